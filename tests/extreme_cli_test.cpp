// Stiff and extreme scenes through `pneumap sim`: each runs clean, stops
// as unstable with exit 3 and finite files, or is refused with exit 2 and
// a message naming file, line and key (tests/extreme_support.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "extreme_support.hpp"

namespace {

using namespace pneumap::test;

// The number of `check`'s "critical dt: X s (...)" line.
double printed_critical_dt(const TempDir& dir, const std::string& yaml) {
  const Result r = dir.run("check " + shell_quote(dir.write("check.yaml", yaml)));
  EXPECT_EQ(r.code, 0) << r.err;
  for (const std::string& l : lines_of(r.out))
    if (l.rfind("critical dt: ", 0) == 0) return std::stod(l.substr(13));
  ADD_FAILURE() << "no critical dt line:\n" << r.out;
  return 0;
}

// --- stiffness with dt: auto ------------------------------------------------

class Stiffness : public ::testing::TestWithParam<double> {};

// dt: auto follows the collision time, which goes as 1/sqrt(k): a dt that
// did not shrink with the spring would blow up the stiff beds.
TEST_P(Stiffness, SettlingBedRunsCleanWithAutoDt) {
  const double k = GetParam();
  Scene s;
  s.contact = fmt::format("  stiffness: {}\n", k);
  s.time += "  dt: auto\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  const double dt = number_of(o.summary, "dt");
  EXPECT_LE(dt, stability_number(o.summary, "critical_dt"));
  // Table 1's 5e3 N/m gives tc / 20 = 6.024e-6 s (the default 20 steps
  // per collision); dt sqrt(k) stays that within the shortening that makes
  // dt divide output.every.
  EXPECT_NEAR(dt * std::sqrt(k / 5e3), 6.024e-6, 0.02 * 6.024e-6) << "k " << k;
}

INSTANTIATE_TEST_SUITE_P(Extreme, Stiffness, ::testing::Values(5e3, 5e4, 5e5, 5e6, 5e7),
                         [](const auto& info) { return fmt::format("k5e{}", std::lround(std::log10(info.param / 5))); });

// --- dt around the critical dt that `check` prints -------------------------

TEST(Extreme, DtJustUnderThePrintedCriticalDtRunsClean) {
  TempDir dir;
  Scene s;
  s.time = "  duration: 0.03\n";
  const double critical = printed_critical_dt(dir, s.yaml());
  s.time += fmt::format("  dt: {:.6e}\n", 0.999 * critical);
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  EXPECT_NEAR(number_of(o.summary, "dt"), 0.999 * critical, 1e-6 * critical);
}

TEST(Extreme, DtJustOverThePrintedCriticalDtIsRefusedNamingTheLimit) {
  TempDir dir;
  Scene s;
  const double critical = printed_critical_dt(dir, s.yaml());
  s.time += fmt::format("  dt: {:.6e}\n", 1.001 * critical);
  const std::string yaml = s.yaml();
  const Outcome o = run_sim(dir, yaml);
  expect_refused(dir, o, line_starting(yaml, "  dt:"), "time.dt",
                 {"stability limit", fmt::format("limit {:.4g} s", critical)});
}

// With time.run_above_critical_dt the same scene at 7 times the limit
// runs, and the engine's checks stop it: status unstable, exit 3 (what the
// stability map's region above the line shows). The printed limit is a
// bound for a close-packed plane: this loose bed still settles cleanly at
// 3 times it (measured: largest overlap 0.5 % of d over 0.3 s); it blew up
// at 5 times until the tangential dashpot took its own force implicitly
// (issue 30), and now runs its 0.05 s there and blows up at 7 times.
TEST(Extreme, DtFarOverTheLimitRunsWhenAskedAndIsStoppedAsUnstable) {
  TempDir dir;
  Scene s;
  s.time = "  duration: 0.05\n";
  const double critical = printed_critical_dt(dir, s.yaml());
  s.time += fmt::format("  dt: {:.6e}\n  run_above_critical_dt: true\n", 7.0 * critical);
  const Result check = dir.run("check " + shell_quote(dir.write("over.yaml", s.yaml())));
  EXPECT_EQ(check.code, 0) << check.err;
  EXPECT_TRUE(contains(check.out, "ABOVE the critical dt")) << check.out;
  const Outcome o = run_sim(dir, s.yaml());
  expect_unstable(o, 0.05, "");
  // With dt: auto there is no dt above the limit to run: the key is refused, not ignored.
  Scene automatic;
  automatic.time = "  duration: 0.05\n  run_above_critical_dt: true\n";
  const std::string yaml = automatic.yaml();
  TempDir fresh;
  expect_refused(fresh, run_sim(fresh, yaml), line_starting(yaml, "  run_above_critical_dt:"),
                 "time.run_above_critical_dt", {"dt: auto"});
}

// The printed limit is a dt the scene accepts: at 6e3 N/m the limit is
// 1.02196e-5 s, which rounded to 4 digits (1.022e-05) lies above it, and
// typing it back in was refused as "dt 1.022e-05 s is above the stability
// limit 1.022e-05 s".
TEST(Extreme, ThePrintedCriticalDtIsItselfAccepted) {
  TempDir dir;
  Scene s;
  s.contact = "  stiffness: 6.0e3\n";
  const double critical = printed_critical_dt(dir, s.yaml());
  EXPECT_NEAR(critical, 1.02196e-5, 1.5e-3 * 1.02196e-5);
  s.time += fmt::format("  dt: {:.4g}\n", critical);
  const Result r = dir.run("check " + shell_quote(dir.write("at_limit.yaml", s.yaml())));
  EXPECT_EQ(r.code, 0) << r.err;
}

// A study refuses a swept dt far above the limit before any case runs, at
// the value's own line in the study file.
TEST(Extreme, StudySweepingDtFarAboveTheLimitIsRefusedAtTheValue) {
  TempDir dir;
  dir.write("base.yaml", Scene().yaml());
  const std::string study =
      dir.write("study.yaml", "study: far\nscene: base.yaml\nsweep:\n  time.dt:\n    - 1.0e-6\n    - 1.0e-3\n");
  const Result r = dir.run("run " + shell_quote(study) + " --db r.sqlite --quiet");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(names(r.err, study, 6, "sweep.time.dt")) << r.err;
  EXPECT_TRUE(contains(r.err, "stability limit")) << r.err;
  EXPECT_TRUE(contains(r.err, "case time.dt=0.001")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "far")) << "a case ran although the study was refused";
}

