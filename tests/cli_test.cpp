// The command line as outside users and scripts meet it (docs/cli.md,
// docs/scene.md): the real `pneumap` binary is run in a fresh folder per
// test, with stdout, stderr and the exit code captured separately.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <sys/wait.h>
#include <unistd.h>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "db/database.hpp"
#include "cli_support.hpp"
#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pneumap::test;

// Numbers in a message that carry the unit s ("1.119e-05 s").
std::vector<double> seconds_in(const std::string& text) {
  static const std::regex re(R"(([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?) ?s\b)");
  std::vector<double> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod((*it)[1].str()));
  return out;
}

bool has_near(const std::vector<double>& values, double x, double rel) {
  return std::any_of(values.begin(), values.end(), [&](double v) { return std::abs(v - x) <= rel * std::abs(x); });
}

// The value of a "label: NUMBER s ..." line of `pneumap check`.
std::optional<double> check_seconds(const std::string& out, const std::string& label) {
  for (const std::string& l : lines_of(out))
    if (l.starts_with(label + ":")) {
      const std::vector<double> s = seconds_in(l.substr(label.size() + 1));
      if (!s.empty()) return s.front();
    }
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// Scenes

// 50 particles in a 0.2 m horizontal pipe, 0.02 s, a frame every 0.005 s.
// `contact` replaces the contact block (friction 0.3, no rolling friction).
std::string small_scene(const std::string& contact = "contact:\n  friction: 0.3\n") {
  return "name: cli-small\n"
         "pipe:\n  orientation: horizontal\n  length: 0.2\n  diameter: 0.04\n"
         "particles:\n  count: 50\n  init: random\n  seed: 3\n" +
         contact +
         "time:\n  duration: 0.02\n"
         "output:\n  every: 0.005\n  vtk: true\n";
}

// A scene with a mistake, and where the message must point: any one of
// `where` (line, dotted key; key "" = no key applies), plus words it must say.
struct BadCase {
  const char* name;
  const char* yaml;
  std::vector<std::pair<int, std::string>> where;
  std::vector<std::string> words = {};
};

// Lines 1-6 of most cases; the mistake follows from line 7.
#define PNEUMAP_BASE "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  count: 50\n  init: random\n"

const BadCase bad_cases[] = {
    {"unknown_top_level_key", PNEUMAP_BASE "colour: red\n", {{7, "colour"}}},
    {"unknown_nested_key", "pipe: {orientaton: vertical}\nparticles:\n  count: 50\n", {{1, "pipe.orientaton"}}},
    {"wrong_type", "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  count: many\n",
     {{5, "particles.count"}}},
    {"negative_density", PNEUMAP_BASE "  density: -1123\n", {{7, "particles.density"}}},
    {"zero_particle_diameter", PNEUMAP_BASE "  diameter: 0\n", {{7, "particles.diameter"}}},
    {"zero_stiffness", PNEUMAP_BASE "contact:\n  stiffness: 0\n", {{8, "contact.stiffness"}}},
    {"zero_pipe_length", "pipe:\n  orientation: horizontal\n  length: 0\nparticles:\n  count: 50\n  init: random\n",
     {{3, "pipe.length"}}},
    {"loading_above_one",
     "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  loading: 1.5\n  init: random\n",
     {{5, "particles.loading"}}},
    {"particle_larger_than_pipe", PNEUMAP_BASE "  diameter: 0.05\n", {{7, "particles.diameter"}}},
    {"yaml_syntax_error", "pipe:\n  orientation: horizontal\n  length: 0.2: 3\nparticles:\n  count: 50\n",
     {{3, ""}}},
    {"count_and_loading", PNEUMAP_BASE "  loading: 0.1\n", {{7, "particles.loading"}, {5, "particles.count"}}},
    {"overlapping_list",
     "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  init: list\n  list:\n"
     "    - [0.05, 0.02, 0, 0, 0]\n    - [0.051, 0.02, 0, 0, 0]\n",
     {{8, "particles.list"}, {7, "particles.list"}}},
    {"listed_particle_outside_pipe",
     "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  init: list\n  list:\n"
     "    - [0.05, 0.02, 0, 0, 0]\n    - [0.25, 0.02, 0, 0, 0]\n",
     {{8, "particles.list"}}},
    {"init_file_missing",
     "pipe:\n  orientation: horizontal\n  length: 0.2\nparticles:\n  init: file\n  file: no_such_frames.csv\n",
     {{6, "particles.file"}},
     {"no_such_frames.csv"}},
    {"gas_cell_does_not_divide_pipe", PNEUMAP_BASE "gas:\n  velocity: 10\n  cell: 3.0e-3\n", {{9, "gas.cell"}}},
    {"dt_above_stability_limit", PNEUMAP_BASE "time:\n  dt: 1.0e-4\n", {{8, "time.dt"}}, {"collision time"}},
};

#undef PNEUMAP_BASE

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

// ---------------------------------------------------------------------------
// 1. Bad input: exit 2, the message names the file, the line and the key.

class BadInput : public ::testing::TestWithParam<std::tuple<std::string, BadCase>> {
 protected:
  TempDir dir_;
};

TEST_P(BadInput, ExitsTwoNamingFileLineAndKey) {
  const auto& [command, c] = GetParam();
  const std::string scene = dir_.write("scene.yaml", c.yaml);
  const std::string args = command == "sim" ? fmt::format("sim {} --out out", shell_quote(scene))
                                            : fmt::format("check {}", shell_quote(scene));
  const Result r = dir_.run(args);
  EXPECT_EQ(r.code, 2) << "stderr:\n" << r.err;
  const bool named = std::any_of(c.where.begin(), c.where.end(),
                                 [&](const auto& w) { return names(r.err, scene, w.first, w.second); });
  std::string expected;
  for (const auto& [line, key] : c.where) expected += fmt::format(" [line {}, key '{}']", line, key);
  EXPECT_TRUE(named) << "no stderr line names " << scene << " with one of" << expected << "; stderr:\n" << r.err;
  for (const std::string& w : c.words) EXPECT_TRUE(contains(r.err, w)) << "stderr lacks '" << w << "':\n" << r.err;
  if (command == "sim") {  // refused before any work: nothing written
    EXPECT_FALSE(fs::exists(dir_ / "out/summary.json"));
    EXPECT_FALSE(fs::exists(dir_ / "out/frames.csv"));
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, BadInput,
                         ::testing::Combine(::testing::Values("check", "sim"), ::testing::ValuesIn(bad_cases)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param).name;
                         });

TEST(Cli, DtAboveLimitSaysTheLimitAndCollisionTimeInSeconds) {
  TempDir dir;
  const Result ok = dir.run("check " + shell_quote(dir.write("auto.yaml", small_scene())));
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto critical = check_seconds(ok.out, "critical dt");
  ASSERT_TRUE(critical) << "no 'critical dt: ... s' line:\n" << ok.out;
  std::vector<double> collision_times;
  for (const std::string& l : lines_of(ok.out))
    if (l.starts_with("collision time")) collision_times.push_back(seconds_in(l).at(0));
  ASSERT_FALSE(collision_times.empty()) << ok.out;

  // The same scene with dt twice the limit.
  std::string yaml = small_scene();
  yaml.replace(yaml.find("time:\n"), 6, fmt::format("time:\n  dt: {:.6e}\n", 2 * *critical));
  const std::string scene = dir.write("fast.yaml", yaml);
  for (const char* command : {"check", "sim"}) {
    const Result r = dir.run(fmt::format("{} {}{}", command, shell_quote(scene),
                                      std::string(command) == "sim" ? " --out out" : ""));
    EXPECT_EQ(r.code, 2) << command << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "time.dt")) << r.err;
    EXPECT_TRUE(contains(r.err, "collision time")) << r.err;
    const std::vector<double> s = seconds_in(r.err);
    EXPECT_TRUE(has_near(s, *critical, 5e-3)) << command << ": the limit " << *critical << " s is not in:\n" << r.err;
    EXPECT_TRUE(std::any_of(collision_times.begin(), collision_times.end(),
                            [&](double t) { return has_near(s, t, 5e-3); }))
        << command << ": no collision time of `check` is in:\n" << r.err;
  }
}

