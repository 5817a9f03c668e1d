// Scene files: defaults, `auto` resolution, and that every kind of bad input
// is refused with the file, the line and the dotted key (docs/scene.md).

#include "study/input/scene_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <fmt/format.h>

#include "engine/stability.hpp"
#include "scene_file_fixture.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;
using test::SceneFile;

const std::string data_dir = PNEUMAP_TEST_DATA;

constexpr const char* minimal = "pipe:\n  orientation: horizontal\nparticles:\n  count: 100\n";

TEST_F(SceneFile, MinimalSceneTakesTable1Defaults) {
  const SceneParams s = load(minimal);
  EXPECT_EQ(s.name, "");
  EXPECT_EQ(s.pipe.orientation, Orientation::horizontal);
  EXPECT_DOUBLE_EQ(s.pipe.length, 1.0);
  EXPECT_DOUBLE_EQ(s.pipe.diameter, 0.04);
  EXPECT_DOUBLE_EQ(s.pipe.thickness, 2.8e-3);  // auto: the particle diameter
  EXPECT_EQ(s.pipe.ends, Ends::closed);        // closed_until_gas without gas
  EXPECT_DOUBLE_EQ(s.gravity[0], 0.0);
  EXPECT_DOUBLE_EQ(s.gravity[1], -9.81);

  EXPECT_EQ(s.particles.count, 100);
  EXPECT_DOUBLE_EQ(s.particles.diameter, 2.8e-3);
  EXPECT_DOUBLE_EQ(s.particles.density, 1123);
  EXPECT_EQ(s.particles.init, InitKind::block);
  EXPECT_DOUBLE_EQ(s.particles.spacing, 1.2);
  EXPECT_EQ(s.particles.seed, 1u);
  EXPECT_TRUE(s.particles.list.empty());

  for (const ContactLaw* law : {&s.contact, &s.wall}) {
    EXPECT_DOUBLE_EQ(law->stiffness, 5.0e3);
    EXPECT_DOUBLE_EQ(law->tangential_stiffness, 5.0e3);
    EXPECT_DOUBLE_EQ(law->damping, 0.35);
    EXPECT_EQ(law->damping_is, DampingIs::ratio);
    EXPECT_DOUBLE_EQ(law->friction, 0.3);
    EXPECT_DOUBLE_EQ(law->cohesion, 0.0);
    EXPECT_DOUBLE_EQ(law->rolling_friction, 0.0);
  }

  EXPECT_FALSE(s.gas.enabled);
  EXPECT_DOUBLE_EQ(s.time.duration, 2.0);
  EXPECT_TRUE(s.time.fluid_dt_auto);
  EXPECT_DOUBLE_EQ(s.time.fluid_cfl, 0.5);
  EXPECT_DOUBLE_EQ(s.time.steps_per_collision, 20);
  EXPECT_EQ(s.time.integrator, Integrator::verlet);
  EXPECT_TRUE(s.time.contact_onset);
  EXPECT_TRUE(s.time.dt_was_auto);
  // auto: the recommended dt, shortened to the nearest whole fraction of
  // output.every so that frames land on their times.
  const double recommended = stability_figures(s).recommended_dt;
  EXPECT_LE(s.time.dt, recommended);
  EXPECT_GT(s.time.dt, recommended * (1 - recommended / s.output.every));
  const double per_frame = s.output.every / s.time.dt;
  EXPECT_NEAR(per_frame, std::round(per_frame), 1e-6);

  EXPECT_DOUBLE_EQ(s.output.every, 0.01);
  EXPECT_TRUE(s.output.frames);
  EXPECT_TRUE(s.output.gas);
  EXPECT_FALSE(s.output.vtk);
}