// --- gas velocity -----------------------------------------------------------

// No inlet flow: the gas stages run and only the particles stir the gas.
TEST(Extreme, GasAtRestRunsClean) {
  Scene s;
  s.gas = "  velocity: 0\n  start: 0.0\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  const Json* stages = o.summary.get("stages");
  ASSERT_TRUE(stages);
  EXPECT_TRUE(stages->has_string("gas"));
  EXPECT_LT(stability_number(o.summary, "max_cfl"), 0.2);
}

// 60 m/s through 4 mm cells at a fixed fluid_dt of 1e-4 s (the default
// before fluid_dt: auto) is CFL 1.5 at the inlet but past 2 between the
// particles of the bed: stopped.
TEST(Extreme, Gas60MetresPerSecondAtFixedFluidDt1e4StopsOnCfl) {
  Scene s;
  s.gas = "  velocity: 60\n  start: 0.0\n";
  s.time = "  duration: 0.02\n  fluid_dt: 1.0e-4\n";
  TempDir dir;
  expect_unstable(run_sim(dir, s.yaml()), 0.02, "fluid CFL");
}

// With fluid_dt 2e-5 s (CFL 0.3 at the inlet) the run goes through.
// Table 1's soft spring lets these fast impacts sink past 10 % of d, so
// the bound here is the engine's own: below 0.5 d.
TEST(Extreme, Gas60MetresPerSecondWithSmallFluidDtRuns) {
  Scene s;
  s.gas = "  velocity: 60\n  start: 0.0\n";
  s.time = "  duration: 0.02\n  fluid_dt: 2.0e-5\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  ASSERT_EQ(o.cli.code, 0) << o.cli.err;
  EXPECT_EQ(status_of(o.summary), "ok");
  EXPECT_LE(stability_number(o.summary, "max_cfl"), 2.0);
  EXPECT_LT(stability_number(o.summary, "max_overlap_ratio"), 0.5);
  // The gas has moved the bed: well above a settling bed's energy.
  EXPECT_GT(number_of(o.summary, "kinetic_energy"), 1e-2);
}

