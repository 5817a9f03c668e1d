#pragma once
// The contact loops' bodies, included only by the kernel tables of each law
// (kernels_<law>.cpp). See kernels.hpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "engine/contact/kernels.hpp"
#include "engine/contact/onset.hpp"
#include "engine/contact/rolling.hpp"
#include "engine/contact/tangential.hpp"

namespace pneumap::contact_loops {

// The release tail (onset.hpp) of a contact that has just parted: its
// normal force over the part of the window it was still in contact, or 0.
// vn < 0 (parting), gap > 0 (m).
template <class Law, bool Central>
[[gnu::always_inline]] inline double release_tail(const Law& law, double gap, double vn, double dt,
                                                  const CentralDashpot& central) {
  if (vn >= 0.0) return 0.0;
  const double in_contact = 0.5 * dt - gap / -vn;
  if (in_contact <= 0.0) return 0.0;
  const ContactState state = law.at(-vn * in_contact);
  const OnsetWeights w =
      release_tail_weights<Law::spring_onset_quarters, Law::dashpot_onset_quarters>(in_contact, dt);
  double no_slip = 0.0;
  return contact_force<false, false, Central>(state, law.surface, vn, 0.0, no_slip, w, central).fn;
}

// Central: the normal dashpot sees v_n (dashpot_velocity.hpp), which needs
// each contact's last normal force (nl.normal_force) and each particle's
// last acceleration (p.ax_last, p.ay_last); the release tail needs the
// former too, to know which pairs touched at the last step.
template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool Periodic, bool Onset, bool Central>
void pair_contacts(Particles& p, NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch) {
  constexpr bool Remember = Onset || Central;
  const Law& law = *std::get_if<Law>(&ctx.pair);
  const SurfaceCoefficients& c = law.surface;
  const double R = ctx.radius, contact = 2.0 * R, contact2 = contact * contact;
  const double dt = ctx.dt, length = ctx.length, half_length = 0.5 * ctx.length;
  const OnsetWeights steady = full_step(dt);
  const double half_dt = 0.5 * dt;
  const double half_dt_over_m = half_dt / c.m_eff;  // speed gained per unit force over dt/2
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict tq = p.torque.data();
  double* __restrict roll = p.rolling_torque.data();
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict w = p.omega.data();
  const std::int32_t* __restrict first = nl.first.data();
  const std::int32_t* __restrict partner = nl.partner.data();
  double* __restrict hist = nl.history.data();
  double* __restrict f_last = nl.normal_force.data();
  const double* __restrict ax_last = p.ax_last.data();
  const double* __restrict ay_last = p.ay_last.data();
  double max_overlap = watch.max_overlap;
  long sliding = 0;
  const int n = static_cast<int>(p.size());

  for (int i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], wi = w[i];
    const double axi = Central ? ax_last[i] : 0.0, ayi = Central ? ay_last[i] : 0.0;
    double fxi = 0, fyi = 0, tqi = 0, rolli = 0;
    for (int k = first[i]; k < first[i + 1]; ++k) {
      const int j = partner[k];
      double dx = x[j] - xi;
      if constexpr (Periodic) dx -= (dx > half_length) * length - (dx < -half_length) * length;
      const double dy = y[j] - yi;
      const double r2 = dx * dx + dy * dy;
      if (r2 >= contact2) {
        // The contact has ended: its history goes with it (stored only when
        // set, so that the pairs that never touch leave their lines clean).
        if constexpr (Tangential)
          if (hist[k] != 0.0) hist[k] = 0.0;
        if constexpr (Remember) {
          if (f_last[k] != 0.0) {
            if constexpr (Onset) {
              const double r = std::sqrt(r2);
              const double nx = dx / r, ny = dy / r;
              const double vn = (vxi - vx[j]) * nx + (vyi - vy[j]) * ny;
              CentralDashpot central;
              if constexpr (Central)
                central = central_dashpot(vn, (axi - ax_last[j]) * nx + (ayi - ay_last[j]) * ny,
                                          f_last[k], half_dt, c.m_eff);
              const double fn = release_tail<Law, Central>(law, r - contact, vn, dt, central);
              fxi -= fn * nx;
              fyi -= fn * ny;
              fx[j] += fn * nx;
              fy[j] += fn * ny;
            }
            f_last[k] = 0.0;
          }
        }
        continue;
      }
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const double nx = dx * inv_r, ny = dy * inv_r;
      const double delta = contact - r;
      max_overlap = std::max(max_overlap, delta);
      const double dvx = vxi - vx[j], dvy = vyi - vy[j];
      const double vn = dvx * nx + dvy * ny;
      // t = z x n; the contact points move with v + omega z x (+-R n).
      const double vt = Tangential ? (-dvx * ny + dvy * nx + R * (wi + w[j])) : 0.0;
      const ContactState state = law.at(delta);
      OnsetWeights weights = steady;
      if constexpr (Onset) {
        // A separating pair is still pushed apart for the rest of the
        // step: its release is timed with the speed at t, not v_{n-1/2}.
        const double push = vn < 0 ? half_dt_over_m * state.fn_spring : 0.0;
        const double vn_now = vn - push;
        if (delta < std::abs(vn_now) * dt) {
          const double e = time_to_surface(dx, dy, push * nx - dvx, push * ny - dvy, contact2);
          if (vn_now > 0 || e < half_dt)  // a release later than dt/2 is the next step's
            weights = onset_weights<Law::spring_onset_quarters, Law::dashpot_onset_quarters>(e, dt);
        }
      }
      CentralDashpot central;
      if constexpr (Central)
        central = central_dashpot(vn, (axi - ax_last[j]) * nx + (ayi - ay_last[j]) * ny, f_last[k],
                                  half_dt, c.m_eff);
      double xi_t = 0.0;
      if constexpr (Tangential) xi_t = hist[k];
      const ContactForce f = contact_force<Tangential, Cohesion, Central>(state, c, vn, vt, xi_t, weights, central);
      if constexpr (Remember) f_last[k] = f.fn;
      if constexpr (Tangential) {
        hist[k] = xi_t;
        sliding += f.sliding;
      }
      // Force on i: -fn n + ft t, with t = (-ny, nx); j gets the opposite.
      const double Fx = -f.fn * nx - f.ft * ny;
      const double Fy = -f.fn * ny + f.ft * nx;
      fxi += Fx;
      fyi += Fy;
      fx[j] -= Fx;
      fy[j] -= Fy;
      if constexpr (Tangential) {
        // Both contact points sit at R from their centres on opposite sides,
        // and carry opposite forces: the torques are equal, R ft each.
        tqi += R * f.ft;
        tq[j] += R * f.ft;
      }
      if constexpr (Rolling) {
        const double m = rolling_resistance(c, f.fn_spring);
        rolli += m;
        roll[j] += m;
      }
    }
    fx[i] += fxi;
    fy[i] += fyi;
    if constexpr (Tangential) tq[i] += tqi;
    if constexpr (Rolling) roll[i] += rolli;
  }
  watch.max_overlap = max_overlap;
  watch.sliding_contacts += sliding;
}

