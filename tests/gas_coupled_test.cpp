// The coupled engine against analytic results: a fluidised bed's pressure
// drop carries its weight. (One particle's terminal slip under each drag
// law: tests/drag_law_test.cpp.)

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/initial.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

// 1000 particles in the closed vertical pipe, gas at 3 m/s from the start
// (about 3.5 times the minimum fluidisation velocity of Wen & Yu for these
// particles: the bed bubbles and slugs in the narrow pipe). Momentum
// balance of the whole column over a window of length T:
//   <P_in - P_out> A T = W T + G T + dP_particles - J_walls
//                        + dM_gas + integral of (outflow - inflow of momentum),
// G the gas column's weight, dP_particles the change of the particles'
// momentum over the window, J_walls the walls' impulse on them (the closed
// bottom and the side walls carry what the gas does not), and the last two
// the gas's own inertia: the incompressible column above a moving bed is
// accelerated back and forth, which swings the pressure by hundreds of Pa.
// Over this window the bed is still settling from the lift at start
// (the particle-momentum term is about -460 Pa); later, between 1.0 and
// 2.5 s, it is pinned against the closed top by the gas (the walls push
// down by about 720 Pa) and the drop is 1877 Pa against a balance of
// 1879 Pa: in this narrow, closed pipe the bed does not hover freely, so
// the weight alone is not the answer, the whole balance is. With the
// pressure-gradient force G = rho g (A L - N V_p); for a freely fluidised
// bed over a long window the last two terms vanish and the drop is the
// bed's weight over A plus the gas column. Without the force (the paper as
// written) the gas balance eps dP/dx = -F - rho eps g gives
// dP/dx = -F/eps - rho g: the drop is sum f_i / eps_i over A plus rho g L,
// more than the weight, since f_i averages to m g and eps < 1.
struct BedFigures {
  double drop = 0;            // Pa, <P_in - P_out>
  double weight = 0;          // Pa, W / A
  double gas_column = 0;      // Pa, G / A
  double momentum = 0;        // Pa, (dP_particles - J_walls) / (A T)
  double walls = 0;           // Pa, J_walls / (A T), the part the walls carry
  double gas_inertia = 0;     // Pa, (dM_gas + net momentum outflow) / (A T)
  double drag_over_eps = 0;   // Pa, <sum f_i / eps_i> / A
  double drag = 0;            // Pa, <sum f_i> / A
  double weight_over_eps = 0; // Pa, <sum m g / eps_i> / A
  // As summary.json gives them, over the same window: the window mean
  // drop, the steady drop (less the solids' momentum change), the walls'
  // stress and the drop's weight of the drag (GasWatch).
  double window_drop = 0, steady_drop = 0, window_walls = 0, drag_weight = 0;
  double particle_momentum = 0;  // Pa, dP_particles / (A T)
  double drag_imbalance = 0;     // GasWatch::window_drag_imbalance
  double inlet_share = 0;        // <drag in the first cell column> / <sum f_i>
  double outlet_share = 0;       // <drag in the last cell column> / <sum f_i>
};

