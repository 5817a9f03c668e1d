// The impact probe (study/run/impact_probe.hpp): a run of two particles,
// or one at a wall, carries its first impact's restitution and contact
// duration as metrics, which must be the contact law's own figures: the
// reference of a convergence study's error.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "engine/initial.hpp"
#include "scene_file_fixture.hpp"
#include "study/run/sim_run.hpp"

namespace pneumap::test {
namespace {

std::map<std::string, double> run_metrics(const SceneParams& s, const std::string& out) {
  SimOptions o;
  o.out_dir = out;
  o.quiet = true;
  const SimResult r = run_scene(s, place_particles(s), o);
  EXPECT_FALSE(r.unstable) << r.reason;
  return {r.metrics.begin(), r.metrics.end()};
}

// Table 1's pair (ratio 0.35): e = exp(-pi z / sqrt(1 - z^2)) = 0.309 and
// pi / omega_d; at dt = tc/200 the run is off by at most about zeta/200
// of e (the drift dashpot's first-order error; the central one's is far less), and the interpolated crossings by a fraction of
// a step in the duration: 1 % and 0.5 % hold, a wrong m_eff misses by 40 %.
TEST_F(SceneFile, ImpactProbeMeasuresThePairsRestitutionAndDuration) {
  const SceneParams s = load(
      "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed}\n"
      "gravity: 0\n"
      "particles:\n  init: list\n  list:\n    - [0.0980, 0.02, 0.5, 0, 0]\n    - [0.1020, 0.02, -0.5, 0, 0]\n"
      "contact: {friction: 0}\n"
      "time: {duration: 0.004, dt: 6.0e-7, contact_onset: true}\n"
      "output: {every: 0.001, frames: false}\n");
  const auto m = run_metrics(s, (folder_ / "pair").string());
  ASSERT_TRUE(m.count("restitution") && m.count("contact_duration"));
  const double z = 0.35, mass = particle_mass(s.particles);
  const double e = std::exp(-std::numbers::pi * z / std::sqrt(1 - z * z));
  const double tc = std::numbers::pi / (std::sqrt(s.contact.stiffness / (0.5 * mass)) * std::sqrt(1 - z * z));
  std::printf("probe: restitution %.5f (law %.5f), contact duration %.5e s (law %.5e s)\n", m.at("restitution"), e,
              m.at("contact_duration"), tc);
  EXPECT_NEAR(m.at("restitution"), e, 0.01 * e);
  EXPECT_NEAR(m.at("contact_duration"), tc, 0.005 * tc);
}

// One particle dropped on the lower wall with no gravity: the wall's law,
// m_eff = m.
TEST_F(SceneFile, ImpactProbeMeasuresTheWallsRestitution) {
  const SceneParams s = load(
      "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed}\n"
      "gravity: 0\n"
      "particles:\n  init: list\n  list:\n    - [0.1, 0.0016, 0, -1.0, 0]\n"
      "contact: {friction: 0, damping: 0.5, damping_is: restitution}\n"
      "time: {duration: 0.003, dt: 8.0e-7, contact_onset: true}\n"
      "output: {every: 0.001, frames: false}\n");
  const auto m = run_metrics(s, (folder_ / "wall").string());
  ASSERT_TRUE(m.count("restitution"));
  EXPECT_NEAR(m.at("restitution"), 0.5, 0.005);
}

// An oblique impact that slides throughout (tangential approach 3 m/s,
// above 7/2 mu (1 + e) = 1.37 times the normal 1 m/s at mu 0.3): the
// tangential over the normal change of velocity is mu, Coulomb's law
// integrated over the impact. At dt = tc/1700 a first-order error would
// be about 0.1 %: 0.5 % holds for each mu, and a friction law that did not
// scale with the normal force, or stuck, would miss.
TEST_F(SceneFile, ImpactProbeMeasuresTheSlidingImpulse) {
  for (const double mu : {0.1, 0.3}) {
    const SceneParams s = load(
        "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed}\n"
        "gravity: 0\n"
        "particles:\n  init: list\n  list:\n    - [0.05, 0.0015, 3.0, -1.0, 0]\n"
        "contact: {friction: " + std::to_string(mu) + "}\n"
        "time: {duration: 0.002, dt: 1.0e-7}\n"
        "output: {every: 0.001, frames: false}\n");
    const auto m = run_metrics(s, (folder_ / ("oblique-" + std::to_string(mu))).string());
    ASSERT_TRUE(m.count("impulse_ratio"));
    EXPECT_NEAR(m.at("impulse_ratio"), mu, 0.005 * mu);
  }
  // Head-on: no tangential change to measure, no impulse_ratio.
  const SceneParams head_on = load(
      "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed}\ngravity: 0\n"
      "particles:\n  init: list\n  list:\n    - [0.05, 0.0015, 0, -1.0, 0]\n"
      "time: {duration: 0.002, dt: 1.0e-6}\noutput: {every: 0.001, frames: false}\n");
  EXPECT_EQ(run_metrics(head_on, (folder_ / "normal").string()).count("impulse_ratio"), 0u);
}

// One particle in an upward stream (the scene of
// studies/convergence-terminal-slip.yaml): the slip probe's terminal_slip
// is Di Felice's balance m g = beta(slip) slip at the particle's own
// porosity under eq. 19's kernel (gas.porosity: paper_3x3, pinned: the
// smooth kernel puts a quarter of the particle in its own cell, 0.98974
// where eq. 19 gives 0.99544, and 1 % less slip), 7.65868 m/s (bisection,
// tests/drag_law_test.cpp). The particle
// starts near it; its wake in the gas it samples is 0.1 % at this gas
// step, so 0.5 % holds; without drag, or with the slip's sign reversed, it
// is off by the whole slip.
TEST_F(SceneFile, SlipProbeMeasuresTheTerminalSlip) {
  const SceneParams s = load(
      "pipe: {orientation: vertical, length: 0.4, diameter: 0.04, ends: periodic}\n"
      "particles:\n  init: list\n  list:\n    - [0.2, 0.02, 4.3, 0, 0]\n"
      "gas: {velocity: 12.0, start: 0.0, cell: 0.01, porosity: paper_3x3, pressure_gradient_force: false}\n"
      "time: {duration: 1.6, fluid_dt: 5.0e-4}\n"
      "output: {every: 0.01, frames: false, gas: false}\n");
  const auto m = run_metrics(s, (folder_ / "slip").string());
  ASSERT_TRUE(m.count("terminal_slip"));
  EXPECT_NEAR(m.at("terminal_slip"), 7.65868, 0.005 * 7.65868);
}

// No impact in the run, or more particles: no such metrics (a figure that
// is not there is not written as if it were).
TEST_F(SceneFile, ImpactProbeOnlyWhereThereIsOneImpact) {
  const SceneParams apart = load(
      "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed}\ngravity: 0\n"
      "particles:\n  init: list\n  list:\n    - [0.05, 0.02, 0, 0, 0]\n    - [0.15, 0.02, 0, 0, 0]\n"
      "time: {duration: 0.001}\noutput: {every: 0.001, frames: false}\n");
  EXPECT_EQ(run_metrics(apart, (folder_ / "apart").string()).count("restitution"), 0u);
  const SceneParams bed = load("pipe: {orientation: vertical, length: 0.1}\nparticles: {count: 20}\n"
                               "time: {duration: 0.01}\noutput: {every: 0.01, frames: false}\n");
  EXPECT_EQ(run_metrics(bed, (folder_ / "bed").string()).count("restitution"), 0u);
}

}  // namespace
}  // namespace pneumap::test
