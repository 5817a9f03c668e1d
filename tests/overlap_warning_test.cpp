// Overlaps past what a contact law models (study/input/overlap_warning.hpp):
// a run that went past a tenth of a diameter says so in summary.json's
// `warnings` and on stderr, with the head-on impact speed that reaches
// that overlap and the stiffness that would hold it to a tenth; `check`
// says it before the run; the study runner stores it and the report
// shows it.
//
// The impact: one particle thrown at the wall y = 0 at v, no gravity (Table
// 1's particle, its 5e3 N/m wall spring at a damping ratio of 0.35). Its
// deepest overlap is v sqrt(m / kappa) exp(-zeta / sqrt(1 - zeta^2)
// atan(sqrt(1 - zeta^2) / zeta)): 0.1153 d at 10 m/s, 0.023 d at 2 m/s.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace pneumap::test {
namespace {

std::string wall_impact(double v, const std::string& wall = "") {
  return fmt::format(
      "pipe:\n  orientation: horizontal\n  length: 0.2\ngravity: 0\nparticles:\n  init: list\n  list:\n"
      "    - [0.1, 0.01, 0, {}, 0]\n{}time:\n  duration: 0.005\noutput:\n  every: 0.005\n",
      -v, wall);
}

// The number that follows `after` in `text` (the first one).
double number_after(const std::string& text, const std::string& after) {
  const std::size_t p = text.find(after);
  if (p == std::string::npos) return std::nan("");
  return std::stod(text.substr(p + after.size()));
}

// A run whose impact goes past 0.1 d finishes ok and warns, naming the
// overlap, the impact speed (the thrown 10 m/s to 1 %: the damped peak's
// closed form, inverted) and the spring that holds it to 0.1 d
// (kappa (overlap / 0.1 d)^2 at the same damping ratio); below 0.1 d
// nothing is said.
TEST(OverlapWarning, ARunPastATenthSaysSoAndWhy) {
  TempDir dir;
  const Result fast = dir.run("sim " + shell_quote(dir.write("fast.yaml", wall_impact(10))) + " --out fast --quiet");
  ASSERT_EQ(fast.code, 0) << fast.err;
  const Json summary = JsonParser(read_text(dir / "fast/summary.json")).parse();
  EXPECT_EQ(summary.get("status")->string, "ok");
  const Json* warnings = summary.get("warnings");
  ASSERT_NE(warnings, nullptr);
  ASSERT_EQ(warnings->items.size(), 1u);
  const std::string w = warnings->items[0].string;
  const double ratio = summary.get("stability")->get("max_overlap_ratio")->number;
  EXPECT_NEAR(ratio, 0.1153, 0.002) << "the closed form's peak";
  EXPECT_NE(w.find("at a wall"), std::string::npos) << w;
  EXPECT_NEAR(number_after(w, "impact at "), 10.0, 0.1) << w;
  EXPECT_NEAR(number_after(w, "; wall.stiffness = "), 5e3 * (ratio / 0.1) * (ratio / 0.1), 0.002 * 5e3) << w;
  EXPECT_TRUE(contains(fast.err, "warning: ")) << fast.err;

  const Result slow = dir.run("sim " + shell_quote(dir.write("slow.yaml", wall_impact(2))) + " --out slow --quiet");
  ASSERT_EQ(slow.code, 0) << slow.err;
  const Json calm = JsonParser(read_text(dir / "slow/summary.json")).parse();
  ASSERT_NE(calm.get("warnings"), nullptr);
  EXPECT_TRUE(calm.get("warnings")->items.empty());
  EXPECT_FALSE(contains(slow.err, "warning: ")) << slow.err;
}

// A Hertz wall: the speed comes from the integrated damped impact, inverted.
TEST(OverlapWarning, AHertzWallNamesItsModulus) {
  TempDir dir;
  const std::string hertz = "wall:\n  model: hertz\n  youngs_modulus: 1.0e6\n  damping: 0.3\n";
  const Result r = dir.run("sim " + shell_quote(dir.write("h.yaml", wall_impact(10, hertz))) + " --out h --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json summary = JsonParser(read_text(dir / "h/summary.json")).parse();
  ASSERT_EQ(summary.get("warnings")->items.size(), 1u);
  const std::string w = summary.get("warnings")->items[0].string;
  EXPECT_NE(w.find("wall.youngs_modulus = 1e+06 Pa"), std::string::npos) << w;
  EXPECT_NEAR(number_after(w, "impact at "), 10.0, 0.2) << w;
}

// check says it before the run, at the gas velocity the laws are timed at.
TEST(OverlapWarning, CheckEstimatesItBeforeTheRun) {
  TempDir dir;
  const std::string base = "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  count: 10\ngas:\n  velocity: ";
  const Result fast = dir.run("check " + shell_quote(dir.write("fast.yaml", base + "60\n")));
  ASSERT_EQ(fast.code, 0) << fast.err;
  EXPECT_TRUE(contains(fast.out, "deepest overlap expected: ")) << fast.out;
  EXPECT_TRUE(contains(fast.out, "warning: an impact at 60 m/s between particles")) << fast.out;
  EXPECT_TRUE(contains(fast.out, "warning: an impact at 60 m/s at a wall")) << fast.out;
  const Result slow = dir.run("check " + shell_quote(dir.write("slow.yaml", base + "3\n")));
  ASSERT_EQ(slow.code, 0) << slow.err;
  EXPECT_FALSE(contains(slow.out, "warning:")) << slow.out;
}

// The study runner keeps the warning with the run, and the report shows it.
TEST(OverlapWarning, StoredWithTheRunAndShownByTheReport) {
  TempDir dir;
  std::string scene = wall_impact(10);
  std::string indented;
  for (const std::string& l : lines_of(scene)) indented += "  " + l + "\n";
  dir.write("study.yaml", "study: impacts\nscene:\n" + indented);
  const Result run = dir.run("run study.yaml --db r.sqlite");
  ASSERT_EQ(run.code, 0) << run.err;
  const Result q = dir.run("query --db r.sqlite \"SELECT text FROM warnings\"");
  ASSERT_EQ(q.code, 0) << q.err;
  EXPECT_TRUE(contains(q.out, "the largest overlap at a wall")) << q.out;
  const Result report = dir.run("report --db r.sqlite --out rep");
  ASSERT_EQ(report.code, 0) << report.err;
  const std::string html = read_text(dir / "rep/index.html");
  EXPECT_TRUE(contains(html, "warning: the largest overlap at a wall")) << "index.html lacks the warning";
}

}  // namespace
}  // namespace pneumap::test
