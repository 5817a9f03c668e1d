#pragma once
// Scene files written by a test into a folder of its own, and the errors a
// bad one is refused with.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "study/input/scene_file.hpp"
#include "temp_folder.hpp"

namespace pneumap::test {

class SceneFile : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) { return folder_.write(name, text); }
  SceneParams load(const std::string& yaml) { return load_scene(write("scene.yaml", yaml)); }

  // The errors a scene is refused with (a test failure if it is accepted).
  std::vector<InputError> errors_of(const std::string& yaml) {
    try {
      load(yaml);
    } catch (const SceneInputError& e) {
      return e.errors;
    }
    ADD_FAILURE() << "the scene was accepted:\n" << yaml;
    return {};
  }

  // The one error on `key`; a test failure listing all errors if there is none.
  InputError error_on(const std::string& yaml, const std::string& key) {
    const std::vector<InputError> errors = errors_of(yaml);
    std::string all;
    for (const InputError& e : errors) {
      if (e.key == key) return e;
      all += e.format() + "\n";
    }
    ADD_FAILURE() << "no error on " << key << "; errors:\n" << all;
    return {};
  }

  TempFolder folder_;
};

}  // namespace pneumap::test
