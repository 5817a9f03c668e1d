// Study files: sweep expansion (product, seeds, stable and unique case
// keys, nested overrides) and their errors (file, line and key).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "study/input/study_file.hpp"
#include "temp_folder.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;

class StudyFile : public ::testing::Test {
 protected:
  StudyFile() {
    write("scenes/base.yaml",
          "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
          "particles: {count: 20, init: random}\n"
          "time: {duration: 0.01}\n");
  }
  std::string write(const std::string& name, const std::string& text) { return dir_.write(name, text); }
  // The errors of a study that must not load.
  std::vector<InputError> errors_of(const std::string& text) {
    try {
      load_study(write("study.yaml", text));
    } catch (const SceneInputError& e) {
      return e.errors;
    }
    ADD_FAILURE() << "the study loaded";
    return {};
  }
  test::TempFolder dir_;
};

TEST_F(StudyFile, CasesAreTheProductLastAxisFastest) {
  const Study s = load_study(write("study.yaml",
                                   "study: grid\n"
                                   "scene: scenes/base.yaml\n"
                                   "sweep:\n"
                                   "  contact.friction: [0.1, 0.3]\n"
                                   "  particles.count: [10, 20, 30]\n"));
  EXPECT_EQ(s.name, "grid");
  ASSERT_EQ(s.cases.size(), 6u);
  EXPECT_EQ(s.cases[0].key, "contact.friction=0.1;particles.count=10");
  EXPECT_EQ(s.cases[1].key, "contact.friction=0.1;particles.count=20");
  EXPECT_EQ(s.cases[5].key, "contact.friction=0.3;particles.count=30");
  EXPECT_DOUBLE_EQ(s.cases[4].scene.contact.friction, 0.3);
  EXPECT_EQ(s.cases[4].scene.particles.count, 20);
  // the wall law takes the swept contact value, as the scene file says
  EXPECT_DOUBLE_EQ(s.cases[4].scene.wall.friction, 0.3);
  std::set<std::string> keys;
  for (const auto& c : s.cases) keys.insert(c.key);
  EXPECT_EQ(keys.size(), s.cases.size());
  EXPECT_NE(s.spec.find("study: grid"), std::string::npos);
}

TEST_F(StudyFile, SeedsRepeatEveryCaseAndSetTheSceneSeed) {
  const Study s = load_study(write("study.yaml",
                                   "study: seeded\nscene: scenes/base.yaml\n"
                                   "sweep: {particles.count: [10, 20]}\nseeds: [1, 7]\n"));
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.cases[0].key, "particles.count=10;seed=1");
  EXPECT_EQ(s.cases[1].key, "particles.count=10;seed=7");
  EXPECT_EQ(s.cases[1].scene.particles.seed, 7u);
}

// Keys are stable: the same values written differently give the same key.
TEST_F(StudyFile, KeysAreCanonical) {
  const Study a = load_study(write("a.yaml", "study: a\nscene: scenes/base.yaml\nsweep: {gas.velocity: [10, 1.0e-5]}\n"));
  const Study b = load_study(write("b.yaml", "study: b\nscene: scenes/base.yaml\nsweep: {gas.velocity: [10.0, 0.00001]}\n"));
  ASSERT_EQ(a.cases.size(), 2u);
  EXPECT_EQ(a.cases[0].key, b.cases[0].key);
  EXPECT_EQ(a.cases[1].key, b.cases[1].key);
  EXPECT_EQ(a.cases[0].key, "gas.velocity=10");
}

// A swept path inside a block the base scene leaves out creates it: here
// the gas block, so the case has gas.
TEST_F(StudyFile, NestedOverridesCreateTheirBlocks) {
  const Study s = load_study(write("study.yaml", "study: gas\nscene: scenes/base.yaml\n"
                                                 "sweep: {gas.velocity: [10, 30], gas.cell: [4.0e-3]}\n"));
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_TRUE(s.cases[1].scene.gas.enabled);
  EXPECT_DOUBLE_EQ(s.cases[1].scene.gas.velocity, 30);
  EXPECT_DOUBLE_EQ(s.cases[1].scene.gas.cell, 4e-3);
}