BedFigures fluidised_bed(bool pressure_gradient_force, double length = 1.0, double t0 = 0.2, double t1 = 0.5) {
  SceneParams s = vertical_bed_scene(length, 3.0, 1000, 1.05);
  s.gas.pressure_gradient_force = pressure_gradient_force;
  Simulation sim(s, s.particles.list);
  sim.set_pressure_window(t0);
  const double d = s.particles.diameter, Vp = std::numbers::pi * d * d * d / 6;
  const double A = s.pipe.diameter * s.pipe.thickness, m = particle_mass(s.particles), g = 9.81;
  BedFigures f;
  f.weight = 1000 * m * g / A;
  f.gas_column = s.gas.density * g * (pressure_gradient_force ? s.pipe.length - 1000 * Vp / A : s.pipe.length);
  if (!sim.advance_to(t0)) {  // let the bed fluidise
    ADD_FAILURE() << sim.watch().reason;
    return f;
  }
  double p0x, p0y;
  sim.momentum(p0x, p0y);
  const double j0 = sim.watch().wall_impulse[0];
  const GasGrid& grid = sim.gas()->grid();
  // The gas's x-momentum, sum rho eps_f u_f over the u faces' volumes (half
  // volumes at the inlet and outlet faces), and its flux out minus in.
  auto gas_momentum = [&] {
    const GasSolver& g = *sim.gas();
    double m_gas = 0;
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i <= grid.nx; ++i) {
        const double eps = 0.5 * (g.porosity[grid.cell(std::max(i - 1, 0), j)] +
                                  g.porosity[grid.cell(std::min(i, grid.nx - 1), j)]);
        const double share = (i == 0 || i == grid.nx) ? 0.5 : 1.0;
        m_gas += s.gas.density * eps * g.u[grid.u_face(i, j)] * share * grid.cell_volume();
      }
    return m_gas;
  };
  auto momentum_outflow = [&] {
    const GasSolver& g = *sim.gas();
    double net = 0;
    for (int j = 0; j < grid.ny; ++j) {
      const double u_out = g.u[grid.u_face(grid.nx, j)], u_in = g.u[grid.u_face(0, j)];
      net += s.gas.density * (g.porosity[grid.cell(grid.nx - 1, j)] * u_out * u_out -
                              g.porosity[grid.cell(0, j)] * u_in * u_in) * grid.h * grid.thickness;
    }
    return net;
  };
  const double m_gas0 = gas_momentum();
  double outflow = 0;
  int samples = 0;
  while (sim.time() < t1 - 0.5 * sim.dt()) {
    if (!sim.advance_to(sim.time() + s.time.fluid_dt)) {
      ADD_FAILURE() << sim.watch().reason;
      return f;
    }
    // The inlet pressure: the first column's mean, extrapolated over the
    // half cell between it and the inlet with the gradient to the second.
    double first = 0, second = 0;
    for (int j = 0; j < grid.ny; ++j) {
      first += sim.gas()->p[grid.cell(0, j)] / grid.ny;
      second += sim.gas()->p[grid.cell(1, j)] / grid.ny;
    }
    f.drop += first + 0.5 * (first - second);
    outflow += momentum_outflow() * s.time.fluid_dt;
    const Particles& p = sim.particles();
    double drag_over_eps = 0, drag = 0, weight = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      drag_over_eps += p.gas_beta[k] * (p.gas_ux[k] - p.vx[k]) / p.gas_porosity[k];
      drag += p.gas_beta[k] * (p.gas_ux[k] - p.vx[k]);
      weight += m * g / p.gas_porosity[k];
    }
    f.drag_over_eps += drag_over_eps / A;
    f.drag += drag / A;
    double inlet = 0, outlet = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const int column = sim.coupling()->cell_of(p.x[k], p.y[k]) % grid.nx;
      const double fk = p.gas_beta[k] * (p.gas_ux[k] - p.vx[k]);
      if (column == 0) inlet += fk;
      if (column == grid.nx - 1) outlet += fk;
    }
    f.inlet_share += inlet / A;
    f.outlet_share += outlet / A;
    f.weight_over_eps += weight / A;
    ++samples;
  }
  double p1x, p1y;
  sim.momentum(p1x, p1y);
  const double walls = sim.watch().wall_impulse[0] - j0;
  f.momentum = ((p1x - p0x) - walls) / (A * (t1 - t0));
  f.particle_momentum = (p1x - p0x) / (A * (t1 - t0));
  const GasWatch& w = sim.gas_watch();
  f.window_drop = w.window_pressure_drop_mean();
  f.steady_drop = sim.steady_pressure_drop_window();
  f.window_walls = w.window_wall_force() / A;
  f.drag_weight = w.window_drag_weight(pressure_gradient_force);
  f.drag_imbalance = w.window_drag_imbalance();
  f.walls = walls / (A * (t1 - t0));
  f.gas_inertia = (gas_momentum() - m_gas0 + outflow) / (A * (t1 - t0));
  f.drop /= samples;
  f.drag_over_eps /= samples;
  f.drag /= samples;
  f.inlet_share /= samples * f.drag;
  f.outlet_share /= samples * f.drag;
  f.weight_over_eps /= samples;
  return f;
}

// 3 %: the balance is exact but for the gas's own inertia and the viscous
// wall shear (12 mu U / D^2 L ~ 0.4 Pa here, 0.04 % of the drop).
//
// These two found a real error: with the gas fed the particles' drag
// averaged over the past sub-steps, the solver's implicit term
// K (u_new - u_sampled) was felt by the gas only, a systematic 20 Pa of
// 600 in this slugging bed, and both balances missed by 3-5 %. The
// coupling now feeds the drag of the moment and lets the particles feel
// the same beta against the new gas field (engine/coupling/coupling.cpp).
TEST(GasCoupled, FluidisedBedPressureDropCarriesItsWeight) {
  const BedFigures on = fluidised_bed(true);
  const double expected = on.weight + on.gas_column + on.momentum + on.gas_inertia;
  std::printf("fluidised bed, pressure-gradient force on: drop %.1f Pa; W/A %.1f + gas %.1f + particle momentum "
              "and walls %.1f (walls carry %.1f) + gas inertia %.1f = %.1f Pa\n",
              on.drop, on.weight, on.gas_column, on.momentum, on.walls, on.gas_inertia, expected);
  EXPECT_NEAR(on.drop, expected, 0.03 * expected);
}