TEST_F(SceneFile, GasBlockGivesGasDefaultsAndKeepsClosedUntilGas) {
  const SceneParams s = load(std::string(minimal) + "gas:\n  velocity: 12\n");
  EXPECT_TRUE(s.gas.enabled);
  EXPECT_DOUBLE_EQ(s.gas.velocity, 12);
  EXPECT_DOUBLE_EQ(s.gas.density, 1.205);
  EXPECT_DOUBLE_EQ(s.gas.viscosity, 1.8e-5);
  EXPECT_DOUBLE_EQ(s.gas.start, 0.5);
  EXPECT_DOUBLE_EQ(s.gas.cell, 4.0e-3);
  EXPECT_EQ(s.gas.drag, DragLaw::di_felice);
  EXPECT_EQ(s.gas.porosity, PorosityKernel::smooth);
  EXPECT_FALSE(s.gas.pressure_gradient_force);
  EXPECT_EQ(s.gas.outer_correctors, 1);  // one PISO pass a step
  EXPECT_EQ(s.gas.porosity_time, PorosityTime::end);
  EXPECT_EQ(load(std::string(minimal) + "gas:\n  porosity_time: start\n").gas.porosity_time, PorosityTime::start);
  EXPECT_EQ(s.gas.drag_reaction, DragReaction::conserved);
  EXPECT_EQ(load(std::string(minimal) + "gas:\n  drag_reaction: start\n").gas.drag_reaction, DragReaction::start);
  EXPECT_EQ(load(std::string(minimal) + "gas:\n  outer_correctors: auto\n").gas.outer_correctors, 0);
  EXPECT_EQ(load(std::string(minimal) + "gas:\n  outer_correctors: 2\n").gas.outer_correctors, 2);
  EXPECT_EQ(s.pipe.ends, Ends::closed_until_gas);
  EXPECT_TRUE(s.time.fluid_dt_auto);
  // dt: auto fits a whole number of times into a fixed fluid_dt, and is no larger than recommended.
  const SceneParams fixed = load(std::string(minimal) + "gas:\n  velocity: 12\ntime:\n  fluid_dt: 1.0e-4\n");
  EXPECT_FALSE(fixed.time.fluid_dt_auto);
  const double substeps = fixed.time.fluid_dt / fixed.time.dt;
  EXPECT_NEAR(substeps, std::round(substeps), 1e-9 * substeps);
  EXPECT_LE(fixed.time.dt, stability_figures(fixed).recommended_dt * (1 + 1e-12));
}

TEST_F(SceneFile, LoadingResolvesToCount) {
  const SceneParams s = load("particles:\n  loading: 0.16\n");
  // The paper (docs/scene.md): about 1000 particles in the 0.04 m x 1.0 m pipe are loading 0.16
  // (1000 are 0.158 exactly); the count is the nearest whole particle.
  EXPECT_NEAR(s.particles.count, 1000, 20);
  const double one_particle = loading_of_count(s, 1);
  EXPECT_NEAR(loading_of_count(s, s.particles.count), 0.16, 0.5 * one_particle);
}

TEST_F(SceneFile, AutoThicknessTangentialAndWallDefaults) {
  const SceneParams s = load(R"(pipe:
  thickness: auto
particles:
  count: 10
  diameter: 3.0e-3
contact:
  stiffness: 1.0e4
  friction: 0.5
wall:
  stiffness: 2.0e4
)");
  EXPECT_DOUBLE_EQ(s.pipe.thickness, 3.0e-3);
  EXPECT_DOUBLE_EQ(s.contact.tangential_stiffness, 1.0e4);
  EXPECT_DOUBLE_EQ(s.wall.stiffness, 2.0e4);
  EXPECT_DOUBLE_EQ(s.wall.friction, 0.5);               // inherited from contact
  EXPECT_DOUBLE_EQ(s.wall.tangential_stiffness, 2.0e4);  // auto: the wall's own stiffness

  const SceneParams t = load(R"(pipe:
  thickness: 0.01
particles:
  count: 10
contact:
  tangential_stiffness: 3.0e3
wall:
  cohesion: 1.0e-4
)");
  EXPECT_DOUBLE_EQ(t.pipe.thickness, 0.01);
  EXPECT_DOUBLE_EQ(t.contact.tangential_stiffness, 3.0e3);
  EXPECT_DOUBLE_EQ(t.wall.tangential_stiffness, 3.0e3);  // a written number is inherited
  EXPECT_DOUBLE_EQ(t.wall.cohesion, 1.0e-4);
  EXPECT_DOUBLE_EQ(t.contact.cohesion, 0.0);
}

