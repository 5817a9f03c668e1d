// The result database: schema and version, WAL and foreign keys, claiming
// and finishing runs, resuming after a kill, read-only queries.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sqlite3.h>

#include "db/database.hpp"
#include "temp_folder.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;

class DatabaseTest : public ::testing::Test {
 protected:
  DatabaseTest() : path_((dir_ / "results.sqlite").string()) {}
  static std::vector<RunRow> rows(int n) {
    std::vector<RunRow> out;
    for (int k = 0; k < n; ++k) out.push_back({"case=" + std::to_string(k), "horizontal", 10, 0.16, 1000, 2e-6, 1, "scene"});
    return out;
  }
  test::TempFolder dir_;
  std::string path_;
};

TEST_F(DatabaseTest, CreatesTheSchemaWithWalAndForeignKeys) {
  Database db(path_, Database::Mode::read_write);
  EXPECT_EQ(db.schema_version(), Database::schema_version_current);
  EXPECT_EQ(*db.query("PRAGMA journal_mode").rows.at(0).at(0), "wal");
  EXPECT_EQ(*db.query("PRAGMA foreign_keys").rows.at(0).at(0), "1");
  for (const char* table : {"studies", "runs", "labels", "metrics", "expected", "series"})
    EXPECT_EQ(db.query(std::string("SELECT name FROM sqlite_master WHERE type='table' AND name='") + table + "'")
                  .rows.size(),
              1u)
        << table;
  // Opening it again migrates nothing and loses nothing.
  const auto id = db.ensure_study("s", "spec");
  Database again(path_, Database::Mode::read_write);
  EXPECT_EQ(again.ensure_study("s", "spec"), id);
}

TEST_F(DatabaseTest, RefusesANewerSchema) {
  {
    Database db(path_, Database::Mode::read_write);
    db.query("PRAGMA user_version = 99");
  }
  EXPECT_THROW(Database(path_, Database::Mode::read_write), DatabaseError);
}

// With a rank, the pending case that ranks highest is claimed first, ties
// going to the first added; without, the first added.
TEST_F(DatabaseTest, RunsAreClaimedByRankThenInTheOrderAdded) {
  Database db(path_, Database::Mode::read_write);
  const auto study = db.ensure_study("sweep", "spec");
  db.add_pending_runs(study, rows(4));
  const auto keys = db.query("SELECT case_key FROM runs ORDER BY id");
  ASSERT_EQ(keys.rows.size(), 4u);
  const std::string k0 = *keys.rows[0][0], k1 = *keys.rows[1][0], k2 = *keys.rows[2][0], k3 = *keys.rows[3][0];
  const auto rank = [&](const std::string& key) { return key == k2 ? 3.0 : key == k0 ? 1.0 : key == k3 ? 1.0 : 0.5; };
  const auto a = db.claim_next(study, rank), b = db.claim_next(study, rank);
  const auto c = db.claim_next(study), d = db.claim_next(study, rank);
  ASSERT_TRUE(a && b && c && d);
  EXPECT_EQ(a->case_key, k2);  // the highest rank
  EXPECT_EQ(b->case_key, k0);  // tied with k3, added first
  EXPECT_EQ(c->case_key, k1);  // no rank: the first added of those left
  EXPECT_EQ(d->case_key, k3);
  EXPECT_FALSE(db.claim_next(study, rank));
}