TEST_F(StudyFile, InlineBaseSceneAndExpectations) {
  const Study s = load_study(write("study.yaml",
                                   "study: inline\n"
                                   "scene:\n"
                                   "  pipe: {orientation: vertical, length: 0.2, diameter: 0.04}\n"
                                   "  particles: {count: 20, init: random}\n"
                                   "sweep: {gas.velocity: [14, 24]}\n"
                                   "classify: {from: 1.0}\n"
                                   "expect:\n"
                                   "  - {gas.velocity: 14, regime: dispersed, source: paper}\n"));
  EXPECT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].scene.pipe.orientation, Orientation::vertical);
  ASSERT_TRUE(s.classify_from);
  EXPECT_DOUBLE_EQ(*s.classify_from, 1.0);
  ASSERT_EQ(s.expect.size(), 1u);
  EXPECT_EQ(s.expect[0].regime, "dispersed");
  EXPECT_EQ(s.expect[0].where[0].second, "14");
  EXPECT_EQ(s.expect[0].source, "paper");
}

bool has(const std::vector<InputError>& errors, const std::string& file_end, int line, const std::string& key) {
  for (const auto& e : errors)
    if (e.file.size() >= file_end.size() && e.file.compare(e.file.size() - file_end.size(), file_end.size(), file_end) == 0 &&
        e.line == line && e.key == key)
      return true;
  return false;
}

std::string dump(const std::vector<InputError>& errors) {
  std::string out;
  for (const auto& e : errors) out += e.format() + "\n";
  return out;
}

TEST_F(StudyFile, SweptPathThatIsNoSceneKeyIsNamedAtItsLine) {
  const auto e = errors_of("study: bad\nscene: scenes/base.yaml\nsweep:\n  pipe.colour: [red]\n");
  EXPECT_TRUE(has(e, "study.yaml", 4, "sweep.pipe.colour")) << dump(e);
}

TEST_F(StudyFile, SweptValueOfTheWrongTypeIsNamedAtItsLine) {
  const auto e = errors_of("study: bad\nscene: scenes/base.yaml\nsweep:\n  gas.velocity:\n    - 10\n    - fast\n");
  EXPECT_TRUE(has(e, "study.yaml", 6, "sweep.gas.velocity")) << dump(e);
}

TEST_F(StudyFile, MissingBaseSceneIsNamed) {
  const auto e = errors_of("study: bad\nscene: scenes/nowhere.yaml\n");
  EXPECT_TRUE(has(e, "study.yaml", 2, "scene")) << dump(e);
}

TEST_F(StudyFile, BaseSceneMistakesNameTheSceneFile) {
  write("scenes/broken.yaml", "pipe: {orientation: sideways, length: 0.2, diameter: 0.04}\nparticles: {count: 20}\n");
  const auto e = errors_of("study: bad\nscene: scenes/broken.yaml\nsweep: {particles.count: [10, 20]}\n");
  EXPECT_TRUE(has(e, "broken.yaml", 1, "pipe.orientation")) << dump(e);
  EXPECT_EQ(e.size(), 1u) << "reported once, not once per case:\n" << dump(e);
}

TEST_F(StudyFile, OtherStudyMistakes) {
  EXPECT_TRUE(has(errors_of("study: x\nscene: scenes/base.yaml\ncolour: red\n"), "study.yaml", 3, "colour"));
  EXPECT_TRUE(has(errors_of("scene: scenes/base.yaml\n"), "study.yaml", 0, "study"));
  EXPECT_TRUE(has(errors_of("study: x\nscene: scenes/base.yaml\nsweep: {gas.velocity: 10}\n"), "study.yaml", 3,
                  "sweep.gas.velocity"));
  EXPECT_TRUE(has(errors_of("study: x\nscene: scenes/base.yaml\nseeds: [1, -2]\n"), "study.yaml", 3, "seeds"));
  EXPECT_TRUE(has(errors_of("study: x\nscene: scenes/base.yaml\nsweep: {gas.velocity: [10]}\n"
                            "expect:\n  - {particles.count: 10, regime: plug}\n"),
                  "study.yaml", 5, "expect.particles.count"));
  EXPECT_TRUE(has(errors_of("study: x\nscene: scenes/base.yaml\nsweep: {gas.velocity: [10]}\n"
                            "expect:\n  - {gas.velocity: 10, regime: wobbly}\n"),
                  "study.yaml", 5, "expect.regime"));
  EXPECT_TRUE(has(errors_of("study: x\nscene: scenes/base.yaml\nsweep: {gas.velocity: [10\n"), "study.yaml", 4, ""));
}

}  // namespace
}  // namespace pneumap