// fluid_dt: auto: the same 60 m/s runs with the fluid step following the
// gas, its CFL held near the 0.5 target (1.5 times it at most: the bound of
// tests/fluid_dt_auto_test.cpp) with no fluid_dt chosen by hand.
TEST(Extreme, Gas60MetresPerSecondWithFluidDtAutoRuns) {
  Scene s;
  s.gas = "  velocity: 60\n  start: 0.0\n";
  s.time = "  duration: 0.02\n  fluid_dt: auto\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  ASSERT_EQ(o.cli.code, 0) << o.cli.err;
  EXPECT_EQ(status_of(o.summary), "ok");
  EXPECT_LT(stability_number(o.summary, "max_cfl"), 0.75);
  EXPECT_LT(stability_number(o.summary, "max_overlap_ratio"), 0.5);
  EXPECT_GT(number_of(o.summary, "kinetic_energy"), 1e-2);
}

// CFL 10 at the inlet, under each gas.algorithm, each step iterated
// (outer_correctors: auto) or `passes` outer passes: a run stopped as
// unstable for `why`, with the finite figures it had.
Outcome run_cfl_10_start(const TempDir& dir, const std::string& algorithm, const std::string& why,
                         const std::string& passes = "auto") {
  Scene s;
  s.gas = "  velocity: 40\n  start: 0.0\n  algorithm: " + algorithm + "\n  outer_correctors: " + passes + "\n";
  s.time = "  duration: 0.02\n  fluid_dt: 1.0e-3\n";
  Outcome o = run_sim(dir, s.yaml());
  expect_unstable(o, 0.02, why);
  EXPECT_TRUE(std::isfinite(stability_number(o.summary, "max_momentum_residual")));
  return o;
}

// Under SIMPLE the first fluid step diverges. The run stops as unstable,
// and the watch keeps the step's infinite residual out of summary.json
// (where it was written as "max_momentum_residual": null).
TEST(Extreme, GasStepThatDivergesStopsWithFiniteFigures) {
  TempDir dir;
  run_cfl_10_start(dir, "simple", "non-finite gas");
}

// Under PISO (the default), each step iterated, the step converges, to a
// flow far beyond the CFL the first-order time step can carry: stopped as
// unstable for that.
TEST(Extreme, GasStepFarAboveItsCflStopsUnderPiso) {
  TempDir dir;
  const Outcome o = run_cfl_10_start(dir, "piso", "fluid CFL");
  EXPECT_GT(stability_number(o.summary, "max_cfl"), 2.0);
}

// One pass a step (the default), under either algorithm: stopped for the
// CFL as well, with finite figures.
TEST(Extreme, GasStepOfOnePassFarAboveItsCflStops) {
  for (const char* algorithm : {"piso", "simple"}) {
    SCOPED_TRACE(algorithm);
    TempDir dir;
    const Outcome o = run_cfl_10_start(dir, algorithm, "fluid CFL", "1");
    EXPECT_GT(stability_number(o.summary, "max_cfl"), 2.0);
  }
}

// --- loading ----------------------------------------------------------------

TEST(Extreme, LoadingOfOneParticleRunsClean) {
  Scene s;
  s.particles = "  loading: 0.001\n  init: block\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  EXPECT_EQ(number_of(o.summary, "particles"), 1);
  EXPECT_EQ(lines_of(read_text(dir / "out/frames.csv")).size(), 1u + 3u);  // frames at 0, 0.005, 0.01
}

