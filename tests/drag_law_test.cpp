// The drag laws a scene selects (engine/coupling/drag_law.hpp): each law's
// beta against its equations written out here, one particle's terminal
// slip in a rising stream under each law, a fixed packed bed's pressure
// drop against Ergun's (gidaspow), and the scene key gas.drag.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "cli_support.hpp"
#include "coupling_fixture.hpp"
#include "engine/coupling/coupling.hpp"
#include "engine/coupling/drag_di_felice.hpp"
#include "engine/coupling/drag_gidaspow.hpp"
#include "engine/coupling/drag_law.hpp"
#include "engine/coupling/drag_wen_yu.hpp"
#include "engine/gas/gas_solver.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

constexpr double rho = 1.205, mu = 1.8e-5;  // Table 1's air
const double Vp = std::numbers::pi * d * d * d / 6;

// --- the equations, written out independently of engine/coupling ----------

// Schiller & Naumann, with Wen & Yu's Re = eps rho d |u - v| / mu.
double schiller_naumann_cd(double re) { return re < 1000 ? 24 / re * (1 + 0.15 * std::pow(re, 0.687)) : 0.44; }

// Wen & Yu's volumetric coefficient (kg/m^3/s) and the per-particle one.
double wen_yu_written_out(double eps, double slip) {
  const double re = eps * rho * d * slip / mu;
  const double beta_vol = 0.75 * schiller_naumann_cd(re) * eps * (1 - eps) * rho * slip / d * std::pow(eps, -2.65);
  return beta_vol * Vp / (1 - eps);
}

double ergun_written_out(double eps, double slip) {
  const double beta_vol = 150 * (1 - eps) * (1 - eps) * mu / (eps * d * d) + 1.75 * (1 - eps) * rho * slip / d;
  return beta_vol * Vp / (1 - eps);
}

// 1e-12 relative: the same arithmetic in another order, a few ulps apart.
// Slips are chosen from Wen & Yu's Re on both sides of its 1000; the
// porosities on both sides of Gidaspow's 0.8.
TEST(DragLaw, WenYuMatchesItsEquations) {
  for (double eps : {0.4, 0.6, 0.79, 0.8, 0.81, 0.95, 0.999})
    for (double re : {0.05, 1.0, 20.0, 300.0, 999.0, 1001.0, 5000.0}) {
      const double slip = re * mu / (eps * rho * d);
      const double expected = wen_yu_written_out(eps, slip);
      EXPECT_NEAR(wen_yu_beta(rho, mu, R, eps, slip), expected, 1e-12 * expected) << eps << " " << re;
    }
}

TEST(DragLaw, GidaspowIsErgunBelowPorosity08AndWenYuAbove) {
  for (double eps : {0.4, 0.6, 0.79, 0.7999, 0.8, 0.81, 0.95})
    for (double re : {0.05, 1.0, 20.0, 300.0, 999.0, 1001.0, 5000.0}) {
      const double slip = re * mu / (eps * rho * d);
      const double expected = eps < 0.8 ? ergun_written_out(eps, slip) : wen_yu_written_out(eps, slip);
      EXPECT_NEAR(gidaspow_beta(rho, mu, R, eps, slip), expected, 1e-12 * expected) << eps << " " << re;
    }
}

// beta (u - v) against Di Felice's eqs. (7)-(11) evaluated directly.
TEST(DragLaw, DiFeliceMatchesTheEquations) {
  for (double slip : {0.01, 0.5, 3.0, 10.0, 30.0})
    for (double eps : {0.4, 0.7, 1.0}) {
      const double re = 2 * rho * R * slip / mu;                                         // (11)
      const double cd0 = std::pow(0.63 + 4.8 / std::sqrt(re), 2);                        // (10)
      const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2) / 2);  // (9)
      const double f0 = 0.5 * cd0 * rho * std::numbers::pi * R * R * slip * slip;        // (8)
      const double f = f0 * std::pow(eps, -chi);                                         // (7)
      EXPECT_NEAR(di_felice_beta(rho, mu, R, eps, slip) * slip, f, 1e-12 * f) << slip << " " << eps;
    }
}

