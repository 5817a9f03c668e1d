#pragma once
// A one-line progress display on a terminal: simulated time, steps per
// second, time left. Silent when stderr is not a terminal or when quiet.

#include <chrono>
#include <string>

namespace pneumap {

class Progress {
 public:
  Progress(bool quiet, double total_time);
  ~Progress();
  void update(double t, long steps);
  void finish();
  bool active() const { return active_; }

 private:
  bool active_;
  double total_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

}  // namespace pneumap
