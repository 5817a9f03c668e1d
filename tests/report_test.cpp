// `pneumap report` on a small fixture database: the figures it draws
// (PNG and SVG of sensible size), the data beside them, index.html, and
// its errors (no gnuplot, no study, an unknown study).

#include <gtest/gtest.h>

#include <cstdio>
#include <fmt/format.h>
#include <set>
#include <sqlite3.h>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "db/database.hpp"
#include "regime_frames.hpp"
#include "reports/sensitivity.hpp"

namespace {

using namespace pneumap::test;
using pneumap::Database;

std::string scene_text(bool horizontal) {
  return fmt::format("pipe: {{orientation: {}, length: 1.0, diameter: 0.04}}\nparticles: {{diameter: 2.8e-3}}\n",
                     horizontal ? "horizontal" : "vertical");
}

struct FixtureRun {
  bool horizontal;
  double u, loading;
  std::string status, regime, expected;
};

// A study of 3 x 3 horizontal runs (one unstable) and two vertical ones,
// with labels, expected labels, series and last frames.
std::vector<FixtureRun> fixture_runs() {
  std::vector<FixtureRun> runs;
  const char* h[3][3] = {{"stratified", "dunes", "slug"}, {"homogeneous", "dunes", "slug"}, {"homogeneous", "", "slug"}};
  const char* expected[3][3] = {{"stratified", "dunes", "slug"}, {"homogeneous", "stratified", ""}, {"", "", ""}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      runs.push_back({true, 10.0 + 10 * i, 0.08 * (j + 1), h[i][j][0] ? "done" : "unstable", h[i][j], expected[i][j]});
  runs.push_back({false, 14, 0.08, "done", "dispersed", "dispersed"});
  runs.push_back({false, 14, 0.24, "done", "plug", "plug"});
  return runs;
}

std::string key_of(const FixtureRun& r) {
  return fmt::format("pipe.orientation={};gas.velocity={};particles.loading={}", r.horizontal ? "horizontal" : "vertical",
                     r.u, r.loading);
}

// `finished` runs get their results (all by default); of the rest, the
// first is left claimed (running) and the others pending: a sweep in progress.
void make_fixture(const std::string& path, std::size_t finished = std::size_t(-1)) {
  Database db(path, Database::Mode::read_write);
  const auto study = db.ensure_study("fixture", "study: fixture\n");
  const std::vector<FixtureRun> runs = fixture_runs();
  std::vector<pneumap::RunRow> rows;
  std::vector<pneumap::ExpectedRow> expected;
  for (const FixtureRun& r : runs) {
    rows.push_back({key_of(r), r.horizontal ? "horizontal" : "vertical", r.u, r.loading, 500, 2e-6, 1,
                    scene_text(r.horizontal)});
    if (!r.expected.empty()) expected.push_back({key_of(r), r.expected, "fixture, Fig. " + std::to_string(expected.size() + 1)});
  }
  db.add_pending_runs(study, rows);
  db.set_expected(study, expected);
  unsigned seed = 1;
  for (std::size_t n = 0; n <= finished; ++n) {
    const auto claimed = db.claim_next(study);
    if (!claimed || n == finished) break;  // the last claim stays running
    const FixtureRun& r = *std::find_if(runs.begin(), runs.end(), [&](auto& f) { return key_of(f) == claimed->case_key; });
    pneumap::RunResult result;
    result.status = r.status;
    result.wall_seconds = 12.5;
    result.output_dir = "fixture/" + claimed->case_key;
    if (r.status == "done") {
      result.labels.push_back({"concentration", "1", r.regime, 0.9});
      for (int k = 0; k <= 20; ++k) {
        const double t = 0.1 * k;
        result.series.push_back({"mean_solids_velocity", t, 5 * (1 - std::exp(-t))});
        result.series.push_back({"pressure_drop", t, 300 + 10 * std::sin(t)});
        if (t >= 1) result.series.push_back({"suspended_share", t, 0.5 + 0.1 * std::cos(t)});
      }
      const pneumap::PipeGeometry pipe = paper_pipe(r.horizontal);
      const pneumap::Frame frame = r.regime == "slug" || r.regime == "plug" ? plug(pipe, seed++, false, 1)[0]
                                   : r.regime == "dunes"                    ? dunes(pipe, seed++, 1)[0]
                                                                            : uniform_suspension(pipe, seed++, 1)[0];
      result.snapshot.t = 2.0;
      for (const auto& p : frame.particles) result.snapshot.particles.push_back({p.id, p.x, p.y, p.vx, p.vy});
    } else {
      result.message = "fluid CFL 2.01 exceeds 2";
    }
    db.finish(claimed->id, result);
  }
}

// A PNG file: its signature and a size a drawn figure has.
void expect_png(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const std::string bytes = read_text(p);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
  EXPECT_GT(bytes.size(), 10000u) << p;  // an empty 960 x 620 canvas is about 3 KB
  EXPECT_LT(bytes.size(), 5000000u) << p;
}

void expect_svg(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const std::string text = read_text(p);
  EXPECT_TRUE(contains(text, "<svg")) << p;
  EXPECT_TRUE(contains(text, "</svg>")) << p;
  EXPECT_GT(text.size(), 5000u) << p;
}

// The number of rows in the data block whose comment names `what`.
int block_rows(const std::string& data, const std::string& what) {
  const std::vector<std::string> lines = lines_of(data);
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (lines[k].starts_with("# block") && contains(lines[k], what)) {
      int n = 0;
      while (k + 1 + n < lines.size() && !lines[k + 1 + n].empty()) ++n;
      return n;
    }
  return 0;
}

TEST(Report, DrawsEveryFigureWithItsDataAndAnIndex) {
  TempDir dir;
  const std::string db = (dir / "fixture.sqlite").string();
  make_fixture(db);
  const Result r = dir.run("report --db " + shell_quote(db) + " --out rep");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path study = dir / "rep/fixture";
  for (const char* stem : {"phase-horizontal", "phase-vertical", "snapshots-horizontal", "snapshots-vertical"}) {
    expect_png(study / (std::string(stem) + ".png"));
    expect_svg(study / (std::string(stem) + ".svg"));
    EXPECT_TRUE(fs::exists(study / (std::string(stem) + ".gp"))) << stem;
  }
  // The phase diagram's data holds every run with its label (or status) and expected label.
  const std::string phase = read_text(study / "phase-horizontal.dat");
  for (const FixtureRun& f : fixture_runs()) {
    if (!f.horizontal) continue;
    const std::string line = fmt::format("\"{}\" {} {}", key_of(f), f.regime.empty() ? f.status : f.regime,
                                         f.expected.empty() ? "-" : f.expected);
    EXPECT_TRUE(contains(phase, line)) << line;
  }
  // Agreement: 4 of the 5 horizontal runs with an expected label agree.
  EXPECT_EQ(block_rows(phase, "agrees with the expected label"), 4) << phase;
  EXPECT_EQ(block_rows(phase, "differs from the expected label"), 1) << phase;
  // A 3 x 3 grid is dense enough to shade the regimes' regions.
  EXPECT_TRUE(contains(phase, "region")) << phase.substr(0, 500);
  EXPECT_FALSE(contains(read_text(study / "phase-vertical.dat"), "region"));
  // Snapshots: one data file per run that kept a frame, every particle in it.
  int snapshot_files = 0;
  for (const auto& e : fs::directory_iterator(study / "snapshots")) {
    ++snapshot_files;
    EXPECT_GT(lines_of(read_text(e.path())).size(), 100u) << e.path();
  }
  EXPECT_EQ(snapshot_files, 10);  // 11 runs, one unstable without a frame
  // Time series for the 10 runs that have them.
  int series = 0;
  for (const auto& e : fs::directory_iterator(study / "series"))
    if (e.path().extension() == ".png") {
      ++series;
      expect_png(e.path());
    }
  EXPECT_EQ(series, 10);
  // Their legends and axes speak in words with units, not variable names.
  for (const auto& e : fs::directory_iterator(study / "series"))
    if (e.path().extension() == ".gp") {
      const std::string gp = read_text(e.path());
      EXPECT_TRUE(contains(gp, "title 'mean axial velocity of the solids'")) << e.path();
      EXPECT_TRUE(contains(gp, "set ylabel 'mean solids velocity (m/s)'")) << e.path();
      EXPECT_TRUE(contains(gp, "set xlabel 'time (s)'")) << e.path();
      EXPECT_FALSE(contains(gp, "title 'mean_solids_velocity'")) << e.path();
      EXPECT_FALSE(contains(gp, "title 'suspended_share'")) << e.path();
    }

  const std::string index = read_text(dir / "rep/index.html");
  for (const FixtureRun& f : fixture_runs()) EXPECT_TRUE(contains(index, key_of(f))) << key_of(f);
  EXPECT_TRUE(contains(index, "Agreement with the expected labels: 6 of 7 runs")) << index.substr(0, 3000);
  EXPECT_TRUE(contains(index, "fixture/phase-horizontal.svg"));
  EXPECT_TRUE(contains(index, "fluid CFL 2.01 exceeds 2"));
  EXPECT_TRUE(contains(index, "stratified<br><small>fixture, Fig. 1</small>")) << "the expected label's source";
  EXPECT_FALSE(contains(index, "http://")) << "index.html must work offline";
  EXPECT_FALSE(contains(index, "https://")) << "index.html must work offline";
}

// The colour gnuplot gives the points titled `title` in a figure script.
std::string colour_titled(const std::string& gp, const std::string& title) {
  const std::string tail = "' title '" + title + "'";
  const std::size_t at = gp.find(tail);
  if (at == std::string::npos || at < 7) return "";
  return gp.substr(at - 7, 7);  // lc rgb '#rrggbb' title '...'
}

TEST(Report, EachRegimeHasOneColourInEveryFigure) {
  TempDir dir;
  const std::string db = (dir / "fixture.sqlite").string();
  make_fixture(db);
  ASSERT_EQ(dir.run("report --db " + shell_quote(db) + " --out rep").code, 0);
  const fs::path study = dir / "rep/fixture";
  const std::string phase = read_text(study / "phase-horizontal.gp") + read_text(study / "phase-vertical.gp");
  // Each snapshot panel is titled with its run's regime and drawn in that regime's colour.
  int panels = 0;
  for (const char* stem : {"snapshots-horizontal.gp", "snapshots-vertical.gp"}) {
    const std::vector<std::string> lines = lines_of(read_text(study / stem));
    std::string regime;
    for (const std::string& line : lines) {
      if (line.starts_with("set title")) {
        regime.clear();
        for (const char* r : {"stratified", "homogeneous", "dunes", "slug", "dispersed", "plug"})
          if (contains(line, r)) regime = r;
      }
      if (!line.starts_with("plot") || regime.empty() || !contains(line, "with circles")) continue;
      const std::string colour = colour_titled(phase, regime);
      ASSERT_EQ(colour.size(), 7u) << regime << " is not in the phase diagrams' legend";
      EXPECT_TRUE(contains(line, "lc rgb '" + colour + "'")) << regime << ": " << line;
      ++panels;
    }
  }
  EXPECT_EQ(panels, 10);  // every run with a frame (the PNG body; the SVG's are points)
  // Distinct regimes, distinct colours.
  std::set<std::string> colours;
  for (const char* r : {"stratified", "homogeneous", "dunes", "slug", "dispersed", "plug"})
    colours.insert(colour_titled(phase, r));
  EXPECT_EQ(colours.size(), 6u);
  // The table of runs in index.html marks each regime with the same colour.
  const std::string index = read_text(dir / "rep/index.html");
  for (const char* r : {"stratified", "homogeneous", "dunes", "slug", "dispersed", "plug"})
    EXPECT_TRUE(contains(index, "style=\"background:" + colour_titled(phase, r) + "\"></span>" + r)) << r;
}

TEST(Report, SnapshotsColouredBySpeedOnOneScale) {
  TempDir dir;
  const std::string db = (dir / "fixture.sqlite").string();
  make_fixture(db);
  const Result bad = dir.run("report --db " + shell_quote(db) + " --out rep --snapshot-colour velocity");
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "--snapshot-colour")) << bad.err;
  const Result r = dir.run("report --db " + shell_quote(db) + " --out rep --snapshot-colour speed");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path study = dir / "rep/fixture";
  expect_png(study / "snapshots-horizontal.png");
  const std::string gp = read_text(study / "snapshots-horizontal.gp");
  EXPECT_TRUE(contains(gp, "set cblabel 'particle speed (m/s)'")) << gp.substr(0, 2000);
  EXPECT_TRUE(contains(gp, ":3 with circles lc palette")) << gp.substr(0, 2000);
  EXPECT_FALSE(contains(gp, "with circles lc rgb")) << "no panel in its regime's colour";
  // The scale's top is the fastest particle of all panels: each file's third column is |v|.
  double top = 0;
  for (const auto& e : fs::directory_iterator(study / "snapshots")) {
    if (!contains(e.path().filename().string(), "horizontal")) continue;
    for (const std::string& line : lines_of(read_text(e.path()))) {
      if (line.empty() || line[0] == '#') continue;
      double x, y, speed;
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf", &x, &y, &speed), 3) << line;
      top = std::max(top, speed);
    }
  }
  ASSERT_GT(top, 0);
  const std::size_t at = gp.find("set cbrange [0:");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(gp.substr(at + 15)), top, 1e-3 * top);  // the data's 4 significant digits
}

