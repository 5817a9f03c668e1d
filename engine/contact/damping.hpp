#pragma once
// Damping in the user's terms (contact.damping_is, and the same under wall:).
//
//   ratio        damping is zeta, the fraction of critical damping
//                2 sqrt(m_eff k) of the contact's normal spring (k the
//                spring's local stiffness dF/d delta for a Hertz law);
//   coefficient  damping is eta in N s/m, as eqs. (5)-(6) write it;
//   restitution  damping is the coefficient of restitution e in (0, 1] of
//                a head-on impact, converted to the law's zeta (as
//                MercuryDPM sets a contact from collision time and e);
//   tsuji        damping is alpha in eta = alpha sqrt(m kappa) (Tsuji,
//                Tanaka & Ishida 1992), m the particle's mass and kappa the
//                law's spring constant (kn, or the Hertz constant K of
//                F = K delta^(3/2), the dashpot then growing as delta^(1/4)).
//
// Each reading applies to both dashpots of the contact, with the
// tangential spring in place of the normal one (eq. 6 writes one eta).
// Table 1's 0.35 read as a ratio gives e = 0.309 for a linear pair; read as
// Tsuji's alpha, 0.448 for a pair and 0.572 at a wall.

namespace pneumap {

// Linear spring-dashpot: e = exp(-pi zeta / sqrt(1 - zeta^2)) (0 for zeta >= 1) and its inverse.
double linear_restitution(double zeta);
double linear_damping_ratio(double restitution);

// Hertz spring with a dashpot of zeta times its local critical damping
// (proportional to delta^(1/4)): the restitution depends on zeta alone,
// not on the impact speed (Tsuji et al. 1992). Computed from the
// dimensionless impact x'' = -x^(3/2) - 2 sqrt(3/2) zeta x^(1/4) x',
// x(0) = 0, x'(0) = 1 (engine/contact/impact.hpp), and inverted by bisection.
double hertz_restitution(double zeta);
double hertz_damping_ratio(double restitution);

}  // namespace pneumap
