#pragma once
// What `pneumap check STUDY` prints: the study validated as `pneumap run`
// would (every case resolved, every error at once), then one row per case
// of the figures that decide its cost and stability.

#include <string>

#include "study/input/study_file.hpp"

namespace pneumap {

// A YAML file whose top level has `study:` (a study file, not a scene).
bool is_study_file(const std::string& path);

std::string study_check_report(const Study& study);

}  // namespace pneumap
