// Sweeps in pieces: `run --case` into result shards, `db merge`, the
// Slurm scripts of `run --slurm` (run here by hand, task by task, as Slurm
// would run them; tests/slurm/ submits them to a real Slurm), and stopped
// runs going on from their checkpoints (`sim --restart`, SIGTERM).

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <string>

#include "cli_support.hpp"
#include "db/database.hpp"

namespace pneumap::test {
namespace {

// Four quick cases of a horizontal pipe with gas, so that each gets a label.
const char* const base_scene =
    "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed_until_gas}\n"
    "particles: {count: 60, init: random}\n"
    "gas: {velocity: 10.0, start: 0.01, cell: 4.0e-3}\n"
    "time: {duration: 0.03}\noutput: {every: 0.005}\n";
const char* const study_text = "study: pieces\nscene: base.yaml\nsweep: {particles.seed: [1, 2], gas.velocity: [8.0, 12.0]}\n";

std::string one_value(const std::string& db_path, const std::string& sql) {
  Database db(db_path, Database::Mode::read_only);
  const QueryResult r = db.query(sql);
  return r.rows.empty() ? "" : r.rows.at(0).at(0).value_or("NULL");
}

// Every table's rows but the times, which differ between two runs of a case.
std::string results_of(const std::string& db_path) {
  return one_value(db_path,
                   "SELECT group_concat(x, '|') FROM (SELECT r.case_key || ':' || r.status || ':' || "
                   "(SELECT group_concat(regime) FROM labels l WHERE l.run_id = r.id) || ':' || "
                   "(SELECT group_concat(name || '=' || value) FROM metrics m WHERE m.run_id = r.id AND "
                   "name NOT LIKE '%wall%' AND name NOT LIKE '%per_second%') || ':' || "
                   "(SELECT COUNT(*) FROM series s WHERE s.run_id = r.id) || ':' || "
                   "(SELECT COUNT(*) FROM snapshots s WHERE s.run_id = r.id) AS x FROM runs r ORDER BY r.case_key)");
}

TEST(Pieces, RunCaseRunsThatCaseAloneAndRefusesAnUnknownKey) {
  TempDir dir;
  dir.write("base.yaml", base_scene);
  const std::string study = dir.write("study.yaml", study_text);
  const Result one = dir.run("run " + shell_quote(study) + " --case 'particles.seed=2;gas.velocity=8' --db one.sqlite");
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(one_value((dir / "one.sqlite").string(), "SELECT group_concat(case_key || ' ' || status) FROM runs"),
            "particles.seed=2;gas.velocity=8 done");
  const Result bad = dir.run("run " + shell_quote(study) + " --case 'particles.seed=7' --db one.sqlite");
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "study.yaml: --case: the study has no case 'particles.seed=7'")) << bad.err;
}