TEST(Cli, MissingSceneFileExitsTwoNamingIt) {
  TempDir dir;
  const std::string scene = (dir / "no_such_scene.yaml").string();
  for (const std::string& args : {"check " + shell_quote(scene), "sim " + shell_quote(scene) + " --out out"}) {
    const Result r = dir.run(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_TRUE(contains(r.err, scene)) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out/summary.json"));
}

// Command lines (run in a folder holding a good scene.yaml) and test names.
const std::pair<const char*, const char*> bad_usages[] = {
    {"unknown_top_option", "--bogus"},
    {"unknown_sim_option", "sim scene.yaml --out out --bogus"},
    {"unknown_check_option", "check scene.yaml --bogus"},
    {"sim_without_out", "sim scene.yaml"},
    {"unknown_command", "frobnicate scene.yaml"},
};

class BadUsage : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadUsage, ExitsTwo) {
  TempDir dir;
  dir.write("scene.yaml", small_scene());
  const Result r = dir.run(GetParam().second);
  EXPECT_EQ(r.code, 2) << "pneumap " << GetParam().second << "\nstdout:\n" << r.out << "stderr:\n" << r.err;
  EXPECT_FALSE(fs::exists(dir / "out/summary.json"));
}

INSTANTIATE_TEST_SUITE_P(Cli, BadUsage, ::testing::ValuesIn(bad_usages),
                         [](const auto& info) { return std::string(info.param.first); });

// ---------------------------------------------------------------------------
// 2. pneumap check on a good scene

TEST(Cli, CheckPrintsStabilityFiguresAndRunsNothing) {
  TempDir dir;
  const Result r = dir.run("check " + shell_quote(dir.write("scene.yaml", small_scene())));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto has_line = [&](std::initializer_list<std::string_view> parts) {
    for (const std::string& l : lines_of(r.out))
      if (std::all_of(parts.begin(), parts.end(), [&](std::string_view p) { return contains(l, p); })) return true;
    return false;
  };
  EXPECT_TRUE(has_line({"collision time", "particle-particle"})) << r.out;
  EXPECT_TRUE(has_line({"collision time", "particle-wall"})) << r.out;
  EXPECT_TRUE(has_line({"critical dt"})) << r.out;
  EXPECT_TRUE(has_line({"chosen dt"})) << r.out;
  EXPECT_TRUE(has_line({"dt / collision time"})) << r.out;
  // Nothing but the scene in the folder: check runs and writes nothing.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(Cli, CheckChosenDtIsTheDtSimRuns) {
  TempDir dir;
  const std::string scene = shell_quote(dir.write("scene.yaml", small_scene()));
  const Result c = dir.run("check " + scene);
  ASSERT_EQ(c.code, 0) << c.err;
  const auto chosen = check_seconds(c.out, "chosen dt");
  ASSERT_TRUE(chosen) << c.out;
  ASSERT_EQ(dir.run("sim " + scene + " --out out --quiet").code, 0);
  EXPECT_NEAR(number_of(read_json(dir / "out/summary.json"), "dt"), *chosen, 1e-3 * *chosen);
}

// A study file given to check: every case validated as `run` would, one
// row of figures per case, each case's dt the one its scene alone gets.
TEST(Cli, CheckOnAStudyChecksEveryCase) {
  TempDir dir;
  dir.write("scene.yaml", small_scene());
  const std::string study = dir.write("s.yaml", "study: s\nscene: scene.yaml\nsweep:\n  contact.stiffness: [1000, 4000]\n");
  const Result r = dir.run("check " + shell_quote(study));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "study: s (")) << r.out;
  EXPECT_TRUE(contains(r.out, "2 cases, all valid")) << r.out;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_GE(lines.size(), 4u) << r.out;
  EXPECT_TRUE(contains(lines[1], "critical dt (s)")) << r.out;
  std::vector<double> dts;
  for (const char* k : {"1000", "4000"}) {
    const auto row = std::find_if(lines.begin(), lines.end(),
                                  [&](const std::string& l) { return l.starts_with(std::string("contact.stiffness=") + k); });
    ASSERT_NE(row, lines.end()) << r.out;
    std::istringstream columns(*row);
    std::vector<std::string> c{std::istream_iterator<std::string>(columns), std::istream_iterator<std::string>()};
    ASSERT_EQ(c.size(), 8u) << *row;  // case particles loading collision critical dt steps fluid
    // The dt column is what check gives for that case's scene alone (printed to 4 digits).
    const std::string scene = dir.write(std::string("case") + k + ".yaml",
                                        small_scene(std::string("contact:\n  friction: 0.3\n  stiffness: ") + k + "\n"));
    const Result one = dir.run("check " + shell_quote(scene));
    ASSERT_EQ(one.code, 0) << one.err;
    const auto dt = check_seconds(one.out, "chosen dt");
    ASSERT_TRUE(dt) << one.out;
    EXPECT_NEAR(std::stod(c[5]), *dt, 1e-3 * *dt) << *row;
    dts.push_back(*dt);
  }
  EXPECT_LT(dts[1], dts[0]) << "a stiffer spring, a shorter collision, a shorter dt";
  // A bad case: exit 2, the file, the line and the key, as run says.
  const std::string bad = dir.write("bad.yaml", "study: b\nscene: scene.yaml\nsweep:\n  contact.stiffness: [1000, -5]\n");
  const Result b = dir.run("check " + shell_quote(bad));
  EXPECT_EQ(b.code, 2);
  EXPECT_TRUE(contains(b.err, "bad.yaml:4")) << b.err;
  EXPECT_TRUE(contains(b.err, "sweep.contact.stiffness")) << b.err;
}