TEST(Extreme, DenseLoadingAtDefaultSpacingIsRefusedSayingWhy) {
  Scene s;
  s.particles = "  loading: 0.6\n  init: block\n";
  const std::string yaml = s.yaml();
  TempDir dir;
  expect_refused(dir, run_sim(dir, yaml), line_starting(yaml, "  init:"), "particles.init",
                 {"380 particles", "needs 0.1072 m of pipe", "lower the spacing"});
}

TEST(Extreme, DenseLoadingInATouchingBlockRunsClean) {
  Scene s;
  s.particles = "  loading: 0.6\n  init: block\n  spacing: 1.0\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  EXPECT_EQ(number_of(o.summary, "particles"), 380);
}

// --- damping ----------------------------------------------------------------

struct DampingCase {
  const char* name;
  const char* contact;
  const char* check_says;  // in `check`'s particle-particle line
};

class Damping : public ::testing::TestWithParam<DampingCase> {};

TEST_P(Damping, RunsCleanAndCheckStatesTheLaw) {
  Scene s;
  s.contact = GetParam().contact;
  TempDir dir;
  const Result check = dir.run("check " + shell_quote(dir.write("check.yaml", s.yaml())));
  ASSERT_EQ(check.code, 0) << check.err;
  EXPECT_TRUE(contains(check.out, GetParam().check_says)) << check.out;
  EXPECT_FALSE(contains(check.out, "-0,")) << "a signed zero printed:\n" << check.out;
  expect_clean(run_sim(dir, s.yaml()));
}

const DampingCase damping_cases[] = {
    {"ratio_0", "  damping: 0\n", "damping ratio 0, restitution 1"},
    {"ratio_1", "  damping: 1\n", "damping ratio 1, restitution 0"},
    {"restitution_1", "  damping: 1.0\n  damping_is: restitution\n", "damping ratio 0, restitution 1"},
    {"restitution_0_01", "  damping: 0.01\n  damping_is: restitution\n", "restitution 0.01"},
};

INSTANTIATE_TEST_SUITE_P(Extreme, Damping, ::testing::ValuesIn(damping_cases),
                         [](const auto& info) { return std::string(info.param.name); });

// --- friction and cohesion ----------------------------------------------------

TEST(Extreme, NoFrictionRunsCleanWithoutAFrictionStage) {
  Scene s;
  s.contact = "  friction: 0\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  EXPECT_FALSE(o.summary.get("stages")->has_string("friction"));
}

TEST(Extreme, FrictionOneRunsClean) {
  Scene s;
  s.contact = "  friction: 1\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  EXPECT_TRUE(o.summary.get("stages")->has_string("friction"));
}

// 1e-2 N against a particle weight of 1.3e-4 N: the tangential cap is
// then the cohesion alone, and the bed still settles clean.
TEST(Extreme, CohesionFarAboveTheWeightRunsClean) {
  Scene s;
  s.contact = "  cohesion: 1.0e-2\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  EXPECT_TRUE(o.summary.get("stages")->has_string("cohesion"));
}

// --- particle and gas cell sizes ------------------------------------------------

// Porosity from the 3 x 3 stencil stays in (0, 1] however much solid a
// cell gets: gas.csv's eps column.
void expect_porosity_in_range(const TempDir& dir) {
  const std::vector<std::string> rows = lines_of(read_text(dir / "out/gas.csv"));
  ASSERT_GT(rows.size(), 1u);
  double lowest = 1;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const double eps = std::stod(rows[r].substr(rows[r].rfind(',') + 1));
    EXPECT_TRUE(eps > 0 && eps <= 1) << rows[r];
    lowest = std::min(lowest, eps);
  }
  EXPECT_LT(lowest, 0.9) << "no cell holds solid: the bed is not where the gas is";
}

TEST(Extreme, ParticleLargerThanAGasCellRunsClean) {
  Scene s;
  s.length = 0.2;
  s.particles = "  count: 100\n  init: block\n  diameter: 5.0e-3\n";
  s.gas = "  velocity: 10\n  start: 0.005\n  cell: 4.0e-3\n";
  TempDir dir;
  expect_clean(run_sim(dir, s.yaml()));
  expect_porosity_in_range(dir);
}