// Shards merged give the database a sweep gives, and merging again
// changes nothing; a shard of another study is refused.
TEST(Pieces, MergedShardsHoldWhatTheSweepHoldsAndMergingAgainChangesNothing) {
  TempDir dir;
  dir.write("base.yaml", base_scene);
  const std::string study = dir.write("study.yaml", study_text);
  ASSERT_EQ(dir.run("run " + shell_quote(study) + " -j 2 --quiet --db whole/sweep.sqlite").code, 0);
  std::string shards;
  for (const char* key : {"particles.seed=1;gas.velocity=8", "particles.seed=1;gas.velocity=12",
                          "particles.seed=2;gas.velocity=8", "particles.seed=2;gas.velocity=12"}) {
    const std::string shard = std::string("shards/") + key + ".sqlite";
    const Result r = dir.run("run " + shell_quote(study) + " --case '" + key + "' --db '" + shard + "' --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    shards += " '" + shard + "'";
  }
  const Result merged = dir.run("db merge" + shards + " --into merged/all.sqlite");
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_TRUE(contains(merged.err, "pieces: 1 merged, 0 already there")) << merged.err;
  const std::string whole = results_of((dir / "whole/sweep.sqlite").string());
  const std::string all = results_of((dir / "merged/all.sqlite").string());
  EXPECT_EQ(all, whole);
  EXPECT_TRUE(contains(all, "done:")) << all;
  // Each merged run's folder, read from the merged database's folder, is there.
  const std::string folder = one_value((dir / "merged/all.sqlite").string(), "SELECT output_dir FROM runs LIMIT 1");
  EXPECT_TRUE(fs::exists(dir / "merged" / folder / "summary.json")) << folder;
  const std::string finished = one_value((dir / "merged/all.sqlite").string(), "SELECT group_concat(finished) FROM runs");

  const Result again = dir.run("db merge" + shards + " --into merged/all.sqlite");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(contains(again.err, "pieces: 0 merged, 1 already there")) << again.err;
  EXPECT_EQ(results_of((dir / "merged/all.sqlite").string()), all);
  EXPECT_EQ(one_value((dir / "merged/all.sqlite").string(), "SELECT group_concat(finished) FROM runs"), finished);
  EXPECT_EQ(one_value((dir / "merged/all.sqlite").string(), "SELECT COUNT(*) FROM labels"), "4");

  // The study file changed, and a shard of it: refused, nothing written.
  const std::string edited = dir.write("edited.yaml", std::string(study_text) + "classify: {from: 0.02}\n");
  ASSERT_EQ(dir.run("run " + shell_quote(edited) + " --case 'particles.seed=1;gas.velocity=8' --db other.sqlite --quiet").code, 0);
  const Result refused = dir.run("db merge other.sqlite --into merged/all.sqlite");
  EXPECT_EQ(refused.code, 2);
  EXPECT_TRUE(contains(refused.err, "other.sqlite is of another study")) << refused.err;
  EXPECT_EQ(results_of((dir / "merged/all.sqlite").string()), all);
  // Not a pneumap database at all.
  dir.write("empty.sqlite", "");
  EXPECT_EQ(dir.run("db merge empty.sqlite --into merged/all.sqlite").code, 2);
}

// run --slurm --dry-run writes the job array, the merge job and the cases
// file, and prints the sbatch commands. The scripts are then run here task
// by task as Slurm runs them (SLURM_ARRAY_TASK_ID), and the merge script
// after them: the database ends as a sweep's. A second submission sends
// only what is not recorded.
TEST(Pieces, SlurmScriptsRunTaskByTaskGiveTheSweepsDatabase) {
  TempDir dir;
  dir.write("base.yaml", base_scene);
  const std::string study = dir.write("study.yaml", study_text);
  const Result dry = dir.run("run " + shell_quote(study) +
                             " --slurm --dry-run --db out/pieces.sqlite --partition short --time 00:10:00 --max-parallel 2");
  ASSERT_EQ(dry.code, 0) << dry.err;
  EXPECT_TRUE(contains(dry.err, "4 of 4 cases to run")) << dry.err;
  const auto lines = lines_of(dry.out);
  ASSERT_EQ(lines.size(), 2u) << dry.out;
  EXPECT_TRUE(contains(lines[0], "array=$(sbatch --parsable ")) << lines[0];
  EXPECT_TRUE(contains(lines[1], "sbatch --parsable --dependency=afterany:${array%%;*} ")) << lines[1];
  const fs::path slurm = dir / "out/pieces.slurm";
  const std::string array = read_text(slurm / "array.sh");
  for (const char* want : {"#SBATCH --array=0-3%2", "#SBATCH --partition=short", "#SBATCH --time=00:10:00",
                           "--case \"$key\" --db", "exec "})
    EXPECT_TRUE(contains(array, want)) << want << "\n" << array;
  EXPECT_TRUE(contains(read_text(slurm / "merge.sh"), " db merge ")) << read_text(slurm / "merge.sh");
  ASSERT_EQ(lines_of(read_text(slurm / "cases.txt")).size(), 4u);
  // Every case resolved into its folder before anything runs.
  EXPECT_TRUE(contains(read_text(slurm / "shards/pieces/particles.seed=1;gas.velocity=8/scene.yaml"), "velocity: 8"));

  // Task 2 alone, then a second dry submission: three cases left.
  const std::string task = "cd " + shell_quote(dir.path().string()) + " && SLURM_ARRAY_TASK_ID=";
  ASSERT_EQ(std::system((task + "2 bash " + shell_quote((slurm / "array.sh").string()) + " >/dev/null 2>&1").c_str()), 0);
  const Result second = dir.run("run " + shell_quote(study) + " --slurm --dry-run --db out/pieces.sqlite");
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_TRUE(contains(second.err, "3 of 4 cases to run")) << second.err;
  for (int k = 0; k < 3; ++k)
    ASSERT_EQ(std::system((task + std::to_string(k) + " bash " + shell_quote((slurm / "array.sh").string()) +
                           " >/dev/null 2>&1").c_str()),
              0);
  ASSERT_EQ(std::system(("bash " + shell_quote((slurm / "merge.sh").string()) + " >/dev/null 2>&1").c_str()), 0);
  ASSERT_EQ(dir.run("run " + shell_quote(study) + " -j 2 --quiet --db local/pieces.sqlite").code, 0);
  EXPECT_EQ(results_of((dir / "out/pieces.sqlite").string()), results_of((dir / "local/pieces.sqlite").string()));
  const Result done = dir.run("run " + shell_quote(study) + " --slurm --dry-run --db out/pieces.sqlite");
  EXPECT_EQ(done.code, 0) << done.err;
  EXPECT_TRUE(contains(done.err, "nothing to submit")) << done.err;
  EXPECT_EQ(done.out, "");

  const Result bad = dir.run("run " + shell_quote(study) + " --slurm --dry-run --time 10min");
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "--time: '10min' is not HH:MM:SS")) << bad.err;
  EXPECT_EQ(dir.run("run " + shell_quote(study) + " --time 00:10:00").code, 2) << "--time without --slurm";
}

