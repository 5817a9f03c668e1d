#pragma once
// One normal impact of a contact law, integrated finely: the reference
// figures (duration, restitution, deepest overlap) for laws without a
// closed form (Hertz), and the check on those with one (the tests compare
// the linear law's with pi/omega_d and exp(-pi zeta / sqrt(1 - zeta^2))).
//
// m_eff x'' = -(F_spring(x) + eta_n(x) x'), x(0) = 0, x'(0) = v, until the
// surfaces part (x back to 0), with classical Runge-Kutta at 4000 steps per
// undamped duration: its error, of order (1/4000)^4, is far below any
// figure quoted from it.

#include <algorithm>
#include <cmath>

namespace pneumap {

struct ImpactFigures {
  double duration = 0;      // s, from touch to release
  double restitution = 0;   // rebound speed / approach speed; 0 when the surfaces never part
  double peak_overlap = 0;  // m
};

// `law.at(delta)` gives the spring force and dashpot at an overlap;
// `estimate` is the undamped duration, for the step size and the give-up
// time (an overdamped contact creeps back and never rebounds).
template <class Law>
ImpactFigures integrate_impact(const Law& law, double m_eff, double speed, double estimate) {
  const double h = estimate / 4000.0;
  const auto accel = [&](double x, double v) {
    if (x <= 0) return 0.0;
    const auto s = law.at(x);
    return -(s.fn_spring + s.eta_n * v) / m_eff;
  };
  double x = 0, v = speed, t = 0;
  ImpactFigures f;
  for (long k = 0; k < 80000; ++k) {
    const double a1 = accel(x, v);
    const double x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1, a2 = accel(x2, v2);
    const double x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2, a3 = accel(x3, v3);
    const double x4 = x + h * v3, v4 = v + h * a3, a4 = accel(x4, v4);
    const double x_new = x + h / 6.0 * (v + 2 * v2 + 2 * v3 + v4);
    const double v_new = v + h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
    if (x_new <= 0 && k > 0) {
      // The crossing within the step, by linear interpolation of x.
      const double part = x / (x - x_new);
      f.duration = t + part * h;
      f.restitution = -(v + part * (v_new - v)) / speed;
      return f;
    }
    x = x_new;
    v = v_new;
    t += h;
    f.peak_overlap = std::max(f.peak_overlap, x);
  }
  f.duration = estimate;  // overdamped: no rebound
  f.restitution = 0;
  return f;
}

}  // namespace pneumap
