#include "study/run/runner.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sched.h>
#include <thread>
#include <unistd.h>

#include <fmt/format.h>
#include <vector>

#include "db/database.hpp"
#include "engine/initial.hpp"
#include "pneumap/version.hpp"
#include "study/run/case_cost.hpp"
#include "study/run/checkpoint_file.hpp"
#include "study/run/classify_frames.hpp"
#include "study/run/sim_run.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;

std::string scene_text(const YAML::Node& scene) {
  YAML::Emitter out;
  out << scene;
  return out.c_str();
}

RunRow row_of(const StudyCase& c) {
  RunRow r;
  r.case_key = c.key;
  r.orientation = c.scene.pipe.orientation == Orientation::vertical ? "vertical" : "horizontal";
  r.gas_velocity = c.scene.gas.enabled ? c.scene.gas.velocity : 0.0;
  r.loading = loading_of_count(c.scene, c.scene.particles.count);
  r.particles = c.scene.particles.count;
  r.dt = c.scene.time.dt;
  r.seed = static_cast<std::int64_t>(c.scene.particles.seed);
  r.scene = scene_text(c.scene_yaml);
  return r;
}

// The expected labels of the study as (case key, regime): a row applies to
// every case whose swept values include all of the row's.
std::vector<ExpectedRow> expected_of(const Study& s) {
  std::vector<ExpectedRow> out;
  for (const StudyCase& c : s.cases)
    for (const ExpectedLabel& e : s.expect) {
      const bool match = std::all_of(e.where.begin(), e.where.end(), [&](const auto& w) {
        if (w.first == "seed") return c.seeded && std::to_string(c.seed) == w.second;
        return std::find(c.values.begin(), c.values.end(), w) != c.values.end();
      });
      if (match) out.push_back({c.key, e.regime, e.source});
    }
  return out;
}

// The label into labels; the window's statistics into metrics (a figure
// that has no value, such as the persistence of no cluster, is left out);
// the per-frame statistics into series.
void add_classification(const Classification& c, RunResult& result) {
  result.labels.push_back({classifier_name, classifier_version, c.regime, c.confidence});
  for (const auto& [name, value] : c.statistics)
    if (std::isfinite(value)) result.metrics.emplace_back(name, value);
  for (const Classification::Point& p : c.series)
    if (std::isfinite(p.value)) result.series.push_back({p.name, p.t, p.value});
}

}  // namespace

std::string study_db_path(const Study& study, const std::string& db_path) {
  return db_path.empty() ? (fs::path("results") / (study.name + ".sqlite")).string() : db_path;
}

int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

std::string folder_of(const std::string& key) {
  std::string f = key.empty() ? "base" : key;
  for (char& c : f)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '=' || c == '-' || c == '_' || c == ';'))
      c = '_';
  return f;
}

std::string scene_text_of(const StudyCase& c) { return scene_text(c.scene_yaml); }

void write_scene_file(const std::string& dir, const StudyCase& c) {
  fs::create_directories(dir);
  std::ofstream f(fs::path(dir) / "scene.yaml");
  f << "# case " << c.key << " of a study, as run\n" << scene_text(c.scene_yaml) << "\n";
  if (!f) throw std::runtime_error("cannot write " + (fs::path(dir) / "scene.yaml").string());
}


std::int64_t record_study(Database& db, const Study& study, const std::string& only_case) {
  const std::int64_t study_id = db.ensure_study(study.name, study.spec);
  std::vector<RunRow> rows;
  for (const StudyCase& c : study.cases)
    if (only_case.empty() || c.key == only_case) rows.push_back(row_of(c));
  if (rows.empty()) throw std::invalid_argument("the study has no case " + only_case);
  db.add_pending_runs(study_id, rows);
  std::vector<ExpectedRow> expected = expected_of(study);
  if (!only_case.empty()) std::erase_if(expected, [&](const ExpectedRow& e) { return e.case_key != only_case; });
  db.set_expected(study_id, expected);
  return study_id;
}

