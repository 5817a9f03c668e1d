#pragma once
// Regime labels from concentration statistics (the paper's Results section
// are the definitions; thresholds.hpp holds every number):
//
//   vertical    plug         one dense cluster across the pipe carries most of the solids
//               dispersed    nearly all in suspension, spread along the pipe
//   horizontal  slug         one dense cluster spanning the cross-section carries most of the solids
//               dunes        separate lasting heaps on the lower wall, much of the solids
//                            suspended above them
//               stratified   a thin layer along most of the lower wall under a
//                            suspension that thins upwards
//               homogeneous  nearly all in suspension, spread along the pipe
//   either      unclassified the evidence fits none of these, or is too weak
//
// A window of frames is labelled from the means of its frames' statistics;
// the confidence is the share of its frames that, labelled alone, agree.

#include <string>
#include <utility>
#include <vector>

#include "classifiers/frame_statistics.hpp"
#include "classifiers/frames.hpp"

namespace pneumap {

inline constexpr const char* classifier_name = "concentration";
inline constexpr const char* classifier_version = "2";  // 2: stratified also from the transverse profile (a saltating layer)

struct Decision {
  std::string regime;
  std::string reason;  // one line: the figures that decided it
};

// `persistence`: the share of dense-region particles still in one a frame
// later (NaN when unknown, as for a single frame).
Decision decide_regime(const FrameStatistics& s, double persistence, const PipeGeometry& pipe);

struct Classification {
  std::string regime = "unclassified";
  std::string reason;
  double confidence = 0;  // share of the frames whose own label agrees
  int frames = 0;
  double window_start = 0, window_end = 0;  // s, first and last frame
  double persistence = 0;                   // NaN when unknown
  FrameStatistics mean;                     // window means (profiles too)
  // Named window figures, the database's metrics: every statistic above.
  std::vector<std::pair<std::string, double>> statistics;
  // Per frame: (name, t, value) of the main statistics, the database's series.
  struct Point {
    std::string name;
    double t, value;
  };
  std::vector<Point> series;
};

// Labels a window of frames fed one at a time, in time order; keeps only
// each frame's statistics, not the frame.
class RegimeClassifier {
 public:
  explicit RegimeClassifier(PipeGeometry pipe) : pipe_(pipe) {}
  // Throws std::invalid_argument when a particle lies outside the pipe.
  void add(const Frame& frame);
  int frames() const { return static_cast<int>(frames_.size()); }
  // Throws std::logic_error when no frame was added.
  Classification result() const;

  // The frames' statistics and the persistence sums, for a run's
  // checkpoint (engine/state_archive.hpp).
  template <class Archive>
  void checkpoint(Archive& a) {
    a.section("classifier");
    a.io(frames_), a.io(persisting_), a.io(dense_before_);
  }

 private:
  PipeGeometry pipe_;
  std::vector<FrameStatistics> frames_;
  long long persisting_ = 0, dense_before_ = 0;  // persistence sums over consecutive frames
};

}  // namespace pneumap
