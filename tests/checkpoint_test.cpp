// Checkpoint and restart (output.checkpoint, sim --restart): a run stopped
// and restarted ends as the run that was never stopped, to the bit. The
// scenes are chaotic (bit_equal.hpp): one value restored a bit off, or one
// piece of state left out (a contact's spring, the neighbour list's build
// positions, the gas solver's kept factorisation, the classifier's
// frames), shows in the printed digits of the end state.

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <yaml-cpp/yaml.h>

#include "bit_equal.hpp"
#include "engine/initial.hpp"
#include "study/input/scene_file.hpp"
#include "study/run/checkpoint_file.hpp"
#include "study/run/sim_run.hpp"
#include "temp_folder.hpp"

namespace pneumap::test {
namespace {

namespace fs = std::filesystem;

// Runs to t_mid, saves, builds a new Simulation of the scene, restores it
// on `threads` threads and runs on to t_end.
RunEnd stopped_and_restarted(const SceneParams& s, double t_mid, double t_end, int threads) {
  StateArchive saved = StateArchive::writer();
  {
    Simulation first(s, s.particles.list);
    EXPECT_TRUE(first.advance_to(t_mid)) << first.watch().reason;
    first.checkpoint(saved);
  }
  Simulation second(s, s.particles.list);
  second.set_threads(threads);
  StateArchive in = StateArchive::reader(saved.bytes());
  second.checkpoint(in);
  in.expect_end();
  EXPECT_TRUE(second.advance_to(t_end)) << second.watch().reason;
  return end_of(second);
}

TEST(Checkpoint, DemBlockWithRoughWallsGoesOnToTheBit) {
  SceneParams s = dem_block();
  s.wall_roughness = 4.0;
  const RunEnd whole = run_to(s, 0.02, 1);
  ASSERT_GT(whole.watch.sliding_contact_steps, 1000);  // it slid and rearranged: the history matters
  ASSERT_GT(whole.rebuilds, 10);
  // 0.0103 s is between two rebuilds of the list, not at one.
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    expect_same_to_the_bit(whole, stopped_and_restarted(s, 0.0103, 0.02, threads));
  }
}

TEST(Checkpoint, CoupledBedWithLiftGoesOnToTheBit) {
  // Drag, porosity, the gas solve with its kept factorisation and warm
  // start, lift and the fluid torque, and the contacts all take part.
  SceneParams s = vertical_bed_scene(0.1, 3.0, 300, 1.05);
  s.pipe.ends = Ends::periodic;
  s.gas.lift.magnus = s.gas.lift.saffman_mei = s.gas.lift.fluid_torque = true;
  const RunEnd whole = run_to(s, 0.01, 1);
  ASSERT_FALSE(whole.u.empty());
  ASSERT_GT(whole.watch.sliding_contact_steps, 100);
  expect_same_to_the_bit(whole, stopped_and_restarted(s, 0.0047, 0.01, 1));
}

TEST(Checkpoint, ReadingItIntoAnotherSceneFailsNamingWhatDiffers) {
  SceneParams dry = dem_block();
  StateArchive saved = StateArchive::writer();
  Simulation(dry, dry.particles.list).checkpoint(saved);
  SceneParams wet = vertical_bed_scene(0.2, 3.0, 600, 1.05);  // as many particles, with gas
  Simulation other(wet, wet.particles.list);
  StateArchive in = StateArchive::reader(saved.bytes());
  try {
    other.checkpoint(in);
    FAIL() << "restored a dry scene's state into a scene with gas";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("gas"), std::string::npos) << e.what();
  }
  // Cut short: refused, not read past its end.
  StateArchive cut = StateArchive::reader(saved.bytes().substr(0, saved.bytes().size() / 2));
  Simulation same(dry, dry.particles.list);
  EXPECT_THROW(same.checkpoint(cut), CheckpointError);
}

// A horizontal pipe that settles, opens its ends and starts the gas at
// 0.02 s, with rough walls and both lifts: the stop at 0.0371 s falls after
// both switches, between two frames and two fluid steps.
const char* const coupled_scene = R"(
name: checkpoint-horizontal
pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed_until_gas}
particles: {count: 200, init: block, spacing: 1.2}
wall: {roughness: 2.0}
gas: {velocity: 10.0, start: 0.02, cell: 4.0e-3, lift: [magnus, saffman_mei]}
time: {duration: 0.06}
output: {every: 0.005}
)";

std::string file_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