namespace pneumap {
namespace {

// The studies shipped in studies/ load and validate, and the paper's carry
// the paper's expected labels (docs/reference/paper-regimes.csv).
// A convergence study: the base case, then each axis alone; a value the
// base already has is the base case, not a second one.
TEST_F(StudyFile, OneAtATimeVariesEachAxisAloneFromTheBase) {
  const Study s = load_study(write("cv.yaml",
                                   "study: cv\nscene: scenes/base.yaml\nsweep_mode: one_at_a_time\n"
                                   "sweep:\n  time.duration: [0.01, 0.02]\n  particles.count: [10, 30]\n"
                                   "seeds: [1, 2]\n"));
  std::vector<std::string> keys;
  for (const StudyCase& c : s.cases) keys.push_back(c.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"seed=1", "seed=2", "time.duration=0.02;seed=1",
                                            "time.duration=0.02;seed=2", "particles.count=10;seed=1",
                                            "particles.count=10;seed=2", "particles.count=30;seed=1",
                                            "particles.count=30;seed=2"}));
  EXPECT_EQ(s.cases[0].scene.particles.count, 20);
  EXPECT_DOUBLE_EQ(s.cases[2].scene.time.duration, 0.02);
  EXPECT_EQ(s.cases[2].scene.particles.count, 20);  // the other axis stays at the base
  EXPECT_EQ(s.cases[4].scene.particles.count, 10);
  EXPECT_DOUBLE_EQ(s.cases[4].scene.time.duration, 0.01);
  EXPECT_EQ(study_sweep_mode(s.spec), SweepMode::one_at_a_time);
  EXPECT_EQ(study_swept_paths(s.spec), (std::vector<std::string>{"time.duration", "particles.count"}));
}

TEST_F(StudyFile, FinestReferencesNeedOneAtATime) {
  const std::string head = "study: cv\nscene: scenes/base.yaml\nsweep:\n  time.duration: [0.01, 0.02]\n";
  const auto grid = errors_of(head + "reference:\n  - {metric: suspended_share, value: finest}\n");
  ASSERT_EQ(grid.size(), 1u);
  EXPECT_EQ(grid[0].key, "reference");
  EXPECT_EQ(grid[0].line, 6);  // the row
  EXPECT_NE(grid[0].message.find("one_at_a_time"), std::string::npos) << grid[0].message;
  const auto label = errors_of(head + "sweep_mode: one_at_a_time\nreference:\n  - {metric: regime, value: 1}\n");
  ASSERT_EQ(label.size(), 1u);
  EXPECT_NE(label[0].message.find("finest"), std::string::npos) << label[0].message;
  const auto mode = errors_of(head + "sweep_mode: each\n");
  ASSERT_EQ(mode.size(), 1u);
  EXPECT_EQ(mode[0].key, "sweep_mode");
  EXPECT_EQ(mode[0].line, 5);
  const Study s = load_study(write("ok.yaml", head + "sweep_mode: one_at_a_time\nreference:\n"
                                                     "  - {metric: regime, value: finest}\n"));
  ASSERT_EQ(s.references.size(), 1u);
  EXPECT_TRUE(s.references[0].finest);
}