// The statement itself, for a bed with room to move (a 3 m pipe,
// 1-2 s): the time-averaged drop is the bed's weight over A plus the gas
// column, less what the walls carry and the particles' momentum change
// over the window. Those two are not small over one second of a slugging
// bed, and they vary from one realisation to the next: together -4, -54,
// -86 and +134 Pa of 1165 (the walls -69, -39, -29 and -119 of them) in
// four runs whose gas solves differ only within their tolerance (SIMPLE;
// PISO, with and without the kept factorisation and the start choice),
// each with the drop matching the balance with them to 0.5 %. So the
// window is not assumed stationary: the balance with every term is exact
// but for the viscous wall shear (12 mu U / D^2 L ~ 0.4 Pa, 0.04 %), 1 %.
TEST(GasCoupled, FreelyFluidisedBedDropIsItsWeightOverTheCrossSection) {
  const BedFigures bed = fluidised_bed(true, 3.0, 1.0, 2.0);
  const double weight = bed.weight + bed.gas_column;
  const double expected = weight + bed.momentum + bed.gas_inertia;
  std::printf("freely fluidised bed (3 m pipe, 1-2 s): drop %.1f Pa; W/A + gas column %.1f Pa; walls carry %.1f, "
              "particle momentum and walls %.1f, gas inertia %.1f: balance %.1f Pa\n",
              bed.drop, weight, bed.walls, bed.momentum, bed.gas_inertia, expected);
  EXPECT_NEAR(bed.drop, expected, 0.01 * weight);
}

// The balance as summary.json gives it (gas.pressure_drop_window_mean and
// gas.wall_stress_window): a bed that the gas cannot lift (0.05 m/s, a
// twentieth of its minimum fluidisation velocity) rests on the closed
// bottom, and over a window after it has settled the walls carry what the
// gas does not: drop + wall stress = W/A + the gas column. 1 %: the bed is
// at rest (no momentum term), and the drop read between the end cells'
// centres misses half a cell of the bed's own drop (its drag, ~2 % of the
// weight here, over 4 mm of a 4 cm bed: 0.1 % of W/A).
TEST(GasCoupled, RestingBedsWallsCarryWhatTheGasDoesNot) {
  SceneParams s = vertical_bed_scene(0.5, 0.05, 200, 1.05);
  s.gas.pressure_gradient_force = true;
  Simulation sim(s, s.particles.list);
  sim.set_pressure_window(0.1);
  ASSERT_TRUE(sim.advance_to(0.4)) << sim.watch().reason;
  const double d = s.particles.diameter, Vp = std::numbers::pi * d * d * d / 6;
  const double A = s.pipe.diameter * s.pipe.thickness, g = 9.81;
  const double weight = 200 * particle_mass(s.particles) * g / A;
  const double gas_column = s.gas.density * g * (s.pipe.length - 200 * Vp / A);
  const GasWatch& w = sim.gas_watch();
  const double walls = w.window_wall_force() / A, drop = w.window_pressure_drop_mean();
  std::printf("resting bed: drop %.2f Pa + walls %.2f Pa = %.2f Pa; W/A %.2f + gas column %.2f = %.2f Pa\n", drop,
              walls, drop + walls, weight, gas_column, weight + gas_column);
  EXPECT_NEAR(w.window_wall_time, 0.3, 2 * sim.dt());
  EXPECT_GT(walls, 0.9 * weight);  // the gas at 0.05 m/s carries a few per cent
  EXPECT_NEAR(drop + walls, weight + gas_column, 0.01 * weight);
  // The pipe's middle half (0.125-0.375 m) lies above the bed (4 cm):
  // its gradient is the gas column's rho g alone, 11.8 Pa/m (the viscous
  // wall shear, 12 mu U / D^2 = 0.007 Pa/m, and the solid-free column's
  // inertia at rest are below 0.1 %; 0.5 % asserted), where the whole
  // pipe's mean gradient is about 460 Pa/m.
  const double rho_g = s.gas.density * g;
  std::printf("resting bed: middle half's gradient %.4f Pa/m against rho g %.4f Pa/m\n",
              sim.interior_pressure_gradient_window(), rho_g);
  EXPECT_NEAR(sim.interior_pressure_gradient_window(), rho_g, 0.005 * rho_g);
}