TEST(Checkpoint, StoppedAndRestartedRunWritesWhatTheWholeRunWrites) {
  TempFolder tmp;
  const SceneParams s = scene_from_yaml(YAML::Load(coupled_scene), "checkpoint-horizontal.yaml", "");
  SimOptions o;
  o.quiet = true;
  o.classify_from = 0.02;
  o.scene_text = coupled_scene;
  o.out_dir = (tmp / "whole").string();
  const SimResult whole = run_scene(s, place_particles(s), o);
  ASSERT_FALSE(whole.unstable) << whole.reason;
  ASSERT_TRUE(whole.classification);

  o.out_dir = (tmp / "parts").string();
  o.stop_at = 0.0371;
  const SimResult first = run_scene(s, place_particles(s), o);
  ASSERT_TRUE(first.stopped);
  EXPECT_FALSE(first.classification) << "a stopped run is no result";
  EXPECT_NEAR(first.stopped_at, 0.0371, s.time.dt);
  ASSERT_TRUE(has_checkpoint(o.out_dir));

  o.stop_at = std::numeric_limits<double>::infinity();
  o.restart_dir = o.out_dir;
  o.threads = 2;
  const SimResult rest = run_scene(s, place_particles(s), o);
  ASSERT_FALSE(rest.unstable) << rest.reason;
  EXPECT_EQ(rest.restarted_from, first.stopped_at);
  EXPECT_FALSE(has_checkpoint(o.out_dir)) << "a finished run keeps no checkpoint";

  EXPECT_EQ(rest.steps, whole.steps);
  for (const char* name : {"frames.csv", "gas.csv"}) {
    SCOPED_TRACE(name);
    const std::string a = file_text(tmp / "whole" / name);
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == file_text(tmp / "parts" / name)) << "the files differ";
  }
  ASSERT_EQ(rest.snapshot.particles.size(), whole.snapshot.particles.size());
  for (std::size_t i = 0; i < whole.snapshot.particles.size(); ++i) {
    const SnapshotParticle &a = whole.snapshot.particles[i], &b = rest.snapshot.particles[i];
    ASSERT_TRUE(a.x == b.x && a.y == b.y && a.vx == b.vx && a.vy == b.vy) << "particle " << a.id;
  }
  ASSERT_EQ(rest.series.size(), whole.series.size());
  for (std::size_t i = 0; i < whole.series.size(); ++i)
    ASSERT_TRUE(rest.series[i].name == whole.series[i].name && rest.series[i].t == whole.series[i].t &&
                rest.series[i].value == whole.series[i].value)
        << whole.series[i].name << " at " << whole.series[i].t;
  ASSERT_TRUE(rest.classification);
  EXPECT_EQ(rest.classification->regime, whole.classification->regime);
  EXPECT_EQ(rest.classification->frames, whole.classification->frames);
  ASSERT_EQ(rest.classification->statistics.size(), whole.classification->statistics.size());
  for (std::size_t i = 0; i < whole.classification->statistics.size(); ++i) {
    const auto &a = whole.classification->statistics[i], &b = rest.classification->statistics[i];
    EXPECT_EQ(a.first, b.first);
    EXPECT_TRUE(a.second == b.second || (std::isnan(a.second) && std::isnan(b.second))) << a.first;
  }
  const std::string summary = file_text(tmp / "parts" / "summary.json");
  EXPECT_NE(summary.find("\"restarted_from\""), std::string::npos);
  EXPECT_NE(summary.find("\"status\": \"ok\""), std::string::npos) << summary.substr(0, 200);
}

TEST(Checkpoint, IsRefusedForAnotherSceneOrWhenDamaged) {
  TempFolder tmp;
  const SceneParams s = scene_from_yaml(YAML::Load(coupled_scene), "checkpoint-horizontal.yaml", "");
  SimOptions o;
  o.quiet = true;
  o.scene_text = coupled_scene;
  o.out_dir = (tmp / "run").string();
  o.stop_at = 0.004;
  ASSERT_TRUE(run_scene(s, place_particles(s), o).stopped);
  const CheckpointInfo info = read_checkpoint_info(o.out_dir);
  EXPECT_EQ(checkpoint_mismatch(info, coupled_scene), "");
  EXPECT_NE(checkpoint_mismatch(info, std::string(coupled_scene) + "# another\n"), "");
  EXPECT_THROW(read_checkpoint(o.out_dir, "name: another"), CheckpointError);
  // Another classification window: the classifier's frames so far are of the old one.
  SimOptions other = o;
  other.stop_at = std::numeric_limits<double>::infinity();
  other.restart_dir = o.out_dir;
  other.classify_from = 0.02;
  EXPECT_THROW(run_scene(s, place_particles(s), other), CheckpointError);
  // One byte of the state flipped: the hash says so.
  const std::string path = checkpoint_path(o.out_dir);
  std::string bytes = file_text(path);
  bytes[bytes.size() - 100] ^= 0x10;
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    read_checkpoint(o.out_dir, coupled_scene);
    FAIL() << "a damaged checkpoint was read";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pneumap::test