TEST_F(DatabaseTest, RunsAreClaimedOnceFinishedInOneGoAndResumed) {
  Database db(path_, Database::Mode::read_write);
  const auto study = db.ensure_study("sweep", "spec");
  db.add_pending_runs(study, rows(3));
  db.add_pending_runs(study, rows(3));  // a resumed sweep adds nothing twice
  EXPECT_EQ(db.query("SELECT COUNT(*) FROM runs").rows[0][0], "3");
  const auto a = db.claim_next(study), b = db.claim_next(study);
  ASSERT_TRUE(a && b);
  EXPECT_NE(a->id, b->id);
  RunResult result;
  result.status = "done";
  result.wall_seconds = 1.5;
  result.engine_version = "0.1.0";
  result.metrics = {{"max_overlap_ratio", 0.01}};
  result.labels = {{"regimes", "1", "dunes", 0.8}};
  result.series = {{"pressure_drop", 0.1, 12.5}, {"pressure_drop", 0.2, 13.0}};
  result.snapshot.t = 0.2;
  result.snapshot.particles = {{7, 0.5, 0.01, 3.0, 0.0}, {2, 0.25, 0.02, 4.0, 0.5}};
  result.output_dir = "sweep/case-a";
  db.finish(a->id, result);
  EXPECT_EQ(db.query("SELECT COUNT(*) FROM series WHERE name = 'pressure_drop'").rows[0][0], "2");
  // What a report reads back: the run with its label, series and last frame.
  const std::vector<StudyRun> runs = db.study_runs(study);
  ASSERT_EQ(runs.size(), 3u);
  const auto done = std::find_if(runs.begin(), runs.end(), [&](const StudyRun& r) { return r.id == a->id; });
  ASSERT_NE(done, runs.end());
  EXPECT_EQ(done->regime, "dunes");
  EXPECT_DOUBLE_EQ(done->confidence, 0.8);
  EXPECT_EQ(done->output_dir, "sweep/case-a");
  EXPECT_EQ(db.run_series(a->id).size(), 2u);
  const Snapshot snap = db.run_snapshot(a->id);
  ASSERT_EQ(snap.particles.size(), 2u);
  EXPECT_DOUBLE_EQ(snap.t, 0.2);
  EXPECT_EQ(snap.particles[0].id, 2);  // by particle id
  EXPECT_DOUBLE_EQ(snap.particles[0].vy, 0.5);
  // b was running when the sweep was killed: it goes back to pending.
  EXPECT_EQ(db.reset_running(study), 1);
  const auto counts = db.status_counts(study);
  EXPECT_EQ(counts, (std::vector<std::pair<std::string, int>>{{"done", 1}, {"pending", 2}}));
  EXPECT_EQ(db.query("SELECT regime FROM labels").rows[0][0], "dunes");
  EXPECT_EQ(db.query("SELECT value FROM metrics WHERE name = 'max_overlap_ratio'").rows[0][0], "0.01");
  RunResult maybe;
  maybe.status = "maybe";
  EXPECT_THROW(db.finish(b->id, maybe), DatabaseError);
}

// A database of schema version 1 is migrated in place and keeps its rows.
TEST_F(DatabaseTest, VersionOneDatabaseIsMigrated) {
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw,
                           // the runs table as version 1 wrote it (docs/cli.md's columns and the message)
                           "CREATE TABLE runs(id INTEGER PRIMARY KEY, study_id INTEGER, case_key TEXT, "
                           "orientation TEXT, gas_velocity REAL, loading REAL, particles INTEGER, dt REAL, "
                           "seed INTEGER, scene TEXT, status TEXT NOT NULL DEFAULT 'pending', wall_seconds REAL, "
                           "started TEXT, finished TEXT, engine_version TEXT, message TEXT); "
                           "INSERT INTO runs(case_key) VALUES('old'); PRAGMA user_version = 1;",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  }
  Database db(path_, Database::Mode::read_write);
  EXPECT_EQ(db.schema_version(), Database::schema_version_current);
  const QueryResult r = db.query("SELECT case_key, output_dir FROM runs");
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(*r.rows[0][0], "old");
  EXPECT_FALSE(r.rows[0][1]);
  EXPECT_EQ(db.query("SELECT COUNT(*) FROM snapshots").rows[0][0], "0");
}

TEST_F(DatabaseTest, ReadOnlyCannotChangeTheDatabase) {
  {
    Database db(path_, Database::Mode::read_write);
    db.add_pending_runs(db.ensure_study("s", "spec"), rows(1));
  }
  Database ro(path_, Database::Mode::read_only);
  EXPECT_EQ(ro.query("SELECT COUNT(*) FROM runs").rows[0][0], "1");
  EXPECT_THROW(ro.query("DELETE FROM runs"), DatabaseError);
  EXPECT_THROW(ro.query("DROP TABLE runs"), DatabaseError);
  EXPECT_EQ(ro.query("SELECT COUNT(*) FROM runs").rows[0][0], "1");
  EXPECT_THROW(Database((dir_ / "none.sqlite").string(), Database::Mode::read_only), DatabaseError);
}

}  // namespace
}  // namespace pneumap