TEST(GasCoupled, FluidisedBedWithoutPressureForceCarriesDragOverPorosity) {
  const BedFigures off = fluidised_bed(false);
  std::printf("fluidised bed, pressure-gradient force off: drop %.1f Pa; sum(f/eps)/A + rho g L = %.1f Pa; "
              "sum(m g/eps)/A + rho g L = %.1f Pa; W/A + rho g L + momentum = %.1f Pa\n",
              off.drop, off.drag_over_eps + off.gas_column, off.weight_over_eps + off.gas_column,
              off.weight + off.gas_column + off.momentum);
  EXPECT_NEAR(off.drop, off.drag_over_eps + off.gas_column, 0.03 * (off.drag_over_eps + off.gas_column));
  // and more than the weight: the paper's coupling reads porosity into the pressure
  EXPECT_GT(off.drop, 1.2 * (off.weight + off.gas_column + off.momentum));
}

// gas.pressure_drop_window_steady: the window's mean drop less what sped
// the solids up over it. Over 0.2-0.5 s this bed is still settling from
// the lift at start (its momentum term is hundreds of Pa), so the plain
// mean misses the balance the steady drop keeps: with the pressure-
// gradient force the drop weighs a change of the drag by 1, and
// steady + walls = W/A + the gas column + the gas's inertia (the balance
// of FluidisedBedPressureDropCarriesItsWeight less the particles'
// momentum). 3 %, as there: the gas's inertia is sampled at fluid steps,
// and summary.json's drop, read between the end cells' centres, misses
// half a cell of the bed's own drop at the closed bottom (~2 % of W/A).
TEST(GasCoupled, SteadyDropLeavesOutWhatAcceleratedTheSolids) {
  const BedFigures on = fluidised_bed(true);
  const double expected = on.weight + on.gas_column + on.gas_inertia;
  std::printf("settling bed, 0.2-0.5 s: window drop %.1f Pa, particle momentum %.1f Pa; steady drop %.1f + walls "
              "%.1f = %.1f Pa; W/A + gas column + gas inertia %.1f Pa\n",
              on.window_drop, on.particle_momentum, on.steady_drop, on.window_walls,
              on.steady_drop + on.window_walls, expected);
  EXPECT_DOUBLE_EQ(on.drag_weight, 1.0);
  EXPECT_GT(std::abs(on.particle_momentum), 0.2 * on.weight);  // a window where the term matters
  EXPECT_NEAR(on.steady_drop + on.window_walls, expected, 0.03 * expected);
  EXPECT_GT(std::abs(on.window_drop + on.window_walls - expected), 0.1 * expected);
}

// Without the force (eq. 17) the gas carries eps grad P, so a change of
// the drag on the solids moves the drop by the drag-weighted mean of
// 1 / eps (GasWatch::window_drag_weight), summed every DEM step; the
// test's own sum of the same, sampled at fluid steps only, agrees to
// 0.5 % (beta and the gas are held over a fluid step, only v moves), and
// both lie between 1 and the bed's 1/eps at its packing (2.4).
TEST(GasCoupled, DropWeighsTheDragByOneOverPorosityWithoutThePressureForce) {
  const BedFigures off = fluidised_bed(false);
  const double sampled = off.drag_over_eps / off.drag;
  std::printf("fluidised bed, pressure-gradient force off: drag weight %.4f (sampled at fluid steps %.4f)\n",
              off.drag_weight, sampled);
  EXPECT_NEAR(off.drag_weight, sampled, 0.005 * sampled);
  EXPECT_GT(off.drag_weight, 1.2);
  EXPECT_LT(off.drag_weight, 2.5);
}

// gas.drag_imbalance_window: the share of the particles' drag the gas did
// not give. Each cell's drag goes half to the u face on either side; the
// inlet face's velocity is fixed, so the first column's western half is
// given to the particles and taken from no gas, and the outlet face, whose
// control volume reaches into a ghost cell mirroring the last, takes the
// last column's half twice. So the imbalance is half the inlet column's
// share of the drag less half the outlet's. The bed sits on the closed
// bottom, in the inlet column. 0.5 % of the drag: what else a fluid step
// leaves out (the particles' change of velocity over its sub-steps, the
// gas's sampling of its own change), 0.1 % here.
TEST(GasCoupled, DragExchangeBalancesButForTheEndHalfCells) {
  const BedFigures on = fluidised_bed(true);
  std::printf("fluidised bed: drag imbalance %.4f; inlet column %.4f, outlet column %.4f of the drag\n",
              on.drag_imbalance, on.inlet_share, on.outlet_share);
  EXPECT_GT(on.inlet_share, 0.01);  // a bed whose inlet half cell shows
  EXPECT_NEAR(on.drag_imbalance, 0.5 * (on.inlet_share - on.outlet_share), 0.005);
}

}  // namespace
}  // namespace pneumap::test