// One wall, flat, with outward normal (nx, ny) from the particle into the
// wall; `gap` is the distance from the centre to the wall.
// (axl, ayl): the particle's last acceleration; f_last: this wall
// contact's last normal force (Central, or Onset for the release tail).
template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool Onset, bool Central>
[[gnu::always_inline]] inline void wall_contact(const Law& law, double R, double dt, double gap, double nx, double ny,
                                                double vxi, double vyi, double wi, double axl, double ayl,
                                                double& xi_t, double& f_last, double& fx, double& fy, double& tq,
                                                double& roll, double& max_overlap, long& sliding) {
  constexpr bool Remember = Onset || Central;
  const SurfaceCoefficients& c = law.surface;
  const double delta = R - gap;
  const double half_dt = 0.5 * dt;
  if (delta <= 0) {
    if constexpr (Tangential) xi_t = 0.0;
    if constexpr (Remember) {
      if (f_last != 0.0) {
        if constexpr (Onset) {
          const double vn = vxi * nx + vyi * ny;
          CentralDashpot central;
          if constexpr (Central) central = central_dashpot(vn, axl * nx + ayl * ny, f_last, half_dt, c.m_eff);
          const double fn = release_tail<Law, Central>(law, -delta, vn, dt, central);
          fx -= fn * nx;
          fy -= fn * ny;
        }
        f_last = 0.0;
      }
    }
    return;
  }
  max_overlap = std::max(max_overlap, delta);
  const double vn = vxi * nx + vyi * ny;
  const double vt = Tangential ? (-vxi * ny + vyi * nx + R * wi) : 0.0;
  const ContactState state = law.at(delta);
  OnsetWeights weights = full_step(dt);
  if constexpr (Onset) {
    // Eq. (13) against a plane: the centre crossed the touching line
    // delta / vn ago, or will cross it back in delta / |vn| (with the
    // speed at t: the spring still pushes, see pair_contacts).
    const double vn_now = vn < 0 ? vn - half_dt * state.fn_spring / c.m_eff : vn;
    if (delta < std::abs(vn_now) * dt) {
      const double e = delta / std::abs(vn_now);
      if (vn_now > 0 || e < half_dt)  // a release later than dt/2 is the next step's
        weights = onset_weights<Law::spring_onset_quarters, Law::dashpot_onset_quarters>(e, dt);
    }
  }
  CentralDashpot central;
  if constexpr (Central) central = central_dashpot(vn, axl * nx + ayl * ny, f_last, half_dt, c.m_eff);
  const ContactForce f = contact_force<Tangential, Cohesion, Central>(state, c, vn, vt, xi_t, weights, central);
  if constexpr (Remember) f_last = f.fn;
  sliding += f.sliding;
  fx += -f.fn * nx - f.ft * ny;
  fy += -f.fn * ny + f.ft * nx;
  if constexpr (Tangential) tq += R * f.ft;
  if constexpr (Rolling) roll += rolling_resistance(c, f.fn_spring);
}

