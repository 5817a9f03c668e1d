#pragma once
// The result database (SQLite): the schema of docs/cli.md plus a
// schema version with migrations, indices and a message column; WAL mode,
// a busy timeout and foreign keys on every connection. Every SQL statement
// of the project lives in db/.
//
// A sweep's life in the database: its cases are inserted `pending`; a
// worker claims one (`running`, atomically, so two sweeps on one database
// never run a case twice); the case's results are written in one
// transaction (`done`, `failed` or `unstable`, with metrics and labels).
// A sweep killed part-way leaves cases `running`: the next start puts them
// back to `pending` (reset_running) and they run again.

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;

namespace pneumap {

struct DatabaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the runner knows of a case before it runs.
struct RunRow {
  std::string case_key;
  std::string orientation;
  double gas_velocity = 0;  // m/s (0 without gas)
  double loading = 0;
  int particles = 0;
  double dt = 0;            // s
  std::int64_t seed = 0;
  std::string scene;        // the resolved scene, YAML text
};

// A label known from elsewhere for one case (the study's `expect` rows).
struct ExpectedRow {
  std::string case_key, regime, source;
};

struct ClaimedRun {
  std::int64_t id = 0;
  std::string case_key;
  std::string scene;
};

struct Label {
  std::string classifier, version, regime;
  double confidence = 0;
};

struct SeriesPoint {
  std::string name;
  double t = 0;  // s
  double value = 0;
};

struct SnapshotParticle {
  std::int64_t id = 0;
  double x = 0, y = 0, vx = 0, vy = 0;
};

// A run's last recorded frame.
struct Snapshot {
  double t = 0;
  std::vector<SnapshotParticle> particles;
};

struct RunResult {
  std::string status;  // done | failed | unstable
  double wall_seconds = 0;
  std::string engine_version;
  std::string message;  // why a run failed or went unstable
  std::vector<std::string> warnings;  // what it went past without stopping (the warnings table)
  std::vector<std::pair<std::string, double>> metrics;
  std::vector<Label> labels;
  std::vector<SeriesPoint> series;
  Snapshot snapshot;
  std::string output_dir;  // the run's folder, relative to the database's folder
};

struct StudyRecord {
  std::int64_t id = 0;
  std::string name, spec, created;
};

// A run as a report sees it: its row, its latest label and the expected one.
struct StudyRun {
  std::int64_t id = 0;
  std::string case_key, orientation, status, message, scene, output_dir;
  double gas_velocity = 0, loading = 0, wall_seconds = 0;
  int particles = 0;
  std::string regime, expected;  // "" when none
  std::string expected_source;
  std::vector<std::string> warnings;  // the run's warnings, in order
  double confidence = 0;
};

struct QueryResult {
  std::vector<std::string> columns;
  std::vector<std::vector<std::optional<std::string>>> rows;  // nullopt: NULL
  std::vector<std::vector<bool>> numeric;  // per cell: an INTEGER or REAL value
};

// What merging one shard did (Database::merge_shard).
struct MergeReport {
  std::string study;     // the shard's study ("" for a shard with none)
  int merged = 0;        // runs copied in (new, or newer than what was there)
  int unchanged = 0;     // runs already there as the shard has them
  int kept_newer = 0;    // runs the database holds from a later finish
};

class Database {
 public:
  enum class Mode { read_write, read_only };
  // read_write creates the file and migrates it to the current schema;
  // read_only refuses a missing file and any statement that writes.
  Database(const std::string& path, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  static constexpr int schema_version_current = 4;
  // The first version with the runs' last frames (the snapshots table),
  // the oldest a report can be drawn from; 3 only adds the status stopped.
  static constexpr int schema_version_snapshots = 2;
  int schema_version();

  std::int64_t ensure_study(const std::string& name, const std::string& spec);
  // Adds the cases that are not there yet (a resumed sweep keeps its rows).
  void add_pending_runs(std::int64_t study_id, const std::vector<RunRow>& runs);
  // Replaces the study's expected labels.
  void set_expected(std::int64_t study_id, const std::vector<ExpectedRow>& rows);
  // Cases left `running` by a sweep that was killed go back to `pending`.
  int reset_running(std::int64_t study_id);
  // Takes the next pending case of the study and marks it running: the
  // first added, or, with a rank, the pending case whose key ranks highest
  // (ties: the first added).
  std::optional<ClaimedRun> claim_next(std::int64_t study_id);
  std::optional<ClaimedRun> claim_next(std::int64_t study_id,
                                       const std::function<double(const std::string& case_key)>& rank);
  // Puts a claimed case back (a sweep stopped by Ctrl-C).
  void release(std::int64_t run_id);
  // Records a case's results in one transaction.
  void finish(std::int64_t run_id, const RunResult& result);
  // (case key, stored scene) of the study's runs that have finished.
  std::vector<std::pair<std::string, std::string>> finished_scenes(std::int64_t study_id);
  // The status of each of the study's cases, by case key.
  std::vector<std::pair<std::string, std::string>> case_statuses(std::int64_t study_id);
  // Takes the case with this key if it is pending or stopped and marks it
  // running; nullopt when it is recorded, running elsewhere or absent.
  std::optional<ClaimedRun> claim_case(std::int64_t study_id, const std::string& case_key);

  // Removes the study's runs whose case key matches the GLOB pattern
  // (SQLite's GLOB: * ? [..]), with their labels, metrics, series and
  // snapshots; the next sweep runs them again. Returns how many.
  int forget_runs(std::int64_t study_id, const std::string& case_glob);
  // Puts the study's recorded runs (done, failed, unstable, stopped) whose
  // key matches the pattern back to pending, their results removed and
  // their scene replaced by the one given (the study file's now), so that
  // the sweep runs them again. Returns how many.
  int rerun_runs(std::int64_t study_id, const std::string& case_glob,
                 const std::vector<RunRow>& now);
  // The study's id, or nullopt when the database has no study of that name.
  std::optional<std::int64_t> study_id(const std::string& name);

  // Copies a result shard's finished runs (done, failed, unstable, stopped)
  // into this database, with their labels, metrics, series and snapshots,
  // in one transaction. Idempotent: a run already here as the shard has it
  // is left alone, and so is one that finished here later. Refuses a shard
  // of another schema version, one holding several studies, and one whose
  // study has the name of a study here but another spec. output_prefix is
  // put before each copied run's folder (the shard's folder seen from this
  // database's).
  MergeReport merge_shard(const std::string& shard_path, const std::string& output_prefix);

  // Number of runs of a study in each status.
  std::vector<std::pair<std::string, int>> status_counts(std::int64_t study_id);

  // The studies (id, name) by name; a study's runs by orientation, gas
  // velocity and loading; a run's series (by name and time) and snapshot.
  std::vector<StudyRecord> studies();
  std::vector<StudyRun> study_runs(std::int64_t study_id);
  std::vector<SeriesPoint> run_series(std::int64_t run_id);
  // A run's metric by name; nullopt when the run has none of that name.
  std::optional<double> run_metric(std::int64_t run_id, const std::string& name);
  Snapshot run_snapshot(std::int64_t run_id);

  // Any SQL; in read_only mode writes fail with DatabaseError.
  QueryResult query(const std::string& sql);
  // The table `pneumap query` shows without SQL: each run with its study,
  // orientation, gas velocity, loading, status, regime and expected regime.
  QueryResult runs_overview();

 private:
  void exec(const char* sql);
  void migrate();
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace pneumap
