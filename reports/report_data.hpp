#pragma once
// What a report draws from: a study's runs as the database holds them,
// each with the pipe its scene describes, and the regimes' styles.

#include <string>
#include <vector>

#include "db/database.hpp"

namespace pneumap {

struct PipeView {
  bool horizontal = true;
  double length = 1.0, diameter = 0.04;  // m (the scene file's defaults)
  double particle_diameter = 2.8e-3;     // m
};

// The pipe of a run's stored scene text (the keys a report needs only).
PipeView pipe_of_scene(const std::string& scene_text);

struct ReportStudy {
  std::int64_t id = 0;
  std::string name;
  std::vector<StudyRun> runs;
  std::vector<PipeView> pipes;  // per run
};

// How a regime (or a run without one) is drawn: gnuplot point types for
// the filled (project) and open (expected) markers, and a colour.
struct RegimeStyle {
  const char* name;
  int filled, open;
  const char* colour;
};

// The regimes in legend order, then "unclassified" and the runs without a
// label ("unstable", "still to run" of a sweep in progress, "no result").
const std::vector<RegimeStyle>& regime_styles();
// A run of a sweep in progress: pending, running, or stopped (it goes on
// at the next `pneumap run`).
bool still_to_run(const StudyRun& r);
// The style of a run: its regime, or "unstable" / "still to run" / "no
// result" by status.
const RegimeStyle& style_of(const StudyRun& r);
const RegimeStyle& style_of_regime(const std::string& regime);  // "" -> "no result"

// A file name for a case key ("gas.velocity=10;particles.loading=0.08").
std::string file_stem(const std::string& case_key);

// Numbers as the reports write them into data: shortest round-trip form.
std::string number(double v);
// Numbers as a reader sees them (titles, tics, tables): 3 significant
// digits, so a loading of 0.0800478 (the count's) reads 0.08.
std::string shown(double v);

}  // namespace pneumap
