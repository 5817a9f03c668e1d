// pneumap: flow regimes of pneumatic conveying with an embedded CFD-DEM
// engine. The command line of docs/cli.md.
//
// Sample runs:
//   pneumap check studies/settle-vertical.yaml
//   pneumap sim studies/settle-vertical.yaml --out results/settle
//
// Exit codes: 0 done, 2 bad input, 3 numerically unstable, 1 anything else.

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <fmt/format.h>
#include <optional>
#include <string>
#include <unistd.h>

#include "engine/initial.hpp"
#include "pneumap/version.hpp"
#include "db/database.hpp"
#include "reports/gnuplot.hpp"
#include "reports/report.hpp"
#include "study/classify_frames.hpp"
#include "study/query_output.hpp"
#include "study/runner.hpp"
#include "study/study_file.hpp"
#include "study/scene_file.hpp"
#include "study/sim_run.hpp"

namespace {

constexpr int exit_done = 0, exit_other = 1, exit_bad_input = 2, exit_unstable = 3;

int report_input_errors(const pneumap::SceneInputError& e) {
  for (const auto& err : e.errors) std::fprintf(stderr, "error: %s\n", err.format().c_str());
  return exit_bad_input;
}

int cmd_check(const std::string& scene_path) {
  const pneumap::SceneParams s = pneumap::load_scene(scene_path);
  std::fputs(pneumap::check_report(scene_path, s).c_str(), stdout);
  return exit_done;
}

int cmd_sim(const std::string& scene_path, const std::string& out, bool quiet, const std::optional<double>& classify_from) {
  const pneumap::SceneParams s = pneumap::load_scene(scene_path);
  if (classify_from && *classify_from >= s.time.duration) {
    std::fprintf(stderr, "error: --classify-from: %g s is not before the end of %s (time.duration %g s)\n",
                 *classify_from, scene_path.c_str(), s.time.duration);
    return exit_bad_input;
  }
  const auto particles = pneumap::place_particles(s);
  pneumap::SimOptions so;
  so.out_dir = out;
  so.quiet = quiet;
  so.classify_from = classify_from;
  const pneumap::SimResult r = pneumap::run_scene(s, particles, so);
  if (r.unstable) {
    std::fprintf(stderr, "unstable: %s: %s (status written to %s/summary.json)\n", scene_path.c_str(),
                 r.reason.c_str(), out.c_str());
    return exit_unstable;
  }
  if (!quiet && isatty(STDERR_FILENO))
    std::fprintf(stderr, "done: %ld steps in %.2f s wall; %s/summary.json\n", r.steps, r.wall_seconds, out.c_str());
  if (r.classification) std::printf("%s\n", r.classification->regime.c_str());
  return exit_done;
}

int cmd_classify(const std::string& frames_path, const std::string& scene_path, const std::optional<double>& from,
                 bool json) {
  const pneumap::SceneParams s = pneumap::load_scene(scene_path);
  const pneumap::Classification c = pneumap::classify_frames_file(
      frames_path, pneumap::pipe_geometry(s), from ? *from : pneumap::default_classify_from(s));
  std::fputs((json ? pneumap::classification_json(c) : pneumap::classification_text(c)).c_str(), stdout);
  return exit_done;
}

int cmd_report(const pneumap::ReportOptions& opt) {
  const pneumap::ReportSummary r = pneumap::write_report(opt);
  std::fprintf(stderr, "report: %d studies, %d runs, %d figures; %s\n", r.studies, r.runs, r.figures, r.index.c_str());
  return exit_done;
}

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted = true; }

int cmd_run(const std::string& study_path, const std::string& db_path, int jobs, bool quiet) {
  const pneumap::Study study = pneumap::load_study(study_path);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const pneumap::RunSummary r = pneumap::run_study(study, {db_path, jobs, quiet, &interrupted});
  if (!quiet)
    std::fprintf(stderr, "%s: %d done, %d unstable, %d failed this time, %d already recorded; %s\n",
                 study.name.c_str(), r.done, r.unstable, r.failed, r.skipped, r.db_path.c_str());
  if (interrupted) {
    std::fprintf(stderr, "interrupted: %d cases in flight went back to pending\n", r.released);
    return exit_other;
  }
  if (r.failed > 0) return exit_other;
  if (r.unstable > 0) return exit_unstable;
  return exit_done;
}

