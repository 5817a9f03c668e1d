// The report's stability map (reports/stability_map.hpp): which studies
// get one, the critical-dt line it draws and where each case's marker goes.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "reports/stability_map.hpp"
#include "temp_folder.hpp"

namespace {

using namespace pneumap::test;

// Table 1 but for the spring, a settling bed of 200; dt as stored, with
// run_above_critical_dt as studies/stability-map.yaml stores it.
std::string stored_scene(double stiffness, double dt) {
  return fmt::format(
      "pipe: {{orientation: horizontal, length: 0.1, diameter: 0.04}}\n"
      "particles: {{count: 200, init: block}}\ncontact: {{stiffness: {}}}\n"
      "time: {{duration: 0.005, dt: {}, run_above_critical_dt: true}}\noutput: {{every: 0.001}}\n",
      stiffness, dt);
}

// Table 1's critical dt at 5e5 N/m (`pneumap check`), and its scaling: a
// linear spring's limit goes as 1/sqrt(k).
constexpr double critical_at_5e5 = 1.11949676e-6;
double critical_of(double k) { return critical_at_5e5 * std::sqrt(5e5 / k); }

pneumap::StudyRun run(double k, double dt, const char* status) {
  pneumap::StudyRun r;
  r.case_key = fmt::format("contact.stiffness={};time.dt={}", k, dt);
  r.status = status;
  r.orientation = "horizontal";
  r.scene = stored_scene(k, dt);
  return r;
}

// The .dat file's blocks by the words after "# block N: ", rows as text.
std::map<std::string, std::vector<std::string>> blocks_of(const std::string& dat) {
  std::map<std::string, std::vector<std::string>> out;
  std::string current;
  for (const std::string& l : lines_of(dat)) {
    if (l.rfind("# block ", 0) == 0) current = l.substr(l.find(": ") + 2);
    else if (!l.empty() && l[0] != '#') out[current].push_back(l);
  }
  return out;
}

TEST(StabilityMap, CriticalDtOfAStoredSceneIgnoresItsOwnDt) {
  // dt 1e-5 s is fine at 5e3 N/m but above the limit at 5e7: the stored
  // dt must not make the scene refused when the line is computed.
  const auto c = pneumap::critical_dt_at(stored_scene(5e3, 1e-5), 5e7);
  ASSERT_TRUE(c);
  EXPECT_NEAR(*c, critical_of(5e7), 1e-6 * critical_of(5e7));
  EXPECT_NEAR(*pneumap::critical_dt_at(stored_scene(5e3, 1e-5), 5e5), critical_at_5e5, 1e-6 * critical_at_5e5);
}

TEST(StabilityMap, OnlyForStudiesSweepingStiffnessAndDt) {
  TempFolder dir;
  pneumap::ReportStudy study;
  study.name = "velocities";
  pneumap::StudyRun r = run(5e3, 1e-6, "done");
  r.case_key = "gas.velocity=10;time.dt=1e-06";
  study.runs = {r};
  EXPECT_FALSE(pneumap::stability_map(study, dir.path().string()));
}

TEST(StabilityMap, DrawsTheLawsLineAndEachCaseByStatus) {
  TempFolder dir;
  pneumap::ReportStudy study;
  study.name = "map";
  study.runs = {run(5e3, 1e-6, "done"), run(5e5, 1e-6, "unstable"), run(5e7, 1e-8, "done"),
                run(5e7, 1e-7, "failed")};
  const auto f = pneumap::stability_map(study, dir.path().string());
  ASSERT_TRUE(f);
  EXPECT_EQ(f->stem, "stability-map");
  EXPECT_TRUE(contains(f->caption, "run_above_critical_dt")) << f->caption;
  EXPECT_TRUE(fs::exists(dir / "stability-map.gp"));
  const auto blocks = blocks_of(read_text(dir / "stability-map.dat"));

  const auto line = blocks.find("critical dt of the contact law (stiffness N/m, critical dt s)");
  ASSERT_NE(line, blocks.end());
  ASSERT_GE(line->second.size(), 20u);
  double k_min = 1e300, k_max = 0;
  for (const std::string& row : line->second) {
    double k = 0, c = 0;
    ASSERT_EQ(std::sscanf(row.c_str(), "%lf %lf", &k, &c), 2) << row;
    EXPECT_NEAR(c, critical_of(k), 1e-6 * critical_of(k)) << row;
    k_min = std::min(k_min, k);
    k_max = std::max(k_max, k);
  }
  EXPECT_LT(k_min, 5e3);  // the line spans every case's stiffness
  EXPECT_GT(k_max, 5e7);

  const auto ok = blocks.find("cases ok (stiffness N/m, dt s, case, status)");
  const auto unstable = blocks.find("cases unstable (stiffness N/m, dt s, case, status)");
  const auto failed = blocks.find("cases failed (stiffness N/m, dt s, case, status)");
  ASSERT_NE(ok, blocks.end());
  ASSERT_NE(unstable, blocks.end());
  ASSERT_NE(failed, blocks.end());
  EXPECT_EQ(ok->second.size(), 2u);
  ASSERT_EQ(unstable->second.size(), 1u);
  EXPECT_EQ(unstable->second[0].rfind("500000 1e-06 ", 0), 0u) << unstable->second[0];
  ASSERT_EQ(failed->second.size(), 1u);
  EXPECT_EQ(failed->second[0].rfind("50000000 1e-07 ", 0), 0u) << failed->second[0];
}

}  // namespace