TEST_F(SceneFile, GravityNumberFollowsOrientationVectorIsTakenAsIs) {
  const SceneParams v = load("pipe:\n  orientation: vertical\nparticles:\n  count: 10\ngravity: 5\n");
  EXPECT_DOUBLE_EQ(v.gravity[0], -5.0);
  EXPECT_DOUBLE_EQ(v.gravity[1], 0.0);
  const SceneParams h = load("pipe:\n  orientation: horizontal\nparticles:\n  count: 10\ngravity: 5\n");
  EXPECT_DOUBLE_EQ(h.gravity[0], 0.0);
  EXPECT_DOUBLE_EQ(h.gravity[1], -5.0);
  const SceneParams vec = load("pipe:\n  orientation: vertical\nparticles:\n  count: 10\ngravity: [1.5, -2]\n");
  EXPECT_DOUBLE_EQ(vec.gravity[0], 1.5);
  EXPECT_DOUBLE_EQ(vec.gravity[1], -2.0);
  EXPECT_EQ(error_on(std::string(minimal) + "gravity: [1, 2, 3]\n", "gravity").line, 5);
  EXPECT_EQ(error_on(std::string(minimal) + "gravity: -1\n", "gravity").line, 5);
}

TEST_F(SceneFile, UnknownKeysAreRefusedAtEveryLevel) {
  const InputError nested = error_on(R"(pipe:
  length: 1.0
particles:
  count: 10
contact:
  stifness: 1.0e3
)", "contact.stifness");
  EXPECT_EQ(nested.line, 6);
  EXPECT_NE(nested.message.find("unknown key"), std::string::npos);
  EXPECT_NE(nested.message.find("stiffness"), std::string::npos) << "suggests the intended key";

  const InputError top = error_on("particles:\n  count: 10\ngass:\n  velocity: 3\n", "gass");
  EXPECT_EQ(top.line, 3);
  EXPECT_NE(top.message.find("unknown key"), std::string::npos);
}

TEST_F(SceneFile, DuplicateKeyIsRefused) {
  EXPECT_EQ(error_on("particles:\n  count: 10\n  count: 20\n", "particles.count").line, 3);
}

TEST_F(SceneFile, WrongTypesNameTheExpectation) {
  const InputError length = error_on("pipe:\n  length: long\nparticles:\n  count: 10\n", "pipe.length");
  EXPECT_EQ(length.line, 2);
  EXPECT_NE(length.message.find("expected a number"), std::string::npos);

  const InputError orientation =
      error_on("pipe:\n  orientation: diagonal\nparticles:\n  count: 10\n", "pipe.orientation");
  EXPECT_EQ(orientation.line, 2);
  EXPECT_NE(orientation.message.find("expected one of vertical|horizontal"), std::string::npos);

  const InputError flag = error_on(std::string(minimal) + "time:\n  contact_onset: maybe\n", "time.contact_onset");
  EXPECT_EQ(flag.line, 6);
  EXPECT_NE(flag.message.find("true or false"), std::string::npos);

  const InputError count = error_on("particles:\n  count: 1.5\n", "particles.count");
  EXPECT_EQ(count.line, 2);
  EXPECT_NE(count.message.find("whole number"), std::string::npos);

  const InputError block = error_on("pipe: 3\nparticles:\n  count: 10\n", "pipe");
  EXPECT_EQ(block.line, 1);

  EXPECT_EQ(error_on(std::string(minimal) + "gas:\n  drag: stokes\n", "gas.drag").line, 6);
}