namespace pneumap {
namespace {

// Version 3 lets a run be `stopped`. A database of version 2 (whose runs
// table refuses that status) is migrated on opening: its runs and what
// refers to them kept, the foreign keys still holding.
TEST_F(DatabaseTest, MigratesAVersionTwoDatabaseToAllowStoppedRuns) {
  std::int64_t study = 0;
  {
    Database db(path_, Database::Mode::read_write);
    study = db.ensure_study("old", "spec");
  }
  {  // the runs table as version 2 had it, with a run and its label
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &raw), SQLITE_OK);
    const char* v2 = R"sql(
PRAGMA foreign_keys = OFF;
DROP TABLE warnings;
DROP TABLE runs;
CREATE TABLE runs(id INTEGER PRIMARY KEY, study_id INTEGER REFERENCES studies(id),
     case_key TEXT, orientation TEXT, gas_velocity REAL, loading REAL, particles INTEGER, dt REAL, seed INTEGER,
     scene TEXT, status TEXT NOT NULL DEFAULT 'pending'
       CHECK (status IN ('pending', 'running', 'done', 'failed', 'unstable')),
     wall_seconds REAL, started TEXT, finished TEXT, engine_version TEXT, message TEXT, output_dir TEXT,
     UNIQUE(study_id, case_key));
INSERT INTO runs(id, study_id, case_key, status, wall_seconds) VALUES(7, 1, 'seed=1', 'done', 12.5);
INSERT INTO labels(run_id, classifier, regime, confidence) VALUES(7, 'c', 'slug', 0.9);
PRAGMA user_version = 2;
)sql";
    ASSERT_EQ(sqlite3_exec(raw, v2, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(raw);
    EXPECT_NE(sqlite3_exec(raw, "UPDATE runs SET status = 'stopped'", nullptr, nullptr, nullptr), SQLITE_OK)
        << "version 2 took a stopped run";
    sqlite3_close(raw);
  }
  Database db(path_, Database::Mode::read_write);
  EXPECT_EQ(db.schema_version(), Database::schema_version_current);  // through 3 (stopped) and on
  EXPECT_EQ(*db.query("SELECT case_key || ' ' || status || ' ' || wall_seconds FROM runs").rows.at(0).at(0),
            "seed=1 done 12.5");
  EXPECT_EQ(*db.query("SELECT regime FROM labels WHERE run_id = 7").rows.at(0).at(0), "slug");
  db.add_pending_runs(study, rows(1));
  const auto claimed = db.claim_next(study);
  ASSERT_TRUE(claimed);
  RunResult stopped;
  stopped.status = "stopped";
  stopped.wall_seconds = 3;
  db.finish(claimed->id, stopped);
  EXPECT_EQ(*db.query("SELECT status FROM runs WHERE id = " + std::to_string(claimed->id)).rows.at(0).at(0), "stopped");
  // A stopped case is claimed again (it goes on from its checkpoint).
  const auto again = db.claim_next(study);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id, claimed->id);
  // The labels still refer to runs: deleting the run deletes its label.
  db.query("DELETE FROM runs WHERE id = 7");
  EXPECT_EQ(*db.query("SELECT COUNT(*) FROM labels").rows.at(0).at(0), "0");
}

}  // namespace
}  // namespace pneumap

namespace pneumap {
namespace {

// A shard is merged only at this pneumap's schema version: one of another
// (an older pneumap's, before it is opened by this one) is refused, and
// nothing of it is written.
TEST_F(DatabaseTest, MergeRefusesAShardOfAnotherSchemaVersion) {
  const std::string shard = (dir_ / "shard.sqlite").string();
  {
    Database s(shard, Database::Mode::read_write);
    s.add_pending_runs(s.ensure_study("sweep", "spec"), rows(1));
    s.query("PRAGMA user_version = 2");
  }
  Database db(path_, Database::Mode::read_write);
  try {
    db.merge_shard(shard, "");
    FAIL() << "merged a shard of schema version 2";
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(*db.query("SELECT COUNT(*) FROM studies").rows.at(0).at(0), "0");
}

// A run's warnings are stored in order, read back with the run, cleared
// when it is recorded anew, and carried by a merged shard.
TEST_F(DatabaseTest, WarningsGoWithTheirRunIntoReportsAndMerges) {
  const std::string shard = (dir_ / "shard.sqlite").string();
  {
    Database s(shard, Database::Mode::read_write);
    const auto study = s.ensure_study("sweep", "spec");
    s.add_pending_runs(study, rows(1));
    const auto run = s.claim_next(study);
    ASSERT_TRUE(run);
    RunResult r;
    r.status = "done";
    r.warnings = {"the largest overlap at a wall was 0.12 d", "the largest overlap between particles was 0.11 d"};
    s.finish(run->id, r);
    const std::vector<StudyRun> runs = s.study_runs(study);
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].warnings, r.warnings);
  }
  Database db(path_, Database::Mode::read_write);
  db.merge_shard(shard, "");
  const auto study = db.study_id("sweep");
  ASSERT_TRUE(study);
  std::vector<StudyRun> runs = db.study_runs(*study);
  ASSERT_EQ(runs.size(), 1u);
  ASSERT_EQ(runs[0].warnings.size(), 2u);
  EXPECT_EQ(runs[0].warnings[1], "the largest overlap between particles was 0.11 d");
  RunResult again;  // recorded anew without warnings: the old ones go
  again.status = "done";
  db.finish(runs[0].id, again);
  EXPECT_TRUE(db.study_runs(*study)[0].warnings.empty());
}

}  // namespace
}  // namespace pneumap
