#pragma once
// `pneumap classify` and the study runner's labels: a scene's pipe as the
// classifiers see it, frames.csv fed to a RegimeClassifier, and the
// classification as text or JSON.

#include <string>
#include <vector>

#include "classifiers/regime.hpp"
#include "engine/params.hpp"

namespace pneumap {

// The pipe of a scene, with its ends as they are while the gas flows
// (closed_until_gas wraps once the gas is on).
PipeGeometry pipe_geometry(const SceneParams& s);

// Where classification starts by default: when the gas starts (the
// settling before it is not conveying), or 0 for a scene without gas.
double default_classify_from(const SceneParams& s);

// Classifies the frames of `frames_path` at t >= from. Throws
// SceneInputError for a bad file, a particle outside the pipe (file and
// line), or a window with no frame in it (key --from).
Classification classify_frames_file(const std::string& frames_path, const PipeGeometry& pipe, double from);

// The label over time: the frames at t >= from cut into consecutive
// windows of `width` seconds (the first opening at `from`), each labelled
// alone as classify_frames_file labels its one window (window_start and
// window_end are its first and last frame). Throws as that does.
std::vector<Classification> labels_over_time(const std::string& frames_path, const PipeGeometry& pipe, double from,
                                             double width);

// "name: value" lines, the reason, and the regime alone on the last line.
std::string classification_text(const Classification& c);
// The label, confidence, classifier, reason, every statistic and the mean profiles.
std::string classification_json(const Classification& c);

}  // namespace pneumap