TEST(Extreme, GasCellSmallerThanTheParticleRunsClean) {
  Scene s;
  s.gas = "  velocity: 10\n  start: 0.005\n  cell: 2.0e-3\n";
  s.time += "  fluid_dt: 2.5e-5\n";
  TempDir dir;
  expect_clean(run_sim(dir, s.yaml()));
  expect_porosity_in_range(dir);
}

// Two cells across: the stencil of every particle spans the whole width.
TEST(Extreme, GasCellOfHalfThePipeRunsClean) {
  Scene s;
  s.gas = "  velocity: 10\n  start: 0.005\n  cell: 0.02\n";
  TempDir dir;
  expect_clean(run_sim(dir, s.yaml()));
  expect_porosity_in_range(dir);
}

// One cell across is no grid the gas solver can work on: refused at the
// key, not a run that fails with exit 1 (as it did).
TEST(Extreme, GasCellOfTheWholePipeIsRefusedAtTheKey) {
  Scene s;
  s.gas = "  velocity: 10\n  start: 0.005\n  cell: 0.04\n";
  const std::string yaml = s.yaml();
  TempDir dir;
  expect_refused(dir, run_sim(dir, yaml), line_starting(yaml, "  cell:"), "gas.cell",
                 {"1 cell(s) over pipe.diameter", "at least 2"});
  const Result check = dir.run("check " + shell_quote(dir / "scene.yaml"));
  EXPECT_EQ(check.code, 2) << "check passes a scene that sim cannot run:\n" << check.out;
}

// --- Hertz with dt: auto --------------------------------------------------------

class Hertz : public ::testing::TestWithParam<double> {};

TEST_P(Hertz, SettlingBedRunsCleanWithAutoDt) {
  Scene s;
  s.contact = fmt::format("  model: hertz\n  youngs_modulus: {}\n", GetParam());
  s.time += "  dt: auto\n";
  TempDir dir;
  const Outcome o = run_sim(dir, s.yaml());
  expect_clean(o);
  EXPECT_EQ(o.summary.get("models")->get("contact")->string, "hertz");
  EXPECT_LE(number_of(o.summary, "dt"), stability_number(o.summary, "critical_dt"));
}

INSTANTIATE_TEST_SUITE_P(Extreme, Hertz, ::testing::Values(1e7, 1e10),
                         [](const auto& info) { return fmt::format("E1e{:.0f}", std::log10(info.param)); });

}  // namespace

// --- values whose time scales leave a double's range ------------------------
//
// The class: a collision time, a step limit or a step count that a finite
// key value takes out of what the engine can step (a frequency
// sqrt(k / m_eff) that overflows, a mass that underflows, a damping ratio
// so large that the step limit is 0, more than 2^53 steps). Each is
// refused before any work, with exit 2, at the key that takes it there
// (or at time.duration for the step count, saying where dt came from), and
// `check` says the same. Found 2026-12-22: contact.stiffness: 1e308 made
// `check` exit 1 with a std::string message and `sim` exit 1; 1e300 was
// accepted with a step count of -2^63 and ran without end; a gas cell of
// 1e-7 m passed `check` and `sim` ended in std::bad_alloc (exit 1).

struct OutOfRange {
  const char* name;
  std::string Scene::*block;
  std::string lines;
  std::string key;       // what the message names
  std::string at;        // the start of the line it names
  std::string words;     // what it says
  bool replace = false;  // the lines replace the block's instead of adding to it
};

class TimeScale : public ::testing::TestWithParam<OutOfRange> {};

TEST_P(TimeScale, IsRefusedAtItsKeyByCheckAndSim) {
  const OutOfRange& c = GetParam();
  Scene s;
  s.*(c.block) = c.replace ? c.lines : s.*(c.block) + c.lines;
  const std::string yaml = s.yaml();
  TempDir dir;
  const int line = line_starting(yaml, c.at);
  const Outcome o = run_sim(dir, yaml);
  expect_refused(dir, o, line, c.key, {c.words});
  const Result check = dir.run("check " + shell_quote(o.scene_path));
  EXPECT_EQ(check.code, 2) << check.err;
  EXPECT_TRUE(names(check.err, o.scene_path, line, c.key)) << check.err;
}

