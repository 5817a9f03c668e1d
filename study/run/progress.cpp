#include "study/run/progress.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <unistd.h>

namespace pneumap {

Progress::Progress(bool quiet, double total_time)
    : active_(!quiet && isatty(STDERR_FILENO)), total_(total_time),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double t, long steps) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double left = t > 0 ? wall * (total_ - t) / t : 0.0;
  std::fprintf(stderr, "\r  t = %.4f / %.4f s  |  %.3g steps/s  |  %d:%02d left   ", t, total_,
               wall > 0 ? steps / wall : 0.0, static_cast<int>(left) / 60, static_cast<int>(left) % 60);
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (active_ && printed_) std::fputs("\n", stderr);
  printed_ = false;
}

}  // namespace pneumap
