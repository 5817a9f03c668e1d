#pragma once
// Wall roughness by Sommerfeld's virtual wall (Sommerfeld 1992; Sommerfeld
// & Huber 1999, Int. J. Multiphase Flow 25, 1457), in the plane of the
// pseudo-3D pipe: a particle that meets a pipe wall meets a wall element
// inclined by gamma to it, drawn per impact from a normal distribution of
// standard deviation sigma (`wall.roughness`, in degrees in the scene).
//
// The shadow effect: at an impact angle alpha (between the velocity and the
// wall), an element facing away by more than alpha (alpha + gamma <= 0)
// cannot be hit, and one facing the particle is hit in proportion to the
// width it shows along the path, sin(alpha + gamma). So gamma is drawn
// from the effective distribution
//
//   f_eff(gamma; alpha) ~ N(gamma; 0, sigma) sin(alpha + gamma), alpha + gamma > 0,
//
// by rejection: gamma from N(0, sigma), kept with probability
// sin(alpha + gamma). Grazing particles (alpha small) meet mostly elements
// that face them, which kick them off the wall: what keeps saltation going
// along a rough wall, and what a smooth wall (the paper's) cannot do.
//
// A soft-sphere contact lasts many steps, so an element is drawn when the
// contact begins and held: a plane through the point where it was met,
// whose normal is the wall's turned by gamma towards the particle's travel
// along the wall, n' = cos(gamma) n + sin(gamma) s (n into the wall, s the
// direction of travel). The contact's overlap is measured to that plane
// and its forces act along n' and the tangent turned with it, so the
// spring is the law's own along n' and stores and returns energy as on a
// flat wall (measuring the overlap to the real wall while pushing along n'
// would not: the force would do work along n' that the spring never
// stored, 2 tan^2(gamma) of a head-on impact's energy gained). A contact
// that lasts (a bed resting or sliding on the wall) meets the next element
// after each diameter of travel, with the overlap carried on (no jump in
// the spring's force). That element is drawn without the shadow (as if met
// head-on): the shadow weights the elements a particle in flight can land
// on, but a particle sliding along the wall follows its profile, down the
// faces turned away as well as up the ones facing it.
//
// The elements form a profile about the real wall, not a random walk away
// from it: each starts at the surface under the particle, at a height h
// above the real wall (element_height: below it, h < 0, after elements
// that faced away), and its drawn slope is tilted by h over a diameter,
// tan(g) = tan(gamma) - h / d, so that it ends where the drawn slope alone
// would take it from the real wall. Heights then stay within one
// element's rise, 2R tan(gamma), of the wall. And an element lies only
// ahead of where it was met: a particle that climbs one, turns and slides
// back behind that point meets the next element there. Without either,
// successive elements let particles pressed to a rough wall (2000 m/s^2,
// 5 degrees) sink through it, centres below the wall within 0.08 s
// (tests/wall_roughness_test.cpp), and the paper's 30 m/s / 0.32 slug at
// 5 degrees overlap beyond 0.5 d 0.02 s after the gas started.
//
// The draws come from a counter-based hash of (seed, particle, wall, step),
// not from a generator's state: the same on any number of threads and in
// any order of the candidates.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace pneumap {

// splitmix64's finaliser (Steele, Lea & Flood 2014): a bijection of 64-bit
// words whose outputs pass as independent for consecutive inputs.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A number in (0, 1) from the top 53 bits of a word.
inline double open_unit(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

// The key of one wall contact's draws.
inline std::uint64_t impact_key(std::uint64_t seed, std::int32_t particle, int wall, long step) {
  std::uint64_t k = mix64(seed ^ 0x5d1c3a7be2f04e69ULL);
  k = mix64(k ^ static_cast<std::uint32_t>(particle));
  k = mix64(k ^ static_cast<std::uint64_t>(wall));
  return mix64(k ^ static_cast<std::uint64_t>(step));
}

// The impact angle (rad, in [0, pi/2]) of a particle whose velocity has
// the component vn into the wall and vt along it; a particle at rest or
// leaving the wall meets it head-on for the draw (pi/2: no shadow).
inline double impact_angle(double vn, double vt) {
  if (vn <= 0.0) return vt == 0.0 ? 0.5 * std::numbers::pi : 0.0;
  return std::atan2(vn, std::abs(vt));
}

// The height above the real wall (along its normal; < 0 inside it) of an
// element's surface under a particle whose centre is `gap` from the real
// wall and `overlap` into the element.
inline double element_height(double gap, double radius, double overlap) { return gap - (radius - overlap); }

// The draw of a lasting contact's next element: no shadow.
inline constexpr double lasting_contact_angle = 0.5 * std::numbers::pi;

// The normal distribution is cut at 4 sigma (6e-5 of its draws), so that
// an element is never steeper than kInclinationCut sigma.
inline constexpr double kInclinationCut = 4.0;

// How much higher than the wall an element can hold a particle's centre:
// the rise of the steepest element over the diameter it is held for.
inline double element_rise(double sigma, double diameter) {
  return diameter * std::tan(kInclinationCut * sigma);
}

// gamma (rad) from f_eff(gamma; alpha) for a wall of roughness sigma (rad),
// positive when the element faces the particle. A draw that exhausts its
// budget (alpha near 0 with sigma tiny: acceptance about sigma / 2.5)
// takes the smooth wall.
inline double virtual_wall_inclination(double sigma, double alpha, std::uint64_t key) {
  constexpr int budget = 4096;
  for (int draw = 0; draw < budget; ++draw) {
    const std::uint64_t base = key + 3ULL * static_cast<std::uint64_t>(draw);
    const double u1 = open_unit(mix64(base)), u2 = open_unit(mix64(base + 1)), u3 = open_unit(mix64(base + 2));
    const double gamma = sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);  // Box-Muller
    if (std::abs(gamma) <= kInclinationCut * sigma && alpha + gamma > 0.0 && u3 < std::sin(alpha + gamma))
      return gamma;
  }
  return 0.0;
}

}  // namespace pneumap
