// pneumap run STUDY [--db FILE] [-j N] [--quiet]: a study's sweep into the
// result database; resumes where it stopped, and Ctrl-C puts the cases in
// flight back to pending.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "study/cli/commands.hpp"
#include "study/input/study_file.hpp"
#include "study/run/runner.hpp"

namespace pneumap::cli {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted = true; }

struct RunArgs {
  std::string study, db;
  int jobs = 0;
  bool quiet = false;
};

int run_sweep(const RunArgs& a) {
  const Study study = load_study(a.study);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const RunSummary r = run_study(study, {a.db, a.jobs, a.quiet, &interrupted});
  if (!a.quiet)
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

}  // namespace

void add_run(CLI::App& app, Action& action) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "run a study's sweep into the result database; resumes");
  run->add_option("study", a->study, "study file (docs/study.md)")->required();
  run->add_option("--db", a->db, "database (default results/<study>.sqlite)");
  run->add_option("-j,--jobs", a->jobs, "parallel cases (default: the core count)")->check(CLI::NonNegativeNumber);
  run->add_flag("--quiet", a->quiet, "no progress and no per-case lines");
  run->callback([a, &action] { action = [a] { return run_sweep(*a); }; });
}

}  // namespace pneumap::cli