// ---------------------------------------------------------------------------
// 3. pneumap sim on a small good scene

class Sim : public ::testing::Test {
 protected:
  // Runs `sim` on the scene; a fatal failure unless it exits 0.
  Json run_ok(const std::string& yaml) {
    const Result r = dir_.run("sim " + shell_quote(dir_.write("scene.yaml", yaml)) + " --out out");
    EXPECT_EQ(r.code, 0) << "stderr:\n" << r.err;
    return read_json(dir_ / "out/summary.json");
  }
  const Json& stages(const Json& summary) {
    const Json* st = summary.get("stages");
    static const Json none;
    EXPECT_TRUE(st && st->kind == Json::Kind::array) << "summary.json has no \"stages\" array";
    return st ? *st : none;
  }
  TempDir dir_;
};

TEST_F(Sim, SummaryHasTheInterfaceKeys) {
  const Json j = run_ok(small_scene());
  ASSERT_EQ(j.kind, Json::Kind::object);
  ASSERT_TRUE(j.get("name") && j.get("status"));
  EXPECT_EQ(j.get("name")->string, "cli-small");
  EXPECT_EQ(j.get("status")->string, "ok");
  EXPECT_EQ(number_of(j, "particles"), 50);
  const double dt = number_of(j, "dt");
  EXPECT_GT(dt, 0);
  EXPECT_GT(number_of(j, "fluid_dt"), 0);
  EXPECT_NEAR(number_of(j, "steps"), 0.02 / dt, 2);
  EXPECT_NEAR(number_of(j, "simulated_seconds"), 0.02, dt);
  EXPECT_GE(number_of(j, "wall_seconds"), 0);
  EXPECT_GT(number_of(j, "particle_steps_per_second"), 0);
  const Json& st = stages(j);
  EXPECT_FALSE(st.items.empty());
  EXPECT_TRUE(st.has_string("friction")) << "friction 0.3 but no \"friction\" stage";

  const Json* stab = j.get("stability");
  ASSERT_TRUE(stab && stab->kind == Json::Kind::object) << "no \"stability\" object";
  const double tc = number_of(*stab, "collision_time");
  EXPECT_GT(tc, 0);
  EXPECT_GE(number_of(*stab, "critical_dt"), dt);
  EXPECT_NEAR(number_of(*stab, "dt_over_collision_time"), dt / tc, 1e-6);
  EXPECT_GE(number_of(*stab, "max_overlap_ratio"), 0);
  for (const char* key : {"max_cfl", "energy_drift"}) {  // null is allowed (no gas, damped contacts)
    const Json* v = stab->get(key);
    EXPECT_TRUE(v && (v->kind == Json::Kind::number || v->kind == Json::Kind::null)) << key;
  }
}

