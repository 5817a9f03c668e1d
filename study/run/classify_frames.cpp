#include "study/run/classify_frames.hpp"

#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <stdexcept>

#include "study/output/frames_file.hpp"
#include "study/output/json_writer.hpp"
#include "study/input/scene_file.hpp"

namespace pneumap {

PipeGeometry pipe_geometry(const SceneParams& s) {
  PipeGeometry p;
  p.horizontal = s.pipe.orientation == Orientation::horizontal;
  p.length = s.pipe.length;
  p.diameter = s.pipe.diameter;
  p.particle_diameter = s.particles.diameter;
  p.periodic = s.pipe.ends == Ends::periodic || (s.pipe.ends == Ends::closed_until_gas && s.gas.enabled);
  return p;
}

double default_classify_from(const SceneParams& s) { return s.gas.enabled ? s.gas.start : 0.0; }

namespace {

// Feeds `take` every frame of `frames_path` at t >= from, in time order,
// its particles checked against the pipe; throws as classify_frames_file
// says (a bad row, a particle outside the pipe, no frame at t >= from).
template <class Take>
void read_frames(const std::string& frames_path, const PipeGeometry& pipe, double from, Take take) {
  FramesCsvReader reader(frames_path);
  std::vector<InputError> errors;
  FrameRows rows;
  Frame frame;
  double first_t = NAN, last_t = NAN;
  int taken = 0;
  while (reader.next(rows)) {
    if (std::isnan(first_t)) first_t = rows.t;
    last_t = rows.t;
    if (rows.t < from - 1e-9) continue;  // times are written to 1e-6 s
    frame.t = rows.t;
    frame.particles.clear();
    for (const FrameRow& r : rows.rows) {
      const ParticleRecord p{r.id, r.p.x, r.p.y, r.p.vx, r.p.vy};
      if (const std::string why = outside_pipe(p, pipe); !why.empty()) {
        if (errors.size() < 20) errors.push_back({frames_path, r.line, "", why});
        continue;
      }
      frame.particles.push_back(p);
    }
    if (errors.empty()) {
      take(frame);
      ++taken;
    }
  }
  errors.insert(errors.begin(), reader.errors().begin(), reader.errors().end());
  if (errors.empty() && taken == 0) {
    const std::string span = std::isnan(first_t) ? std::string("it has none")
                                                 : fmt::format("its frames run from t = {:g} to {:g} s", first_t, last_t);
    errors.push_back({frames_path, 0, "--from", fmt::format("no frame at t >= {:g} s to classify ({})", from, span)});
  }
  if (!errors.empty()) throw SceneInputError(std::move(errors));
}

}  // namespace

Classification classify_frames_file(const std::string& frames_path, const PipeGeometry& pipe, double from) {
  RegimeClassifier classifier(pipe);
  read_frames(frames_path, pipe, from, [&](const Frame& f) { classifier.add(f); });
  return classifier.result();
}

std::vector<Classification> labels_over_time(const std::string& frames_path, const PipeGeometry& pipe, double from,
                                             double width) {
  if (!(width > 0)) throw std::invalid_argument("labels_over_time: the window must be longer than 0 s");
  std::vector<Classification> windows;
  std::optional<RegimeClassifier> current;
  long window = -1;
  read_frames(frames_path, pipe, from, [&](const Frame& f) {
    // A frame on a window's edge (to rounding) opens the next window.
    const long k = static_cast<long>(std::floor((f.t - from) / width + 1e-6));
    if (k != window) {
      if (current) windows.push_back(current->result());
      current.emplace(pipe);
      window = k;
    }
    current->add(f);
  });
  if (current) windows.push_back(current->result());
  return windows;
}

std::string classification_text(const Classification& c) {
  std::string out = fmt::format("classifier: {} {}\nframes: {} (t = {:g} to {:g} s)\n", classifier_name,
                                classifier_version, c.frames, c.window_start, c.window_end);
  // Counts whole, the rest to three significant digits, as the statistics
  // mean; --json keeps every digit.
  for (const auto& [name, value] : c.statistics)
    out += std::isfinite(value) && value == std::round(value) && std::abs(value) < 1e9
               ? fmt::format("{}: {}\n", name, static_cast<long long>(value))
               : fmt::format("{}: {:.3g}\n", name, value);
  out += fmt::format("reason: {}\n{}\n", c.reason, c.regime);
  return out;
}

std::string classification_json(const Classification& c) {
  JsonWriter j;
  j.begin_object();
  j.field("regime", c.regime);
  j.field("confidence", c.confidence);
  j.field("classifier", classifier_name);
  j.field("classifier_version", classifier_version);
  j.field("reason", c.reason);
  j.field("frames", c.frames);
  j.field("window_start", c.window_start);
  j.field("window_end", c.window_end);
  j.begin_object("statistics");
  for (const auto& [name, value] : c.statistics) j.field(name.c_str(), value);
  j.end_object();
  j.begin_array("axial_profile");
  for (double v : c.mean.axial_profile) j.field(nullptr, v);
  j.end_array();
  j.begin_array("transverse_profile");
  for (double v : c.mean.transverse_profile) j.field(nullptr, v);
  j.end_array();
  j.end_object();
  return j.str();
}

}  // namespace pneumap
