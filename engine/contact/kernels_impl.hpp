#pragma once
// The contact loops' bodies, included only by the kernel tables of each law
// (kernels_<law>.cpp). See kernels.hpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <utility>

#include <omp.h>

#include "engine/contact/kernels.hpp"
#include "engine/contact/onset.hpp"
#include "engine/contact/rolling.hpp"
#include "engine/contact/tangential.hpp"
#include "engine/contact/wall_roughness.hpp"

namespace pneumap::contact_loops {

// How long a contact that has just parted was still in contact within this
// step's window (s, 0 if none): it parted gap / |vn| ago, the window began
// dt/2 ago. vn < 0 (parting), gap > 0 (m).
[[gnu::always_inline]] inline double time_in_tail(double gap, double vn, double dt) {
  if (vn >= 0.0) return 0.0;
  return std::max(0.0, 0.5 * dt - gap / -vn);
}

// The release tail's tangential force: over the part of the window still
// in contact, the last step's tangential force held, but never above
// Coulomb's cap c + tan(phi) f_cn, which falls to c at the release
// (capped_impulse). Left out (a spring still stretched at release, as
// cohesion keeps it), the tail would lose O(dt).
template <class Law>
[[gnu::always_inline]] inline double release_tail_tangential(const Law& law, double ft_last, double gap, double vn,
                                                             double dt) {
  const double s = time_in_tail(gap, vn, dt);
  if (s <= 0.0 || ft_last == 0.0) return 0.0;
  const SurfaceCoefficients& c = law.surface;
  const double fall = c.friction * law.at(-vn * s).fn_spring;  // the cap's part that falls, at the window's start
  const double held = capped_impulse(std::abs(ft_last), c.cohesion, fall, 0.25 * Law::spring_onset_quarters, 0.0, 1.0);
  return std::copysign(held * s / dt, ft_last);
}

// The release tail (onset.hpp) of a contact that has just parted: its
// normal force over the part of the window it was still in contact, or 0.
// vn < 0 (parting), gap > 0 (m).
template <class Law, bool Central>
[[gnu::always_inline]] inline double release_tail(const Law& law, double gap, double vn, double dt,
                                                  const CentralDashpot& central) {
  const double in_contact = time_in_tail(gap, vn, dt);
  if (in_contact <= 0.0) return 0.0;
  const ContactState state = law.at(-vn * in_contact);
  const OnsetWeights w =
      release_tail_weights<Law::spring_onset_quarters, Law::dashpot_onset_quarters>(in_contact, dt);
  double no_slip = 0.0;
  return contact_force<false, false, Central>(state, law.surface, vn, 0.0, no_slip, w, central).fn;
}

// A pair's force or torque rounded where it stands. The compiler may fuse
// the product that makes it into the sums that take it (FMA contraction),
// and it does so where those sums follow (DirectSink, RunSink) and not
// where the value is stored for later (CrossSink): the same pair would then
// add differently on one thread and on several. An empty asm that holds the
// value in a register is opaque to that fusion.
[[gnu::always_inline]] inline double rounded(double v) {
#if defined(__x86_64__)
  asm("" : "+x"(v));
#elif defined(__aarch64__)
  asm("" : "+w"(v));
#else
  volatile double kept = v;
  v = kept;
#endif
  return v;
}

// An axial distance taken across the periodic seam where that is shorter.
template <bool Periodic>
[[gnu::always_inline]] inline double across_seam(double dx, double length, double half_length) {
  if constexpr (Periodic) dx -= (dx > half_length) * length - (dx < -half_length) * length;
  return dx;
}

// Whether eq. (13)'s correction times this contact's onset or release
// within the step (both pair loops): a separating pair is still pushed
// apart for the rest of the step, so its release is timed with the speed
// at t, not v_{n-1/2} (push, vn_now); parting, a tangential contact is
// timed two steps ahead (Coulomb's falling cap may take its force off a
// step before the release).
template <bool Tangential>
[[gnu::always_inline]] inline bool near_surface(double delta, double vn, double fn_spring, double dt,
                                                double push_per_force, double& push, double& vn_now) {
  push = vn < 0 ? push_per_force * fn_spring : 0.0;
  vn_now = vn - push;
  return delta < std::abs(vn_now) * (Tangential && vn_now <= 0 ? 2.0 * dt : dt);
}

// Two pair loops; pair_contacts (below) picks one a step by the share of
// the listed pairs in contact at the last step (kDenseShare).
//
// The dense loop (dense_pair_contacts), in two passes over the listed
// pairs, so that the common pair needs no branch and runs in vector
// registers:
//   1. each pair's force and torques from the particles' state, stored by
//      pair (nl.pair_forces): a steady pair (apart, or in contact over the
//      whole step) in steady_pairs, a loop GCC vectorises, and a pair with
//      an onset or a release within the step (eq. 13's correction, the
//      release tail) flagged there and computed alone by one_pair;
//   2. the stored shares added to the particles in the one-thread order
//      (add_rows): a row's pairs in list order, each pair's opposite share
//      to its partner as it comes, the row's sum at the row's end.
// Every pair's force is the same however the rows are cut among threads,
// and every sum is added in the same order, so a run is the same to the
// bit on any number of threads. (The stores also keep the compiler from
// fusing a pair's products into the sums that take them.)
// Central: the normal dashpot sees v_n (dashpot_velocity.hpp), which needs
// each contact's last normal force (nl.normal_force) and each particle's
// last acceleration (p.ax_last, p.ay_last); the release tail needs the
// former too, to know which pairs touched at the last step.
template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool Periodic, bool Onset, bool Central>
struct PairLoop {
  static constexpr bool Remember = Onset || Central;
  static constexpr bool CentralT = Central && Tangential;  // the tangential dashpot at v_t,n

  const Law& law;
  const SurfaceCoefficients& c;
  const double R, contact, contact2, dt, length, half_length, half_dt;
  const double half_dt_over_m;  // speed gained per unit force over dt/2
  const CentralConstants central_k;
  const double *__restrict x, *__restrict y, *__restrict vx, *__restrict vy, *__restrict w;
  const double *__restrict ax_last, *__restrict ay_last, *__restrict alpha_last;
  const std::int32_t *__restrict row, *__restrict partner;
  double *__restrict hist, *__restrict f_last, *__restrict ft_last;
  double *__restrict out_fx, *__restrict out_fy, *__restrict out_torque, *__restrict out_rolling;
  std::int32_t* __restrict special;

