// The contact block's models and damping readings in scene files: what is
// accepted, what is refused (with the key and line), and what `pneumap
// check` says of a Hertz law.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/stability.hpp"
#include "scene_file_fixture.hpp"

namespace pneumap::test {
namespace {

constexpr const char* base = "pipe:\n  orientation: horizontal\nparticles:\n  count: 100\n";

TEST_F(SceneFile, HertzLawIsReadWithItsMaterial) {
  const SceneParams s = load(std::string(base) +
                             "contact:\n  model: hertz\n  youngs_modulus: 2.0e9\n  poisson_ratio: 0.35\n"
                             "  damping: 0.5\n  damping_is: restitution\n"
                             "wall:\n  youngs_modulus: 2.0e11\n  poisson_ratio: 0.29\n");
  EXPECT_EQ(s.contact.model, NormalModel::hertz);
  EXPECT_DOUBLE_EQ(s.contact.youngs_modulus, 2.0e9);
  EXPECT_DOUBLE_EQ(s.contact.poisson_ratio, 0.35);
  EXPECT_EQ(s.contact.damping_is, DampingIs::restitution);
  EXPECT_EQ(s.wall.model, NormalModel::hertz);  // inherited
  EXPECT_DOUBLE_EQ(s.wall.youngs_modulus, 2.0e11);
  EXPECT_DOUBLE_EQ(s.wall.damping, 0.5);
}

TEST_F(SceneFile, WallRoughnessIsReadInDegrees) {
  EXPECT_EQ(load(base).wall_roughness, 0.0);
  EXPECT_DOUBLE_EQ(load(std::string(base) + "wall:\n  roughness: 2.5\n").wall_roughness, 2.5);
}

TEST_F(SceneFile, EveryDampingReadingIsAccepted) {
  for (const char* reading : {"ratio", "coefficient", "restitution", "tsuji"}) {
    const SceneParams s = load(std::string(base) + "contact:\n  damping: 0.3\n  damping_is: " + reading + "\n");
    EXPECT_GT(s.time.dt, 0) << reading;
  }
}

TEST_F(SceneFile, ContactModelKeysAreRefusedWhereTheyWouldBeIgnored) {
  struct Case {
    std::string yaml, key;
    int line;
  };
  const Case cases[] = {
      {"contact:\n  model: hertz\n  stiffness: 1.0e4\n", "contact.stiffness", 7},
      {"contact:\n  model: hertz\n  tangential_stiffness: 1.0e4\n", "contact.tangential_stiffness", 7},
      {"contact:\n  youngs_modulus: 1.0e9\n", "contact.youngs_modulus", 6},
      {"wall:\n  poisson_ratio: 0.3\n", "wall.poisson_ratio", 6},
      {"contact:\n  model: hooke\n", "contact.model", 6},
      {"contact:\n  damping_is: fraction\n", "contact.damping_is", 6},
      {"contact:\n  damping: 0\n  damping_is: restitution\n", "contact.damping", 6},
      {"wall:\n  damping: 1.5\n  damping_is: restitution\n", "wall.damping", 6},
      {"contact:\n  model: hertz\n  poisson_ratio: 0.5\n", "contact.poisson_ratio", 7},
      {"contact:\n  model: hertz\n  youngs_modulus: -1\n", "contact.youngs_modulus", 7},
      {"contact:\n  model: hertz\n  reference_speed: 0\n", "contact.reference_speed", 7},
      {"contact:\n  reference_speed: 3\n", "contact.reference_speed", 6},
      {"wall:\n  roughness: -1\n", "wall.roughness", 6},
      {"wall:\n  roughness: 20\n", "wall.roughness", 6},
      {"contact:\n  roughness: 2\n", "contact.roughness", 6},  // the wall's alone
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    const InputError e = error_on(std::string(base) + c.yaml, c.key);
    EXPECT_EQ(e.line, c.line) << e.format();
  }
}

// The particle's own material enters a Hertz wall contact: contact's
// youngs_modulus is not ignored when only the wall is Hertz.
TEST_F(SceneFile, ParticleMaterialIsReadForAHertzWall) {
  const SceneParams s = load(std::string(base) + "contact:\n  youngs_modulus: 3.0e9\nwall:\n  model: hertz\n");
  EXPECT_EQ(s.contact.model, NormalModel::linear);
  EXPECT_EQ(s.wall.model, NormalModel::hertz);
  EXPECT_DOUBLE_EQ(s.contact.youngs_modulus, 3.0e9);
}

// auto: the gas velocity in a gas scene (faster than a fall along 1 m);
// a number is taken as given, and the wall inherits it.
TEST_F(SceneFile, ReferenceSpeedAutoAndGiven) {
  const SceneParams gas = load(std::string(base) + "contact:\n  model: hertz\ngas:\n  velocity: 12\n");
  EXPECT_DOUBLE_EQ(gas.contact.reference_speed, 12.0);
  const SceneParams dry = load(std::string(base) + "contact:\n  model: hertz\n");
  EXPECT_NEAR(dry.contact.reference_speed, std::sqrt(2 * 9.81 * 1.0), 1e-12);
  const SceneParams given = load(std::string(base) + "contact:\n  model: hertz\n  reference_speed: 3\n");
  EXPECT_DOUBLE_EQ(given.contact.reference_speed, 3.0);
  EXPECT_DOUBLE_EQ(given.wall.reference_speed, 3.0);
}

// pneumap check states the speed a Hertz collision time is for, and the
// time is Hertz's at that speed; dt: auto takes a 20th of it (the default
// time.steps_per_collision).
TEST_F(SceneFile, CheckStatesTheHertzCollisionTimeAtTheReferenceSpeed) {
  const std::string path =
      write("hertz.yaml", std::string(base) + "contact:\n  model: hertz\n  damping: 0\n  reference_speed: 5\n");
  const SceneParams s = load_scene(path);
  const std::string report = check_report(path, s);
  EXPECT_NE(report.find("at impact speed 5 m/s (contact.reference_speed) (hertz law;"), std::string::npos) << report;
  const double m = particle_mass(s.particles), R = 0.5 * s.particles.diameter;
  const double e_star = 1.0e9 / (2 * (1 - 0.09));
  const double tc = 2.87 * std::pow(0.25 * m * m / (0.5 * R * e_star * e_star * 5.0), 0.2);
  EXPECT_NEAR(stability_figures(s).pair.collision_time, tc, 2e-3 * tc);
  EXPECT_LE(s.time.dt, stability_figures(s).collision_time / 20 * (1 + 1e-12));
}

}  // namespace
}  // namespace pneumap::test
