#include "db/database.hpp"

#include <sqlite3.h>

#include <chrono>
#include <ctime>
#include <filesystem>

namespace pneumap {
namespace {

// Schema, one entry per version: migration k takes a database from
// version k to k + 1. Version 1 is the tables of docs/cli.md, plus the
// run's message, the labels' classifier version, a table of time series
// and indices; version 2 adds the run's folder and its last frame;
// version 3 lets a run be `stopped` (by SIGTERM, with a checkpoint to go
// on from).
const char* const migrations[] = {
    R"sql(
CREATE TABLE studies(id INTEGER PRIMARY KEY, name TEXT UNIQUE, spec TEXT, created TEXT);
CREATE TABLE runs(id INTEGER PRIMARY KEY, study_id INTEGER REFERENCES studies(id),
     case_key TEXT, orientation TEXT, gas_velocity REAL, loading REAL,
     particles INTEGER, dt REAL, seed INTEGER, scene TEXT,
     status TEXT NOT NULL DEFAULT 'pending'
       CHECK (status IN ('pending', 'running', 'done', 'failed', 'unstable')),
     wall_seconds REAL, started TEXT, finished TEXT, engine_version TEXT, message TEXT,
     UNIQUE(study_id, case_key));
CREATE TABLE labels(run_id INTEGER REFERENCES runs(id) ON DELETE CASCADE, classifier TEXT, regime TEXT,
       confidence REAL, classifier_version TEXT);
CREATE TABLE metrics(run_id INTEGER REFERENCES runs(id) ON DELETE CASCADE, name TEXT, value REAL);
CREATE TABLE expected(study_id INTEGER REFERENCES studies(id), case_key TEXT, regime TEXT, source TEXT);
-- Time series of a run (the classifiers' statistics over time, the mean
-- solids velocity, the pressure drop): one row per quantity and time.
CREATE TABLE series(run_id INTEGER REFERENCES runs(id) ON DELETE CASCADE, name TEXT, t REAL, value REAL);
CREATE INDEX runs_by_status ON runs(study_id, status);
CREATE INDEX series_by_run ON series(run_id, name, t);
CREATE INDEX labels_by_run ON labels(run_id);
CREATE INDEX metrics_by_run ON metrics(run_id, name);
CREATE INDEX expected_by_case ON expected(study_id, case_key);
)sql",
    // Version 2: where a run's files are (its folder, relative to the
    // database's), and its last recorded frame, so a report needs the
    // database alone.
    R"sql(
ALTER TABLE runs ADD COLUMN output_dir TEXT;
CREATE TABLE snapshots(run_id INTEGER REFERENCES runs(id) ON DELETE CASCADE, t REAL, particle INTEGER,
       x REAL, y REAL, vx REAL, vy REAL);
CREATE INDEX snapshots_by_run ON snapshots(run_id);
)sql",
    // Version 3: the status `stopped`. SQLite cannot change a CHECK in
    // place: the table is built anew and renamed (migrate() turns the
    // foreign keys off around it, so dropping the old table deletes none of
    // the rows that refer to it).
    R"sql(
CREATE TABLE runs_v3(id INTEGER PRIMARY KEY, study_id INTEGER REFERENCES studies(id),
     case_key TEXT, orientation TEXT, gas_velocity REAL, loading REAL,
     particles INTEGER, dt REAL, seed INTEGER, scene TEXT,
     status TEXT NOT NULL DEFAULT 'pending'
       CHECK (status IN ('pending', 'running', 'done', 'failed', 'unstable', 'stopped')),
     wall_seconds REAL, started TEXT, finished TEXT, engine_version TEXT, message TEXT, output_dir TEXT,
     UNIQUE(study_id, case_key));
INSERT INTO runs_v3(id, study_id, case_key, orientation, gas_velocity, loading, particles, dt, seed, scene, status,
                    wall_seconds, started, finished, engine_version, message, output_dir)
  SELECT id, study_id, case_key, orientation, gas_velocity, loading, particles, dt, seed, scene, status,
         wall_seconds, started, finished, engine_version, message, output_dir FROM runs;
DROP TABLE runs;
ALTER TABLE runs_v3 RENAME TO runs;
CREATE INDEX runs_by_status ON runs(study_id, status);
)sql",
    // Version 4: what a run went past without stopping (summary.json's
    // `warnings`: an overlap past a tenth of d), a sentence a row.
    R"sql(