TEST(Report, ASweepInProgressDrawsWhatIsDoneAndSaysWhatIsNot) {
  TempDir dir;
  const std::string db = (dir / "fixture.sqlite").string();
  make_fixture(db, 6);  // of 11: 6 finished, 1 running, 4 pending
  const Result r = dir.run("report --db " + shell_quote(db) + " --out rep");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "11 runs (5 still to run: drawn from the finished ones)")) << r.err;
  const std::string index = read_text(dir / "rep/index.html");
  EXPECT_TRUE(contains(index, "Sweep in progress: 6 of 11 runs finished, 5 still to run.")) << index.substr(0, 3000);
  EXPECT_TRUE(contains(index, "<li>1 running now: <code>")) << index.substr(0, 3000);
  EXPECT_TRUE(contains(index, "<li>4 pending: <code>")) << index.substr(0, 3000);
  // Every run has its row in the table, finished or not.
  const std::size_t table = index.find("<table class=\"runs\">");
  ASSERT_NE(table, std::string::npos);
  const std::string runs = index.substr(table, index.find("</table>", table) - table);
  EXPECT_EQ(count_of(runs, "<tr"), 12u);  // the header and 11 runs
  EXPECT_EQ(count_of(runs, "<td>pending</td>"), 4u);
  EXPECT_EQ(count_of(runs, "<td>running</td>"), 1u);
  // Runs still to run are not compared with their expected labels: no row, ring or count calls them different.
  std::size_t waiting_expected = 0, finished_expected = 0, finished_agree = 0;
  {
    Database d(db, Database::Mode::read_only);
    for (const pneumap::StudyRun& run : d.study_runs(d.studies().at(0).id)) {
      if (run.expected.empty()) continue;
      if (run.status == "pending" || run.status == "running") {
        ++waiting_expected;
        continue;
      }
      ++finished_expected;
      finished_agree += run.regime == run.expected;
    }
  }
  ASSERT_GT(waiting_expected, 0u) << "the fixture leaves a run with an expected label unfinished";
  EXPECT_EQ(count_of(runs, "class=\"differs\""), finished_expected - finished_agree);
  EXPECT_TRUE(contains(index, fmt::format("Agreement with the expected labels: {} of {} finished runs</b>; {} more with "
                                          "an expected label still to run",
                                          finished_agree, finished_expected, waiting_expected)))
      << index.substr(0, 3000);

  // The figures draw the finished runs; the phase diagram marks the others.
  std::size_t done = 0;
  {
    Database d(db, Database::Mode::read_only);
    for (const pneumap::StudyRun& run : d.study_runs(d.studies().at(0).id)) done += run.status == "done";
  }
  const fs::path study = dir / "rep/fixture";
  const std::string phase = read_text(study / "phase-horizontal.dat") + read_text(study / "phase-vertical.dat");
  EXPECT_EQ(block_rows(read_text(study / "phase-horizontal.dat"), "this project: still to run") +
                block_rows(read_text(study / "phase-vertical.dat"), "this project: still to run"),
            5);
  EXPECT_EQ(block_rows(read_text(study / "phase-horizontal.dat"), "differs from the expected label") +
                block_rows(read_text(study / "phase-vertical.dat"), "differs from the expected label"),
            static_cast<int>(finished_expected - finished_agree));
  EXPECT_TRUE(contains(read_text(study / "phase-horizontal.gp") + read_text(study / "phase-vertical.gp"),
                       "still to run)'"))
      << "the title counts them";
  std::size_t snapshots = 0, series = 0;
  for (const auto& e : fs::directory_iterator(study / "snapshots")) snapshots += e.path().extension() == ".dat";
  for (const auto& e : fs::directory_iterator(study / "series")) series += e.path().extension() == ".png";
  EXPECT_EQ(snapshots, done);
  EXPECT_EQ(series, done);

  // Finished, the same report says nothing of progress.
  const std::string full = (dir / "full.sqlite").string();
  make_fixture(full);
  ASSERT_EQ(dir.run("report --db " + shell_quote(full) + " --out rep2").code, 0);
  EXPECT_FALSE(contains(read_text(dir / "rep2/index.html"), "in progress"));

  // Nothing finished yet: 10 pending, of which the list names 8.
  const std::string fresh = (dir / "fresh.sqlite").string();
  make_fixture(fresh, 0);
  ASSERT_EQ(dir.run("report --db " + shell_quote(fresh) + " --out rep3").code, 0);
  const std::string none = read_text(dir / "rep3/index.html");
  EXPECT_TRUE(contains(none, "Sweep in progress: 0 of 11 runs finished, 11 still to run.")) << none.substr(0, 3000);
  EXPECT_TRUE(contains(none, "<li>10 pending: <code>")) << none.substr(0, 3000);
  EXPECT_TRUE(contains(none, " and 2 more</li>")) << none.substr(0, 3000);
}

