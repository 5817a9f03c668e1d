// pneumap report --db FILE --out DIR [--study NAME]: phase diagrams,
// snapshots, time series and index.html from a result database.

#include <cstdio>
#include <fmt/format.h>
#include <memory>

#include "reports/report.hpp"
#include "study/cli/commands.hpp"

namespace pneumap::cli {

void add_report(CLI::App& app, Action& action) {
  auto opt = std::make_shared<ReportOptions>();
  CLI::App* report =
      app.add_subcommand("report", "phase diagrams, snapshots, time series and index.html from a database");
  report->add_option("--db", opt->db_path, "the result database")->required();
  report->add_option("--out", opt->out_dir, "output folder (index.html and a folder per study)")->required();
  report->add_option("--study", opt->study, "only this study (default: every study in the database)");
  report->add_option("--peers", opt->peers,
                     "a table of other codes' runs (code,setting,value,reference,error,wall_seconds) to draw on the "
                     "error-against-run-time figures");
  report
      ->add_option("--snapshot-colour", opt->snapshot_colour,
                   "colour of the snapshot panels' particles: regime (the run's, as in every figure) or speed")
      ->check(CLI::IsMember({"regime", "speed"}))
      ->capture_default_str();
  report->callback([opt, &action] {
    action = [opt] {
      const ReportSummary r = write_report(*opt);
      const std::string waiting =
          r.still_to_run > 0 ? fmt::format(" ({} still to run: drawn from the finished ones)", r.still_to_run) : "";
      std::fprintf(stderr, "report: %d studies, %d runs%s, %d figures; %s\n", r.studies, r.runs, waiting.c_str(),
                   r.figures, r.index.c_str());
      return exit_done;
    };
  });
}

}  // namespace pneumap::cli