  PairLoop(Particles& p, NeighbourList& nl, const ContactContext& ctx)
      : law(*std::get_if<Law>(&ctx.pair)), c(law.surface), R(ctx.radius), contact(2.0 * R),
        contact2(contact * contact), dt(ctx.dt), length(ctx.length), half_length(0.5 * ctx.length),
        half_dt(0.5 * ctx.dt), half_dt_over_m(half_dt / c.m_eff), central_k(CentralConstants::of(law, dt)),
        x(p.x.data()), y(p.y.data()), vx(p.vx.data()), vy(p.vy.data()), w(p.omega.data()),
        ax_last(p.ax_last.data()), ay_last(p.ay_last.data()), alpha_last(p.alpha_last.data()), row(nl.row.data()),
        partner(nl.partner.data()), hist(nl.history.data()), f_last(nl.normal_force.data()),
        ft_last(nl.tangential_force.data()) {
    NeighbourList::PairForces& out = nl.pair_forces;
    const std::size_t pairs = nl.partner.size();
    for (auto* v : {&out.fx, &out.fy, &out.torque, &out.rolling}) v->resize(pairs);
    out.special.resize(pairs);
    out.kind.resize(pairs);
    out_fx = out.fx.data();
    out_fy = out.fy.data();
    out_torque = out.torque.data();
    out_rolling = out.rolling.data();
    special = out.special.data();
  }

  // Pass 1 over pairs [k_lo, k_hi): the steady ones' forces and state;
  // the others flagged (Onset only), their state left for one_pair.
  void steady_pairs(int k_lo, int k_hi, double& max_overlap_out, long& sliding_out, long& touching_out) const {
    // Locals, which the vectoriser knows nothing else writes (a member
    // it would read again after every store).
    const Law lw = law;
    const SurfaceCoefficients sc = c;
    const CentralConstants ck = central_k;
    const OnsetWeights steady = full_step(dt);
    const double radius = R, contact_2 = contact2, contact_d = contact, step = dt, push_per_force = half_dt_over_m;
    const double L = length, half_L = half_length;
    const double *__restrict px = x, *__restrict py = y, *__restrict pvx = vx, *__restrict pvy = vy,
                             *__restrict pw = w;
    const double *__restrict pax = ax_last, *__restrict pay = ay_last, *__restrict pal = alpha_last;
    const std::int32_t *__restrict prow = row, *__restrict ppartner = partner;
    double *__restrict phist = hist, *__restrict pf_last = f_last, *__restrict pft_last = ft_last;
    double *__restrict ofx = out_fx, *__restrict ofy = out_fy, *__restrict otq = out_torque,
                       *__restrict oroll = out_rolling;
    std::int32_t* __restrict pspecial = special;
    double max_overlap = max_overlap_out;
    long sliding = 0, touching_count = 0;
#pragma omp simd reduction(max : max_overlap) reduction(+ : sliding, touching_count)
    for (int k = k_lo; k < k_hi; ++k) {
      const int i = prow[k], j = ppartner[k];
      const double dx = across_seam<Periodic>(px[j] - px[i], L, half_L);
      const double dy = py[j] - py[i];
      const double r2 = dx * dx + dy * dy;
      const bool touching = r2 < contact_2;
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const double nx = dx * inv_r, ny = dy * inv_r;
      const double delta = contact_d - r;
      const double dvx = pvx[i] - pvx[j], dvy = pvy[i] - pvy[j];
      const double vn = dvx * nx + dvy * ny;
      // t = z x n; the contact points move with v + omega z x (+-R n).
      const double vt = Tangential ? (-dvx * ny + dvy * nx + radius * (pw[i] + pw[j])) : 0.0;
      const ContactState state = lw.at(delta);
      bool alone = false;
      if constexpr (Onset) {
        double push, vn_now;
        const bool near = near_surface<Tangential>(delta, vn, state.fn_spring, step, push_per_force, push, vn_now);
        const bool parted_loaded = pf_last[k] != 0.0;  // a release tail
        alone = (touching & near) | (!touching & parted_loaded);  // no branch: the loop stays in vector registers
      }
      CentralDashpot central;
      if constexpr (Central)
        central = central_dashpot(vn, (pax[i] - pax[j]) * nx + (pay[i] - pay[j]) * ny, pf_last[k], ck, true);
      // The contact points' relative tangential acceleration over the last
      // step: (a_i - a_j) . t + R (alpha_i + alpha_j).
      if constexpr (CentralT)
        central_tangential(central, vt,
                           -(pax[i] - pax[j]) * ny + (pay[i] - pay[j]) * nx + radius * (pal[i] + pal[j]),
                           pft_last[k], ck, true);
      double xi_t = Tangential ? phist[k] : 0.0;
      const ContactForce f = contact_force<Tangential, Cohesion, Central>(state, sc, vn, vt, xi_t, steady, central);
      const bool loaded = touching && !alone;
      // Force on i: -fn n + ft t, with t = (-ny, nx); j gets the opposite.
      // Both contact points sit at R from their centres on opposite sides,
      // and carry opposite forces: the torques are equal, R ft each.
      ofx[k] = loaded ? -f.fn * nx - f.ft * ny : 0.0;
      ofy[k] = loaded ? -f.fn * ny + f.ft * nx : 0.0;
      if constexpr (Tangential) otq[k] = loaded ? radius * f.ft : 0.0;
      if constexpr (Rolling) oroll[k] = loaded ? rolling_resistance(sc, f.fn_spring) : 0.0;
      // A contact that has ended takes its history with it.
      if constexpr (Tangential) phist[k] = alone ? phist[k] : (touching ? xi_t : 0.0);
      if constexpr (Remember) pf_last[k] = alone ? pf_last[k] : (touching ? f.fn : 0.0);
      if constexpr (CentralT) pft_last[k] = alone ? pft_last[k] : (touching ? f.ft : 0.0);
      if constexpr (Onset) pspecial[k] = alone ? 1 : 0;
      max_overlap = std::max(max_overlap, loaded ? delta : 0.0);  // an overlap is positive
      if constexpr (Tangential) sliding += loaded && f.sliding ? 1 : 0;
      touching_count += touching ? 1 : 0;
    }
    max_overlap_out = std::max(max_overlap_out, max_overlap);
    sliding_out += sliding;
    touching_out += touching_count;
  }