CREATE TABLE warnings(run_id INTEGER REFERENCES runs(id) ON DELETE CASCADE, text TEXT);
CREATE INDEX warnings_by_run ON warnings(run_id);
)sql",
};
static_assert(sizeof(migrations) / sizeof(migrations[0]) == Database::schema_version_current);

// Waits for another connection's write for up to this long before giving
// up: sweeps writing one database at the same time take turns.
constexpr int busy_timeout_ms = 30000;

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// A prepared statement, finalised when it goes out of scope.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK)
      throw DatabaseError(std::string("SQL error: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int k, const std::string& v) {
    sqlite3_bind_text(s_, k, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int k, double v) {
    sqlite3_bind_double(s_, k, v);
    return *this;
  }
  Statement& bind(int k, std::int64_t v) {
    sqlite3_bind_int64(s_, k, v);
    return *this;
  }
  // Steps once: true while a row is there.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw DatabaseError(std::string("SQL error: ") + sqlite3_errmsg(db_));
  }
  void run() {
    while (step()) {
    }
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(s_, col); }
  std::string text(int col) const {
    const auto* t = sqlite3_column_text(s_, col);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  sqlite3_stmt* raw() { return s_; }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

// BEGIN IMMEDIATE takes the write lock at once, so that a claim or a
// result is never half-seen by another sweep; rolled back unless committed.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { Statement(db, "BEGIN IMMEDIATE").run(); }
  ~Transaction() {
    if (!done_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  void commit() {
    Statement(db_, "COMMIT").run();
    done_ = true;
  }

 private:
  sqlite3* db_;
  bool done_ = false;
};

// A case's figures (orientation, gas velocity, loading, particles, dt,
// seed, scene) into parameters first .. first + 6.
Statement& bind_case(Statement& s, int first, const RunRow& r) {
  return s.bind(first, r.orientation)
      .bind(first + 1, r.gas_velocity)
      .bind(first + 2, r.loading)
      .bind(first + 3, static_cast<std::int64_t>(r.particles))
      .bind(first + 4, r.dt)
      .bind(first + 5, r.seed)
      .bind(first + 6, r.scene);
}

// A run that has an outcome recorded: the statuses finish() writes.
bool recorded(const std::string& status) {
  return status == "done" || status == "failed" || status == "unstable" || status == "stopped";
}

// Removes what a run recorded (its metrics, labels, series and snapshot),
// before it is recorded anew or run again.
void clear_results(sqlite3* db, std::int64_t run_id) {
  for (const char* table : {"metrics", "labels", "series", "snapshots", "warnings"})
    Statement(db, (std::string("DELETE FROM ") + table + " WHERE run_id = ?1").c_str()).bind(1, run_id).run();
}

}  // namespace

Database::Database(const std::string& path, Mode mode) : path_(path) {
  if (mode == Mode::read_only && !std::filesystem::exists(path))
    throw DatabaseError("no such database: " + path);
  const int flags = mode == Mode::read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw DatabaseError("cannot open " + path + ": " + why);
  }
  sqlite3_busy_timeout(db_, busy_timeout_ms);
  exec("PRAGMA foreign_keys = ON");
  if (mode == Mode::read_write) {
    exec("PRAGMA journal_mode = WAL");
    migrate();
  } else {
    exec("PRAGMA query_only = ON");
    const int v = schema_version();
    if (v > schema_version_current)
      throw DatabaseError(path + " has schema version " + std::to_string(v) + "; this pneumap reads up to " +
                          std::to_string(schema_version_current));
  }
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "unknown error";
    sqlite3_free(err);
    throw DatabaseError("SQL error: " + why);
  }
}

int Database::schema_version() {
  Statement s(db_, "PRAGMA user_version");
  s.step();
  return static_cast<int>(s.integer(0));
}

void Database::migrate() {
  if (schema_version() == schema_version_current) return;
  // Off outside the transaction (SQLite ignores the pragma inside one), on
  // again whatever happens.
  exec("PRAGMA foreign_keys = OFF");
  struct KeysOn {
    Database* d;
    ~KeysOn() { sqlite3_exec(d->db_, "PRAGMA foreign_keys = ON", nullptr, nullptr, nullptr); }
  } keys_on{this};
  Transaction t(db_);
  const int v = schema_version();
  if (v > schema_version_current)
    throw DatabaseError(path_ + " has schema version " + std::to_string(v) + "; this pneumap knows up to " +
                        std::to_string(schema_version_current));
  for (int k = v; k < schema_version_current; ++k) exec(migrations[k]);
  Statement check(db_, "PRAGMA foreign_key_check");
  if (check.step()) throw DatabaseError(path_ + ": the migration left a row that refers to no row");
  exec(("PRAGMA user_version = " + std::to_string(schema_version_current)).c_str());
  t.commit();
}

