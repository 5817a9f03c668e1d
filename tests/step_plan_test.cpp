// The step plan (engine/step_plan.hpp): stages() lists what ran, not what
// the scene could run: a gas scene stopped before gas.start ran no gas
// stage, one run past it ran both plans; and the plan's contact terms are
// the pair's and the wall's own.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

bool listed(const std::vector<std::string>& stages, const char* name) {
  return std::find(stages.begin(), stages.end(), name) != stages.end();
}

SceneParams gas_scene() {
  SceneParams s = bare_scene();
  s.pipe.ends = Ends::closed_until_gas;
  s.gas.enabled = true;
  s.gas.start = 0.01;
  s.gas.velocity = 1.0;
  s.time.fluid_dt = 100 * s.time.dt;
  s.gravity[1] = -9.81;
  const double R = radius(s);
  set_particles(s, {{0.05, R * 1.5, 0, 0, 0}, {0.1, R * 1.5, 0, 0, 0}});
  return s;
}

TEST(StepPlan, StagesAreThoseThatRan) {
  const SceneParams s = gas_scene();
  Simulation before(s, s.particles.list);
  before.advance_to(0.5 * s.gas.start);
  const auto settling = before.stages();
  for (const char* gas_stage : {"gas", "porosity", "drag", "periodic_ends"})
    EXPECT_FALSE(listed(settling, gas_stage)) << gas_stage << " listed before gas.start";
  EXPECT_TRUE(listed(settling, "end_walls"));
  EXPECT_TRUE(listed(settling, "gravity"));
  EXPECT_EQ(before.gas_watch().fluid_steps, 0);

  Simulation after(s, s.particles.list);
  after.advance_to(2 * s.gas.start);
  const auto both = after.stages();
  for (const char* stage : {"gas", "porosity", "drag", "periodic_ends", "end_walls"})
    EXPECT_TRUE(listed(both, stage)) << stage << " not listed after gas.start";
  EXPECT_GT(after.gas_watch().fluid_steps, 0);
  EXPECT_TRUE(after.plan().gas && after.plan().periodic);
}

// Friction on the pairs only: the wall kernel carries no tangential term
// (and keeps no history), the stage is named for the pairs.
TEST(StepPlan, PairAndWallTermsAreTheirOwn) {
  SceneParams s = bare_scene();
  s.contact.friction = 0.3;
  s.contact.rolling_friction = 1e-5;
  s.wall = s.contact;
  s.wall.friction = 0;
  s.wall.rolling_friction = 0;
  set_particles(s, {{0.05, 0.02, 0, 0, 0}});
  const Simulation sim(s, s.particles.list);
  EXPECT_TRUE(sim.plan().pair.tangential);
  EXPECT_FALSE(sim.plan().wall.tangential);
  EXPECT_TRUE(sim.plan().pair.rolling);
  EXPECT_FALSE(sim.plan().wall.rolling);
  EXPECT_TRUE(sim.plan().rolling);
  EXPECT_TRUE(sim.plan().has(Stage::friction));
  EXPECT_FALSE(sim.plan().has(Stage::cohesion));
  EXPECT_FALSE(sim.plan().has(Stage::gas));
}

}  // namespace
}  // namespace pneumap::test
