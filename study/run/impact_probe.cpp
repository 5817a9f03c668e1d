#include "study/run/impact_probe.hpp"

#include <algorithm>
#include <cmath>

namespace pneumap {

ImpactProbe::ImpactProbe(const SceneParams& s, const Simulation& sim) : scene_(s) {
  last_ = measure(sim);
  t_last_ = sim.time();
}

ImpactProbe::Contact ImpactProbe::measure(const Simulation& sim) const {
  const auto p = sim.snapshot();
  const double R = 0.5 * scene_.particles.diameter;
  Contact c{};
  if (p.size() == 2) {
    double dx = p[1].x - p[0].x;
    if (sim.periodic()) dx -= scene_.pipe.length * std::round(dx / scene_.pipe.length);
    const double dy = p[1].y - p[0].y, r = std::hypot(dx, dy);
    c.nx = dx / r;
    c.ny = dy / r;
    c.gap = r - 2 * R;
    c.approach = -((p[1].vx - p[0].vx) * c.nx + (p[1].vy - p[0].vy) * c.ny);
    c.tangential = -((p[1].vx - p[0].vx) * -c.ny + (p[1].vy - p[0].vy) * c.nx);
    return c;
  }
  // One particle: the nearest wall (the end walls too while the ends are closed).
  const double D = scene_.pipe.diameter, L = scene_.pipe.length, x = p[0].x, y = p[0].y;
  struct Wall {
    double gap, nx, ny;
  };
  Wall walls[4] = {{y - R, 0, -1}, {D - y - R, 0, 1}, {x - R, -1, 0}, {L - x - R, 1, 0}};
  const Wall* nearest = &walls[0];
  for (int k = 1; k < (sim.periodic() ? 2 : 4); ++k)
    if (walls[k].gap < nearest->gap) nearest = &walls[k];
  c.gap = nearest->gap;
  c.nx = nearest->nx;
  c.ny = nearest->ny;
  c.approach = p[0].vx * c.nx + p[0].vy * c.ny;
  c.tangential = p[0].vx * -c.ny + p[0].vy * c.nx;
  return c;
}

void ImpactProbe::observe(const Simulation& sim) {
  if (t_release_ >= 0 && !awaiting_separation_) return;  // the first impact is measured
  const Contact now = measure(sim);
  const double t = sim.time();
  const auto crossing = [&] { return t_last_ + (t - t_last_) * last_.gap / (last_.gap - now.gap); };
  if (awaiting_separation_) {
    // Two samples after release: the first one's step may still carry the
    // release tail (engine/contact/onset.hpp), and the velocity a sample
    // reports adds half of its last step's kick. The rebound speed, along
    // the normal the contact had.
    if (++steps_since_release_ == 2) {
      separation_speed_ = -now.approach;
      tangential_after_ = now.tangential;
      awaiting_separation_ = false;
    }
  } else if (t_touch_ < 0 && last_.gap >= 0 && now.gap < 0) {
    t_touch_ = crossing();
    approach_speed_ = last_.approach;
    tangential_before_ = last_.tangential;
  } else if (t_touch_ >= 0 && last_.gap < 0 && now.gap >= 0) {
    t_release_ = crossing();
    awaiting_separation_ = true;
  }
  last_ = now;
  t_last_ = t;
}

std::vector<std::pair<std::string, double>> ImpactProbe::metrics() const {
  if (t_release_ < 0 || awaiting_separation_ || approach_speed_ <= 0) return {};
  std::vector<std::pair<std::string, double>> out = {{"restitution", separation_speed_ / approach_speed_},
                                                     {"contact_duration", t_release_ - t_touch_}};
  // Oblique: the tangential over the normal change of the centres' velocity.
  if (std::abs(tangential_before_) > 1e-9 * approach_speed_)
    out.emplace_back("impulse_ratio",
                     std::abs(tangential_before_ - tangential_after_) / (approach_speed_ + separation_speed_));
  return out;
}

}  // namespace pneumap
