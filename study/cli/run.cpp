// pneumap run STUDY [--db FILE] [-j N] [--quiet] [--case KEY]
//   [--slurm [--partition P] [--time HH:MM:SS] [--max-parallel N] [--dry-run]]:
// a study's sweep into the result database; resumes where it stopped.
// Ctrl-C puts the cases in flight back to pending, SIGTERM records them
// stopped; both leave checkpoints the next sweep goes on from. --slurm
// hands the sweep to Slurm instead (study/run/slurm.hpp).

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "study/cli/commands.hpp"
#include "study/input/study_file.hpp"
#include "study/run/runner.hpp"
#include "study/run/slurm.hpp"

namespace pneumap::cli {
namespace {

std::atomic<int> stop_signal{0};
extern "C" void on_sweep_stop(int sig) { stop_signal = sig; }

struct RunArgs {
  std::string study, db, only_case;
  int jobs = 0;
  bool quiet = false;
  bool slurm = false, dry_run = false;
  std::string partition, time_limit;
  int max_parallel = 0;
  std::optional<std::string> rerun;  // --rerun [GLOB]
};

int run_sweep(const RunArgs& a) {
  const Study study = load_study(a.study);
  const auto has_case = [&](const std::string& key) {
    return std::any_of(study.cases.begin(), study.cases.end(), [&](const StudyCase& c) { return c.key == key; });
  };
  if (!a.only_case.empty() && !has_case(a.only_case)) {
    std::fprintf(stderr, "error: %s: --case: the study has no case '%s' (its first is '%s')\n", a.study.c_str(),
                 a.only_case.c_str(), study.cases.empty() ? "" : study.cases.front().key.c_str());
    return exit_bad_input;
  }
  if (a.slurm) {
    SlurmOptions so;
    so.db_path = a.db;
    so.partition = a.partition;
    so.time_limit = a.time_limit;
    so.max_parallel = a.max_parallel;
    so.dry_run = a.dry_run;
    if (const std::string bad = slurm_time_problem(so.time_limit); !bad.empty()) {
      std::fprintf(stderr, "error: --time: %s\n", bad.c_str());
      return exit_bad_input;
    }
    return submit_to_slurm(study, so);
  }
  std::signal(SIGINT, on_sweep_stop);
  std::signal(SIGTERM, on_sweep_stop);
  RunOptions ro;
  ro.db_path = a.db;
  ro.jobs = a.jobs;
  ro.quiet = a.quiet;
  ro.stop = &stop_signal;
  ro.only_case = a.only_case;
  ro.rerun = a.rerun;
  const RunSummary r = run_study(study, ro);
  if (!a.quiet) {
    std::string stopped;
    if (r.stopped > 0) stopped += ", " + std::to_string(r.stopped) + " stopped";
    if (r.restarted > 0) stopped += ", " + std::to_string(r.restarted) + " went on from a checkpoint";
    if (a.rerun) stopped += ", " + std::to_string(r.rerun) + " recorded run again (--rerun)";
    std::fprintf(stderr, "%s: %d done, %d unstable, %d failed this time%s, %d already recorded; %s\n",
                 study.name.c_str(), r.done, r.unstable, r.failed, stopped.c_str(), r.skipped, r.db_path.c_str());
  }
  if (stop_signal == SIGTERM) {
    std::fprintf(stderr, "stopped (SIGTERM): %d cases in flight are recorded stopped, with checkpoints to go on from\n",
                 r.stopped);
    return exit_other;
  }
  if (stop_signal != 0) {
    std::fprintf(stderr, "interrupted: %d cases in flight went back to pending, with checkpoints to go on from\n",
                 r.released);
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
  run->add_option("-j,--jobs", a->jobs, "parallel cases (default: the cores this process may use)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--quiet", a->quiet, "no progress and no per-case lines");
  run->add_option_function<std::string>(
         "--rerun", [a](const std::string& glob) { a->rerun = glob.empty() ? "*" : glob; },
         "run recorded cases again: all, or those whose key matches GLOB (* ? [..]); their results are replaced")
      ->expected(0, 1)
      ->default_str("*");
  run->add_option("--case", a->only_case, "run only the case with this key (what each Slurm array task runs)");
  run->add_flag("--slurm", a->slurm,
                "submit the sweep to Slurm: a job array, one task per case missing, failed or stopped, each into "
                "its own shard, and a dependent job that merges them into --db");
  run->add_option("--partition", a->partition, "--slurm: the partition to submit to (default: the cluster's)");
  run->add_option("--time", a->time_limit, "--slurm: each task's time limit, HH:MM:SS (or D-HH:MM:SS)");
  run->add_option("--max-parallel", a->max_parallel, "--slurm: tasks running at once (the array's %N; default: no limit)")
      ->check(CLI::PositiveNumber);
  run->add_flag("--dry-run", a->dry_run, "--slurm: write the scripts and print the sbatch commands, submit nothing");
  run->callback([a, &action] {
    if (!a->slurm && (!a->partition.empty() || !a->time_limit.empty() || a->max_parallel > 0 || a->dry_run))
      throw CLI::ValidationError("--partition, --time, --max-parallel and --dry-run", "go with --slurm only");
    if (a->slurm && a->rerun)
      throw CLI::ValidationError("--rerun", "goes with a local run (db forget, then --slurm, reruns on a cluster)");
    if (a->slurm && !a->only_case.empty())
      throw CLI::ValidationError("--case", "runs one case here; --slurm submits the study's cases");
    action = [a] { return run_sweep(*a); };
  });
}

}  // namespace pneumap::cli
