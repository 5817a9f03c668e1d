// The user documentation and the parsers stay in step: every key the scene
// parser accepts is documented in docs/scene.md and every key documented
// there is accepted; the same for the study file and docs/study.md.
//
// A documented key is a Markdown table row whose first cell is the full
// dotted key in backticks and nothing else:
//   | `contact.stiffness` | 5.0e3 | N/m | ... |
// Keys are lower case letters, digits and '_', joined by dots. Rows for
// free-form entries (a swept scene path) use a placeholder in capitals,
// `sweep.PATH`, which is not a key and is not counted.
//
// The accepted keys come from the parsers' own key tables
// (scene_file_keys(), study_file_keys()); a further test checks that the
// scene reader really takes each of them, so the list cannot drift from
// what the reader does.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "study/input/scene_file.hpp"
#include "study/input/study_file.hpp"

namespace pneumap {
namespace {

// The documented keys of a Markdown file, in the order they appear; a key
// documented twice is listed twice (and the test says so).
std::vector<std::string> documented_keys(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  static const std::regex row(R"(^\s*\|\s*`([a-z][a-z0-9_]*(\.[a-z][a-z0-9_]*)*)`\s*\|)");
  std::vector<std::string> keys;
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, row)) keys.push_back(m[1]);
  return keys;
}

std::string listed(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

// What `a` has and `b` has not.
std::vector<std::string> missing_from(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const std::set<std::string> in_b(b.begin(), b.end());
  std::vector<std::string> out;
  for (const std::string& k : a)
    if (!in_b.count(k)) out.push_back(k);
  return out;
}

std::vector<std::string> duplicates(const std::vector<std::string>& keys) {
  std::set<std::string> seen;
  std::vector<std::string> out;
  for (const std::string& k : keys)
    if (!seen.insert(k).second) out.push_back(k);
  return out;
}

const std::string scene_doc = PNEUMAP_SOURCE_DIR "/docs/scene.md";
const std::string study_doc = PNEUMAP_SOURCE_DIR "/docs/study.md";

TEST(DocsKeys, SceneDocIsReadAndHasKeys) {
  const std::vector<std::string> documented = documented_keys(scene_doc);
  EXPECT_GE(documented.size(), 40u) << "the convention matched too few rows in " << scene_doc;
  EXPECT_TRUE(duplicates(documented).empty()) << "documented twice: " << listed(duplicates(documented));
}

TEST(DocsKeys, EverySceneKeyIsDocumented) {
  const std::vector<std::string> missing = missing_from(scene_file_keys(), documented_keys(scene_doc));
  EXPECT_TRUE(missing.empty()) << "accepted by the scene parser, not in docs/scene.md: " << listed(missing);
}

TEST(DocsKeys, EveryDocumentedSceneKeyIsAccepted) {
  const std::vector<std::string> extra = missing_from(documented_keys(scene_doc), scene_file_keys());
  EXPECT_TRUE(extra.empty()) << "documented in docs/scene.md, not accepted by the scene parser: " << listed(extra);
}

TEST(DocsKeys, StudyDocIsReadAndHasKeys) {
  const std::vector<std::string> documented = documented_keys(study_doc);
  EXPECT_GE(documented.size(), 5u) << "the convention matched too few rows in " << study_doc;
  EXPECT_TRUE(duplicates(documented).empty()) << "documented twice: " << listed(duplicates(documented));
}

TEST(DocsKeys, EveryStudyKeyIsDocumented) {
  const std::vector<std::string> missing = missing_from(study_file_keys(), documented_keys(study_doc));
  EXPECT_TRUE(missing.empty()) << "accepted by the study parser, not in docs/study.md: " << listed(missing);
}

TEST(DocsKeys, EveryDocumentedStudyKeyIsAccepted) {
  const std::vector<std::string> extra = missing_from(documented_keys(study_doc), study_file_keys());
  EXPECT_TRUE(extra.empty()) << "documented in docs/study.md, not accepted by the study parser: " << listed(extra);
}

// scene_file_keys() is what the reader takes: each key, given a value of
// the wrong kind (a mapping), is refused for its value, never as unknown.
TEST(DocsKeys, SceneFileKeysAreWhatTheReaderTakes) {
  for (const std::string& key : scene_file_keys()) {
    YAML::Node root(YAML::NodeType::Map);
    const std::size_t dot = key.find('.');
    YAML::Node wrong(YAML::NodeType::Map);
    wrong["x"] = 1;
    if (dot == std::string::npos) {
      root[key] = wrong;
    } else {
      root[key.substr(0, dot)][key.substr(dot + 1)] = wrong;
    }
    try {
      (void)scene_from_yaml(root, "keys.yaml", "");
      ADD_FAILURE() << key << ": a mapping as its value was accepted";
    } catch (const SceneInputError& e) {
      for (const InputError& err : e.errors)
        EXPECT_FALSE(err.key == key && err.message.starts_with("unknown key")) << key << ": " << err.format();
    }
  }
}

// The check above can fail: a key the reader does not take is refused as
// unknown under its dotted name.
TEST(DocsKeys, TheReaderRefusesAKeyNotListed) {
  YAML::Node root(YAML::NodeType::Map);
  root["pipe"]["no_such_key"] = 1;
  try {
    (void)scene_from_yaml(root, "keys.yaml", "");
    FAIL() << "pipe.no_such_key was accepted";
  } catch (const SceneInputError& e) {
    const bool unknown = std::any_of(e.errors.begin(), e.errors.end(), [](const InputError& err) {
      return err.key == "pipe.no_such_key" && err.message.starts_with("unknown key");
    });
    EXPECT_TRUE(unknown) << e.what();
  }
}

}  // namespace
}  // namespace pneumap