  // Pass 1's other pairs, one at a time: a contact touching or releasing
  // within the step (eq. 13's weights), or one that has just parted and
  // still pushes over the part of the window it was in contact (the
  // release tail).
  void one_pair(int k, double& max_overlap, long& sliding) const {
    const int i = row[k], j = partner[k];
    const double dx = across_seam<Periodic>(x[j] - x[i], length, half_length), dy = y[j] - y[i];
    const double r2 = dx * dx + dy * dy;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const double axr = ax_last[i] - ax_last[j], ayr = ay_last[i] - ay_last[j];
    double Fx = 0, Fy = 0, T = 0, M = 0;
    if (r2 >= contact2) {  // parted, with a force at the last step
      const double r = std::sqrt(r2);
      const double nx = dx / r, ny = dy / r;
      const double vn = dvx * nx + dvy * ny;
      CentralDashpot central;
      if constexpr (Central) central = central_dashpot(vn, axr * nx + ayr * ny, f_last[k], central_k, false);
      const double fn = release_tail<Law, Central>(law, r - contact, vn, dt, central);
      const double ft = CentralT ? release_tail_tangential(law, ft_last[k], r - contact, vn, dt) : 0.0;
      Fx = -(fn * nx) - ft * ny;  // on i; j the opposite
      Fy = -(fn * ny) + ft * nx;
      if constexpr (CentralT) T = R * ft;
      if constexpr (Tangential) hist[k] = 0.0;
      f_last[k] = 0.0;
      if constexpr (CentralT) ft_last[k] = 0.0;
    } else {
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const double nx = dx * inv_r, ny = dy * inv_r;
      const double delta = contact - r;
      max_overlap = std::max(max_overlap, delta);
      const double vn = dvx * nx + dvy * ny;
      const double vt = Tangential ? (-dvx * ny + dvy * nx + R * (w[i] + w[j])) : 0.0;
      const ContactState state = law.at(delta);
      OnsetWeights weights = full_step(dt);
      double push, vn_now;
      near_surface<Tangential>(delta, vn, state.fn_spring, dt, half_dt_over_m, push, vn_now);
      const double e = time_to_surface(dx, dy, push * nx - dvx, push * ny - dvy, contact2);
      if (vn_now > 0 || e < half_dt) {  // a release later than dt/2 is the next step's
        weights = onset_weights<Law::spring_onset_quarters, Law::dashpot_onset_quarters>(e, dt);
        weights.touch = vn_now > 0;
      }
      if (vn_now <= 0) {
        weights.release = e;
        weights.spring_power = 0.25 * Law::spring_onset_quarters;
      }
      CentralDashpot central;
      if constexpr (Central)
        central = central_dashpot(vn, axr * nx + ayr * ny, f_last[k], central_k, weights.dashpot == 1.0);
      if constexpr (CentralT)
        central_tangential(central, vt, -axr * ny + ayr * nx + R * (alpha_last[i] + alpha_last[j]), ft_last[k],
                           central_k, weights.dashpot == 1.0);
      double xi_t = 0.0;
      if constexpr (Tangential) xi_t = hist[k];
      const ContactForce f = contact_force<Tangential, Cohesion, Central>(state, c, vn, vt, xi_t, weights, central);
      if constexpr (Remember) f_last[k] = f.fn;
      if constexpr (CentralT) ft_last[k] = f.ft;
      if constexpr (Tangential) {
        hist[k] = xi_t;
        sliding += f.sliding;
      }
      Fx = -f.fn * nx - f.ft * ny;
      Fy = -f.fn * ny + f.ft * nx;
      if constexpr (Tangential) T = R * f.ft;
      if constexpr (Rolling) M = rolling_resistance(c, f.fn_spring);
    }
    out_fx[k] = Fx;
    out_fy[k] = Fy;
    if constexpr (Tangential) out_torque[k] = T;
    if constexpr (Rolling) out_rolling[k] = M;
  }