std::int64_t Database::ensure_study(const std::string& name, const std::string& spec) {
  Transaction t(db_);
  Statement(db_, "INSERT INTO studies(name, spec, created) VALUES(?1, ?2, ?3) ON CONFLICT(name) DO UPDATE SET spec = ?2")
      .bind(1, name)
      .bind(2, spec)
      .bind(3, now_utc())
      .run();
  Statement q(db_, "SELECT id FROM studies WHERE name = ?1");
  q.bind(1, name).step();
  const std::int64_t id = q.integer(0);
  t.commit();
  return id;
}

void Database::add_pending_runs(std::int64_t study_id, const std::vector<RunRow>& runs) {
  Transaction t(db_);
  Statement s(db_,
              "INSERT INTO runs(study_id, case_key, orientation, gas_velocity, loading, particles, dt, seed, scene, "
              "status) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, 'pending') "
              "ON CONFLICT(study_id, case_key) DO NOTHING");
  for (const RunRow& r : runs) {
    sqlite3_reset(s.raw());
    bind_case(s.bind(1, study_id).bind(2, r.case_key), 3, r).run();
  }
  t.commit();
}

void Database::set_expected(std::int64_t study_id, const std::vector<ExpectedRow>& rows) {
  Transaction t(db_);
  Statement(db_, "DELETE FROM expected WHERE study_id = ?1").bind(1, study_id).run();
  Statement s(db_, "INSERT INTO expected(study_id, case_key, regime, source) VALUES(?1, ?2, ?3, ?4)");
  for (const ExpectedRow& e : rows) {
    sqlite3_reset(s.raw());
    s.bind(1, study_id).bind(2, e.case_key).bind(3, e.regime).bind(4, e.source).run();
  }
  t.commit();
}

int Database::reset_running(std::int64_t study_id) {
  Transaction t(db_);
  Statement(db_, "UPDATE runs SET status = 'pending', started = NULL WHERE study_id = ?1 AND status = 'running'")
      .bind(1, study_id)
      .run();
  const int n = sqlite3_changes(db_);
  t.commit();
  return n;
}

std::optional<ClaimedRun> Database::claim_next(std::int64_t study_id) {
  return claim_next(study_id, [](const std::string&) { return 0.0; });
}

std::optional<ClaimedRun> Database::claim_next(std::int64_t study_id,
                                               const std::function<double(const std::string&)>& rank) {
  Transaction t(db_);
  Statement q(db_, "SELECT id, case_key FROM runs WHERE study_id = ?1 AND status IN ('pending', 'stopped') ORDER BY id");
  q.bind(1, study_id);
  std::optional<ClaimedRun> best;
  double best_rank = 0;
  while (q.step()) {
    const std::string key = q.text(1);
    const double r = rank(key);
    if (!best || r > best_rank) {
      best = ClaimedRun{q.integer(0), key, {}};
      best_rank = r;
    }
  }
  if (!best) return std::nullopt;
  Statement scene(db_, "SELECT scene FROM runs WHERE id = ?1");  // the chosen case's only
  if (scene.bind(1, best->id).step()) best->scene = scene.text(0);
  const ClaimedRun c = *best;
  Statement(db_, "UPDATE runs SET status = 'running', started = ?2 WHERE id = ?1")
      .bind(1, c.id)
      .bind(2, now_utc())
      .run();
  t.commit();
  return c;
}

void Database::release(std::int64_t run_id) {
  Statement(db_, "UPDATE runs SET status = 'pending', started = NULL WHERE id = ?1 AND status = 'running'")
      .bind(1, run_id)
      .run();
}