const std::string kFinite = "must all be positive finite numbers";
const std::string kCounted = "at most 2^53";

INSTANTIATE_TEST_SUITE_P(
    Extreme, TimeScale,
    ::testing::Values(
        // sqrt(1e308 / 6.5e-6) overflows: no frequency, no collision time.
        OutOfRange{"StiffnessOverflows", &Scene::contact, "  stiffness: 1.0e308\n", "contact.stiffness",
                   "  stiffness:", kFinite},
        OutOfRange{"WallStiffnessOverflows", &Scene::wall, "  stiffness: 1.0e308\n", "wall.stiffness",
                   "  stiffness:", kFinite},
        // A finite collision time of 1e-152 s: 1e151 steps in 0.01 s.
        OutOfRange{"StiffnessTakesMoreStepsThanCount", &Scene::contact, "  stiffness: 1.0e300\n", "time.duration",
                   "  duration:", kCounted},
        // Hertz at E = 1e300 Pa: the impact's integration has no number.
        OutOfRange{"YoungsModulusOverflows", &Scene::contact,
                   "  model: hertz\n  youngs_modulus: 1.0e300\n  damping: 0.3\n", "contact.youngs_modulus",
                   "  youngs_modulus:", kFinite},
        // d^3 underflows: a particle of no mass.
        OutOfRange{"DiameterUnderflowsTheMass", &Scene::particles, "  diameter: 1.0e-300\n", "particles.diameter",
                   "  diameter: 1.0e-300", "must be a positive finite number"},
        // zeta of 1e300: the step limit 2 / (omega (hypot(1, zeta) + zeta)) is 1e-300 s.
        OutOfRange{"DampingTakesMoreStepsThanCount", &Scene::contact, "  damping: 1.0e300\n", "time.duration", "  duration:",
                   "auto: critical dt"},
        // tc / 1e308 underflows to a dt of 0.
        OutOfRange{"StepsPerCollisionUnderflowsDt", &Scene::time, "  steps_per_collision: 1.0e308\n",
                   "time.duration", "  duration:", kCounted},
        // 1e6 x 4e5 cells: beyond the solver's indices and any machine's memory.
        OutOfRange{"GasGridOutgrowsTheMemory", &Scene::gas, "  velocity: 5\n  cell: 1.0e-7\n", "gas.cell",
                   "  cell: 1.0e-7", "use a larger cell"},
        OutOfRange{"DurationTakesMoreStepsThanCount", &Scene::time, "  dt: 1.0e-6\n  duration: 1.0e100\n",
                   "time.duration", "  duration: 1.0e100", kCounted, true}),
    [](const auto& info) { return std::string(info.param.name); });

// At the edge of the count: 0.01 s at the stiffness whose dt: auto takes
// just under 2^53 steps runs (check only: it would take years), and the
// printed count is the one the limit is held against.
TEST(Extreme, StepCountJustUnderTheLimitIsAccepted) {
  TempDir dir;
  Scene s;
  // Table 1's 5e3 N/m gives dt 6.024e-6 s (tests above); dt scales as
  // 1/sqrt(k), so 0.01 s is 2^53 steps at k = 5e3 (2^53 6.024e-6 / 0.01)^2.
  const double k_edge = 5e3 * std::pow(9007199254740992.0 * 6.024e-6 / 0.01, 2);
  s.contact = fmt::format("  stiffness: {:.6e}\n", 0.9 * k_edge);
  const Result under = dir.run("check " + shell_quote(dir.write("under.yaml", s.yaml())));
  EXPECT_EQ(under.code, 0) << under.err;
  s.contact = fmt::format("  stiffness: {:.6e}\n", 1.1 * k_edge);
  const Result over = dir.run("check " + shell_quote(dir.write("over.yaml", s.yaml())));
  EXPECT_EQ(over.code, 2) << over.err;
  EXPECT_TRUE(contains(over.err, "at most 2^53")) << over.err;
}
