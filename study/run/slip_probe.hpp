#pragma once
// A run of one particle in a gas stream is a drag experiment: the slip
// between the gas it sees and its own axial velocity, once it has reached
// its terminal speed, is what the drag law balances against its weight
// (m g = beta(slip) slip; tests/drag_law_test.cpp solves it for each law).
// The probe averages the slip over every step of the run's last quarter
// (time from 0.75 duration), the run's `terminal_slip` metric: the
// reference of a convergence study over the gas settings
// (studies/convergence-terminal-slip.yaml).

#include <string>
#include <utility>
#include <vector>

#include "engine/params.hpp"
#include "engine/simulation.hpp"

namespace pneumap {

class SlipProbe {
 public:
  static bool applies(const SceneParams& s) { return s.gas.enabled && s.particles.count == 1; }
  explicit SlipProbe(const SceneParams& s) : from_(0.75 * s.time.duration) {}
  void observe(const Simulation& sim);
  // "terminal_slip" (m/s), once the last quarter has begun.
  std::vector<std::pair<std::string, double>> metrics() const;
  // What it has summed so far, for a checkpoint.
  void checkpoint(StateArchive& a) {
    a.section("slip probe");
    a.io(sum_), a.io(samples_);
  }

 private:
  double from_;
  double sum_ = 0;
  long samples_ = 0;
};

}  // namespace pneumap
