// A convergence study's references (study files' `reference` rows) and
// what the report makes of them: error-vs-runtime.csv holds each finished
// run's |metric / value - 1| with its wall seconds, and the figure is drawn.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "study/input/study_file.hpp"
#include "temp_folder.hpp"

namespace pneumap::test {
namespace {

constexpr const char* pair_study =
    "study: cv\n"
    "scene:\n"
    "  pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed}\n"
    "  gravity: 0\n"
    "  particles:\n    init: list\n    list:\n      - [0.0980, 0.02, 0.5, 0, 0]\n      - [0.1020, 0.02, -0.5, 0, 0]\n"
    "  contact: {friction: 0}\n"
    "  time: {duration: 0.004, dt: 1.0e-6}\n"
    "  output: {every: 0.001, frames: false}\n"
    "reference:\n"
    "  - {metric: restitution, value: 0.30919, source: analytic}\n"
    "sweep:\n  time.dt: [5.0e-7, 2.0e-6]\n";

TEST(StudyReferences, AreReadAndBadRowsRefused) {
  TempFolder dir;
  const Study s = load_study(dir.write("cv.yaml", pair_study));
  ASSERT_EQ(s.references.size(), 1u);
  EXPECT_EQ(s.references[0].metric, "restitution");
  EXPECT_DOUBLE_EQ(s.references[0].value, 0.30919);
  EXPECT_EQ(study_references(pair_study).size(), 1u);
  for (const char* bad : {"reference:\n  - {metric: restitution, value: 0}\n",
                          "reference:\n  - {value: 0.3}\n", "reference:\n  - {metric: e, value: 0.3, unit: s}\n",
                          "reference: 0.3\n"}) {
    const std::string text = std::string("study: x\nscene: {particles: {count: 2}}\n") + bad;
    try {
      load_study(dir.write("bad.yaml", text));
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const SceneInputError& e) {
      ASSERT_FALSE(e.errors.empty());
      EXPECT_EQ(e.errors[0].key, "reference") << e.errors[0].format();
      EXPECT_GT(e.errors[0].line, 2) << e.errors[0].format();
    }
  }
}

// The CSV's errors are the runs' restitutions against the reference: at
// dt = 5e-7 s (a 240th of the collision time) under 1 %, and the coarser
// step's larger (second order in dt, tests/contact_pair_test.cpp).
TEST(ErrorVsRuntime, ReportWritesTheTableAndTheFigure) {
  TempDir dir;
  dir.write("cv.yaml", pair_study);
  const Result run = dir.run("run cv.yaml --db cv.sqlite -j 1 --quiet");
  ASSERT_EQ(run.code, 0) << run.err;
  const Result report = dir.run("report --db cv.sqlite --out report");
  ASSERT_EQ(report.code, 0) << report.err;
  const std::string csv = read_text(dir / "report" / "cv" / "error-vs-runtime.csv");
  EXPECT_TRUE(fs::exists(dir / "report" / "cv" / "error-vs-runtime.png"));
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "setting,value,reference,error,wall_seconds,case,spread,seeds");
  double fine = -1, coarse = -1;
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 8u) << line;
    EXPECT_EQ(f[6], "");  // one run a point: no seed-to-seed spread
    EXPECT_EQ(f[7], "1");
    EXPECT_EQ(f[0], "time.dt");
    EXPECT_EQ(f[2], "restitution");
    EXPECT_GT(std::stod(f[4]), 0.0);
    (f[1] == "5e-07" ? fine : coarse) = std::stod(f[3]);
  }
  EXPECT_EQ(rows, 2);
  EXPECT_GE(fine, 0.0);
  EXPECT_LT(fine, 0.01);
  EXPECT_GT(coarse, fine);
}


// sweep_mode: one_at_a_time with a finest reference: the base case is the
// reference (its own error 0), each point averages its seeds and carries
// their spread (0 here: a `list` start does not depend on the seed), and a
// peers table is drawn beside the runs.
TEST(ErrorVsRuntime, FinestReferenceSeedsAndPeers) {
  TempDir dir;
  std::string study = pair_study;
  study.replace(study.find("dt: 1.0e-6"), 10, "dt: 2.5e-7");
  study.replace(study.find("reference:"), std::string::npos,
                "reference:\n  - {metric: restitution, value: finest}\n  - {metric: regime, value: finest}\n"
                "sweep_mode: one_at_a_time\nsweep:\n  time.dt: [2.0e-6]\n  time.contact_onset: [false]\n"
                "seeds: [1, 2]\n");
  dir.write("cv.yaml", study);
  dir.write("peers.csv", "code,setting,value,reference,error,wall_seconds\nLAMMPS,time.dt,5e-06,restitution,0.073,0.5\n");
  dir.write("bad-peers.csv", "code,value\nLAMMPS,1\n");
  const Result run = dir.run("run cv.yaml --db cv.sqlite -j 1 --quiet");
  ASSERT_EQ(run.code, 0) << run.err;
  const Result bad = dir.run("report --db cv.sqlite --out bad --peers bad-peers.csv");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad-peers.csv:1"), std::string::npos) << bad.err;
  const Result report = dir.run("report --db cv.sqlite --out report --peers peers.csv");
  ASSERT_EQ(report.code, 0) << report.err;
  std::istringstream in(read_text(dir / "report" / "cv" / "error-vs-runtime.csv"));
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::vector<std::string>> rows;  // "reference setting" -> cells
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 8u) << line;
    rows[f[2] + " " + f[0]] = f;
  }
  ASSERT_EQ(rows.size(), 6u);  // restitution and regime, each at the base and the two settings
  EXPECT_EQ(std::stod(rows["restitution base"][3]), 0.0);
  EXPECT_EQ(rows["restitution base"][6], "0");
  EXPECT_EQ(rows["restitution base"][7], "2");
  // A step 8 times longer (tc/60) loses restitution at second order in dt,
  // ~(dt/tc)^2 ~ 3e-4 (7e-4 measured); one that compared the run with
  // itself would give 0. Onset off loses more at 2.5e-7 s than nothing.
  EXPECT_GT(std::stod(rows["restitution time.dt"][3]), 1e-4);
  EXPECT_GT(std::stod(rows["restitution time.contact_onset"][3]), 0.0);
  EXPECT_EQ(std::stod(rows["regime time.dt"][3]), 0.0);  // the same label as the base's
  EXPECT_NE(read_text(dir / "report" / "cv" / "error-vs-runtime.dat").find("LAMMPS time.dt=5e-06"), std::string::npos);
  const std::string index = read_text(dir / "report" / "index.html");
  EXPECT_NE(index.find("<td>time.contact_onset</td><td>true</td><td>restitution</td>"), std::string::npos);
}

}  // namespace
}  // namespace pneumap::test