TEST_F(Sim, FramesCsvHasFiveFramesOfAllParticlesInsideThePipe) {
  const double dt = number_of(run_ok(small_scene()), "dt");
  std::ifstream in(dir_ / "out/frames.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "t,id,x,y,vx,vy,omega");
  std::vector<std::pair<double, std::set<long>>> frames;  // t, ids seen
  int rows = 0;
  while (std::getline(in, line)) {
    double v[7];
    std::istringstream fields(line);
    std::string f;
    int n = 0;
    for (; n < 7 && std::getline(fields, f, ','); ++n) {
      char* end = nullptr;
      v[n] = std::strtod(f.c_str(), &end);
      ASSERT_TRUE(!f.empty() && *end == '\0') << "not a number '" << f << "' in: " << line;
    }
    ASSERT_EQ(n, 7) << line;
    if (frames.empty() || v[0] != frames.back().first) frames.push_back({v[0], {}});
    ASSERT_EQ(v[1], std::floor(v[1])) << line;
    EXPECT_TRUE(frames.back().second.insert(static_cast<long>(v[1])).second) << "repeated id: " << line;
    EXPECT_TRUE(v[2] >= 0 && v[2] < 0.2) << "x outside [0, length): " << line;
    EXPECT_TRUE(v[3] >= 0 && v[3] <= 0.04) << "y outside [0, diameter]: " << line;
    ++rows;
  }
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(rows, 250);
  std::set<long> all_ids;
  for (long id = 0; id < 50; ++id) all_ids.insert(id);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    // Recorded at the first step at or after k * every: within one dt.
    EXPECT_NEAR(frames[k].first, 0.005 * static_cast<double>(k), dt) << "frame " << k;
    EXPECT_EQ(frames[k].second, all_ids) << "frame " << k;
  }
}

// frames.csv writes each frame's time to every digit: frames 5e-7 s apart
// (where six decimals made one time of two) read back as distinct times,
// each exactly the step count times dt that the run reached.
TEST_F(Sim, FrameTimesKeepEveryDigit) {
  std::string yaml = small_scene();
  yaml.replace(yaml.find("duration: 0.02"), 14, "duration: 2.0e-6");
  yaml.replace(yaml.find("every: 0.005"), 12, "every: 5.0e-7");
  const double dt = number_of(run_ok(yaml), "dt");
  ASSERT_LE(dt, 5e-7);
  std::set<double> times;
  for (const auto& line : lines_of(read_text(dir_ / "out/frames.csv")))
    if (line[0] != 't') times.insert(std::stod(line.substr(0, line.find(','))));
  ASSERT_EQ(times.size(), 5u);
  for (const double t : times) EXPECT_EQ(t, static_cast<double>(std::llround(t / dt)) * dt) << t;
}

TEST_F(Sim, WritesParaViewFilesForEveryFrame) {
  run_ok(small_scene());
  const std::string pvd = read_text(dir_ / "out/particles.pvd");
  static const std::regex dataset(R"re(<DataSet[^>]*file="([^"]+)")re");
  std::vector<std::string> files;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1].str());
  ASSERT_EQ(files.size(), 5u) << pvd;
  EXPECT_EQ(files.front(), "vtk/particles_00000.vtp");
  for (const std::string& f : files) {
    const std::string vtp = read_text(dir_ / "out" / f);
    ASSERT_FALSE(vtp.empty()) << f << " is missing or empty";
    EXPECT_TRUE(contains(vtp, "NumberOfPoints=\"50\"")) << f;
    for (const char* array : {"velocity", "omega", "id"})
      EXPECT_TRUE(contains(vtp, fmt::format("Name=\"{}\"", array))) << f << " has no array " << array;
  }
}

TEST_F(Sim, FrictionlessSceneHasNoFrictionStage) {
  const Json j = run_ok(small_scene("contact:\n  friction: 0\nwall:\n  friction: 0\n"));
  EXPECT_FALSE(stages(j).has_string("friction"));
}

TEST_F(Sim, RollingFrictionIsAStageWhenGiven) {
  const Json j = run_ok(small_scene("contact:\n  rolling_friction: 1.0e-4\n"));
  EXPECT_TRUE(stages(j).has_string("rolling_friction"));
}

TEST_F(Sim, NoRollingFrictionStageWithoutIt) {
  const Json j = run_ok(small_scene());
  EXPECT_FALSE(stages(j).has_string("rolling_friction"));
}