  // Pass 1 over the pairs of rows [lo, hi). Called, not inlined, by the
  // one-thread and the threaded loop alike, so that both run the same
  // instructions (see wall_contacts' run).
  [[gnu::noinline]] void compute(int lo, int hi, NeighbourList& nl, double& max_overlap, long& sliding,
                                 long& touching) const {
    const int k_lo = nl.first[lo], k_hi = nl.first[hi];
    steady_pairs(k_lo, k_hi, max_overlap, sliding, touching);
    // Every pair stored: gather_crossing adds each (kind 2), zeros too.
    std::fill(nl.pair_forces.kind.begin() + k_lo, nl.pair_forces.kind.begin() + k_hi, std::uint8_t{2});
    if constexpr (Onset)
      for (int k = k_lo; k < k_hi; ++k)
        if (special[k]) one_pair(k, max_overlap, sliding);
  }
};

// Pass 2 over rows [lo, hi): each row's stored shares into its sum, in
// list order, and the opposite share into the partner where own(i, j)
// (else gather_crossing adds it); the row's sum at the row's end.
template <bool Tangential, bool Rolling, class Own>
[[gnu::always_inline]] inline void add_row_shares(int lo, int hi, const std::int32_t* __restrict first,
                                                  const std::int32_t* __restrict partner, const double* __restrict sfx,
                                                  const double* __restrict sfy, const double* __restrict stq,
                                                  const double* __restrict sroll, double* __restrict fx,
                                                  double* __restrict fy, double* __restrict tq,
                                                  double* __restrict roll, Own own) {
  for (int i = lo; i < hi; ++i) {
    double fxi = 0, fyi = 0, tqi = 0, rolli = 0;
    for (int k = first[i]; k < first[i + 1]; ++k) {
      const double Fx = sfx[k], Fy = sfy[k];
      fxi += Fx;
      fyi += Fy;
      const double T = Tangential ? stq[k] : 0.0, M = Rolling ? sroll[k] : 0.0;
      if constexpr (Tangential) tqi += T;
      if constexpr (Rolling) rolli += M;
      const int j = partner[k];
      if (own(i, j)) {
        fx[j] -= Fx;
        fy[j] -= Fy;
        if constexpr (Tangential) tq[j] += T;
        if constexpr (Rolling) roll[j] += M;
      }
    }
    fx[i] += fxi;
    fy[i] += fyi;
    if constexpr (Tangential) tq[i] += tqi;
    if constexpr (Rolling) roll[i] += rolli;
  }
}

template <bool Tangential, bool Rolling, class Own>
[[gnu::always_inline]] inline void add_rows(int lo, int hi, Particles& p, const NeighbourList& nl, Own own) {
  const NeighbourList::PairForces& in = nl.pair_forces;
  add_row_shares<Tangential, Rolling>(lo, hi, nl.first.data(), nl.partner.data(), in.fx.data(), in.fy.data(),
                                      in.torque.data(), in.rolling.data(), p.fx.data(), p.fy.data(),
                                      p.torque.data(), p.rolling_torque.data(), own);
}

// The sparse loop (sparse_pair_contacts): one pass that leaves a pair apart
// at the distance test, for lists whose pairs are nearly all apart (a
// suspension), where the dense loop's full work on every pair costs more.
// Where it puts a pair's forces, and which pairs a pass computes.
//   DirectSink (one thread): every pair, its partner's share straight into
//   the particles' sums as the loop goes, the row's own sum at the row's
//   end.
//   With threads each takes a run of rows [lo, hi), and its particles'
//   sums. A pair whose partner j is a later row of the same run is the
//   run's own (RunSink: as DirectSink). The others (partners in another
//   run, or before the row: the periodic seam) cross: CrossSink computes
//   them first and stores their forces (nl.pair_forces); RunSink then adds
//   a stored force to its row's sum in the row's order, and
//   gather_crossing adds the partners' shares before and after the run's
//   own, in row order. So every sum is added in DirectSink's order, and a
//   run is the same to the bit on any number of threads.
template <bool Tangential, bool Rolling>
struct DirectSink {
  double* __restrict fx;
  double* __restrict fy;
  double* __restrict tq;
  double* __restrict roll;
  static bool computes(int, int) { return true; }
  void stored(int, double&, double&, double&, double&) const {}
  void apart(int) const {}
  void force(int, int j, double Fx, double Fy) const {
    fx[j] -= Fx;
    fy[j] -= Fy;
  }
  void torques(int, int j, double T, double M) const {
    if constexpr (Tangential) tq[j] += T;
    if constexpr (Rolling) roll[j] += M;
  }
  void row(int i, double Fx, double Fy, double T, double M) const {
    fx[i] += Fx;
    fy[i] += Fy;
    if constexpr (Tangential) tq[i] += T;
    if constexpr (Rolling) roll[i] += M;
  }
};

template <bool Tangential, bool Rolling>
struct RunSink : DirectSink<Tangential, Rolling> {
  const NeighbourList::PairForces* in;
  int hi;
  bool computes(int i, int j) const { return j > i && j < hi; }
  void stored(int k, double& fxi, double& fyi, double& tqi, double& rolli) const {
    if (in->kind[k] == 0) return;
    fxi += in->fx[k];
    fyi += in->fy[k];
    if (in->kind[k] == 2) {
      if constexpr (Tangential) tqi += in->torque[k];
      if constexpr (Rolling) rolli += in->rolling[k];
    }
  }
};

template <bool Tangential, bool Rolling>
struct CrossSink {
  NeighbourList::PairForces* out;
  int hi;
  bool computes(int i, int j) const { return !(j > i && j < hi); }
  void stored(int, double&, double&, double&, double&) const {}
  void apart(int k) const { out->kind[k] = 0; }
  void force(int k, int, double Fx, double Fy) const {
    out->kind[k] = 1;
    out->fx[k] = Fx;
    out->fy[k] = Fy;
  }
  void torques(int k, int, double T, double M) const {
    out->kind[k] = 2;
    if constexpr (Tangential) out->torque[k] = T;
    if constexpr (Rolling) out->rolling[k] = M;
  }
  void row(int, double, double, double, double) const {}
};

// The pairs of rows [lo, hi).
// Central: the normal dashpot sees v_n (dashpot_velocity.hpp), which needs
// each contact's last normal force (nl.normal_force) and each particle's
// last acceleration (p.ax_last, p.ay_last); the release tail needs the
// former too, to know which pairs touched at the last step.
template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool Periodic, bool Onset, bool Central,
          class Sink>
[[gnu::always_inline]] inline void pair_rows(int lo, int hi, Particles& p, NeighbourList& nl,
                                             const ContactContext& ctx, const Sink& sink, double& max_overlap_out,
                                             long& sliding_out, long& touching_out) {
  constexpr bool Remember = Onset || Central;
  const Law& law = *std::get_if<Law>(&ctx.pair);
  const SurfaceCoefficients& c = law.surface;
  const double R = ctx.radius, contact = 2.0 * R, contact2 = contact * contact;
  const double dt = ctx.dt, length = ctx.length, half_length = 0.5 * ctx.length;
  const OnsetWeights steady = full_step(dt);
  const double half_dt = 0.5 * dt;
  const double half_dt_over_m = half_dt / c.m_eff;  // speed gained per unit force over dt/2
  const CentralConstants central_k = CentralConstants::of(law, dt);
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
  const double* __restrict alpha_last = p.alpha_last.data();
  double* __restrict ft_last = nl.tangential_force.data();
  constexpr bool CentralT = Central && Tangential;  // the tangential dashpot at v_t,n
  double max_overlap = max_overlap_out;
  long sliding = 0, touching = 0;

  for (int i = lo; i < hi; ++i) {
    const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], wi = w[i];
    const double axi = Central ? ax_last[i] : 0.0, ayi = Central ? ay_last[i] : 0.0;
    const double ali = CentralT ? alpha_last[i] : 0.0;
    double fxi = 0, fyi = 0, tqi = 0, rolli = 0;
    for (int k = first[i]; k < first[i + 1]; ++k) {
      const int j = partner[k];
      if (!sink.computes(i, j)) {
        sink.stored(k, fxi, fyi, tqi, rolli);
        continue;
      }
      const double dx = across_seam<Periodic>(x[j] - xi, length, half_length);
      const double dy = y[j] - yi;
      const double r2 = dx * dx + dy * dy;
      if (r2 >= contact2) {
        // The contact has ended: its history goes with it (stored only when
        // set, so that the pairs that never touch leave their lines clean).
        if constexpr (Tangential)
          if (hist[k] != 0.0) hist[k] = 0.0;
        sink.apart(k);
        if constexpr (Remember) {
          if (f_last[k] != 0.0) {
            if constexpr (Onset) {
              const double r = std::sqrt(r2);
              const double nx = dx / r, ny = dy / r;
              const double vn = (vxi - vx[j]) * nx + (vyi - vy[j]) * ny;
              CentralDashpot central;
              if constexpr (Central)
                central = central_dashpot(vn, (axi - ax_last[j]) * nx + (ayi - ay_last[j]) * ny, f_last[k],
                                          central_k, false);
              const double fn = release_tail<Law, Central>(law, r - contact, vn, dt, central);
              const double ft = CentralT ? release_tail_tangential(law, ft_last[k], r - contact, vn, dt) : 0.0;
              const double Fx = rounded(-(fn * nx) - ft * ny), Fy = rounded(-(fn * ny) + ft * nx);  // on i; j the opposite
              fxi += Fx;
              fyi += Fy;
              sink.force(k, j, Fx, Fy);
              if constexpr (CentralT) {
                const double T = rounded(R * ft);
                tqi += T;
                sink.torques(k, j, T, 0.0);
              }
            }
            f_last[k] = 0.0;
            if constexpr (CentralT) ft_last[k] = 0.0;
          }
        }
        continue;
      }
      ++touching;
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
        double push, vn_now;
        if (near_surface<Tangential>(delta, vn, state.fn_spring, dt, half_dt_over_m, push, vn_now)) {
          const double e = time_to_surface(dx, dy, push * nx - dvx, push * ny - dvy, contact2);
          if (vn_now > 0 || e < half_dt) {  // a release later than dt/2 is the next step's
            weights = onset_weights<Law::spring_onset_quarters, Law::dashpot_onset_quarters>(e, dt);
            weights.touch = vn_now > 0;
          }
          if (vn_now <= 0) {
            weights.release = e;
            weights.spring_power = 0.25 * Law::spring_onset_quarters;
          }
        }
      }
      CentralDashpot central;
      if constexpr (Central)
        central = central_dashpot(vn, (axi - ax_last[j]) * nx + (ayi - ay_last[j]) * ny, f_last[k], central_k,
                                  weights.dashpot == 1.0);
      // The contact points' relative tangential acceleration over the last
      // step: (a_i - a_j) . t + R (alpha_i + alpha_j).
      if constexpr (CentralT)
        central_tangential(central, vt, -(axi - ax_last[j]) * ny + (ayi - ay_last[j]) * nx + R * (ali + alpha_last[j]),
                           ft_last[k], central_k, weights.dashpot == 1.0);
      double xi_t = 0.0;
      if constexpr (Tangential) xi_t = hist[k];
      const ContactForce f = contact_force<Tangential, Cohesion, Central>(state, c, vn, vt, xi_t, weights, central);
      if constexpr (Remember) f_last[k] = f.fn;
      if constexpr (CentralT) ft_last[k] = f.ft;
      if constexpr (Tangential) {
        hist[k] = xi_t;
        sliding += f.sliding;
      }
      // Force on i: -fn n + ft t, with t = (-ny, nx); j gets the opposite.
      const double Fx = rounded(-f.fn * nx - f.ft * ny);
      const double Fy = rounded(-f.fn * ny + f.ft * nx);
      fxi += Fx;
      fyi += Fy;
      sink.force(k, j, Fx, Fy);
      // Both contact points sit at R from their centres on opposite sides,
      // and carry opposite forces: the torques are equal, R ft each.
      const double T = Tangential ? rounded(R * f.ft) : 0.0;
      const double M = Rolling ? rounded(rolling_resistance(c, f.fn_spring)) : 0.0;
      if constexpr (Tangential) tqi += T;
      if constexpr (Rolling) rolli += M;
      if constexpr (Tangential || Rolling) sink.torques(k, j, T, M);
    }
    sink.row(i, fxi, fyi, tqi, rolli);
  }
  max_overlap_out = max_overlap;
  sliding_out += sliding;
  touching_out += touching;
}