// Zero slip stays finite: each law's viscous limit. 1e-12 but for Di
// Felice's, which floors Re at 1e-8 (its chi needs log10 Re): 1e-3 there.
TEST(DragLaw, ZeroSlipGivesTheViscousLimit) {
  EXPECT_NEAR(di_felice_beta(rho, mu, R, 1.0, 0.0), 0.5 * 4.8 * 4.8 * std::numbers::pi * R * mu / 2,
              1e-3 * di_felice_beta(rho, mu, R, 1.0, 0.0));
  // A lone particle at zero slip under Wen & Yu feels Stokes' 3 pi mu d.
  EXPECT_NEAR(wen_yu_beta(rho, mu, R, 1.0, 0.0), 3 * std::numbers::pi * mu * d, 1e-12 * 3 * std::numbers::pi * mu * d);
  for (double eps : {0.5, 0.9}) {
    const double wen_yu = 18 * mu / (d * d) * std::pow(eps, -2.65) * Vp;
    EXPECT_NEAR(wen_yu_beta(rho, mu, R, eps, 0.0), wen_yu, 1e-12 * wen_yu);
    const double ergun = 150 * (1 - eps) * mu / (eps * d * d) * Vp;
    EXPECT_NEAR(ergun_beta(rho, mu, R, eps, 0.0), ergun, 1e-12 * ergun);
  }
  for (const auto& [name, law] : drag_law_names) {
    const double beta = drag_coefficient_of(law)(rho, mu, R, 0.7, 0.0);
    EXPECT_TRUE(std::isfinite(beta) && beta > 0) << name;
  }
}

TEST(DragLaw, NamesAndSelection) {
  EXPECT_EQ(drag_coefficient_of(DragLaw::di_felice), &di_felice_beta);
  EXPECT_EQ(drag_coefficient_of(DragLaw::wen_yu), &wen_yu_beta);
  EXPECT_EQ(drag_coefficient_of(DragLaw::gidaspow), &gidaspow_beta);
  for (const auto& [name, law] : drag_law_names) EXPECT_EQ(drag_law_name(law), name);
}

// The coupling evaluates the law it was built with, at the particle's slip
// and porosity (one particle at rest in the uniform inlet stream).
TEST(DragLaw, CouplingUsesTheChosenLaw) {
  for (const auto& [name, law] : drag_law_names) {
    CouplingFixture f;
    f.params.drag = law;
    Coupling c(f.grid, f.params);
    EXPECT_EQ(c.drag_law_name(), name);
    GasSettings gs;
    gs.inlet_velocity = 3.0;
    GasSolver gas(f.grid, gs);
    gas.start_uniform();
    Particles p = particles_at({{0.05, 0.02}});
    p.enable_gas();
    c.update_porosity(p, false);
    c.prepare_drag(p, gas);
    const double eps = 1 - Vp / (9 * f.cell_volume());
    EXPECT_DOUBLE_EQ(p.gas_porosity[0], eps);
    EXPECT_DOUBLE_EQ(p.gas_beta[0], drag_coefficient_of(law)(rho, mu, R, eps, 3.0)) << name;
  }
}

// --- terminal slip of one particle ------------------------------------------