// A scene with gas flowing from t = 0.005 s: gas.csv has a header and one
// row per fluid cell (50 x 10) per frame; the stages name gas, porosity
// and drag; the ParaView output has the gas cells too.
TEST_F(Sim, GasSceneWritesGasCsvAndGasStages) {
  const Json j = run_ok(small_scene() + "gas:\n  velocity: 5.0\n  start: 0.005\n  cell: 4.0e-3\n");
  for (const char* stage : {"gas", "porosity", "drag"}) EXPECT_TRUE(stages(j).has_string(stage)) << stage;
  EXPECT_FALSE(stages(j).has_string("pressure_gradient_force"));
  const Json* stab = j.get("stability");
  ASSERT_TRUE(stab);
  EXPECT_EQ(stab->get("max_cfl")->kind, Json::Kind::number);
  const auto rows = lines_of(read_text(dir_ / "out/gas.csv"));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], "t,i,j,x,y,u,v,p,eps");
  EXPECT_EQ(rows.size(), 1u + 5u * 50u * 10u);  // 5 frames of 500 cells
  EXPECT_TRUE(fs::exists(dir_ / "out/gas.pvd"));
  EXPECT_TRUE(fs::exists(dir_ / "out/vtk/gas_00004.vti"));
  // After gas.start the inlet column carries the inlet velocity; before
  // it the gas is at rest.
  // (t is written to every digit: the frame's time within a step of t.)
  auto u_of = [&](double t, const std::string& cell) {
    for (std::size_t k = 1; k < rows.size(); ++k) {
      std::stringstream ss(rows[k]);
      std::string field;
      std::getline(ss, field, ',');
      if (std::abs(std::stod(field) - t) > 1e-9 || rows[k].find("," + cell + ",") != field.size()) continue;
      for (int c = 1; c < 6; ++c) std::getline(ss, field, ',');
      return std::stod(field);
    }
    ADD_FAILURE() << "no row at t = " << t << " for cell " << cell;
    return -1.0;
  };
  EXPECT_NEAR(u_of(0.02, "0,5"), 5.0, 0.5);
  EXPECT_EQ(u_of(0.0, "0,5"), 0.0);
}

TEST_F(Sim, SceneWithoutGasHasNoGasStagesNorGasCsv) {
  const Json j = run_ok(small_scene());
  for (const char* stage : {"gas", "porosity", "drag"}) EXPECT_FALSE(stages(j).has_string(stage)) << stage;
  EXPECT_FALSE(fs::exists(dir_ / "out/gas.csv"));
  EXPECT_EQ(j.get("stability")->get("max_cfl")->kind, Json::Kind::null);
}

// ---------------------------------------------------------------------------
// 4. Numerically unstable runs: exit 3, recorded as unstable with a reason.

void expect_unstable(const std::string& yaml, const std::string& why = "") {
  TempDir dir;
  const Result r = dir.run("sim " + shell_quote(dir.write("scene.yaml", yaml)) + " --out out");
  EXPECT_EQ(r.code, 3) << "stderr:\n" << r.err;
  EXPECT_TRUE(contains(r.err, "unstable")) << r.err;
  ASSERT_TRUE(fs::exists(dir / "out/summary.json"));
  const Json j = read_json(dir / "out/summary.json");
  ASSERT_TRUE(j.get("status"));
  EXPECT_EQ(j.get("status")->string, "unstable");
  const Json* reason = j.get("reason");
  ASSERT_TRUE(reason && reason->kind == Json::Kind::string) << "no \"reason\"";
  EXPECT_FALSE(reason->string.empty());
  EXPECT_TRUE(contains(reason->string, why)) << reason->string;
}

TEST(Cli, HeadOnAt1e4MetresPerSecondIsUnstable) {
  expect_unstable(
      "pipe:\n  orientation: horizontal\n  length: 0.2\ngravity: 0\n"
      "particles:\n  init: list\n  list:\n    - [0.09, 0.02, 1.0e4, 0, 0]\n    - [0.11, 0.02, -1.0e4, 0, 0]\n"
      "time:\n  duration: 0.001\n");
}

TEST(Cli, WallHitAt1e5MetresPerSecondIsUnstable) {
  expect_unstable(
      "pipe:\n  orientation: horizontal\n  length: 0.2\ngravity: 0\n"
      "particles:\n  init: list\n  list:\n    - [0.1, 0.02, 0, 1.0e5, 0]\n"
      "time:\n  duration: 0.001\n");
}

// ---------------------------------------------------------------------------
// 5. Quiet in logs

// The gas phase's own watch: a fluid step that cannot converge in its
// outer iterations, and a fluid step whose CFL is past the limit, stop the run.
TEST(Cli, GasThatDoesNotConvergeIsUnstable) {
  expect_unstable(small_scene() +
                      "gas:\n  velocity: 5.0\n  start: 0.0\n  outer_correctors: auto\n  max_iterations: 1\n"
                      "  tolerance: 1.0e-12\n",
                  "the gas step (piso) did not converge in 1 outer iterations");
}

TEST(Cli, GasCflPastTheLimitIsUnstable) {
  // 20 m/s through 4 mm cells every 5e-4 s: CFL 2.5, where the solver
  // still converges (at CFL 5 it diverges and is caught as non-finite).
  std::string scene = small_scene() + "gas:\n  velocity: 20.0\n  start: 0.0\n";
  scene.replace(scene.find("time:\n"), 6, "time:\n  fluid_dt: 5.0e-4\n");
  expect_unstable(scene, "fluid CFL");
}

