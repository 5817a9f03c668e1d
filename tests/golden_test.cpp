// Golden (saved-output) regression tests, the way LAMMPS' force-style tests
// work: every tests/golden/*.yaml is a small scene, a step count, the
// per-particle state and last-step forces the engine gave when the file was
// generated, and a tolerance. Replaying each file guards the engine's
// numbers as a whole (contact law, friction, cohesion, rolling friction,
// walls, contact onset, both integrators, periodic ends, the gas coupling)
// against unintended change: a refactor must reproduce them to the file's
// tolerance, a deliberate physics change regenerates them
// (PNEUMAP_GOLDEN_UPDATE=1, see tests/golden/README.md) and says so in its
// commit message.
//
// One test per file, named after it (Golden/GoldenCase.Matches/<file>). A
// file without an expected block fails, and so does an empty folder.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "golden_case.hpp"

namespace pneumap::test::golden {
namespace {

namespace fs = std::filesystem;

fs::path golden_folder() { return fs::path(PNEUMAP_SOURCE_DIR) / "tests" / "golden"; }

std::vector<std::string> case_files() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(golden_folder(), ec))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool update_requested() {
  const char* v = std::getenv("PNEUMAP_GOLDEN_UPDATE");
  return v && std::string(v) == "1";
}

// A test name from a file name: letters, digits and underscores only.
std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).stem().string();
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

TEST(GoldenFolder, HasCases) {
  EXPECT_FALSE(case_files().empty()) << "no *.yaml cases in " << golden_folder();
}

class GoldenCase : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenCase, Matches) {
  const fs::path path = golden_folder() / GetParam();
  try {
    const Case c = read_case(path);
    const std::vector<Row> got = replay(c, path);
    if (update_requested()) {
      write_expected(path, got);
      GTEST_SKIP() << c.name << ": UPDATED the expected block of " << path << " (PNEUMAP_GOLDEN_UPDATE=1), not checked";
    }
    ASSERT_TRUE(c.expected.has_value())
        << c.name << ": " << path << " has no expected block; generate it with PNEUMAP_GOLDEN_UPDATE=1";
    for (const std::string& problem : compare(c, *c.expected, got)) ADD_FAILURE() << problem;
  } catch (const CaseError& e) {
    FAIL() << e.what();
  } catch (const std::exception& e) {
    FAIL() << GetParam() << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenCase, ::testing::ValuesIn(case_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GoldenCase);  // an empty folder fails GoldenFolder.HasCases instead

}  // namespace
}  // namespace pneumap::test::golden