void Database::finish(std::int64_t run_id, const RunResult& r) {
  if (!recorded(r.status))
    throw DatabaseError("a finished run is done, failed, unstable or stopped, not " + r.status);
  Transaction t(db_);
  clear_results(db_, run_id);
  Statement sn(db_, "INSERT INTO snapshots(run_id, t, particle, x, y, vx, vy) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  for (const SnapshotParticle& p : r.snapshot.particles) {
    sqlite3_reset(sn.raw());
    sn.bind(1, run_id).bind(2, r.snapshot.t).bind(3, p.id).bind(4, p.x).bind(5, p.y).bind(6, p.vx).bind(7, p.vy).run();
  }
  if (!r.output_dir.empty())
    Statement(db_, "UPDATE runs SET output_dir = ?2 WHERE id = ?1").bind(1, run_id).bind(2, r.output_dir).run();
  Statement ts(db_, "INSERT INTO series(run_id, name, t, value) VALUES(?1, ?2, ?3, ?4)");
  for (const SeriesPoint& point : r.series) {
    sqlite3_reset(ts.raw());
    ts.bind(1, run_id).bind(2, point.name).bind(3, point.t).bind(4, point.value).run();
  }
  Statement m(db_, "INSERT INTO metrics(run_id, name, value) VALUES(?1, ?2, ?3)");
  for (const auto& [name, value] : r.metrics) {
    sqlite3_reset(m.raw());
    m.bind(1, run_id).bind(2, name).bind(3, value).run();
  }
  Statement w(db_, "INSERT INTO warnings(run_id, text) VALUES(?1, ?2)");
  for (const std::string& text : r.warnings) {
    sqlite3_reset(w.raw());
    w.bind(1, run_id).bind(2, text).run();
  }
  Statement l(db_, "INSERT INTO labels(run_id, classifier, regime, confidence, classifier_version) "
                   "VALUES(?1, ?2, ?3, ?4, ?5)");
  for (const Label& label : r.labels) {
    sqlite3_reset(l.raw());
    l.bind(1, run_id).bind(2, label.classifier).bind(3, label.regime).bind(4, label.confidence).bind(5, label.version).run();
  }
  Statement(db_, "UPDATE runs SET status = ?2, wall_seconds = ?3, finished = ?4, engine_version = ?5, message = ?6 "
                 "WHERE id = ?1")
      .bind(1, run_id)
      .bind(2, r.status)
      .bind(3, r.wall_seconds)
      .bind(4, now_utc())
      .bind(5, r.engine_version)
      .bind(6, r.message)
      .run();
  t.commit();
}

std::optional<std::int64_t> Database::study_id(const std::string& name) {
  Statement q(db_, "SELECT id FROM studies WHERE name = ?1");
  q.bind(1, name);
  if (!q.step()) return std::nullopt;
  return q.integer(0);
}

int Database::forget_runs(std::int64_t study_id, const std::string& case_glob) {
  Transaction t(db_);
  // The foreign keys' ON DELETE CASCADE takes the labels, metrics, series and snapshots.
  Statement(db_, "DELETE FROM runs WHERE study_id = ?1 AND case_key GLOB ?2").bind(1, study_id).bind(2, case_glob).run();
  const int n = sqlite3_changes(db_);
  t.commit();
  return n;
}

int Database::rerun_runs(std::int64_t study_id, const std::string& case_glob, const std::vector<RunRow>& now) {
  Transaction t(db_);
  Statement q(db_, "SELECT id, case_key FROM runs WHERE study_id = ?1 AND case_key GLOB ?2 "
                   "AND status IN ('done', 'failed', 'unstable', 'stopped')");
  q.bind(1, study_id).bind(2, case_glob);
  std::vector<std::pair<std::int64_t, std::string>> chosen;
  while (q.step()) chosen.emplace_back(q.integer(0), q.text(1));
  for (const auto& [id, key] : chosen) {
    clear_results(db_, id);
    Statement(db_, "UPDATE runs SET status = 'pending', started = NULL, finished = NULL, wall_seconds = NULL, "
                   "message = NULL, engine_version = NULL WHERE id = ?1")
        .bind(1, id)
        .run();
    for (const RunRow& r : now)
      if (r.case_key == key) {
        Statement up(db_, "UPDATE runs SET orientation = ?2, gas_velocity = ?3, loading = ?4, particles = ?5, "
                          "dt = ?6, seed = ?7, scene = ?8 WHERE id = ?1");
        bind_case(up.bind(1, id), 2, r).run();
      }
  }
  t.commit();
  return static_cast<int>(chosen.size());
}

std::vector<std::pair<std::string, std::string>> Database::case_statuses(std::int64_t study_id) {
  Statement q(db_, "SELECT case_key, status FROM runs WHERE study_id = ?1 ORDER BY id");
  q.bind(1, study_id);
  std::vector<std::pair<std::string, std::string>> out;
  while (q.step()) out.emplace_back(q.text(0), q.text(1));
  return out;
}