// The crossing pairs' shares of the reached particles of run [lo, hi):
// those of rows before the run, added before the run's own pairs (Before),
// or those of rows after each particle's own (the periodic seam's), after
// them.
template <bool Tangential, bool Rolling, bool Before>
void gather_crossing(const std::vector<std::int32_t>& reached, int lo, Particles& p, const NeighbourList& nl) {
  const NeighbourList::PairForces& in = nl.pair_forces;
  for (const int m : reached) {
    int s = nl.in_first[m], e = nl.in_first[m + 1];
    if (Before) {
      while (e > s && nl.in_row[e - 1] >= lo) --e;
    } else {
      while (s < e && nl.in_row[s] < m) ++s;
    }
    for (; s < e; ++s) {
      const int k = nl.in_pair[s];
      if (in.kind[k] == 0) continue;
      p.fx[m] -= in.fx[k];
      p.fy[m] -= in.fy[k];
      if (in.kind[k] == 2) {
        if constexpr (Tangential) p.torque[m] += in.torque[k];
        if constexpr (Rolling) p.rolling_torque[m] += in.rolling[k];
      }
    }
  }
}

// Run [lo, hi)'s part of the plan (NeighbourList::PairForces): its rows with a
// crossing pair, and its particles that a crossing pair reaches.
inline void plan_run(const NeighbourList& nl, int lo, int hi, std::vector<std::int32_t>& crossing_rows,
                     std::vector<std::int32_t>& reached) {
  crossing_rows.clear();
  reached.clear();
  for (int i = lo; i < hi; ++i) {
    for (int k = nl.first[i]; k < nl.first[i + 1]; ++k) {
      const int j = nl.partner[k];
      if (!(j > i && j < hi)) {
        crossing_rows.push_back(i);
        break;
      }
    }
    for (int s = nl.in_first[i]; s < nl.in_first[i + 1]; ++s)
      if (nl.in_row[s] < lo || nl.in_row[s] > i) {
        reached.push_back(i);
        break;
      }
  }
}

// Runs of rows a thread's share of the pairs is cut into.
constexpr int kRunsPerThread = 8;

// The threads' runs of rows for this list (NeighbourList::PairForces),
// each holding about an equal share of the pairs, cut once a list; true
// when cut anew, so that each run plans its part (plan_run).
inline bool cut_into_runs(NeighbourList& nl, int n, int runs) {
  NeighbourList::PairForces& out = nl.pair_forces;
  if (out.list == nl.rebuilds() && out.runs == runs) return false;
  const std::size_t pairs = nl.partner.size();
  out.list = nl.rebuilds();
  out.runs = runs;
  out.bounds.assign(runs + 1, n);
  for (int r = 0; r < runs; ++r) {
    const auto target = static_cast<std::int32_t>(pairs * r / runs);
    out.bounds[r] = static_cast<int>(std::lower_bound(nl.first.begin(), nl.first.end() - 1, target) - nl.first.begin());
  }
  out.bounds[0] = 0;
  out.crossing_rows.resize(runs);
  out.reached.resize(runs);
  return true;
}