int cmd_query(const std::string& db_path, const std::string& sql, const std::string& format) {
  const pneumap::QueryFormat f = format == "table" ? pneumap::QueryFormat::table
                                 : format == "json" ? pneumap::QueryFormat::json
                                                    : pneumap::QueryFormat::csv;
  pneumap::Database db(db_path, pneumap::Database::Mode::read_only);
  const pneumap::QueryResult r = sql.empty() ? db.runs_overview() : db.query(sql);
  std::fputs(pneumap::format_query(r, f).c_str(), stdout);
  return exit_done;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pneumap: flow regimes of pneumatic conveying (CFD-DEM after Lim & Wang 2004)", "pneumap"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print the version and build type");

  std::string scene_path, out_dir;
  bool quiet = false;
  CLI::App* sim = app.add_subcommand("sim", "run one scene");
  sim->add_option("scene", scene_path, "scene file (docs/scene.md)")->required();
  sim->add_option("--out", out_dir, "output folder for summary.json, frames.csv, ParaView files")->required();
  sim->add_flag("--quiet", quiet, "no progress display");
  std::optional<double> sim_classify_from;
  sim->add_option("--classify-from", sim_classify_from,
                  "label the frames at t >= T0 s; the regime goes into summary.json and stdout")
      ->check(CLI::NonNegativeNumber);

  CLI::App* check = app.add_subcommand("check", "validate a scene and print its stability figures");
  check->add_option("scene", scene_path, "scene file")->required();

  std::string db_path, sql, format = "csv", study_path;
  int jobs = 0;
  CLI::App* run = app.add_subcommand("run", "run a study's sweep into the result database; resumes");
  run->add_option("study", study_path, "study file (docs/study.md)")->required();
  run->add_option("--db", db_path, "database (default results/<study>.sqlite)");
  run->add_option("-j,--jobs", jobs, "parallel cases (default: the core count)")->check(CLI::NonNegativeNumber);
  run->add_flag("--quiet", quiet, "no progress and no per-case lines");
  std::string frames_path;
  std::optional<double> classify_from;
  bool json = false;
  CLI::App* classify = app.add_subcommand("classify", "label recorded frames with a flow regime");
  classify->add_option("frames", frames_path, "frames.csv (docs/cli.md)")->required();
  classify->add_option("--scene", scene_path, "the scene the frames were recorded in (its pipe)")->required();
  classify->add_option("--from", classify_from, "classify frames at t >= T0 s (default: the scene's gas.start)")
      ->check(CLI::NonNegativeNumber);
  classify->add_flag("--json", json, "print the label, confidence and every statistic as JSON");
  pneumap::ReportOptions report_opt;
  CLI::App* report = app.add_subcommand("report", "phase diagrams, snapshots, time series and index.html from a database");
  report->add_option("--db", report_opt.db_path, "the result database")->required();
  report->add_option("--out", report_opt.out_dir, "output folder (index.html and a folder per study)")->required();
  report->add_option("--study", report_opt.study, "only this study (default: every study in the database)");
  CLI::App* query = app.add_subcommand("query", "read-only SQL against a result database; CSV on stdout");
  query->add_option("--db", db_path, "the database")->required();
  query->add_option("sql", sql, "SQL (default: a table of runs and labels)");
  query->add_option("--format", format, "csv | table | json")->check(CLI::IsMember({"csv", "table", "json"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? exit_done : exit_bad_input;
  }
  if (show_version) {
    std::printf("pneumap %s (%s)\n", pneumap::engine_version, pneumap::build_type);
    return exit_done;
  }
  try {
    if (*sim) return cmd_sim(scene_path, out_dir, quiet, sim_classify_from);
    if (*check) return cmd_check(scene_path);
    if (*classify) return cmd_classify(frames_path, scene_path, classify_from, json);
    if (*report) return cmd_report(report_opt);
    if (*query) return cmd_query(db_path, sql, format);
    if (*run) return cmd_run(study_path, db_path, jobs, quiet);
  } catch (const pneumap::SceneInputError& e) {
    return report_input_errors(e);
  } catch (const pneumap::GnuplotMissing& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return exit_bad_input;
  } catch (const pneumap::ReportInputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return exit_bad_input;
  } catch (const pneumap::DatabaseError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return exit_bad_input;
  } catch (const pneumap::PlacementError& e) {
    std::fprintf(stderr, "error: %s: particles.init: %s\n", scene_path.c_str(), e.what());
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return exit_other;
  }
  std::fputs(app.help().c_str(), stdout);
  return exit_done;
}
