#pragma once
// What every normal law hands the other parts of a contact, and the
// coefficients those parts own.
//
// Sign conventions for one contact seen from particle i: n points from i
// towards the other body, t = z x n; delta > 0 is the overlap; vn > 0 while
// the surfaces approach; vt is the tangential slip velocity of i's contact
// point relative to the other body's. The force on i is -fn n + ft t, the
// torque R ft about z.

namespace pneumap {

// A contact at overlap delta, as its normal law gives it.
struct ContactState {
  double fn_spring;  // N, |f_cn| of eq. (3) (or its Hertz counterpart)
  double kt;         // N/m, tangential spring at this overlap (eq. 4)
  double eta_n;      // N s/m, normal dashpot at this overlap (eq. 5)
  double eta_t;      // N s/m, tangential dashpot at this overlap (eq. 6)
};

// The surface terms, the same for every normal law: Coulomb friction with
// cohesion (engine/contact/tangential.hpp) and rolling friction (eq. 12,
// engine/contact/rolling.hpp), and the contact's effective mass.
struct SurfaceCoefficients {
  double friction = 0;  // tan(phi)
  double cohesion = 0;  // N
  double rolling = 0;   // m, mu_r (eq. 12)
  double m_eff = 0;     // kg: m/2 for a pair of equal particles, m against a wall
  // kg: the mass the contact points' relative tangential motion has, 1/m_t
  // = sum over the bodies of 1/m + R^2/I (a sphere's I = 2/5 m R^2: m_t =
  // 2/7 m_eff); the central tangential dashpot's own term (tangential.hpp).
  double m_t = 0;

  bool has_tangential() const { return friction > 0 || cohesion > 0; }
};

}  // namespace pneumap