// sim --stop-at stops as SIGTERM does: status stopped, a checkpoint;
// --restart goes on from it to the frames the whole run writes.
// (tests/checkpoint_test.cpp holds the state to the bit.)
TEST(Pieces, SimStoppedGoesOnWithRestart) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", base_scene);
  ASSERT_EQ(dir.run("sim " + shell_quote(scene) + " --out whole --quiet").code, 0);
  const Result stopped = dir.run("sim " + shell_quote(scene) + " --out parts --quiet --stop-at 0.017");
  EXPECT_EQ(stopped.code, 1) << stopped.err;
  EXPECT_TRUE(contains(stopped.err, "--restart parts --out parts")) << stopped.err;
  EXPECT_EQ(read_json(dir / "parts/summary.json").get("status")->string, "stopped");
  ASSERT_TRUE(fs::exists(dir / "parts/checkpoint.bin"));
  const Result rest = dir.run("sim " + shell_quote(scene) + " --restart parts --out parts --quiet");
  ASSERT_EQ(rest.code, 0) << rest.err;
  EXPECT_EQ(read_text(dir / "parts/frames.csv"), read_text(dir / "whole/frames.csv"));
  EXPECT_EQ(read_text(dir / "parts/gas.csv"), read_text(dir / "whole/gas.csv"));
  EXPECT_NEAR(number_of(read_json(dir / "parts/summary.json"), "restarted_from"), 0.017, 1e-5);
  EXPECT_FALSE(fs::exists(dir / "parts/checkpoint.bin"));

  const Result none = dir.run("sim " + shell_quote(scene) + " --restart parts --out again --quiet");
  EXPECT_EQ(none.code, 2);
  EXPECT_TRUE(contains(none.err, "no checkpoint in parts")) << none.err;
  ASSERT_EQ(dir.run("sim " + shell_quote(scene) + " --out other --quiet --stop-at 0.01").code, 1);
  const std::string changed = dir.write("changed.yaml", std::string(base_scene) + "contact: {friction: 0.1}\n");
  const Result refused = dir.run("sim " + shell_quote(changed) + " --restart other --out other --quiet");
  EXPECT_EQ(refused.code, 2);
  EXPECT_TRUE(contains(refused.err, "another scene")) << refused.err;
  dir.write("other/checkpoint.bin", "not a checkpoint");
  const Result damaged = dir.run("sim " + shell_quote(scene) + " --restart other --out other --quiet");
  EXPECT_EQ(damaged.code, 2);
  EXPECT_TRUE(contains(damaged.err, "is not a pneumap checkpoint")) << damaged.err;
}