// A database of an older pneumap is drawn without being upgraded when it has
// what the report needs (version 2: the runs' last frames), refused before that.
TEST(Report, ReadsAnOlderDatabaseThatHasTheLastFrames) {
  TempDir dir;
  const std::string db = (dir / "fixture.sqlite").string();
  make_fixture(db);
  const auto set_version = [&](int v) {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, ("PRAGMA user_version = " + std::to_string(v)).c_str(), nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  };
  set_version(2);
  const Result two = dir.run("report --db " + shell_quote(db) + " --out rep");
  EXPECT_EQ(two.code, 0) << two.err;
  EXPECT_TRUE(fs::exists(dir / "rep/fixture/snapshots-horizontal.png"));
  {
    Database d(db, Database::Mode::read_only);
    EXPECT_EQ(d.schema_version(), 2) << "the report only reads";
  }
  set_version(1);
  const Result one = dir.run("report --db " + shell_quote(db) + " --out rep1");
  EXPECT_EQ(one.code, 2);
  EXPECT_TRUE(contains(one.err, "schema version 1, older than 2 (it lacks the runs' last frames)")) << one.err;
}

TEST(Report, OneStudyOnlyAndUnknownStudies) {
  TempDir dir;
  const std::string db = (dir / "fixture.sqlite").string();
  make_fixture(db);
  const Result unknown = dir.run("report --db " + shell_quote(db) + " --out rep --study nothing");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_TRUE(contains(unknown.err, "--study nothing: no such study (the database holds: fixture)")) << unknown.err;
  EXPECT_FALSE(fs::exists(dir / "rep/index.html"));
  const Result one = dir.run("report --db " + shell_quote(db) + " --out rep --study fixture");
  EXPECT_EQ(one.code, 0) << one.err;

  // A study with no runs: alone, an error; beside another, skipped and said.
  { Database d(db, Database::Mode::read_write); d.ensure_study("hollow", "study: hollow\n"); }
  const Result hollow = dir.run("report --db " + shell_quote(db) + " --out rep4 --study hollow");
  EXPECT_EQ(hollow.code, 2);
  EXPECT_TRUE(contains(hollow.err, "study hollow has no runs")) << hollow.err;
  const Result both = dir.run("report --db " + shell_quote(db) + " --out rep5");
  EXPECT_EQ(both.code, 0) << both.err;
  EXPECT_TRUE(contains(read_text(dir / "rep5/index.html"), "No runs recorded")) << both.err;

  const std::string empty = (dir / "empty.sqlite").string();
  { Database e(empty, Database::Mode::read_write); }
  const Result none = dir.run("report --db " + shell_quote(empty) + " --out rep2");
  EXPECT_EQ(none.code, 2);
  EXPECT_TRUE(contains(none.err, "holds no study")) << none.err;
  const Result missing = dir.run("report --db nowhere.sqlite --out rep3");
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(contains(missing.err, "nowhere.sqlite")) << missing.err;
}