std::optional<ClaimedRun> Database::claim_case(std::int64_t study_id, const std::string& case_key) {
  Transaction t(db_);
  Statement q(db_, "SELECT id, scene FROM runs WHERE study_id = ?1 AND case_key = ?2 AND status IN ('pending', 'stopped')");
  q.bind(1, study_id).bind(2, case_key);
  if (!q.step()) return std::nullopt;
  const ClaimedRun c{q.integer(0), case_key, q.text(1)};
  Statement(db_, "UPDATE runs SET status = 'running', started = ?2 WHERE id = ?1").bind(1, c.id).bind(2, now_utc()).run();
  t.commit();
  return c;
}

MergeReport Database::merge_shard(const std::string& shard_path, const std::string& output_prefix) {
  if (!std::filesystem::is_regular_file(shard_path)) throw DatabaseError("no such shard: " + shard_path);
  Statement(db_, "ATTACH DATABASE ?1 AS shard").bind(1, shard_path).run();
  struct Detach {
    sqlite3* db;
    ~Detach() { sqlite3_exec(db, "DETACH DATABASE shard", nullptr, nullptr, nullptr); }
  } detach{db_};
  {
    Statement v(db_, "PRAGMA shard.user_version");
    v.step();
    if (const int sv = static_cast<int>(v.integer(0)); sv != schema_version_current)
      throw DatabaseError(shard_path + " has schema version " + std::to_string(sv) +
                          (sv == 0 ? " (it is no pneumap database)" : "") + "; merging needs version " +
                          std::to_string(schema_version_current) + ", as this pneumap writes");
  }
  MergeReport report;
  std::string spec, created;
  {
    Statement q(db_, "SELECT name, spec, created FROM shard.studies ORDER BY id");
    int n = 0;
    while (q.step()) {
      if (++n > 1) throw DatabaseError(shard_path + " holds several studies; a shard holds one");
      report.study = q.text(0);
      spec = q.text(1);
      created = q.text(2);
    }
    if (n == 0) return report;
  }
  Transaction t(db_);
  std::int64_t study_id = 0;
  {
    Statement q(db_, "SELECT id, spec FROM studies WHERE name = ?1");
    q.bind(1, report.study);
    if (q.step()) {
      if (q.text(1) != spec)
        throw DatabaseError(shard_path + " is of another study: its study '" + report.study + "' has another spec than " +
                            path_ + "'s (the study file was changed between them)");
      study_id = q.integer(0);
    } else {
      Statement(db_, "INSERT INTO studies(name, spec, created) VALUES(?1, ?2, ?3)")
          .bind(1, report.study).bind(2, spec).bind(3, created).run();
      study_id = sqlite3_last_insert_rowid(db_);
    }
  }
  Statement runs(db_,
                 "SELECT id, case_key, orientation, gas_velocity, loading, particles, dt, seed, scene, status, "
                 "wall_seconds, started, finished, engine_version, message, output_dir FROM shard.runs "
                 "WHERE status IN ('done', 'failed', 'unstable', 'stopped') ORDER BY id");
  while (runs.step()) {
    const std::int64_t shard_id = runs.integer(0);
    const std::string key = runs.text(1), status = runs.text(9), finished = runs.text(12);
    const double wall = sqlite3_column_double(runs.raw(), 10);
    std::int64_t id = 0;
    {
      Statement here(db_, "SELECT id, status, finished, wall_seconds FROM runs WHERE study_id = ?1 AND case_key = ?2");
      here.bind(1, study_id).bind(2, key);
      if (here.step()) {
        id = here.integer(0);
        const std::string st = here.text(1), fin = here.text(2);
        if (st == status && fin == finished && sqlite3_column_double(here.raw(), 3) == wall) {
          ++report.unchanged;
          continue;
        }
        if (recorded(st) && fin > finished) {  // ISO 8601 UTC times order as text
          ++report.kept_newer;
          continue;
        }
      }
    }
    const std::string out_dir = runs.text(15);
    const std::string dir = out_dir.empty() || output_prefix.empty() ? out_dir : output_prefix + "/" + out_dir;
    if (id == 0) {
      Statement(db_, "INSERT INTO runs(study_id, case_key) VALUES(?1, ?2)").bind(1, study_id).bind(2, key).run();
      id = sqlite3_last_insert_rowid(db_);
    }
    Statement up(db_,
                 "UPDATE runs SET (orientation, gas_velocity, loading, particles, dt, seed, scene, status, wall_seconds, "
                 "started, finished, engine_version, message, output_dir) = (SELECT orientation, gas_velocity, loading, "
                 "particles, dt, seed, scene, status, wall_seconds, started, finished, engine_version, message, ?3 "
                 "FROM shard.runs WHERE id = ?2) WHERE id = ?1");
    up.bind(1, id).bind(2, shard_id);
    if (dir.empty()) sqlite3_bind_null(up.raw(), 3);
    else up.bind(3, dir);
    up.run();
    clear_results(db_, id);
    Statement(db_, "INSERT INTO labels(run_id, classifier, regime, confidence, classifier_version) "
                   "SELECT ?1, classifier, regime, confidence, classifier_version FROM shard.labels WHERE run_id = ?2 "
                   "ORDER BY rowid")
        .bind(1, id).bind(2, shard_id).run();
    Statement(db_, "INSERT INTO metrics(run_id, name, value) SELECT ?1, name, value FROM shard.metrics "
                   "WHERE run_id = ?2 ORDER BY rowid")
        .bind(1, id).bind(2, shard_id).run();
    Statement(db_, "INSERT INTO series(run_id, name, t, value) SELECT ?1, name, t, value FROM shard.series "
                   "WHERE run_id = ?2 ORDER BY rowid")
        .bind(1, id).bind(2, shard_id).run();
    Statement(db_, "INSERT INTO snapshots(run_id, t, particle, x, y, vx, vy) SELECT ?1, t, particle, x, y, vx, vy "
                   "FROM shard.snapshots WHERE run_id = ?2 ORDER BY rowid")
        .bind(1, id).bind(2, shard_id).run();
    Statement(db_, "INSERT INTO warnings(run_id, text) SELECT ?1, text FROM shard.warnings WHERE run_id = ?2 "
                   "ORDER BY rowid")
        .bind(1, id).bind(2, shard_id).run();
    // The case's expected labels travel with it.
    Statement(db_, "DELETE FROM expected WHERE study_id = ?1 AND case_key = ?2").bind(1, study_id).bind(2, key).run();
    Statement(db_, "INSERT INTO expected(study_id, case_key, regime, source) SELECT ?1, case_key, regime, source "
                   "FROM shard.expected WHERE case_key = ?2")
        .bind(1, study_id).bind(2, key).run();
    ++report.merged;
  }
  t.commit();
  return report;
}