// SIGTERM (Slurm at a time limit) stops a sweep's cases as `stopped`, each
// with its checkpoint; the next sweep goes on from them.
TEST(Pieces, SweepStoppedBySigtermGoesOnFromItsCheckpoints) {
  TempDir dir;
  dir.write("base.yaml", "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
                         "particles: {count: 400, init: random}\ntime: {duration: 0.6}\noutput: {every: 0.05}\n");
  const std::string study = dir.write("study.yaml", "study: term\nscene: base.yaml\nsweep: {particles.seed: [1, 2]}\n");
  const std::string db_path = (dir / "results/term.sqlite").string();
  const int pid = start_in_background(dir, "run " + shell_quote(study) + " -j 2", (dir / "err.txt").string());
  ASSERT_GT(pid, 0);
  ASSERT_EQ(wait_for_runs(db_path, "running", 2, 20), 2);
  ::usleep(300000);
  ::kill(pid, SIGTERM);
  wait_until_gone(pid);
  EXPECT_TRUE(contains(read_text(dir / "err.txt"), "recorded stopped")) << read_text(dir / "err.txt");
  ASSERT_EQ(one_value(db_path, "SELECT COUNT(*) FROM runs WHERE status = 'stopped'"), "2") << read_text(dir / "err.txt");
  EXPECT_TRUE(fs::exists(dir / "results/term/particles.seed=1/checkpoint.bin"));
  EXPECT_EQ(read_json(dir / "results/term/particles.seed=1/summary.json").get("status")->string, "stopped");
  const Result again = dir.run("run " + shell_quote(study) + " -j 2");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(contains(again.err, "2 done, 0 unstable, 0 failed this time, 2 went on from a checkpoint")) << again.err;
  EXPECT_EQ(one_value(db_path, "SELECT COUNT(*) FROM runs WHERE status = 'done'"), "2");
  EXPECT_GT(number_of(read_json(dir / "results/term/particles.seed=2/summary.json"), "restarted_from"), 0);
}

}  // namespace
}  // namespace pneumap::test

namespace pneumap::test {
namespace {

// kill -9 gives no warning: a sweep killed so goes on from each running
// case's last periodic checkpoint (output.checkpoint), not from t = 0.
TEST(Pieces, SweepKilledGoesOnFromTheLastPeriodicCheckpoint) {
  TempDir dir;
  dir.write("base.yaml", "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
                         "particles: {count: 400, init: random}\ntime: {duration: 0.6}\n"
                         "output: {every: 0.05, checkpoint: 0.1}\n");
  const std::string study = dir.write("study.yaml", "study: killed\nscene: base.yaml\nsweep: {particles.seed: [1]}\n");
  const int pid = start_in_background(dir, "run " + shell_quote(study) + " -j 1 --quiet", "/dev/null");
  ASSERT_GT(pid, 0);
  const fs::path checkpoint = dir / "results/killed/particles.seed=1/checkpoint.bin";
  for (int k = 0; k < 2400 && !fs::exists(checkpoint); ++k) ::usleep(25000);
  ASSERT_TRUE(fs::exists(checkpoint)) << "no checkpoint within 60 s";
  ::kill(pid, SIGKILL);
  wait_until_gone(pid);
  EXPECT_EQ(one_value((dir / "results/killed.sqlite").string(), "SELECT status FROM runs"), "running");
  const Result again = dir.run("run " + shell_quote(study) + " -j 1");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(contains(again.err, "1 done, 0 unstable, 0 failed this time, 1 went on from a checkpoint")) << again.err;
  const double from = number_of(read_json(dir / "results/killed/particles.seed=1/summary.json"), "restarted_from");
  EXPECT_GE(from, 0.1 - 1e-9);
  EXPECT_NEAR(std::remainder(from, 0.1), 0.0, 1e-6) << "a checkpoint is written every 0.1 s of simulated time";
}

}  // namespace
}  // namespace pneumap::test