TEST(ShippedStudies, LoadWithThePapersExpectations) {
  const Study quick = load_study(PNEUMAP_SOURCE_DIR "/studies/quick.yaml");
  EXPECT_EQ(quick.cases.size(), 4u);
  EXPECT_EQ(quick.expect.size(), 4u);  // the paper's label at each of the main job's cases
  for (const auto& c : quick.cases) EXPECT_EQ(c.scene.pipe.orientation, Orientation::vertical);
  const Study horizontal = load_study(PNEUMAP_SOURCE_DIR "/studies/paper-horizontal.yaml");
  const Study vertical = load_study(PNEUMAP_SOURCE_DIR "/studies/paper-vertical.yaml");
  EXPECT_EQ(horizontal.cases.size(), 8u);
  EXPECT_EQ(vertical.cases.size(), 8u);
  EXPECT_EQ(horizontal.expect.size(), 8u);
  EXPECT_EQ(vertical.expect.size(), 7u);
  for (const auto& c : horizontal.cases) {
    EXPECT_EQ(c.scene.pipe.orientation, Orientation::horizontal);
    EXPECT_DOUBLE_EQ(c.scene.gas.start, 0.5);
    EXPECT_DOUBLE_EQ(c.scene.contact.stiffness, 5.0e3);
  }
  EXPECT_EQ(horizontal.cases[1].key, "gas.velocity=10;particles.loading=0.16");
  EXPECT_EQ(horizontal.cases[1].scene.particles.count, 1013);

  // Every row of the paper's table is an expect row of its study, with its
  // regime and source, and there are no others.
  const char* const regimes_file = PNEUMAP_SOURCE_DIR "/docs/reference/paper-regimes.csv";
  std::ifstream csv(regimes_file);
  ASSERT_TRUE(csv) << "cannot read " << regimes_file;
  std::string line;
  std::getline(csv, line);  // orientation,gas_velocity,loading,particles,regime,source
  int rows = 0;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 6u) << line;
    ++rows;
    const Study& study = f[0] == "vertical" ? vertical : horizontal;
    const auto match = std::find_if(study.expect.begin(), study.expect.end(), [&](const ExpectedLabel& e) {
      return e.where == std::vector<std::pair<std::string, std::string>>{{"gas.velocity", f[1]},
                                                                          {"particles.loading", f[2]}};
    });
    ASSERT_NE(match, study.expect.end()) << line;
    EXPECT_EQ(match->regime, f[4]) << line;
    EXPECT_EQ(match->source, f[5]) << line;
  }
  EXPECT_EQ(rows, static_cast<int>(horizontal.expect.size() + vertical.expect.size()));
}

