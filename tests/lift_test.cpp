// Lift and the fluid torque (engine/coupling/lift.hpp): each against its
// formula written out for one particle in a given spin or shear, through
// the coupling's own sampling of the gas; their limits; the scene keys.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/coupling/coupling.hpp"
#include "engine/coupling/lift.hpp"
#include "gas_grids.hpp"
#include "scene_file_fixture.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

constexpr double rho = 1.205, mu = 1.8e-5, d = 2.8e-3;

GasGrid small_pipe() { return paper_pipe_grid(20); }  // 80 mm of the paper's pipe

// One particle at (x, y) with velocity (vx, vy) and spin omega in the gas
// as set by `fill`; returns the force and torque the drag stage adds with
// the drag itself off (beta 0: prepare_drag not called).
struct Push {
  double fx, fy, torque;
  double gas_fx, gas_fy;  // what the gas's source holds (eq. 18), times the cell volume
};
template <class Fill>
Push push_on_one(const LiftModels& models, double x, double y, double vx, double vy, double omega, Fill fill) {
  const GasGrid grid = small_pipe();
  GasSettings settings;
  settings.density = rho;
  settings.viscosity = mu;
  GasSolver gas(grid, settings);
  fill(grid, gas);
  CouplingParams cp;
  cp.gas_density = rho;
  cp.gas_viscosity = mu;
  cp.radius = 0.5 * d;
  cp.particle_volume = std::numbers::pi * d * d * d / 6;
  cp.lift = models;
  Coupling coupling(grid, cp);
  Particles p;
  p.resize(1);
  p.enable_gas();
  p.enable_lift();
  p.x[0] = x;
  p.y[0] = y;
  p.vx[0] = vx;
  p.vy[0] = vy;
  p.omega[0] = omega;
  coupling.sample_gas(p, gas, false);
  coupling.apply_drag(p);
  coupling.feed_gas(p, gas);
  double gx = 0, gy = 0;
  for (double f : gas.drag_x) gx += f * grid.cell_volume();
  for (double f : gas.drag_y) gy += f * grid.cell_volume();
  return {p.fx[0], p.fy[0], p.torque[0], gx, gy};
}

// u = U + G (y - y0) on every u face, v = 0: vorticity -G everywhere inside.
auto shear(double U, double G, double y0) {
  return [=](const GasGrid& grid, GasSolver& gas) {
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i <= grid.nx; ++i) gas.u[grid.u_face(i, j)] = U + G * ((j + 0.5) * grid.h - y0);
    std::fill(gas.v.begin(), gas.v.end(), 0.0);
  };
}

TEST(Lift, CoefficientsHaveTheirSmallReynoldsLimits) {
  // C_LR -> Re_r / Re_p (Rubinow & Keller): at Re_p = 1e-3, Re_r = 1e-4,
  // exp(-0.05684 Re_r^0.4 Re_p^0.3) = 0.99993, so within 1e-4 of 0.1... plus
  // 0.45 (1 - 0.99993) = 3e-5.
  EXPECT_NEAR(magnus_lift_coefficient(1e-3, 1e-4), 0.1, 1e-4);
  // Mei's f -> 1 (Saffman) as Re_p -> 0 at a fixed shear ratio.
  EXPECT_NEAR(saffman_mei_factor(1e-6, 1e-6), 1.0, 1e-3);
  // C_R = 64 pi / Re_r below 32; the two branches nearly meet at 32
  // (6.28 against 6.29: Dennis et al.'s fit).
  EXPECT_DOUBLE_EQ(rotational_drag_coefficient(10.0), 64 * std::numbers::pi / 10.0);
  EXPECT_NEAR(rotational_drag_coefficient(32.0 + 1e-9), 64 * std::numbers::pi / 32.0, 0.02);
  // Above Re_p 40 Mei's f is 0.0524 (b Re_p)^(1/2), b = Re_s / (2 Re_p).
  EXPECT_DOUBLE_EQ(saffman_mei_factor(100.0, 50.0), 0.0524 * std::sqrt(0.25 * 100.0));
}