std::vector<std::pair<std::string, int>> Database::status_counts(std::int64_t study_id) {
  Statement q(db_, "SELECT status, COUNT(*) FROM runs WHERE study_id = ?1 GROUP BY status ORDER BY status");
  q.bind(1, study_id);
  std::vector<std::pair<std::string, int>> out;
  while (q.step()) out.emplace_back(q.text(0), static_cast<int>(q.integer(1)));
  return out;
}

QueryResult Database::runs_overview() {
  return query(
      "SELECT s.name AS study, r.case_key, r.orientation, r.gas_velocity, r.loading, r.particles, r.status, "
      "(SELECT l.regime FROM labels l WHERE l.run_id = r.id ORDER BY l.rowid DESC LIMIT 1) AS regime, "
      "(SELECT e.regime FROM expected e WHERE e.study_id = r.study_id AND e.case_key = r.case_key LIMIT 1) "
      "AS expected, r.wall_seconds "
      "FROM runs r JOIN studies s ON s.id = r.study_id ORDER BY s.name, r.id");
}

std::vector<std::pair<std::string, std::string>> Database::finished_scenes(std::int64_t study_id) {
  Statement s(db_, "SELECT case_key, scene FROM runs WHERE study_id = ?1 AND status IN ('done', 'failed', 'unstable')");
  s.bind(1, study_id);
  std::vector<std::pair<std::string, std::string>> out;
  while (s.step()) out.emplace_back(s.text(0), s.text(1));
  return out;
}

std::vector<StudyRecord> Database::studies() {
  Statement s(db_, "SELECT id, name, spec, created FROM studies ORDER BY name");
  std::vector<StudyRecord> out;
  while (s.step()) out.push_back({sqlite3_column_int64(s.raw(), 0), s.text(1), s.text(2), s.text(3)});
  return out;
}