TEST_F(SceneFile, OutOfRangeValuesAreRefused) {
  struct Case {
    std::string yaml, key;
    int line;
  };
  const Case cases[] = {
      {"particles:\n  count: 10\n  density: -1\n", "particles.density", 3},
      {"particles:\n  count: 10\n  diameter: 0\n", "particles.diameter", 3},
      {"particles:\n  loading: 1.5\n", "particles.loading", 2},
      {"particles:\n  count: 0\n", "particles.count", 2},
      {"particles:\n  count: 10\n  spacing: 0.9\n", "particles.spacing", 3},
      {"particles:\n  count: 10\ncontact:\n  damping: -0.1\n", "contact.damping", 4},
      {"particles:\n  count: 10\ncontact:\n  stiffness: 0\n", "contact.stiffness", 4},
      {"particles:\n  count: 10\nwall:\n  friction: -1\n", "wall.friction", 4},
      {"pipe:\n  length: -1\nparticles:\n  count: 10\n", "pipe.length", 2},
      {"particles:\n  count: 10\ntime:\n  duration: 0\n", "time.duration", 4},
      {"particles:\n  count: 10\noutput:\n  every: 0\n", "output.every", 4},
      {"particles:\n  count: 10\ngas:\n  start: -1\n", "gas.start", 4},
      {"particles:\n  count: 10\ngas:\n  viscosity: 0\n", "gas.viscosity", 4},
      {"particles:\n  count: 10\ngas:\n  outer_correctors: 0\n", "gas.outer_correctors", 4},
      {"particles:\n  count: 10\ngas:\n  outer_correctors: 1.5\n", "gas.outer_correctors", 4},
      {"particles:\n  count: 10\ngas:\n  outer_correctors: some\n", "gas.outer_correctors", 4},
      {"particles:\n  count: 10\ngas:\n  porosity_time: later\n", "gas.porosity_time", 4},
      {"particles:\n  count: 10\ngas:\n  drag_reaction: later\n", "gas.drag_reaction", 4},
      {"particles:\n  count: 10\n  density: .inf\n", "particles.density", 3},
      {"particles:\n  count: 10\n  density: .nan\n", "particles.density", 3},
      // A particle as wide as the pipe cannot move in it.
      {"pipe:\n  diameter: 0.01\nparticles:\n  count: 1\n  diameter: 0.01\n", "particles.diameter", 5},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    EXPECT_EQ(error_on(c.yaml, c.key).line, c.line);
  }
}

TEST_F(SceneFile, AllErrorsOfAFileAreReportedTogether) {
  const std::vector<InputError> errors =
      errors_of("pipe:\n  length: -1\nparticles:\n  count: 10\n  density: 0\ntime:\n  integrator: rk4\n");
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].key, "pipe.length");
  EXPECT_EQ(errors[1].key, "particles.density");
  EXPECT_EQ(errors[2].key, "time.integrator");
}

TEST_F(SceneFile, YamlSyntaxErrorGivesItsLine) {
  const std::vector<InputError> errors = errors_of("pipe:\n  length: 1.0\nparticles:\n  count: [10, 20\n\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_GT(errors[0].line, 3);
  EXPECT_NE(errors[0].message.find("YAML"), std::string::npos);
  EXPECT_EQ(errors[0].file, (folder_ / "scene.yaml").string());

  const std::vector<InputError> tabs = errors_of("pipe:\n  length: 1.0\n\tdiameter: 0.04\n");
  ASSERT_EQ(tabs.size(), 1u);
  EXPECT_EQ(tabs[0].line, 3);
}

TEST_F(SceneFile, EmptyOrNonMappingSceneIsOneError) {
  const std::vector<InputError> empty = errors_of("# nothing but a comment\n");
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_NE(empty[0].message.find("empty"), std::string::npos);
  const std::vector<InputError> list = errors_of("- 1\n- 2\n");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].line, 1);
}