// `pneumap query`: read-only SQL, CSV by default, table and JSON on
// request; a statement that writes fails and changes nothing.
TEST(Cli, QueryReadsAndCannotWrite) {
  TempDir dir;
  const std::string db_path = (dir / "r.sqlite").string();
  {
    pneumap::Database db(db_path, pneumap::Database::Mode::read_write);
    const auto study = db.ensure_study("demo", "study: demo");
    db.add_pending_runs(study, {{"gas.velocity=10", "horizontal", 10, 0.16, 1000, 2e-6, 1, "scene"},
                                {"gas.velocity=30", "horizontal", 30, 0.16, 1000, 2e-6, 1, "scene"}});
    db.set_expected(study, {{"gas.velocity=10", "dunes", "paper"}});
  }
  const Result overview = dir.run("query --db " + shell_quote(db_path));
  EXPECT_EQ(overview.code, 0) << overview.err;
  const auto lines = lines_of(overview.out);
  ASSERT_EQ(lines.size(), 3u) << overview.out;
  EXPECT_EQ(lines[0].rfind("study,case_key,orientation,gas_velocity,loading", 0), 0u) << lines[0];
  EXPECT_TRUE(contains(lines[1], "demo,gas.velocity=10,horizontal,10.0,0.16,1000,pending,,dunes")) << lines[1];
  const Result json = dir.run("query --db " + shell_quote(db_path) + " --format json 'SELECT case_key, gas_velocity FROM runs'");
  EXPECT_EQ(json.code, 0);
  EXPECT_TRUE(contains(json.out, "\"case_key\": \"gas.velocity=30\", \"gas_velocity\": 30.0")) << json.out;
  const Result table = dir.run("query --db " + shell_quote(db_path) + " --format table 'SELECT status FROM runs'");
  EXPECT_TRUE(contains(table.out, "status\n-------\npending")) << table.out;
  const Result write = dir.run("query --db " + shell_quote(db_path) + " 'DELETE FROM runs'");
  EXPECT_EQ(write.code, 2);
  EXPECT_TRUE(contains(write.err, "readonly") || contains(write.err, "read-only") || contains(write.err, "query_only"))
      << write.err;
  EXPECT_EQ(lines_of(dir.run("query --db " + shell_quote(db_path) + " 'SELECT * FROM runs'").out).size(), 3u);
  EXPECT_EQ(dir.run("query --db " + shell_quote((dir / "missing.sqlite").string())).code, 2);
}

// query --format table rounds figures to what they mean (loading to 3
// significant figures, seconds to 0.1 s); csv and json keep every digit.
TEST(Cli, QueryTableRoundsWhatCsvKeeps) {
  TempDir dir;
  const std::string db_path = (dir / "r.sqlite").string();
  {
    pneumap::Database db(db_path, pneumap::Database::Mode::read_write);
    const auto study = db.ensure_study("demo", "study: demo");
    db.add_pending_runs(study, {{"a", "horizontal", 10, 0.0800477808134679, 1000, 2.4e-6, 1, "scene"}});
    const auto run = db.claim_next(study);
    ASSERT_TRUE(run);
    pneumap::RunResult r;
    r.status = "done";
    r.wall_seconds = 9.326417799;
    db.finish(run->id, r);
  }
  const std::string sql = " 'SELECT loading, particles, dt, wall_seconds FROM runs'";
  const Result table = dir.run("query --db " + shell_quote(db_path) + " --format table" + sql);
  ASSERT_EQ(table.code, 0) << table.err;
  const auto lines = lines_of(table.out);
  ASSERT_EQ(lines.size(), 3u) << table.out;
  EXPECT_EQ(lines[2], "0.08     1000       2.4e-06  9.3") << table.out;
  const Result csv = dir.run("query --db " + shell_quote(db_path) + sql);
  EXPECT_TRUE(contains(csv.out, "0.0800477808134679,1000,2.4e-06,9.326417799")) << csv.out;
}

// `pneumap run`: a sweep runs every case once, a second start skips them.
TEST(Cli, RunRecordsEveryCaseAndResumes) {
  TempDir dir;
  dir.write("base.yaml", small_scene());
  const std::string study = dir.write("study.yaml", "study: tiny\nscene: base.yaml\n"
                                                    "sweep: {contact.friction: [0.1, 0.3], particles.count: [20, 40]}\n");
  const Result first = dir.run("run " + shell_quote(study) + " -j 2");
  EXPECT_EQ(first.code, 0) << first.err;
  pneumap::Database db((dir / "results/tiny.sqlite").string(), pneumap::Database::Mode::read_only);
  EXPECT_EQ(*db.query("SELECT COUNT(*) FROM runs WHERE status = 'done'").rows.at(0).at(0), "4");
  const std::string finished = *db.query("SELECT group_concat(finished) FROM runs").rows.at(0).at(0);
  EXPECT_GT(std::stoi(*db.query("SELECT COUNT(*) FROM metrics").rows.at(0).at(0)), 4 * 5);
  const Result again = dir.run("run " + shell_quote(study));
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(contains(again.err, "0 done, 0 unstable, 0 failed this time, 4 already recorded")) << again.err;
  EXPECT_EQ(*db.query("SELECT group_concat(finished) FROM runs").rows.at(0).at(0), finished);
  EXPECT_TRUE(fs::exists(dir / "results/tiny/contact.friction=0.3;particles.count=40/summary.json"));
  EXPECT_FALSE(contains(again.err, "warning")) << again.err;
  // The base scene edited: the recorded cases are kept, and the run says so.
  dir.write("base.yaml", small_scene("contact:\n  friction: 0.3\n  damping: 0.2\n"));
  const Result edited = dir.run("run " + shell_quote(study));
  EXPECT_EQ(edited.code, 0) << edited.err;
  EXPECT_TRUE(contains(edited.err, "warning: 4 cases recorded in results/tiny.sqlite")) << edited.err;
  EXPECT_TRUE(contains(edited.err, "4 already recorded")) << edited.err;
  // A bad study file: exit 2, naming the key.
  const Result bad = dir.run("run " + shell_quote(dir.write("bad.yaml", "study: bad\nscene: base.yaml\nsweep: {pipe.colour: [red]}\n")));
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "bad.yaml:3: sweep.pipe.colour")) << bad.err;
}

