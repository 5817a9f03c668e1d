#pragma once
// The two bodies of a contact, as the laws' coefficients need them.

#include "engine/params.hpp"

namespace pneumap {

struct ContactPartners {
  double m_eff = 0;          // kg: m/2 for two equal particles, m for a particle on a wall
  double m_t = 0;            // kg: the tangential mass of the contact points (SurfaceCoefficients::m_t)
  double particle_mass = 0;  // kg, m (Tsuji's damping reads it)
  double r_eff = 0;          // m: R/2 for two equal particles, R on a (flat) wall
  // The materials: a pair is two particles of `contact`; a wall contact is
  // a particle of `contact` against the wall's own law.
  const ContactLaw* particle = nullptr;
  const ContactLaw* other = nullptr;
};

}  // namespace pneumap