// A particle spinning counter-clockwise at 300 rad/s in uniform flow at 5
// m/s past it: Magnus lift, written out.
TEST(Lift, MagnusIsOesterleAndBuiDinhsInAUniformFlow) {
  const double U = 5.0, omega = 300.0;
  const Push f = push_on_one({true, false, false}, 0.04, 0.02, 0.0, 0.0, omega, shear(U, 0.0, 0.0));
  const double w = U, Omega = -omega;  // no vorticity: Omega = -omega
  const double re_p = rho * d * w / mu, re_r = rho * d * d * std::abs(Omega) / mu;
  const double c_lr = 0.45 + (re_r / re_p - 0.45) * std::exp(-0.05684 * std::pow(re_r, 0.4) * std::pow(re_p, 0.3));
  // pi/8 rho d^2 C_LR |w| (Omega/|Omega| z) x (w, 0) = (0, -pi/8 rho d^2 C_LR w^2)
  const double expected_fy = -std::numbers::pi / 8 * rho * d * d * c_lr * w * w;
  std::printf("magnus: Re_p %.1f Re_r %.1f C_LR %.4f fy %.4e expected %.4e\n", re_p, re_r, c_lr, f.fy, expected_fy);
  EXPECT_NEAR(f.fy, expected_fy, 1e-12 * std::abs(expected_fy));
  EXPECT_NEAR(f.fx, 0.0, 1e-12 * std::abs(expected_fy));
  EXPECT_EQ(f.torque, 0.0);  // fluid_torque off
  EXPECT_NEAR(f.gas_fy, f.fy, 1e-12 * std::abs(expected_fy));
}

// A particle at rest in a shear u = U + G (y - y_p): Saffman lift with
// Mei's correction, towards the faster gas (+y); at Re_p 28 and 94 (both
// of Mei's branches).
TEST(Lift, SaffmanMeiIsMeisInALinearShear) {
  const double G = 200.0, y_p = 0.022;
  for (double U : {0.15, 0.5}) {
    const Push f = push_on_one({false, true, false}, 0.04, y_p, 0.0, 0.0, 0.0, shear(U, G, y_p));
    const double omega_f = -G, w = U;
    const double re_p = rho * d * w / mu, re_s = rho * d * d * G / mu, b = 0.5 * re_s / re_p;
    const double fmei = re_p <= 40 ? (1 - 0.3314 * std::sqrt(b)) * std::exp(-0.1 * re_p) + 0.3314 * std::sqrt(b)
                                   : 0.0524 * std::sqrt(b * re_p);
    // 1.615 d^2 (rho mu)^(1/2) |omega_f|^(-1/2) f (w, 0, 0) x (0, 0, omega_f) = (0, -w omega_f, 0) ...
    const double expected_fy = -1.615 * d * d * std::sqrt(rho * mu / G) * fmei * w * omega_f;
    std::printf("saffman: Re_p %.1f Re_s %.1f f %.4f fy %.4e expected %.4e\n", re_p, re_s, fmei, f.fy, expected_fy);
    EXPECT_GT(f.fy, 0.0);
    // The coupling samples the vorticity from the faces by differences; on
    // a linear shear they are exact, so only round-off (1e-9 of it) differs.
    EXPECT_NEAR(f.fy, expected_fy, 1e-9 * expected_fy);
    EXPECT_NEAR(f.fx, 0.0, 1e-9 * expected_fy);
    // The gas is given the lift's reaction (its source is the force on the
    // particles, which it takes with the opposite sign): momentum balances.
    EXPECT_NEAR(f.gas_fy, f.fy, 1e-12 * expected_fy);
  }
}

// A spinning particle in still gas: the torque slows it, as Stokes's at
// low Re_r and as Dennis et al.'s fit above Re_r 32.
TEST(Lift, FluidTorqueIsDennisSinghAndIngham) {
  const double R = 0.5 * d;
  for (double omega : {20.0, 500.0}) {
    const Push f = push_on_one({false, false, true}, 0.04, 0.02, 0.0, 0.0, omega, shear(0.0, 0.0, 0.0));
    const double re_r = rho * d * d * omega / mu;
    const double c_r = re_r <= 32 ? 64 * std::numbers::pi / re_r : 12.9 / std::sqrt(re_r) + 128.4 / re_r;
    const double expected = -0.5 * rho * std::pow(R, 5) * c_r * omega * omega;
    std::printf("torque: omega %.0f Re_r %.1f T %.4e expected %.4e (Stokes %.4e)\n", omega, re_r, f.torque, expected,
                -8 * std::numbers::pi * mu * R * R * R * omega);
    EXPECT_NEAR(f.torque, expected, 1e-12 * std::abs(expected));
    if (re_r <= 32) {
      EXPECT_NEAR(f.torque, -8 * std::numbers::pi * mu * R * R * R * omega, 1e-12 * std::abs(expected));
    }
    EXPECT_EQ(f.fx, 0.0);
    EXPECT_EQ(f.fy, 0.0);
  }
}