RunSummary run_study(const Study& study, const RunOptions& opt) {
  RunSummary summary;
  summary.db_path = study_db_path(study, opt.db_path);
  if (const fs::path dir = fs::path(summary.db_path).parent_path(); !dir.empty()) fs::create_directories(dir);
  const fs::path out_root = fs::path(summary.db_path).parent_path() / study.name;

  std::int64_t study_id = 0;
  {
    Database db(summary.db_path, Database::Mode::read_write);
    study_id = record_study(db, study, opt.only_case);
    if (opt.rerun) {
      std::vector<RunRow> rows;
      for (const StudyCase& c : study.cases) rows.push_back(row_of(c));
      summary.rerun = db.rerun_runs(study_id, *opt.rerun, rows);
    }
    db.reset_running(study_id);
    std::map<std::string, std::string> now;
    for (const StudyCase& c : study.cases) now[c.key] = scene_text_of(c);
    for (const auto& [key, scene] : db.finished_scenes(study_id))
      if (const auto it = now.find(key); it != now.end() && it->second != scene) summary.changed.push_back(key);
    if (!summary.changed.empty())  // said at the start, quiet or not: results may not be what the file says
      std::fprintf(stderr,
                   "warning: %zu cases recorded in %s (first: %s) were run with another scene than %s gives now; "
                   "they are kept as recorded: run them again with --rerun [GLOB]\n",
                   summary.changed.size(), summary.db_path.c_str(), summary.changed.front().c_str(), study.file.c_str());
    for (const auto& [status, n] : db.status_counts(study_id))
      if (status == "done" || status == "failed" || status == "unstable") summary.skipped += n;
  }

  std::map<std::string, const StudyCase*> by_key;
  for (const StudyCase& c : study.cases) by_key[c.key] = &c;
  // The costliest pending case starts first (case_cost.hpp), so that the
  // sweep does not end with its longest case running alone.
  std::map<std::string, double> cost;
  for (const StudyCase& c : study.cases) cost[c.key] = estimated_case_seconds(c.scene);
  const auto rank = [&cost](const std::string& key) {
    const auto it = cost.find(key);
    return it == cost.end() ? 0.0 : it->second;
  };
  const int total = opt.only_case.empty() ? static_cast<int>(study.cases.size()) : 1;
  const int cores = opt.jobs > 0 ? opt.jobs : usable_cores();
  const int jobs = opt.only_case.empty() ? cores : 1;
  const bool terminal = !opt.quiet && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex lock;  // guards summary and the progress output
  int finished = summary.skipped;
  std::atomic<int> running{0};

  auto report = [&](const std::string& key, const std::string& status, double wall) {
    std::lock_guard<std::mutex> g(lock);
    ++finished;
    if (opt.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int fresh = finished - summary.skipped;
    const double left = fresh > 0 ? elapsed / fresh * (total - finished) : 0.0;
    if (terminal)
      std::fprintf(stderr, "\r  %d/%d cases  |  %d running  |  %.2f cases/min  |  %d:%02d left  |  last: %s %s        ",
                   finished, total, running.load(), elapsed > 0 ? 60.0 * fresh / elapsed : 0.0,
                   static_cast<int>(left) / 60, static_cast<int>(left) % 60, key.c_str(), status.c_str());
    else
      std::fprintf(stderr, "[%d/%d] %s: %s (%.1f s)\n", finished, total, key.c_str(), status.c_str(), wall);
  };

  auto work = [&] {
    Database db(summary.db_path, Database::Mode::read_write);
    bool claimed_once = false;
    while (!(opt.stop && opt.stop->load())) {
      if (!opt.only_case.empty() && claimed_once) return;
      claimed_once = true;
      const std::optional<ClaimedRun> run =
          opt.only_case.empty() ? db.claim_next(study_id, rank) : db.claim_case(study_id, opt.only_case);
      if (!run) return;
      const auto it = by_key.find(run->case_key);
      RunResult result;
      result.engine_version = engine_version;
      if (it == by_key.end()) {
        // A pending case of an earlier version of the study file: recorded,
        // not run (putting it back would have it claimed again at once).
        result.status = "failed";
        result.message = "the case is no longer in the study file";
        db.finish(run->id, result);
        continue;
      }
      const StudyCase& c = *it->second;
      SimOptions so;
      so.out_dir = (out_root / folder_of(c.key)).string();
      so.quiet = true;
      so.stop = opt.stop;
      so.scene_text = scene_text_of(c);
      if (has_checkpoint(so.out_dir)) so.restart_dir = so.out_dir;
      so.classify_from = study.classify_from ? *study.classify_from : default_classify_from(c.scene);
      // The last cases to start take the cores that no other case of this
      // sweep uses (a study of one case runs it on all of them).
      const int others = running.load();
      int pending = 0;
      for (const auto& [status, n] : db.status_counts(study_id))
        if (status == "pending" || status == "stopped") pending += n;  // what claim_next takes
      so.threads = pending == 0 ? std::max(1, cores - others) : 1;
      ++running;
      bool cancelled = false;
      try {
        write_scene_file(so.out_dir, c);
        // A checkpoint the run cannot go on from (of another build, scene
        // or classification window, or damaged) is dropped: the case
        // starts again at t = 0 and will write its own.
        const auto run_case = [&] {
          try {
            return run_scene(c.scene, place_particles(c.scene), so);
          } catch (const CheckpointError&) {
            if (so.restart_dir.empty()) throw;
            remove_checkpoint(so.out_dir);
            so.restart_dir.clear();
            return run_scene(c.scene, place_particles(c.scene), so);
          }
        };
        const SimResult r = run_case();
        cancelled = r.cancelled && !r.stopped;
        result.status = r.unstable ? "unstable" : r.stopped ? "stopped" : "done";
        result.message = r.reason;
        if (r.stopped)
          result.message = fmt::format("stopped by SIGTERM at t = {:.6g} s; its checkpoint is in its folder", r.stopped_at);
        if (r.restarted_from >= 0) {
          std::lock_guard<std::mutex> g(lock);
          ++summary.restarted;
        }
        result.wall_seconds = r.wall_seconds;
        if (!r.stopped) {  // a stopped run's figures are of a part of it
          result.metrics = r.metrics;
          result.warnings = r.warnings;
        }
        result.output_dir = (fs::path(study.name) / folder_of(c.key)).string();
        // An unstable run keeps its diagnostics (metrics, the reason, its
        // folder) but no series or snapshot: nothing that reads as a result.
        if (!r.unstable && !r.stopped) {
          result.series = r.series;
          result.snapshot = r.snapshot;
        }
        if (r.classification) add_classification(*r.classification, result);
      } catch (const std::exception& e) {
        result.status = "failed";
        result.message = e.what();
      }
      --running;
      if (cancelled) {
        db.release(run->id);
        std::lock_guard<std::mutex> g(lock);
        ++summary.released;
        continue;
      }
      db.finish(run->id, result);
      {
        std::lock_guard<std::mutex> g(lock);
        (result.status == "done"       ? summary.done
         : result.status == "unstable" ? summary.unstable
         : result.status == "stopped"  ? summary.stopped
                                       : summary.failed)++;
      }
      report(c.key, result.status, result.wall_seconds);
    }
  };
  std::string worker_error;  // the first error a worker met, rethrown here
  auto worker = [&] {
    try {
      work();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> g(lock);
      if (worker_error.empty()) worker_error = e.what();
    }
  };

  std::vector<std::thread> threads;
  for (int k = 0; k < jobs; ++k) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (terminal) std::fputs("\n", stderr);
  if (!worker_error.empty()) throw DatabaseError(worker_error);
  return summary;
}

}  // namespace pneumap