TEST(Report, WithoutGnuplotNamesThePackage) {
  TempDir dir;
  const std::string db = (dir / "fixture.sqlite").string();
  make_fixture(db);
  const std::string cmd = fmt::format("cd {} && PATH={} {} report --db {} --out rep >/dev/null 2>err.txt",
                                      shell_quote(dir.path().string()), shell_quote((dir / "no-tools").string()),
                                      shell_quote(PNEUMAP_BINARY), shell_quote(db));
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = read_text(dir / "err.txt");
  EXPECT_TRUE(contains(err, "gnuplot-nox")) << err;
  EXPECT_FALSE(fs::exists(dir / "rep/index.html"));
}

}  // namespace

namespace {

TEST(Report, VariantIsTheCaseKeyLessTheMapsAxes) {
  EXPECT_EQ(pneumap::variant_of("contact.damping=0.6;gas.velocity=30;particles.loading=0.16;seed=2"),
            "contact.damping=0.6");
  EXPECT_EQ(pneumap::variant_of("pipe.orientation=vertical;gas.velocity=14;particles.loading=0.08"), "");
  EXPECT_EQ(pneumap::variant_of("wall.roughness=2.5;gas.lift=magnus;gas.velocity=10"),
            "wall.roughness=2.5;gas.lift=magnus");
}

// A sensitivity study: two restitutions x two cases x two seeds. The
// report draws a panel per variant and tabulates each case's labels and
// the shares' change from the first variant.
TEST(Report, SensitivityPanelsAndTheirTable) {
  TempDir dir;
  const std::string db_path = (dir / "sens.sqlite").string();
  {
    Database db(db_path, Database::Mode::read_write);
    const auto study = db.ensure_study("sens", "study: sens\n");
    std::vector<pneumap::RunRow> rows;
    for (const char* e : {"0.3", "0.9"})
      for (double a : {0.08, 0.16})
        for (int seed : {1, 2})
          rows.push_back({fmt::format("contact.damping={};gas.velocity=30;particles.loading={};seed={}", e, a, seed),
                          "horizontal", 30.0, a, 500, 2e-6, seed, scene_text(true)});
    db.add_pending_runs(study, rows);
    db.set_expected(study, {{rows[0].case_key, "homogeneous", "paper"}});
    while (const auto c = db.claim_next(study)) {
      const bool high = contains(c->case_key, "damping=0.9");
      const bool second = contains(c->case_key, "seed=2");
      pneumap::RunResult result;
      result.status = "done";
      result.wall_seconds = 1;
      result.labels.push_back({"concentration", "1", high ? "homogeneous" : "dunes", 0.9});
      result.metrics = {{"suspended_share", (high ? 0.9 : 0.3) + (second ? 0.02 : 0.0)},
                        {"heap_share", high ? 0.05 : 0.6},
                        {"spanning_share", 0.0}};
      db.finish(c->id, result);
    }
  }
  const Result r = dir.run("report --db " + shell_quote(db_path) + " --out rep");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path out = dir / "rep";
  expect_png(out / "sens" / "sensitivity-horizontal.png");
  expect_svg(out / "sens" / "sensitivity-horizontal.svg");
  const std::string gp = read_text(out / "sens" / "sensitivity-horizontal.gp");
  EXPECT_TRUE(contains(gp, "multiplot layout 1,2"));
  EXPECT_TRUE(contains(gp, "contact.damping=0.3") && contains(gp, "contact.damping=0.9"));
  const std::string index = read_text(out / "index.html");
  // the 0.9 rows: both seeds homogeneous, suspended 0.91 against 0.31:
  // +0.600 with a spread of 0.0141 in each (SE of the difference 0.01414)
  EXPECT_TRUE(contains(index, "homogeneous, homogeneous")) << index;
  EXPECT_TRUE(contains(index, "+0.600 (+42.4 SE)")) << index;
  EXPECT_TRUE(contains(index, "-0.550")) << "the heap share's change";
}

}  // namespace