template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool EndWalls, bool Onset, bool Central>
void wall_contacts(Particles& p, const NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch) {
  const Law& law = *std::get_if<Law>(&ctx.wall);
  const double R = ctx.radius, dt = ctx.dt, D = ctx.width, L = ctx.length;
  double max_overlap = watch.max_overlap;
  long sliding = 0;
  double wall_fx = 0, wall_fy = 0;
  for (const std::int32_t i : nl.wall_candidates) {
    const double xi = p.x[i], yi = p.y[i];
    const double vxi = p.vx[i], vyi = p.vy[i], wi = p.omega[i];
    const double axl = Central ? p.ax_last[i] : 0.0, ayl = Central ? p.ay_last[i] : 0.0;
    double fx = 0, fy = 0, tq = 0, roll = 0;
    auto touch = [&](int wall, double gap, double nx, double ny) {
      wall_contact<Law, Tangential, Cohesion, Rolling, Onset, Central>(
          law, R, dt, gap, nx, ny, vxi, vyi, wi, axl, ayl, p.wall_history[wall][i], p.wall_normal_force[wall][i],
          fx, fy, tq, roll, max_overlap, sliding);
    };
    touch(0, yi, 0.0, -1.0);     // y = 0
    touch(1, D - yi, 0.0, 1.0);  // y = D
    if constexpr (EndWalls) {
      touch(2, xi, -1.0, 0.0);     // x = 0
      touch(3, L - xi, 1.0, 0.0);  // x = L
    }
    p.fx[i] += fx;
    p.fy[i] += fy;
    wall_fx += fx;
    wall_fy += fy;
    if constexpr (Tangential) p.torque[i] += tq;
    if constexpr (Rolling) p.rolling_torque[i] += roll;
  }
  watch.max_overlap = max_overlap;
  watch.sliding_contacts += sliding;
  watch.wall_fx += wall_fx;
  watch.wall_fy += wall_fy;
}

// Bits: 1 tangential, 2 cohesion (only with tangential), 4 rolling,
// 8 periodic (pairs) or end walls (walls), 16 onset, 32 central dashpot.
template <class Law, unsigned Bits>
void pair_entry(Particles& p, NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch) {
  pair_contacts<Law, (Bits & 1u) != 0, (Bits & 3u) == 3u, (Bits & 4u) != 0, (Bits & 8u) != 0, (Bits & 16u) != 0,
                (Bits & 32u) != 0>(p, nl, ctx, watch);
}
template <class Law, unsigned Bits>
void wall_entry(Particles& p, const NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch) {
  wall_contacts<Law, (Bits & 1u) != 0, (Bits & 3u) == 3u, (Bits & 4u) != 0, (Bits & 8u) != 0, (Bits & 16u) != 0,
                (Bits & 32u) != 0>(p, nl, ctx, watch);
}
template <class Law, unsigned... B>
constexpr std::array<PairKernel, sizeof...(B)> pair_table(std::integer_sequence<unsigned, B...>) {
  return {&pair_entry<Law, B>...};
}
template <class Law, unsigned... B>
constexpr std::array<WallKernel, sizeof...(B)> wall_table(std::integer_sequence<unsigned, B...>) {
  return {&wall_entry<Law, B>...};
}

}  // namespace pneumap::contact_loops

namespace pneumap {

// One law's tables; kernels_<law>.cpp instantiates them.
template <class Law>
PairKernel pair_kernel_of(unsigned bits) {
  static constexpr auto table = contact_loops::pair_table<Law>(std::make_integer_sequence<unsigned, 64>{});
  return table[bits];
}
template <class Law>
WallKernel wall_kernel_of(unsigned bits) {
  static constexpr auto table = contact_loops::wall_table<Law>(std::make_integer_sequence<unsigned, 64>{});
  return table[bits];
}

}  // namespace pneumap
