// The estimate a sweep orders its cases by (study/run/case_cost.hpp): it
// grows with the DEM's particle-steps and with the gas's cell-steps, each
// as its formula says, so that of two cases the one that takes longer
// ranks first.

#include <gtest/gtest.h>

#include "study/run/case_cost.hpp"

namespace pneumap {
namespace {

SceneParams dem_scene() {
  SceneParams s;
  s.particles.count = 1000;
  s.time.duration = 2.0;
  s.time.dt = 2.5e-6;
  s.gas.enabled = false;
  return s;
}

TEST(CaseCost, TheDemPartIsParticleStepsAtTheirCost) {
  SceneParams s = dem_scene();
  EXPECT_DOUBLE_EQ(estimated_case_seconds(s), kSecondsPerParticleStep * 1000 * 2.0 / 2.5e-6);
  SceneParams twice = s;
  twice.particles.count = 2000;
  EXPECT_DOUBLE_EQ(estimated_case_seconds(twice), 2 * estimated_case_seconds(s));
  SceneParams finer = s;
  finer.time.dt = 1.25e-6;
  EXPECT_DOUBLE_EQ(estimated_case_seconds(finer), 2 * estimated_case_seconds(s));
}

TEST(CaseCost, TheGasPartGrowsWithTheInletVelocityAndTheGasTime) {
  SceneParams s = dem_scene();
  s.gas.enabled = true;
  s.gas.velocity = 10;
  s.gas.start = 0.5;
  s.gas.cell = 4e-3;
  s.pipe.length = 1.0;
  s.pipe.diameter = 0.04;
  s.time.fluid_cfl = 0.25;
  const double dem = estimated_case_seconds(dem_scene());
  // 250 x 10 cells, 1.5 s of gas at CFL 0.25 of 10 m/s in 4 mm cells: 15000 fluid steps.
  EXPECT_NEAR(estimated_case_seconds(s) - dem, kSecondsPerCellStep * 2500 * 15000, 1e-9);
  SceneParams fast = s;
  fast.gas.velocity = 30;
  EXPECT_NEAR(estimated_case_seconds(fast) - dem, 3 * (estimated_case_seconds(s) - dem), 1e-9);
  SceneParams late = s;
  late.gas.start = 1.25;  // half the gas time
  EXPECT_NEAR(estimated_case_seconds(late) - dem, 0.5 * (estimated_case_seconds(s) - dem), 1e-9);
}

}  // namespace
}  // namespace pneumap
