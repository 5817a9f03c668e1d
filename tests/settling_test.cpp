// The paper's settling stage (studies/settle-vertical.yaml): 2000 particles
// fall from a block and settle for 0.5 s in the closed vertical pipe with
// Table 1's contact law. The bed must come to rest, its overlaps stay
// small, and its height must be what its own packing fraction implies.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/initial.hpp"
#include "study/input/scene_file.hpp"
#include "test_scenes.hpp"

namespace pneumap::test {
namespace {

TEST(Settling, PaperBedComesToRestAtItsPackingHeight) {
  const SceneParams s = load_scene(PNEUMAP_SOURCE_DIR "/studies/settle-vertical.yaml");
  ASSERT_EQ(s.particles.count, 2000);
  ASSERT_EQ(s.pipe.orientation, Orientation::vertical);
  Simulation sim(s, place_particles(s));
  double peak = 0;
  while (sim.time() < s.time.duration - 0.5 * sim.dt()) {
    ASSERT_TRUE(sim.advance_to(std::min(s.time.duration, sim.time() + 0.005))) << sim.watch().reason;
    peak = std::max(peak, sim.kinetic_energy());
  }
  const double final_energy = sim.kinetic_energy();

  // Packing: the area fraction of the discs in the bulk of the bed, away
  // from its floor and its free surface, with each disc's area clipped to
  // the window exactly (counting centres would quantise it by whole rows).
  const auto ps = sim.snapshot();
  const double R = 0.5 * s.particles.diameter, D = s.pipe.diameter, disc = std::numbers::pi * R * R;
  const auto start = place_particles(s);
  double block_top = 0;
  for (const auto& p : start) block_top = std::max(block_top, p.x);
  auto area_below = [&](double centre, double line) {  // of one disc, below x = line
    const double u = std::clamp((line - centre) / R, -1.0, 1.0);
    return disc - R * R * (std::acos(u) - u * std::sqrt(1 - u * u));
  };
  const double lo = 0.02, hi = 0.34;
  double covered = 0;
  for (const auto& p : ps) covered += area_below(p.x, hi) - area_below(p.x, lo);
  const double packing = covered / ((hi - lo) * D);
  const double height_from_packing = ps.size() * disc / (packing * D);
  // The free surface: the mean top of the highest row (as many particles
  // as fit across the pipe).
  std::vector<double> x;
  for (const auto& p : ps) x.push_back(p.x);
  std::sort(x.rbegin(), x.rend());
  const int row = static_cast<int>(D / s.particles.diameter);
  double top = 0;
  for (int k = 0; k < row; ++k) top += x[k] / row;
  const double height = top + R;

  // The largest overlap is set by the last rows to land: they fall freely
  // from the top of the block onto the bed, v = sqrt(2 g h), and a single
  // impact of the damped linear spring on a bed far heavier than the
  // particle peaks at 0.636 v / omega_0 (zeta = 0.35, omega_0 = sqrt(k/m)),
  // the same at any dt. With Table 1's soft spring that is 1.4 % of d for
  // the 0.07 m fall of this scene's block at spacing 1.05; rows landing
  // together press harder (measured 1.4-1.8 % over seeds and dts). From a
  // block at 1.2 d (bench/settle-2000.yaml) the fall is 0.18 m and the
  // overlap reaches 1.6-2.1 %: physics of the soft spring, not of dt.
  const double z = s.contact.damping, m = particle_mass(s.particles);
  const double v_fall = std::sqrt(2 * 9.81 * (block_top - (height - R)));
  const double peak_factor = std::exp(-z / std::sqrt(1 - z * z) * std::atan(std::sqrt(1 - z * z) / z));
  const double impact_overlap = peak_factor * v_fall / std::sqrt(s.contact.stiffness / m) / s.particles.diameter;
  std::printf("settling: peak KE %.3e J, final %.3e J (ratio %.1e); max overlap %.4f d (single impact at %.2f m/s: "
              "%.4f d); packing %.4f; bed height %.4f m, from packing %.4f m\n",
              peak, final_energy, peak / final_energy, sim.watch().max_overlap_ratio, v_fall, impact_overlap, packing,
              height, height_from_packing);
  EXPECT_GT(peak / final_energy, 1e4);
  EXPECT_LT(sim.watch().max_overlap_ratio, 0.02);
  // Within one diameter: the floor layer and the rough top row, each +-R.
  EXPECT_NEAR(height, height_from_packing, s.particles.diameter);
}

}  // namespace
}  // namespace pneumap::test
