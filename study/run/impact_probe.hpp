#pragma once
// A run of one or two particles without gas is an impact experiment: its
// first impact's restitution and contact duration, measured from the run,
// are the figures the contact law promises (engine/contact/impact.hpp,
// engine/stability.hpp), and so the analytic references of a convergence
// study (a sweep of time.dt, time.integrator, time.contact_onset over such
// a scene). The runner stores them as metrics beside wall_seconds.
//
// The gap between the surfaces (the pair's, or the particle's to its
// nearest wall) is read after every step; touch and release are placed
// within their steps by linear interpolation of the gap. The restitution
// is the normal separation speed two samples after release (once the
// release tail's kick is over) over the
// approach speed one step before touch, along the line of centres (or the
// wall's normal) at that moment. An oblique impact also gives its
// impulse_ratio: the change of the tangential velocity of the centres over
// that of the normal one, through the impact. A contact that slides
// throughout (a tangential approach above 7/2 mu (1 + e) times the normal
// one, for a sphere) has the friction coefficient mu for it: Coulomb's law
// integrated over the impact.

#include <string>
#include <utility>
#include <vector>

#include "engine/params.hpp"
#include "engine/simulation.hpp"

namespace pneumap {

class ImpactProbe {
 public:
  static bool applies(const SceneParams& s) {
    return !s.gas.enabled && (s.particles.count == 1 || s.particles.count == 2);
  }
  ImpactProbe(const SceneParams& s, const Simulation& sim);
  void observe(const Simulation& sim);
  // "restitution" and "contact_duration" (s) of the first impact, once it
  // is over; "impulse_ratio" too when it was oblique.
  std::vector<std::pair<std::string, double>> metrics() const;
  // What it has seen so far, for a checkpoint.
  void checkpoint(StateArchive& a) {
    a.section("impact probe");
    a.io(last_.gap), a.io(last_.nx), a.io(last_.ny), a.io(last_.approach), a.io(last_.tangential);
    a.io(t_last_), a.io(t_touch_), a.io(t_release_), a.io(approach_speed_), a.io(separation_speed_);
    a.io(tangential_before_), a.io(tangential_after_), a.io(awaiting_separation_), a.io(steps_since_release_);
  }

 private:
  struct Contact {
    double gap;         // m, surface to surface; < 0 in contact
    double nx, ny;      // unit normal from the particle (the first) to the other body
    double approach;    // m/s, relative velocity along n (> 0 closing)
    double tangential;  // m/s, relative velocity of the centres across n
  };
  Contact measure(const Simulation& sim) const;

  SceneParams scene_;
  Contact last_{};
  double t_last_ = 0;
  double t_touch_ = -1, t_release_ = -1;
  double approach_speed_ = 0, separation_speed_ = 0;
  double tangential_before_ = 0, tangential_after_ = 0;
  bool awaiting_separation_ = false;
  int steps_since_release_ = 0;
};

}  // namespace pneumap