std::vector<StudyRun> Database::study_runs(std::int64_t study_id) {
  Statement s(db_,
              "SELECT r.id, r.case_key, r.orientation, r.gas_velocity, r.loading, r.particles, r.status, "
              "r.wall_seconds, r.message, r.scene, r.output_dir, "
              "(SELECT l.regime FROM labels l WHERE l.run_id = r.id ORDER BY l.rowid DESC LIMIT 1), "
              "(SELECT l.confidence FROM labels l WHERE l.run_id = r.id ORDER BY l.rowid DESC LIMIT 1), "
              "(SELECT e.regime FROM expected e WHERE e.study_id = r.study_id AND e.case_key = r.case_key LIMIT 1), "
              "(SELECT e.source FROM expected e WHERE e.study_id = r.study_id AND e.case_key = r.case_key LIMIT 1) "
              "FROM runs r WHERE r.study_id = ?1 ORDER BY r.orientation, r.gas_velocity, r.loading, r.id");
  s.bind(1, study_id);
  std::vector<StudyRun> out;
  while (s.step()) {
    StudyRun r;
    r.id = sqlite3_column_int64(s.raw(), 0);
    r.case_key = s.text(1);
    r.orientation = s.text(2);
    r.gas_velocity = sqlite3_column_double(s.raw(), 3);
    r.loading = sqlite3_column_double(s.raw(), 4);
    r.particles = sqlite3_column_int(s.raw(), 5);
    r.status = s.text(6);
    r.wall_seconds = sqlite3_column_double(s.raw(), 7);
    r.message = s.text(8);
    r.scene = s.text(9);
    r.output_dir = s.text(10);
    r.regime = s.text(11);
    r.confidence = sqlite3_column_double(s.raw(), 12);
    r.expected = s.text(13);
    r.expected_source = s.text(14);
    out.push_back(std::move(r));
  }
  Statement w(db_, "SELECT text FROM warnings WHERE run_id = ?1 ORDER BY rowid");
  for (StudyRun& r : out) {
    sqlite3_reset(w.raw());
    w.bind(1, r.id);
    while (w.step()) r.warnings.push_back(w.text(0));
  }
  return out;
}

std::vector<SeriesPoint> Database::run_series(std::int64_t run_id) {
  Statement s(db_, "SELECT name, t, value FROM series WHERE run_id = ?1 ORDER BY name, t");
  s.bind(1, run_id);
  std::vector<SeriesPoint> out;
  while (s.step()) out.push_back({s.text(0), sqlite3_column_double(s.raw(), 1), sqlite3_column_double(s.raw(), 2)});
  return out;
}

std::optional<double> Database::run_metric(std::int64_t run_id, const std::string& name) {
  Statement s(db_, "SELECT value FROM metrics WHERE run_id = ?1 AND name = ?2");
  s.bind(1, run_id).bind(2, name);
  if (!s.step()) return std::nullopt;
  return sqlite3_column_double(s.raw(), 0);
}

Snapshot Database::run_snapshot(std::int64_t run_id) {
  Statement s(db_, "SELECT t, particle, x, y, vx, vy FROM snapshots WHERE run_id = ?1 ORDER BY particle");
  s.bind(1, run_id);
  Snapshot out;
  while (s.step()) {
    out.t = sqlite3_column_double(s.raw(), 0);
    out.particles.push_back({sqlite3_column_int64(s.raw(), 1), sqlite3_column_double(s.raw(), 2),
                             sqlite3_column_double(s.raw(), 3), sqlite3_column_double(s.raw(), 4),
                             sqlite3_column_double(s.raw(), 5)});
  }
  return out;
}

QueryResult Database::query(const std::string& sql) {
  Statement q(db_, sql.c_str());
  QueryResult r;
  const int n = sqlite3_column_count(q.raw());
  for (int c = 0; c < n; ++c) r.columns.emplace_back(sqlite3_column_name(q.raw(), c));
  while (q.step()) {
    std::vector<std::optional<std::string>> row;
    std::vector<bool> numeric;
    for (int c = 0; c < n; ++c) {
      const int type = sqlite3_column_type(q.raw(), c);
      numeric.push_back(type == SQLITE_INTEGER || type == SQLITE_FLOAT);
      if (type == SQLITE_NULL) row.emplace_back(std::nullopt);
      else row.emplace_back(q.text(c));
    }
    r.rows.push_back(std::move(row));
    r.numeric.push_back(std::move(numeric));
  }
  return r;
}

}  // namespace pneumap