// A study's last case to start takes the cores no other case uses: a
// study of one case with -j 2 runs it on two threads, with -j 1 on one
// (summary.json's threads; the result is the same either way,
// tests/threads_test.cpp).
TEST(Cli, RunGivesALoneCaseTheSpareCores) {
  TempDir dir;
  dir.write("base.yaml", small_scene());
  const std::string one = dir.write("one.yaml", "study: one\nscene: base.yaml\nsweep: {contact.friction: [0.3]}\n");
  const Result lone = dir.run("run " + shell_quote(one) + " -j 2 --quiet");
  ASSERT_EQ(lone.code, 0) << lone.err;
  EXPECT_EQ(number_of(read_json(dir / "results/one/contact.friction=0.3/summary.json"), "threads"), 2);
  // -j 1 into another database (the case folder, named for the study, is
  // written again).
  const Result serial = dir.run("run " + shell_quote(one) + " -j 1 --quiet --db results/one-j1.sqlite");
  ASSERT_EQ(serial.code, 0) << serial.err;
  EXPECT_EQ(number_of(read_json(dir / "results/one/contact.friction=0.3/summary.json"), "threads"), 1);
}

// A sweep starts its costliest case first (study/run/case_cost.hpp), so
// that it does not end with its longest case running alone: with one job
// the cases finish in the order of their particle counts, largest first,
// not in the study file's order.
TEST(Cli, RunStartsTheCostliestCaseFirst) {
  TempDir dir;
  dir.write("base.yaml", "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
                         "particles: {count: 20, init: random}\ntime: {duration: 0.02}\noutput: {every: 0.01}\n");
  const std::string study =
      dir.write("order.yaml", "study: order\nscene: base.yaml\nsweep: {particles.count: [20, 80, 40]}\n");
  const Result r = dir.run("run " + shell_quote(study) + " -j 1");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t first = r.err.find("particles.count=80: done"), second = r.err.find("particles.count=40: done"),
                    third = r.err.find("particles.count=20: done");
  ASSERT_NE(first, std::string::npos) << r.err;
  ASSERT_NE(second, std::string::npos) << r.err;
  ASSERT_NE(third, std::string::npos) << r.err;
  EXPECT_LT(first, second) << r.err;
  EXPECT_LT(second, third) << r.err;
}

// A sweep killed with SIGKILL part-way, then started again, ends with
// every case done exactly once and none that was done run again.
TEST(Cli, RunKilledPartWayResumesWithNothingLost) {
  TempDir dir;
  dir.write("base.yaml", "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
                         "particles: {count: 300, init: random}\ntime: {duration: 0.3}\noutput: {every: 0.1}\n");
  const std::string study = dir.write("study.yaml", "study: killed\nscene: base.yaml\n"
                                                    "sweep: {particles.seed: [1, 2, 3, 4, 5, 6]}\n");
  const std::string db_path = (dir / "results/killed.sqlite").string();
  const int pid = start_in_background(dir, "run " + shell_quote(study) + " -j 1 --quiet", "/dev/null");
  ASSERT_GT(pid, 0);
  // Wait for the first case to be recorded, then kill the sweep mid-way.
  int done = wait_for_runs(db_path, "done", 1, 30);
  ASSERT_GE(done, 1);
  ::kill(pid, SIGKILL);
  wait_until_gone(pid);
  std::string before;
  {
    pneumap::Database db(db_path, pneumap::Database::Mode::read_only);
    const auto r = db.query("SELECT COUNT(*) FROM runs WHERE status = 'done'");
    done = std::stoi(*r.rows.at(0).at(0));
    before = db.query("SELECT group_concat(case_key || finished) FROM runs WHERE status = 'done'").rows.at(0).at(0).value_or("");
  }
  ASSERT_LT(done, 6) << "the sweep finished before it was killed: make the cases longer";
  const Result again = dir.run("run " + shell_quote(study) + " -j 2");
  EXPECT_EQ(again.code, 0) << again.err;
  pneumap::Database db(db_path, pneumap::Database::Mode::read_only);
  EXPECT_EQ(*db.query("SELECT COUNT(*) FROM runs").rows.at(0).at(0), "6");
  EXPECT_EQ(*db.query("SELECT COUNT(*) FROM runs WHERE status = 'done'").rows.at(0).at(0), "6");
  // the cases done before the kill were not run again: same finish times
  const std::string after =
      db.query("SELECT group_concat(case_key || finished) FROM runs WHERE status = 'done'").rows.at(0).at(0).value_or("");
  for (std::size_t start = 0, end; start < before.size(); start = end + 1) {
    end = before.find(',', start);
    if (end == std::string::npos) end = before.size();
    EXPECT_TRUE(contains(after, before.substr(start, end - start))) << before.substr(start, end - start);
  }
  EXPECT_TRUE(contains(again.err, std::to_string(6 - done) + " done")) << again.err;
}