namespace pneumap::test {
namespace {

// A changed study or engine is run again case by case in the same
// database: run --rerun [GLOB] replaces the matching cases' results (their
// scene the study file's now), db forget removes cases so that the next
// sweep runs them; the others keep their rows and finish times.
TEST(Reruns, RerunAndForgetRunTheChosenCasesAgainInTheSameDatabase) {
  TempDir dir;
  dir.write("base.yaml", base_scene);
  const std::string study = dir.write("study.yaml", study_text);
  const std::string db = (dir / "results/pieces.sqlite").string();
  ASSERT_EQ(dir.run("run " + shell_quote(study) + " -j 2 --quiet").code, 0);
  const auto finished = [&](const std::string& key) {
    return one_value(db, "SELECT finished || ' ' || status FROM runs WHERE case_key = '" + key + "'");
  };
  const std::string kept = finished("particles.seed=2;gas.velocity=12");
  ::sleep(1);  // finish times have one-second resolution

  // The base scene edited: --rerun of seed 1 runs those two again, with the new scene.
  dir.write("base.yaml", std::string(base_scene) + "contact: {friction: 0.1}\n");
  const Result rerun = dir.run("run " + shell_quote(study) + " --rerun 'particles.seed=1;*' -j 2");
  ASSERT_EQ(rerun.code, 0) << rerun.err;
  EXPECT_TRUE(contains(rerun.err, "2 done, 0 unstable, 0 failed this time, 2 recorded run again (--rerun)")) << rerun.err;
  EXPECT_EQ(one_value(db, "SELECT COUNT(*) FROM runs WHERE scene LIKE '%friction: 0.1%'"), "2");
  EXPECT_EQ(one_value(db, "SELECT COUNT(*) FROM labels"), "4");
  EXPECT_EQ(finished("particles.seed=2;gas.velocity=12"), kept);
  EXPECT_TRUE(contains(rerun.err, "warning: 2 cases recorded")) << "the two not rerun still have the old scene:\n" << rerun.err;

  const Result forget = dir.run("db forget --db " + shell_quote(db) + " --study pieces --case '*velocity=12'");
  ASSERT_EQ(forget.code, 0) << forget.err;
  EXPECT_TRUE(contains(forget.err, "2 cases of pieces forgotten")) << forget.err;
  EXPECT_EQ(one_value(db, "SELECT COUNT(*) FROM runs"), "2");
  EXPECT_EQ(one_value(db, "SELECT COUNT(*) FROM labels"), "2") << "a forgotten run's label stayed";
  const Result again = dir.run("run " + shell_quote(study) + " -j 2");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(contains(again.err, "2 done, 0 unstable, 0 failed this time, 2 already recorded")) << again.err;
  EXPECT_EQ(dir.run("db forget --db " + shell_quote(db) + " --study nosuch").code, 2);
}

}  // namespace
}  // namespace pneumap::test

namespace pneumap::test {
namespace {

// A checkpoint in a case's folder that the case cannot go on from (here:
// written for another scene) is dropped, and the case runs from t = 0.
TEST(Pieces, SweepStartsAgainFromZeroPastACheckpointOfAnotherScene) {
  TempDir dir;
  dir.write("base.yaml", base_scene);
  const std::string other = dir.write("other.yaml", std::string(base_scene) + "contact: {friction: 0.1}\n");
  const std::string study = dir.write("study.yaml", "study: stale\nscene: base.yaml\nsweep: {particles.seed: [1]}\n");
  ASSERT_EQ(dir.run("sim " + shell_quote(other) + " --out 'results/stale/particles.seed=1' --quiet --stop-at 0.01").code, 1);
  ASSERT_TRUE(fs::exists(dir / "results/stale/particles.seed=1/checkpoint.bin"));
  const Result r = dir.run("run " + shell_quote(study) + " -j 1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "1 done, 0 unstable, 0 failed this time, 0 already recorded")) << r.err;
  EXPECT_FALSE(contains(r.err, "went on from a checkpoint")) << r.err;
  EXPECT_EQ(read_json(dir / "results/stale/particles.seed=1/summary.json").get("restarted_from"), nullptr);
  EXPECT_FALSE(fs::exists(dir / "results/stale/particles.seed=1/checkpoint.bin"));
}

}  // namespace
}  // namespace pneumap::test
