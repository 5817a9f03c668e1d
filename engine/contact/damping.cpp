#include "engine/contact/damping.hpp"

#include <cmath>
#include <numbers>

#include "engine/contact/contact_state.hpp"
#include "engine/contact/impact.hpp"

namespace pneumap {

double linear_restitution(double zeta) {
  if (zeta >= 1.0) return 0.0;
  return std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta));
}

double linear_damping_ratio(double restitution) {
  // 0 - log(e), not -log(e): e = 1 then gives +0, which `check` prints
  // as 0 rather than -0.
  const double l = 0.0 - std::log(restitution);
  return l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

namespace {

// The dimensionless Hertz contact: unit mass, F = x^(3/2), approach speed 1.
struct UnitHertz {
  double zeta;
  ContactState at(double x) const {
    const double root = std::sqrt(x);
    return {x * root, 0.0, 2.0 * std::sqrt(1.5) * zeta * std::sqrt(root), 0.0};
  }
};

// The undamped dimensionless duration: 2 sqrt(pi) Gamma(2/5) / Gamma(9/10) (5/4)^(2/5) = 3.2180.
constexpr double unit_hertz_duration = 3.2180;

}  // namespace

double hertz_restitution(double zeta) {
  return integrate_impact(UnitHertz{zeta}, 1.0, 1.0, unit_hertz_duration).restitution;
}

double hertz_damping_ratio(double restitution) {
  // e(zeta) falls monotonically from 1 at zeta = 0; it reaches 0 (no
  // rebound) before zeta = 2.
  double lo = 0.0, hi = 2.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace pneumap