// Solves m g = beta(slip) slip for the slip by bisection, beta the law's
// formula written out above (Di Felice: eqs. 7-11 as the engine's, checked
// against them in DiFeliceMatchesTheEquations).
double terminal_slip(DragLaw law, double m, double g, double eps) {
  const auto beta = [&](double slip) {
    switch (law) {
      case DragLaw::di_felice: return di_felice_beta(rho, mu, R, eps, slip);
      case DragLaw::wen_yu: return wen_yu_written_out(eps, slip);
      case DragLaw::gidaspow: return eps < 0.8 ? ergun_written_out(eps, slip) : wen_yu_written_out(eps, slip);
    }
    return 0.0;
  };
  double lo = 0, hi = 100;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (beta(mid) * mid < m * g ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

class TerminalSlip : public ::testing::TestWithParam<DragLaw> {};

// A vertical pipe with periodic particle ends and an upward stream faster
// than the terminal velocity: the particle rises at U - slip. It starts 5 %
// off the expected slip, so after three relaxation times (v_t / 2g each,
// the quadratic-drag time scale) the error left is well under 1 %. The
// slip is measured against the gas velocity the particle sees, so the
// particle's own wake in the gas does not enter. A lone particle sees
// eps = 1 - V_p / (9 dV) > 0.99: gidaspow is Wen & Yu there (its Ergun
// branch is the packed bed below).
TEST_P(TerminalSlip, SingleParticleReachesTheLawsTerminalSlip) {
  const DragLaw law = GetParam();
  SceneParams s = gas_scene();
  s.pipe.orientation = Orientation::vertical;
  s.pipe.length = 0.4;
  s.pipe.diameter = 0.04;
  s.pipe.ends = Ends::periodic;
  s.gravity[0] = -9.81;
  s.gravity[1] = 0;
  s.gas.cell = 0.01;
  s.gas.velocity = 12.0;
  s.gas.drag = law;
  s.gas.porosity = PorosityKernel::paper_3x3;  // the lone particle's eps below is eq. 19's
  s.time.fluid_dt = 5e-4;
  s.time.dt = s.time.fluid_dt / std::ceil(s.time.fluid_dt / s.time.dt);
  const double m = particle_mass(s.particles);
  const double cell_volume = s.gas.cell * s.gas.cell * s.pipe.thickness;
  const double eps = 1 - Vp / (9 * cell_volume);
  const double slip = terminal_slip(law, m, 9.81, eps);
  set_particles(s, {{0.2, 0.02, s.gas.velocity - 1.05 * slip, 0, 0}});
  Simulation sim(s, s.particles.list);
  ASSERT_EQ(sim.coupling()->drag_law_name(), drag_law_name(law));
  // The particle's own drag disturbs the gas it then samples, a little
  // differently in each cell it crosses: the slip is averaged over the last
  // 0.4 s, about one relaxation time.
  const double t_end = 3 * slip / (2 * 9.81) + 0.4;
  ASSERT_TRUE(sim.advance_to(t_end - 0.4)) << sim.watch().reason;
  const Particles& p = sim.particles();
  double measured = 0;
  int samples = 0;
  while (sim.time() < t_end) {
    ASSERT_TRUE(sim.advance_to(sim.time() + 1e-3)) << sim.watch().reason;
    measured += p.gas_ux[0] - p.vx[0];
    ++samples;
  }
  measured /= samples;
  std::printf("%s: terminal slip %.5f m/s, expected %.5f m/s (eps %.5f, after %.2f s)\n",
              std::string(drag_law_name(law)).c_str(), measured, slip, p.gas_porosity[0], t_end);
  EXPECT_DOUBLE_EQ(p.gas_porosity[0], eps);
  EXPECT_NEAR(measured, slip, 0.01 * slip);
}

INSTANTIATE_TEST_SUITE_P(Laws, TerminalSlip,
                         ::testing::Values(DragLaw::di_felice, DragLaw::wen_yu, DragLaw::gidaspow),
                         [](const auto& info) { return std::string(drag_law_name(info.param)); });

// --- a fixed packed bed under gidaspow: Ergun's pressure drop ---------------

// One particle at the centre of every cell of a 50 x 10 grid, held still
// (no DEM: the coupling and the gas solver are stepped as the engine's
// fluid step does). In the core, away from the walls and ends, every cell
// sees nine full cells: eps = 1 - V_p / dV = 0.744, Ergun's side of 0.8.
// There the flow is uniform, so the gas balance is eps dP/dx = -F with
// F = beta_vol u: -dP/dx must be Ergun's with U_s = eps u, u the core's
// measured interstitial velocity.
TEST(DragLaw, PackedBedPressureDropIsErgunsUnderGidaspow) {
  GasGrid grid;
  grid.nx = 50;
  grid.ny = 10;
  grid.h = 4e-3;
  grid.thickness = d;
  CouplingParams cp;
  cp.gas_density = rho;
  cp.gas_viscosity = mu;
  cp.radius = R;
  cp.particle_volume = Vp;
  cp.drag = DragLaw::gidaspow;
  Coupling coupling(grid, cp);
  GasSettings gs;
  gs.density = rho;
  gs.viscosity = mu;
  gs.inlet_velocity = 1.0;
  gs.tolerance = 1e-10;
  gs.max_iterations = 2000;
  GasSolver gas(grid, gs);
  gas.start_uniform();
  std::vector<std::pair<double, double>> centres;
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) centres.push_back({(i + 0.5) * grid.h, (j + 0.5) * grid.h});
  Particles p = particles_at(centres);
  p.enable_gas();
  // Steady: the drag relaxes the gas in rho eps / K ~ 1 ms; 400 steps of
  // 1 ms, and the last step's change is checked below.
  double change = 0;
  for (int step = 0; step < 400; ++step) {
    const std::vector<double> before = gas.u;
    coupling.update_porosity(p, false);
    coupling.prepare_drag(p, gas);
    coupling.feed_gas(p, gas);
    const GasStepReport r = gas.step(1e-3);
    ASSERT_TRUE(r.converged && r.finite) << "step " << step;
    change = 0;
    for (std::size_t k = 0; k < gas.u.size(); ++k) change = std::max(change, std::abs(gas.u[k] - before[k]));
  }
  EXPECT_LT(change, 1e-9);
  // The core: rows 3..6, columns 10..39 (nine full cells each, and a few
  // cells from the rows and columns where the porosity changes).
  const double eps = 1 - Vp / grid.cell_volume();
  double u_sum = 0, gradient_sum = 0;
  int n = 0;
  for (int j = 3; j <= 6; ++j)
    for (int i = 10; i <= 39; ++i) {
      ASSERT_DOUBLE_EQ(coupling.porosity()[grid.cell(i, j)], eps);
      double ux, uy;
      gas.cell_velocity(i, j, ux, uy);
      u_sum += ux;
      gradient_sum += (gas.p[grid.cell(i + 1, j)] - gas.p[grid.cell(i - 1, j)]) / (2 * grid.h);
      ++n;
    }
  const double u = u_sum / n, dpdx = gradient_sum / n;
  const double Us = eps * u;
  const double ergun = 150 * mu * Us * (1 - eps) * (1 - eps) / (eps * eps * eps * d * d) +
                       1.75 * rho * Us * Us * (1 - eps) / (eps * eps * eps * d);
  std::printf("packed bed (eps %.4f, U_s %.4f m/s): -dP/dx %.3f Pa/m, Ergun %.3f Pa/m\n", eps, Us, -dpdx, ergun);
  // 0.5 %: the core is uniform, so only the flow's spread across the
  // rows (viscous shear ~ mu u / h^2, 0.02 % of Ergun here) and the
  // steady-state residual separate the two; Wen & Yu's beta at this eps
  // is about half of Ergun's, which this cannot pass.
  EXPECT_NEAR(-dpdx, ergun, 0.005 * ergun);
}

// --- the scene key ----------------------------------------------------------

constexpr const char* gas_scene_yaml =
    "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  count: 10\ngas:\n  velocity: 5\n";

TEST(DragLaw, SceneKeyChoosesTheLaw) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", std::string(gas_scene_yaml) + "  drag: wen_yu\n");
  const Result r = dir.run("check " + shell_quote(scene));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "drag law: wen_yu\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "porosity kernel: smooth\n")) << r.out;
  // and the run says which models it was built with
  const std::string run = dir.write(
      "run.yaml", std::string(gas_scene_yaml) + "  drag: gidaspow\n  start: 0\ntime:\n  duration: 0.001\n"
                                                "output:\n  every: 0.001\n");
  const Result sim = dir.run("sim " + shell_quote(run) + " --out out");
  ASSERT_EQ(sim.code, 0) << sim.err;
  const Json summary = JsonParser(read_text(dir / "out/summary.json")).parse();
  const Json* models = summary.get("models");
  ASSERT_NE(models, nullptr);
  ASSERT_NE(models->get("drag"), nullptr);
  EXPECT_EQ(models->get("drag")->string, "gidaspow");
  ASSERT_NE(models->get("porosity"), nullptr);
  EXPECT_EQ(models->get("porosity")->string, "smooth");
  EXPECT_TRUE(summary.get("stages")->has_string("drag"));
  EXPECT_TRUE(summary.get("stages")->has_string("porosity"));
}

TEST(DragLaw, UnknownLawIsRefusedNamingFileLineKeyAndChoices) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", std::string(gas_scene_yaml) + "  drag: stokes\n");
  const Result r = dir.run("check " + shell_quote(scene));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(names(r.err, scene, 8, "gas.drag")) << r.err;
  EXPECT_TRUE(contains(r.err, "di_felice|wen_yu|gidaspow")) << r.err;
}

}  // namespace
}  // namespace pneumap::test