// The vorticity the coupling samples: -G inside a linear shear, and at a
// wall the one-sided difference to the no-slip value.
TEST(Lift, VorticityOfALinearShearIsMinusItsRate) {
  const GasGrid grid = small_pipe();
  GasSettings settings;
  GasSolver gas(grid, settings);
  shear(1.0, 150.0, 0.0)(grid, gas);
  CouplingParams cp;
  cp.radius = 0.5 * d;
  cp.particle_volume = 1e-9;
  Coupling coupling(grid, cp);
  for (double y : {0.006, 0.013, 0.031}) EXPECT_NEAR(coupling.vorticity_at(gas, 0.037, y), -150.0, 1e-9);
}

TEST(Lift, StagesAreNamedOnlyWhenOn) {
  SceneParams s = gas_scene();
  set_particles(s, {{0.1, 0.02, 0, 0, 0}});
  const auto stages = [&](LiftModels m) {
    s.gas.lift = m;
    Simulation sim(s, s.particles.list);
    sim.step();
    return sim.stages();
  };
  const auto has = [](const std::vector<std::string>& st, const char* name) {
    return std::find(st.begin(), st.end(), name) != st.end();
  };
  const auto none = stages({});
  EXPECT_FALSE(has(none, "magnus_lift") || has(none, "saffman_mei_lift") || has(none, "fluid_torque"));
  const auto magnus = stages({true, false, true});
  EXPECT_TRUE(has(magnus, "magnus_lift") && has(magnus, "fluid_torque"));
  EXPECT_FALSE(has(magnus, "saffman_mei_lift"));
}

constexpr const char* base = "pipe:\n  orientation: horizontal\nparticles:\n  count: 100\n";

TEST_F(SceneFile, LiftKeysAreReadAndFluidTorqueFollowsMagnus) {
  const SceneParams none = load(std::string(base) + "gas:\n  velocity: 10\n");
  EXPECT_FALSE(none.gas.lift.any());
  const SceneParams m = load(std::string(base) + "gas:\n  lift: [magnus]\n");
  EXPECT_TRUE(m.gas.lift.magnus && m.gas.lift.fluid_torque && !m.gas.lift.saffman_mei);
  const SceneParams both = load(std::string(base) + "gas:\n  lift: [saffman_mei, magnus]\n  fluid_torque: false\n");
  EXPECT_TRUE(both.gas.lift.magnus && both.gas.lift.saffman_mei && !both.gas.lift.fluid_torque);
  const SceneParams t = load(std::string(base) + "gas:\n  lift: []\n  fluid_torque: true\n");
  EXPECT_TRUE(t.gas.lift.fluid_torque && !t.gas.lift.magnus);
}

TEST_F(SceneFile, Porosity3dIsReadAndChecked) {
  EXPECT_EQ(load(std::string(base) + "gas:\n  velocity: 10\n").gas.porosity_3d, Porosity3d::slab);
  EXPECT_EQ(load(std::string(base) + "gas:\n  porosity_3d: hoomans\n").gas.porosity_3d, Porosity3d::hoomans);
  EXPECT_EQ(error_on(std::string(base) + "gas:\n  porosity_3d: cubic\n", "gas.porosity_3d").line, 6);
}

TEST_F(SceneFile, BadLiftKeysAreRefusedWithTheirLine) {
  for (const char* yaml : {"gas:\n  lift: magnus\n", "gas:\n  lift: [magnus, lift]\n", "gas:\n  lift: [magnus, magnus]\n",
                           "gas:\n  fluid_torque: sometimes\n"}) {
    SCOPED_TRACE(yaml);
    const std::string key = std::string(yaml).find("fluid_torque") != std::string::npos ? "gas.fluid_torque" : "gas.lift";
    const InputError e = error_on(std::string(base) + yaml, key);
    EXPECT_EQ(e.line, 6) << e.format();
  }
}

}  // namespace
}  // namespace pneumap::test
