// pneumap: flow regimes of pneumatic conveying with an embedded CFD-DEM
// engine. The command line of docs/cli.md; each command in its own file.
//
// Sample runs:
//   pneumap check studies/settle-vertical.yaml
//   pneumap sim studies/settle-vertical.yaml --out results/settle
//
// Exit codes: 0 done, 2 bad input, 3 numerically unstable, 1 anything else.

#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "db/database.hpp"
#include "engine/initial.hpp"
#include "engine/state_archive.hpp"
#include "pneumap/version.hpp"
#include "reports/gnuplot.hpp"
#include "reports/report.hpp"
#include "study/cli/commands.hpp"
#include "study/input/scene_file.hpp"

int main(int argc, char** argv) {
  using namespace pneumap::cli;
  CLI::App app{"pneumap: flow regimes of pneumatic conveying (CFD-DEM after Lim & Wang 2004)", "pneumap"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print the version and build type");
  Action action;
  add_sim(app, action);
  add_check(app, action);
  add_run(app, action);
  add_classify(app, action);
  add_report(app, action);
  add_query(app, action);
  add_db(app, action);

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
  if (!action) {
    std::fputs(app.help().c_str(), stdout);
    return exit_done;
  }
  const auto error = [](const std::exception& e, int code) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return code;
  };
  try {
    return action();
  } catch (const pneumap::SceneInputError& e) {
    for (const auto& err : e.errors) std::fprintf(stderr, "error: %s\n", err.format().c_str());
    return exit_bad_input;
  } catch (const pneumap::GnuplotMissing& e) {
    return error(e, exit_bad_input);
  } catch (const pneumap::ReportInputError& e) {
    return error(e, exit_bad_input);
  } catch (const pneumap::DatabaseError& e) {
    return error(e, exit_bad_input);
  } catch (const pneumap::CheckpointError& e) {  // sim --restart: damaged, or of another window
    return error(e, exit_bad_input);
  } catch (const std::exception& e) {
    return error(e, exit_other);
  }
}
