// A fluid step whose momentum residual cannot go below the tolerance,
// because the pressures it needs are so high that the round-off of the
// pressure forces arm (p_P - p_nb) is above it, is taken as converged at
// that floor and flagged (GasStepReport::at_roundoff), not run to
// max_iterations and stopped as unconverged. A step that can reach the
// tolerance never is.

#include <gtest/gtest.h>

#include <cstdio>

#include "engine/gas/gas_solver.hpp"
#include "gas_grids.hpp"

namespace pneumap::test {
namespace {

// The paper's pipe, 1 m of 4 mm cells, at porosity 0.4 through a packed
// bed at rest whose drag coefficient K (N s/m^4) holds the gas back: the
// pressure drop is about K U / eps over the metre.
GasStepReport step_through_bed(double K, double tolerance, double& roundoff, double& scale, double& drop) {
  const GasGrid g = paper_pipe_grid(250);
  GasSettings s;  // air
  s.inlet_velocity = 10.0;
  s.tolerance = tolerance;
  GasSolver gas(g, s);
  gas.start_uniform();
  for (int c = 0; c < g.nx * g.ny; ++c) {
    gas.porosity[c] = 0.4;
    gas.drag_coefficient[c] = K;
    gas.drag_x[c] = K * s.inlet_velocity;  // the particles at rest, the gas at its start
    gas.drag_y[c] = 0.0;
  }
  const GasStepReport r = gas.step(1e-4);
  roundoff = gas.pressure_roundoff();
  scale = 1.205 * 0.4 * s.inlet_velocity * s.inlet_velocity * g.ny * g.h;  // rho eps U^2 over the inlet
  drop = gas.pressure_drop();
  return r;
}

TEST(GasRoundoff, StepStuckAtThePressureRoundoffIsTakenAsConvergedThere) {
  double roundoff = 0, scale = 0, drop = 0;
  // K = 4e8: a drop of about 1e10 Pa. The momentum residual stops at
  // 6.1e-7 of the inlet's momentum flux from the fifth iteration on
  // (traced to the 200th); the floor's bound is 8.7e-6. A tolerance of
  // 1e-12 cannot be reached: without the floor the step would run to
  // max_iterations and be stopped as unconverged.
  const GasStepReport r = step_through_bed(4e8, 1e-12, roundoff, scale, drop);
  std::printf("drop %.3g Pa, momentum residual %.3g (round-off floor %.3g) after %d iterations\n", drop,
              r.momentum_residual, roundoff / scale, r.iterations);
  ASSERT_GT(drop, 1e9);
  EXPECT_TRUE(r.converged && r.finite);
  EXPECT_TRUE(r.at_roundoff);
  EXPECT_GT(r.momentum_residual, 1e-12);  // it could not reach the tolerance...
  EXPECT_LE(r.momentum_residual * scale, roundoff);  // ...and stopped at the floor
  EXPECT_GE(r.iterations, 20);
  EXPECT_LT(r.iterations, 500);
}

TEST(GasRoundoff, StepThatReachesTheToleranceIsNotFlagged) {
  double roundoff = 0, scale = 0, drop = 0;
  // The same bed at K = 2e4 (Table 1's packed bed) and the default
  // tolerance: a drop of about 5e5 Pa, whose floor (measured 4e-10 of the
  // flux) lies more than two orders below the tolerance.
  const GasStepReport r = step_through_bed(2e4, 1e-6, roundoff, scale, drop);
  EXPECT_TRUE(r.converged && r.finite);
  EXPECT_FALSE(r.at_roundoff);
  EXPECT_LT(r.momentum_residual, 1e-6);
  EXPECT_LT(roundoff / scale, 1e-8);
}

}  // namespace
}  // namespace pneumap::test