// The sensitivity studies (issue 13) and the full maps load; each varies
// its choice over the paper's cases with two seeds, and the choice reaches
// the scenes it makes.
TEST(ShippedStudies, SensitivityStudiesAndMapsVaryWhatTheySay) {
  const std::string dir = PNEUMAP_SOURCE_DIR "/studies/";
  struct Expect {
    const char* file;
    std::size_t cases;
  };
  for (const Expect& e : {Expect{"sensitivity/restitution-horizontal.yaml", 80},
                          Expect{"sensitivity/restitution-vertical.yaml", 80},
                          Expect{"sensitivity/roughness-horizontal.yaml", 48},
                          Expect{"sensitivity/lift-horizontal.yaml", 64},
                          Expect{"sensitivity/porosity-horizontal.yaml", 64},
                          Expect{"sensitivity/porosity-elastic-horizontal.yaml", 64},
                          Expect{"sensitivity/porosity-vertical.yaml", 32},
                          Expect{"sensitivity/wall-horizontal.yaml", 64},
                          Expect{"sensitivity/pairs-horizontal.yaml", 48},
                          Expect{"sensitivity/pairs-vertical.yaml", 16},
                          Expect{"sensitivity/start-horizontal.yaml", 48},
                          Expect{"sensitivity/start-elastic-horizontal.yaml", 48},
                          Expect{"sensitivity/gas-ramp-horizontal.yaml", 48}, Expect{"map-horizontal.yaml", 40},
                          Expect{"map-vertical.yaml", 48}}) {
    SCOPED_TRACE(e.file);
    const Study s = load_study(dir + e.file);
    EXPECT_EQ(s.cases.size(), e.cases);
    EXPECT_FALSE(s.expect.empty());
  }
  const Study rough = load_study(dir + "sensitivity/roughness-horizontal.yaml");
  std::set<double> roughness;
  for (const auto& c : rough.cases) roughness.insert(c.scene.wall_roughness);
  EXPECT_EQ(roughness, (std::set<double>{0.0, 2.5, 5.0}));
  const Study lift = load_study(dir + "sensitivity/lift-horizontal.yaml");
  int magnus = 0, saffman = 0, torque = 0;
  for (const auto& c : lift.cases) {
    magnus += c.scene.gas.lift.magnus;
    saffman += c.scene.gas.lift.saffman_mei;
    torque += c.scene.gas.lift.fluid_torque;
  }
  EXPECT_EQ(magnus, 32);
  EXPECT_EQ(saffman, 32);
  EXPECT_EQ(torque, 32);  // auto: with magnus
  const Study restitution = load_study(dir + "sensitivity/restitution-horizontal.yaml");
  for (const auto& c : restitution.cases) EXPECT_EQ(c.scene.wall.damping, c.scene.contact.damping) << c.key;
  // The wall apart: the pairs stay at 0.309 while the wall's restitution and roughness cross.
  const Study wall = load_study(dir + "sensitivity/wall-horizontal.yaml");
  std::set<std::pair<double, double>> walls;
  for (const auto& c : wall.cases) {
    EXPECT_EQ(c.scene.contact.damping, 0.309) << c.key;
    walls.insert({c.scene.wall.damping, c.scene.wall_roughness});
  }
  EXPECT_EQ(walls.size(), 4u);
  // The converse: the pairs at 0.9, the wall lowered.
  std::set<double> pair_walls;
  for (const auto& c : load_study(dir + "sensitivity/pairs-horizontal.yaml").cases) {
    EXPECT_EQ(c.scene.contact.damping, 0.9) << c.key;
    pair_walls.insert(c.scene.wall.damping);
  }
  EXPECT_EQ(pair_walls, (std::set<double>{0.309, 0.6, 0.75}));
  // The same contacts on the vertical cases, and under the elastic porosity
  // and start studies, whose first variant is then pairs-horizontal's wall 0.75.
  for (const char* file : {"sensitivity/pairs-vertical.yaml", "sensitivity/porosity-elastic-horizontal.yaml",
                           "sensitivity/start-elastic-horizontal.yaml"}) {
    for (const auto& c : load_study(dir + file).cases) {
      EXPECT_EQ(c.scene.contact.damping, 0.9) << file << ' ' << c.key;
      EXPECT_EQ(c.scene.wall.damping, 0.75) << file << ' ' << c.key;
    }
  }
  // The plain porosity and start studies keep Table 1 as the default reads
  // it (a damping ratio of 0.35 for pairs and, by default, the wall), so
  // that those choices are judged on the contacts the paper gives; the maps
  // take those contacts too (docs/sensitivity/README.md, "The choices made").
  const Study paper = load_study(dir + "paper-horizontal.yaml");
  const ContactLaw& table1 = paper.cases.front().scene.contact;
  const ContactLaw& table1_wall = paper.cases.front().scene.wall;
  for (const char* file : {"sensitivity/porosity-horizontal.yaml", "sensitivity/start-horizontal.yaml",
                           "sensitivity/porosity-vertical.yaml", "map-horizontal.yaml", "map-vertical.yaml"}) {
    for (const auto& c : load_study(dir + file).cases) {
      EXPECT_EQ(c.scene.contact.damping, table1.damping) << file << ' ' << c.key;
      EXPECT_EQ(c.scene.contact.damping_is, table1.damping_is) << file << ' ' << c.key;
      EXPECT_EQ(c.scene.wall.damping, table1_wall.damping) << file << ' ' << c.key;
    }
  }
  std::set<PorosityKernel> kernels;
  for (const auto& c : load_study(dir + "sensitivity/porosity-vertical.yaml").cases) {
    EXPECT_EQ(c.scene.pipe.orientation, Orientation::vertical) << c.key;
    kernels.insert(c.scene.gas.porosity);
  }
  EXPECT_EQ(kernels, (std::set<PorosityKernel>{PorosityKernel::paper_3x3, PorosityKernel::smooth}));
  for (const char* file : {"sensitivity/start-horizontal.yaml", "sensitivity/start-elastic-horizontal.yaml"}) {
    std::set<InitKind> inits;
    for (const auto& c : load_study(dir + file).cases) inits.insert(c.scene.particles.init);
    EXPECT_EQ(inits, (std::set<InitKind>{InitKind::block, InitKind::poured, InitKind::random})) << file;
  }
  std::set<double> ramps;
  for (const auto& c : load_study(dir + "sensitivity/gas-ramp-horizontal.yaml").cases) ramps.insert(c.scene.gas.ramp);
  EXPECT_EQ(ramps, (std::set<double>{0.0, 0.1, 0.3}));
}

}  // namespace
}  // namespace pneumap