template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool Periodic, bool Onset, bool Central>
void sparse_pair_contacts(Particles& p, NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch,
                          long& touching) {
  const int n = static_cast<int>(p.size());
  if (ctx.threads <= 1) {
    const DirectSink<Tangential, Rolling> sink{p.fx.data(), p.fy.data(), p.torque.data(), p.rolling_torque.data()};
    pair_rows<Law, Tangential, Cohesion, Rolling, Periodic, Onset, Central>(0, n, p, nl, ctx, sink, watch.max_overlap,
                                                                            watch.sliding_contacts, touching);
    return;
  }
  // Threads: the rows are cut into runs holding about equal shares of the
  // pairs (see DirectSink), planned once a list; the threads take runs as
  // they come free (a core that runs slower, as a shared one may, then
  // takes fewer). The sums do not depend on how the rows are cut or who
  // takes which run; max and integer sums do not depend on the order.
  NeighbourList::PairForces& out = nl.pair_forces;
  const std::size_t pairs = nl.partner.size();
  for (auto* v : {&out.fx, &out.fy, &out.torque, &out.rolling}) v->resize(pairs);
  out.kind.resize(pairs);
  const int runs = kRunsPerThread * ctx.threads;
  const bool replan = cut_into_runs(nl, n, runs);
  double max_overlap = watch.max_overlap;
  long sliding = 0;
#pragma omp parallel num_threads(ctx.threads) reduction(max : max_overlap) reduction(+ : sliding, touching)
  {
    double mo = watch.max_overlap;
    long sl = 0, tc = 0;
#pragma omp for schedule(dynamic, 1)
    for (int r = 0; r < runs; ++r) {
      const int lo = out.bounds[r], hi = out.bounds[r + 1];
      if (replan) plan_run(nl, lo, hi, out.crossing_rows[r], out.reached[r]);
      const CrossSink<Tangential, Rolling> cross{&out, hi};
      for (const int i : out.crossing_rows[r])
        pair_rows<Law, Tangential, Cohesion, Rolling, Periodic, Onset, Central>(i, i + 1, p, nl, ctx, cross, mo, sl, tc);
    }  // the implied barrier: every crossing pair is stored
#pragma omp for schedule(dynamic, 1)
    for (int r = 0; r < runs; ++r) {
      const int lo = out.bounds[r], hi = out.bounds[r + 1];
      gather_crossing<Tangential, Rolling, true>(out.reached[r], lo, p, nl);
      RunSink<Tangential, Rolling> own;
      static_cast<DirectSink<Tangential, Rolling>&>(own) = {p.fx.data(), p.fy.data(), p.torque.data(),
                                                            p.rolling_torque.data()};
      own.in = &out;
      own.hi = hi;
      pair_rows<Law, Tangential, Cohesion, Rolling, Periodic, Onset, Central>(lo, hi, p, nl, ctx, own, mo, sl, tc);
      gather_crossing<Tangential, Rolling, false>(out.reached[r], lo, p, nl);
    }
    max_overlap = std::max(max_overlap, mo);
    sliding += sl;
    touching += tc;
  }
  watch.max_overlap = max_overlap;
  watch.sliding_contacts += sliding;
}

template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool Periodic, bool Onset, bool Central>
void dense_pair_contacts(Particles& p, NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch,
                         long& touching) {
  const int n = static_cast<int>(p.size());
  const PairLoop<Law, Tangential, Cohesion, Rolling, Periodic, Onset, Central> loop(p, nl, ctx);
  if (ctx.threads <= 1) {
    loop.compute(0, n, nl, watch.max_overlap, watch.sliding_contacts, touching);
    add_rows<Tangential, Rolling>(0, n, p, nl, [](int, int) { return true; });
    return;
  }
  // Threads: the runs of sparse_pair_contacts, every pair of a run computed
  // first, then each run's sums added as the one-thread loop adds them.
  NeighbourList::PairForces& out = nl.pair_forces;
  const int runs = kRunsPerThread * ctx.threads;
  const bool replan = cut_into_runs(nl, n, runs);
  double max_overlap = watch.max_overlap;
  long sliding = 0;
#pragma omp parallel num_threads(ctx.threads) reduction(max : max_overlap) reduction(+ : sliding, touching)
  {
    double mo = watch.max_overlap;
    long sl = 0, tc = 0;
#pragma omp for schedule(dynamic, 1)
    for (int r = 0; r < runs; ++r) {
      const int lo = out.bounds[r], hi = out.bounds[r + 1];
      if (replan) plan_run(nl, lo, hi, out.crossing_rows[r], out.reached[r]);
      loop.compute(lo, hi, nl, mo, sl, tc);
    }  // the implied barrier: every pair is stored
#pragma omp for schedule(dynamic, 1)
    for (int r = 0; r < runs; ++r) {
      const int lo = out.bounds[r], hi = out.bounds[r + 1];
      gather_crossing<Tangential, Rolling, true>(out.reached[r], lo, p, nl);
      add_rows<Tangential, Rolling>(lo, hi, p, nl, [hi](int i, int j) { return j > i && j < hi; });
      gather_crossing<Tangential, Rolling, false>(out.reached[r], lo, p, nl);
    }
    max_overlap = std::max(max_overlap, mo);
    sliding += sl;
    touching += tc;
  }
  watch.max_overlap = max_overlap;
  watch.sliding_contacts += sliding;
}

// The share of the listed pairs in contact at the last step from which the
// pair loop takes every pair in vector registers (dense_pair_contacts);
// below it nearly every listed pair is apart, and the loop that leaves a
// pair apart at the distance test (sparse_pair_contacts) is cheaper. Set
// by a study of 0 to 0.5 on a settling bed and a dispersed coupled run
// (bench/README.md, "Two pair loops"): from 0.05 to 0.2 both are within
// 3 % of their fastest. The choice is the same on every thread (the count
// is the whole list's, checkpointed), and each loop is the same to the bit
// on any number of them.
constexpr double kDenseShare = 0.1;

template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool Periodic, bool Onset, bool Central>
void pair_contacts(Particles& p, NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch) {
  NeighbourList::PairForces& out = nl.pair_forces;
  const bool dense = static_cast<double>(out.touching) >= kDenseShare * static_cast<double>(nl.partner.size());
  long touching = 0;
  if (dense)
    dense_pair_contacts<Law, Tangential, Cohesion, Rolling, Periodic, Onset, Central>(p, nl, ctx, watch, touching);
  else
    sparse_pair_contacts<Law, Tangential, Cohesion, Rolling, Periodic, Onset, Central>(p, nl, ctx, watch, touching);
  out.touching = touching;
}