// Two sweeps writing one database at the same time both finish with all
// their cases, and a third study's cases do not mix with theirs.
TEST(Cli, TwoSweepsShareOneDatabase) {
  TempDir dir;
  dir.write("base.yaml", "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
                         "particles: {count: 100, init: random}\ntime: {duration: 0.05}\noutput: {every: 0.05}\n");
  const std::string a = dir.write("a.yaml", "study: a\nscene: base.yaml\nsweep: {particles.seed: [1, 2, 3, 4]}\n");
  const std::string b = dir.write("b.yaml", "study: b\nscene: base.yaml\nsweep: {particles.seed: [5, 6, 7, 8]}\n");
  const std::string db = (dir / "shared.sqlite").string();
  // Each run's exit code and stderr in its own file, for the message if one fails.
  const std::string cmd = fmt::format(
      "cd {0} && ({1} run {2} --db {4} -j 1 --quiet 2>err1.txt; echo $? >rc1.txt) & "
      "(cd {0} && {1} run {3} --db {4} -j 1 --quiet 2>err2.txt; echo $? >rc2.txt) & "
      "(cd {0} && {1} run {2} --db {4} -j 1 --quiet 2>err3.txt; echo $? >rc3.txt) & wait",
      shell_quote(dir.path().string()), shell_quote(PNEUMAP_BINARY), shell_quote(a), shell_quote(b), shell_quote(db));
  ASSERT_EQ(std::system(("(" + cmd + ") >/dev/null 2>&1 </dev/null").c_str()), 0);
  for (int k = 1; k <= 3; ++k) {
    const std::string rc = read_text(dir / ("rc" + std::to_string(k) + ".txt"));
    ASSERT_EQ(rc, "0\n") << "run " << k << " exited " << rc << ": " << read_text(dir / ("err" + std::to_string(k) + ".txt"));
  }
  pneumap::Database d(db, pneumap::Database::Mode::read_only);
  EXPECT_EQ(*d.query("SELECT COUNT(*) FROM runs WHERE status = 'done'").rows.at(0).at(0), "8");
  // two sweeps of study a at once ran each of its cases once
  EXPECT_EQ(*d.query("SELECT COUNT(DISTINCT case_key) FROM runs r JOIN studies s ON s.id = r.study_id "
                     "WHERE s.name = 'a'").rows.at(0).at(0), "4");
  EXPECT_EQ(*d.query("SELECT COUNT(*) FROM metrics WHERE name = 'steps'").rows.at(0).at(0), "8");
}

// Ctrl-C: the sweep stops, the cases in flight go back to pending, and a
// later start finishes them.
TEST(Cli, InterruptedSweepPutsCasesInFlightBack) {
  TempDir dir;
  dir.write("base.yaml", "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
                         "particles: {count: 300, init: random}\ntime: {duration: 0.5}\noutput: {every: 0.5}\n");
  const std::string study = dir.write("study.yaml", "study: ctrlc\nscene: base.yaml\nsweep: {particles.seed: [1, 2]}\n");
  const int pid = start_in_background(dir, "run " + shell_quote(study) + " -j 2", (dir / "err.txt").string());
  ASSERT_GT(pid, 0);
  const std::string db_path = (dir / "results/ctrlc.sqlite").string();
  ASSERT_EQ(wait_for_runs(db_path, "running", 2, 10), 2);
  ::kill(pid, SIGINT);
  wait_until_gone(pid);
  EXPECT_TRUE(contains(read_text(dir / "err.txt"), "went back to pending")) << read_text(dir / "err.txt");
  {
    pneumap::Database db(db_path, pneumap::Database::Mode::read_only);
    EXPECT_EQ(*db.query("SELECT COUNT(*) FROM runs WHERE status = 'pending'").rows.at(0).at(0), "2");
  }
  EXPECT_EQ(dir.run("run " + shell_quote(study) + " --quiet").code, 0);
  pneumap::Database db(db_path, pneumap::Database::Mode::read_only);
  EXPECT_EQ(*db.query("SELECT COUNT(*) FROM runs WHERE status = 'done'").rows.at(0).at(0), "2");
}

TEST(Cli, QuietSimPrintsNothingOnStderr) {
  TempDir dir;
  const Result r = dir.run("sim " + shell_quote(dir.write("scene.yaml", small_scene())) + " --out out --quiet");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
}

TEST(Cli, SimShowsNoProgressWhenStderrIsNotATerminal) {
  TempDir dir;
  const Result r = dir.run("sim " + shell_quote(dir.write("scene.yaml", small_scene())) + " --out out");
  EXPECT_EQ(r.code, 0);
  EXPECT_FALSE(contains(r.err, "\r")) << "a progress line went to a non-terminal stderr:\n" << r.err;
  EXPECT_LE(lines_of(r.err).size(), 1u) << r.err;
}

// ---------------------------------------------------------------------------
// 6. --version

TEST(Cli, VersionPrintsNameAndVersion) {
  TempDir dir;
  const Result r = dir.run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(contains(r.out, "pneumap")) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(\b[0-9]+\.[0-9]+(\.[0-9]+)?\b)"))) << r.out;
}

}  // namespace