TEST_F(SceneFile, MissingSceneFileNamesIt) {
  const std::string path = (folder_ / "nowhere.yaml").string();
  try {
    load_scene(path);
    FAIL() << "a missing file was accepted";
  } catch (const SceneInputError& e) {
    ASSERT_EQ(e.errors.size(), 1u);
    EXPECT_EQ(e.errors[0].file, path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST_F(SceneFile, CountAndLoadingTogetherAreRefused) {
  const InputError e = error_on("particles:\n  count: 10\n  loading: 0.1\n", "particles.loading");
  EXPECT_EQ(e.line, 3);
  EXPECT_NE(e.message.find("not both"), std::string::npos);
  EXPECT_EQ(error_on("particles:\n  density: 1000\n", "particles.count").line, 1);
}

TEST_F(SceneFile, DtAboveTheStabilityLimitStatesLimitAndCollisionTime) {
  const InputError e = error_on(std::string(minimal) + "time:\n  dt: 1.0e-3\n", "time.dt");
  EXPECT_EQ(e.line, 6);
  // The numbers in the message are the engine's own stability figures.
  SceneParams s = load(minimal);
  const StabilityFigures f = stability_figures(s);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(e.message, m, std::regex(R"(stability limit ([0-9.eE+-]+) s)"))) << e.message;
  EXPECT_NEAR(std::stod(m[1]), f.critical_dt, 1e-3 * f.critical_dt);
  ASSERT_TRUE(std::regex_search(e.message, m, std::regex(R"(collision time ([0-9.eE+-]+) s)"))) << e.message;
  EXPECT_NEAR(std::stod(m[1]), f.pair.collision_time, 1e-3 * f.pair.collision_time);

  // Just below the limit is accepted and kept as written.
  const SceneParams ok = load(std::string(minimal) + fmt::format("time:\n  dt: {}\n", 0.99 * f.critical_dt));
  EXPECT_FALSE(ok.time.dt_was_auto);
  EXPECT_DOUBLE_EQ(ok.time.dt, 0.99 * f.critical_dt);
}

TEST_F(SceneFile, GasSceneDtMustDivideFluidDt) {
  const std::string gas = std::string(minimal) + "gas:\n  velocity: 5\n";
  EXPECT_EQ(error_on(gas + "time:\n  dt: 3.0e-6\n  fluid_dt: 1.0e-4\n", "time.dt").line, 8);
  const SceneParams s = load(gas + "time:\n  dt: 2.5e-6\n  fluid_dt: 1.0e-4\n");
  EXPECT_DOUBLE_EQ(s.time.dt, 2.5e-6);
  EXPECT_EQ(error_on(gas + "time:\n  dt: 2.5e-6\n  fluid_dt: 1.0e-6\n", "time.fluid_dt").line, 9);
}

TEST_F(SceneFile, CellMustDivideThePipe) {
  const InputError e = error_on(std::string(minimal) + "gas:\n  cell: 3.0e-3\n", "gas.cell");
  EXPECT_EQ(e.line, 6);
  EXPECT_NE(e.message.find("pipe.length"), std::string::npos);
  // The default cell does not divide a 0.05 m pipe either: reported at the gas block.
  const std::string wide = "pipe:\n  diameter: 0.05\nparticles:\n  count: 10\ngas:\n  velocity: 1\n";
  EXPECT_EQ(error_on(wide, "gas.cell").line, 5);
}

TEST_F(SceneFile, ListParticlesAreRead) {
  const SceneParams s = load(R"(particles:
  init: list
  list:
    - [0.5, 0.02, 1.0, -0.5, 3.0]
    - [0.6, 0.02]
)");
  ASSERT_EQ(s.particles.count, 2);
  ASSERT_EQ(s.particles.list.size(), 2u);
  EXPECT_DOUBLE_EQ(s.particles.list[0].vx, 1.0);
  EXPECT_DOUBLE_EQ(s.particles.list[0].vy, -0.5);
  EXPECT_DOUBLE_EQ(s.particles.list[0].omega, 3.0);
  EXPECT_DOUBLE_EQ(s.particles.list[1].x, 0.6);
  EXPECT_DOUBLE_EQ(s.particles.list[1].vx, 0.0);
}

TEST_F(SceneFile, OverlappingListParticlesNameBothRows) {
  const InputError e = error_on(R"(particles:
  init: list
  list:
    - [0.2, 0.02]
    - [0.5, 0.02]
    - [0.501, 0.02]
)", "particles.list");
  EXPECT_TRUE(e.line == 5 || e.line == 6) << e.format();
  EXPECT_NE(e.message.find("row 2"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("row 3"), std::string::npos) << e.message;
}

TEST_F(SceneFile, ListParticleOutsideThePipeNamesItsRow) {
  const InputError e = error_on(R"(particles:
  init: list
  list:
    - [0.2, 0.02]
    - [0.5, 0.0001]
)", "particles.list");
  EXPECT_EQ(e.line, 5);
  EXPECT_NE(e.message.find("row 2"), std::string::npos) << e.message;
}

TEST_F(SceneFile, ListRowsAndCountMustAgree) {
  EXPECT_EQ(error_on("particles:\n  init: list\n  count: 3\n  list:\n    - [0.2, 0.02]\n", "particles.count").line,
            3);
  EXPECT_EQ(error_on("particles:\n  init: list\n  list:\n    - [0.2]\n", "particles.list").line, 4);
  EXPECT_EQ(error_on("particles:\n  init: list\n  list:\n    - [0.2, x]\n", "particles.list").line, 4);
  EXPECT_EQ(error_on("particles:\n  init: list\n", "particles.list").line, 2);
  // A list that init would ignore is a mistake, not a silent no-op.
  EXPECT_EQ(error_on("particles:\n  count: 2\n  list:\n    - [0.2, 0.02]\n", "particles.list").line, 4);
}

TEST_F(SceneFile, BlockThatDoesNotFitIsRefusedOnInit) {
  const InputError e =
      error_on("pipe:\n  length: 0.05\nparticles:\n  count: 500\n  init: block\n", "particles.init");
  EXPECT_EQ(e.line, 5);
}

TEST_F(SceneFile, InitFileIsRelativeToTheSceneFile) {
  const SceneParams s = load_scene(data_dir + "/scene_init_file.yaml");
  EXPECT_EQ(s.name, "from-file");
  ASSERT_EQ(s.particles.count, 3);
  EXPECT_DOUBLE_EQ(s.particles.list[0].x, 0.11);
  EXPECT_DOUBLE_EQ(s.particles.list[2].omega, 3.0);
}

TEST_F(SceneFile, MissingInitFileNamesIt) {
  const InputError e = error_on("particles:\n  init: file\n  file: nope.csv\n", "particles.file");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.file, (folder_ / "scene.yaml").string());
  EXPECT_NE(e.message.find("nope.csv"), std::string::npos);
}

TEST_F(SceneFile, BadFramesFileRowNamesTheFramesFileAndLine) {
  const std::string frames = data_dir + "/frames_bad_row.csv";
  const InputError e = error_on("particles:\n  init: file\n  file: " + frames + "\n", "particles.file");
  EXPECT_EQ(e.file, frames);
  EXPECT_EQ(e.line, 3);
}

TEST(ReadLastFrame, PicksTheLastTimeSortedById) {
  const std::vector<ParticleInit> ps = read_last_frame(data_dir + "/frames_two_frames.csv");
  ASSERT_EQ(ps.size(), 3u);
  EXPECT_DOUBLE_EQ(ps[0].x, 0.11);
  EXPECT_DOUBLE_EQ(ps[0].omega, 1.0);
  EXPECT_DOUBLE_EQ(ps[1].x, 0.21);
  EXPECT_DOUBLE_EQ(ps[1].y, 0.013);
  EXPECT_DOUBLE_EQ(ps[2].x, 0.31);
  EXPECT_DOUBLE_EQ(ps[2].vx, 0.5);
  EXPECT_DOUBLE_EQ(ps[2].vy, -0.1);
}

TEST(ReadLastFrame, BadRowsAreReportedWithTheirLines) {
  const std::string path = data_dir + "/frames_bad_row.csv";
  try {
    read_last_frame(path);
    FAIL() << "a bad frames file was accepted";
  } catch (const SceneInputError& e) {
    ASSERT_EQ(e.errors.size(), 2u);
    EXPECT_EQ(e.errors[0].line, 3);  // y is not a number
    EXPECT_EQ(e.errors[1].line, 4);  // a field is missing
    EXPECT_EQ(e.errors[0].file, path);
    EXPECT_NE(std::string(e.what()).find(path + ":3:"), std::string::npos) << e.what();
  }
}

TEST(ReadLastFrame, MissingFileIsAnError) {
  EXPECT_THROW(read_last_frame("/nonexistent/frames.csv"), SceneInputError);
}

TEST(InputErrorFormat, LeavesOutEmptyParts) {
  EXPECT_EQ((InputError{"a.yaml", 3, "pipe.length", "must be > 0"}).format(),
            "a.yaml:3: pipe.length: must be > 0");
  EXPECT_EQ((InputError{"a.yaml", 0, "pipe.length", "must be > 0"}).format(), "a.yaml: pipe.length: must be > 0");
  EXPECT_EQ((InputError{"", 4, "pipe", "m"}).format(), "line 4: pipe: m");
  EXPECT_EQ((InputError{"a.yaml", 0, "", "no such scene file"}).format(), "a.yaml: no such scene file");
  const SceneInputError two({{"a.yaml", 1, "x", "m1"}, {"a.yaml", 2, "y", "m2"}});
  EXPECT_STREQ(two.what(), "a.yaml:1: x: m1\na.yaml:2: y: m2");
}

TEST_F(SceneFile, SceneFromYamlWithoutMarksStillNamesTheKey) {
  // A study runner's overridden scene: nodes built in code have no lines.
  YAML::Node root;
  root["particles"]["count"] = 10;
  root["pipe"]["length"] = -2.0;
  try {
    scene_from_yaml(root, "study.yaml", "");
    FAIL() << "accepted";
  } catch (const SceneInputError& e) {
    ASSERT_EQ(e.errors.size(), 1u);
    EXPECT_EQ(e.errors[0].key, "pipe.length");
    EXPECT_EQ(e.errors[0].line, 0);
    EXPECT_EQ(e.errors[0].format().rfind("study.yaml: pipe.length: ", 0), 0u) << e.errors[0].format();
  }
}

TEST_F(SceneFile, CheckReportStatesTheStabilityFigures) {
  const std::string path = write("scene.yaml", std::string(minimal) + "gas:\n  velocity: 5\n");
  const SceneParams s = load_scene(path);
  const std::string report = check_report(path, s);
  for (const char* label : {"collision time (particle-particle): ", "collision time (particle-wall): ",
                            "critical dt: ", "chosen dt: ", "dt / collision time: ", "steps: ", "fluid dt: ",
                            "DEM sub-steps per fluid step: ", "restitution", "damping ratio"})
    EXPECT_NE(report.find(label), std::string::npos) << label << " missing from\n" << report;
  EXPECT_NE(report.find("auto: collision time / 20 (time.steps_per_collision)"), std::string::npos) << report;
  const long long steps = std::llround(s.time.duration / s.time.dt);
  EXPECT_NE(report.find(fmt::format("steps: {}\n", steps)), std::string::npos) << report;
}

}  // namespace
}  // namespace pneumap