// One wall, flat, with outward normal (nx, ny) from the particle into the
// wall; `gap` is the distance from the centre to the wall.
// (axl, ayl): the particle's last acceleration; f_last: this wall
// contact's last normal force (Central, or Onset for the release tail).
template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool Onset, bool Central>
[[gnu::always_inline]] inline void wall_contact(const Law& law, double R, double dt, double gap, double nx, double ny,
                                                double vxi, double vyi, double wi, double axl, double ayl,
                                                const CentralConstants& central_k, double alphal, double& xi_t, double& f_last, double& ft_last,
                                                double& fx, double& fy, double& tq, double& roll, double& max_overlap,
                                                long& sliding) {
  constexpr bool Remember = Onset || Central;
  constexpr bool CentralT = Central && Tangential;
  const SurfaceCoefficients& c = law.surface;
  const double delta = R - gap;
  const double half_dt = 0.5 * dt;
  if (delta <= 0) {
    if constexpr (Tangential)
      if (xi_t != 0.0) xi_t = 0.0;  // stored only when set, as pair_rows
    if constexpr (Remember) {
      if (f_last != 0.0) {
        if constexpr (Onset) {
          const double vn = vxi * nx + vyi * ny;
          CentralDashpot central;
          if constexpr (Central) central = central_dashpot(vn, axl * nx + ayl * ny, f_last, central_k, false);
          const double fn = release_tail<Law, Central>(law, -delta, vn, dt, central);
          fx -= fn * nx;
          fy -= fn * ny;
          if constexpr (CentralT) {
            const double ft = release_tail_tangential(law, ft_last, -delta, vn, dt);
            fx -= ft * ny;
            fy += ft * nx;
            tq += R * ft;
          }
        }
        f_last = 0.0;
        if constexpr (CentralT) ft_last = 0.0;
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
    if (delta < std::abs(vn_now) * (Tangential && vn_now <= 0 ? 2.0 * dt : dt)) {  // as pair_rows
      const double e = delta / std::abs(vn_now);
      if (vn_now > 0 || e < half_dt) {  // a release later than dt/2 is the next step's
        weights = onset_weights<Law::spring_onset_quarters, Law::dashpot_onset_quarters>(e, dt);
        weights.touch = vn_now > 0;
      }
      if (vn_now <= 0) {
        weights.release = e;
        weights.spring_power = 0.25 * Law::spring_onset_quarters;
      }
    }
  }
  CentralDashpot central;
  if constexpr (Central)
    central = central_dashpot(vn, axl * nx + ayl * ny, f_last, central_k, weights.dashpot == 1.0);
  if constexpr (CentralT) central_tangential(central, vt, -axl * ny + ayl * nx + R * alphal, ft_last, central_k, weights.dashpot == 1.0);
  const ContactForce f = contact_force<Tangential, Cohesion, Central>(state, c, vn, vt, xi_t, weights, central);
  if constexpr (Remember) f_last = f.fn;
  if constexpr (CentralT) ft_last = f.ft;
  sliding += f.sliding;
  fx += -f.fn * nx - f.ft * ny;
  fy += -f.fn * ny + f.ft * nx;
  if constexpr (Tangential) tq += R * f.ft;
  if constexpr (Rolling) roll += rolling_resistance(c, f.fn_spring);
}

template <class Law, bool Tangential, bool Cohesion, bool Rolling, bool EndWalls, bool Onset, bool Central,
          bool Rough>
void wall_contacts(Particles& p, NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch) {
  const Law& law = *std::get_if<Law>(&ctx.wall);
  const double R = ctx.radius, dt = ctx.dt, D = ctx.width, L = ctx.length;
  const double sigma = ctx.wall_roughness;
  const CentralConstants central_k = CentralConstants::of(law, dt);
  // A candidate's walls, its forces added to its sums; returns the walls'
  // force on it.
  auto candidate = [&](const std::int32_t i, unsigned walls, double& max_overlap, long& sliding) __attribute__((always_inline)) {
    const double xi = p.x[i], yi = p.y[i];
    const double vxi = p.vx[i], vyi = p.vy[i], wi = p.omega[i];
    const double axl = Central ? p.ax_last[i] : 0.0, ayl = Central ? p.ay_last[i] : 0.0;
    const double alphal = Central && Tangential ? p.alpha_last[i] : 0.0;
    double fx = 0, fy = 0, tq = 0, roll = 0;
    auto touch = [&](int wall, double gap, double nx, double ny) __attribute__((always_inline)) {
      wall_contact<Law, Tangential, Cohesion, Rolling, Onset, Central>(
          law, R, dt, gap, nx, ny, vxi, vyi, wi, axl, ayl, central_k, alphal, p.wall_history[wall][i],
          p.wall_normal_force[wall][i], p.wall_tangential_force[wall][i], fx, fy, tq, roll, max_overlap, sliding);
    };
    // A pipe wall as Sommerfeld's virtual wall (wall_roughness.hpp): the
    // element met when the contact began, a plane through where it was met
    // with normal n' = cos(g) n + sin(g) t, t = (-ny, nx), sets the
    // contact's overlap and directions until the particle leaves it or
    // has travelled a diameter along it (then the next element, met where
    // it stands: the overlap runs on unbroken, only the directions turn).
    auto touch_pipe_wall = [&](int wall, double gap, double nx, double ny) __attribute__((always_inline)) {
      if constexpr (Rough) {
        double& g = p.wall_inclination[wall][i];
        double& ax = p.wall_anchor_x[wall][i];
        double& ay = p.wall_anchor_y[wall][i];
        double& a_overlap = p.wall_anchor_overlap[wall][i];
        double& travel = p.wall_anchor_travel[wall][i];
        const auto turned = [&](double by, double& tx, double& ty) __attribute__((always_inline)) {
          const double c = std::cos(by), sn = std::sin(by);
          tx = c * nx - sn * ny;
          ty = c * ny + sn * nx;
        };
        double overlap = R - gap, dx = 0, mx = nx, my = ny;
        if (g != kNoWallContact) {
          dx = xi - ax;
          if (dx > 0.5 * L) dx -= L;  // across the periodic ends
          if (dx < -0.5 * L) dx += L;
        }
        // An element is left behind after a diameter of travel, a little
        // more in one step at most; farther means the particle left the
        // wall's reach while on it (it cannot: NeighbourList's wall reach
        // covers element_rise), and that element is no more.
        if (g != kNoWallContact && std::abs(dx) > 3.0 * R) g = kNoWallContact;
        if (g != kNoWallContact) {
          turned(g, mx, my);
          overlap = a_overlap + dx * mx + (yi - ay) * my;
          if (overlap <= 0.0) {  // left the element: the law's release
            g = kNoWallContact;
            touch(wall, R - overlap, mx, my);
            return;
          }
        }
        if (overlap <= 0.0) {
          touch(wall, gap, nx, ny);
          return;
        }
        const double vn = vxi * nx + vyi * ny, vt = -vxi * ny + vyi * nx;
        // Off an element that faced away a particle can leave still inside
        // the real wall (by its travel times sin(gamma)); moving away from
        // the wall it meets no new element until it comes back.
        if (g == kNoWallContact && vn < 0.0) {
          touch(wall, R, nx, ny);
          return;
        }
        // An element lies ahead of where it was met: a particle that turns
        // back behind that point (up an element and down again) is off it,
        // and meets the next one there.
        const double along = dx * -ny + (yi - ay) * nx;  // travel along the tangent t = (-ny, nx)
        if (g == kNoWallContact || std::abs(dx) > 2.0 * R || along * travel < 0.0) {  // the next element, met here
          const bool fresh = g == kNoWallContact;
          // An impact sees the shadowed draw; a contact going on follows
          // the wall's profile, up and down alike (lasting_contact_angle).
          const double gamma = virtual_wall_inclination(sigma, fresh ? impact_angle(vn, vt) : lasting_contact_angle,
                                                        impact_key(ctx.roughness_seed, p.id[i], wall, ctx.step));
          // A contact going on keeps its overlap. A new one starts with at
          // most the overlap one step's approach can make: a particle that
          // comes back to the wall still inside it meets the next element
          // at its surface, not with a spring already compressed.
          a_overlap = fresh ? std::min(overlap, std::max(0.0, vn) * dt) : overlap;
          // The element starts where the particle stands, and rises back
          // to the mean wall over its diameter (element_height).
          const double h = element_height(gap, R, a_overlap);
          const double rise = std::atan(std::tan(gamma) - h / (2.0 * R));
          travel = vt < 0.0 ? -1.0 : 1.0;
          g = travel * rise;  // towards the direction of travel
          turned(g, mx, my);
          ax = xi;
          ay = yi;
          overlap = a_overlap;
        }
        touch(wall, R - overlap, mx, my);
        return;
      }
      touch(wall, gap, nx, ny);
    };
    // Only the walls within its reach (NeighbourList::wall_reach): the
    // others would add nothing, in the same order.
    if (walls & 1u) touch_pipe_wall(0, yi, 0.0, -1.0);     // y = 0
    if (walls & 2u) touch_pipe_wall(1, D - yi, 0.0, 1.0);  // y = D
    if constexpr (EndWalls) {
      if (walls & 4u) touch(2, xi, -1.0, 0.0);     // x = 0
      if (walls & 8u) touch(3, L - xi, 1.0, 0.0);  // x = L
    }
    p.fx[i] += fx;
    p.fy[i] += fy;
    if constexpr (Tangential) p.torque[i] += tq;
    if constexpr (Rolling) p.rolling_torque[i] += roll;
    return std::pair{fx, fy};
  };
  const std::vector<std::int32_t>& candidates = nl.wall_candidates;
  const std::uint8_t* reach = nl.wall_reach.data();
  std::vector<double>& fxs = nl.pair_forces.wall_fx;
  std::vector<double>& fys = nl.pair_forces.wall_fy;
  const long count = static_cast<long>(candidates.size());
  fxs.resize(count);
  fys.resize(count);
  // Candidates [lo, hi), the walls' force on each kept for the total. One
  // routine for one thread and for several, called and not inlined into
  // either: two inlined copies of the same code may round differently (the
  // compiler orders or fuses their products each its own way), and a run
  // on two threads would then not repeat the run on one
  // (tests/threads_test.cpp, with rough walls).
  const auto run = [&](long lo, long hi, double& max_overlap, long& sliding) __attribute__((noinline)) {
    for (long c = lo; c < hi; ++c) std::tie(fxs[c], fys[c]) = candidate(candidates[c], reach[c], max_overlap, sliding);
  };
  double max_overlap = watch.max_overlap;
  long sliding = 0;
  if (ctx.threads <= 1) {
    run(0, count, max_overlap, sliding);
  } else {
    // Each candidate is its own.
#pragma omp parallel num_threads(ctx.threads) reduction(max : max_overlap) reduction(+ : sliding)
    {
      const long t = omp_get_thread_num(), threads = omp_get_num_threads();
      run(count * t / threads, count * (t + 1) / threads, max_overlap, sliding);
    }
  }
  // The walls' total in the candidates' order.
  double wall_fx = 0, wall_fy = 0;
  for (long c = 0; c < count; ++c) {
    wall_fx += fxs[c];
    wall_fy += fys[c];
  }
  watch.max_overlap = max_overlap;
  watch.sliding_contacts += sliding;
  watch.wall_fx += wall_fx;
  watch.wall_fy += wall_fy;
}

// Bits: 1 tangential, 2 cohesion (only with tangential), 4 rolling,
// 8 periodic (pairs) or end walls (walls), 16 onset, 32 central dashpot,
// 64 rough pipe walls (walls only).
template <class Law, unsigned Bits>
void pair_entry(Particles& p, NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch) {
  pair_contacts<Law, (Bits & 1u) != 0, (Bits & 3u) == 3u, (Bits & 4u) != 0, (Bits & 8u) != 0, (Bits & 16u) != 0,
                (Bits & 32u) != 0>(p, nl, ctx, watch);
}
template <class Law, unsigned Bits>
void wall_entry(Particles& p, NeighbourList& nl, const ContactContext& ctx, ContactWatch& watch) {
  wall_contacts<Law, (Bits & 1u) != 0, (Bits & 3u) == 3u, (Bits & 4u) != 0, (Bits & 8u) != 0, (Bits & 16u) != 0,
                (Bits & 32u) != 0, (Bits & 64u) != 0>(p, nl, ctx, watch);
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
  static constexpr auto table = contact_loops::wall_table<Law>(std::make_integer_sequence<unsigned, 128>{});
  return table[bits];
}

}  // namespace pneumap
