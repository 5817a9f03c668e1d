#include "integrators.hpp"

#include "parallel.hpp"

namespace pneumap {
namespace {

// The arrays the integrators stream through, and eqs. (1)-(2)'s
// accelerations. The arrays never overlap; GCC ignores __restrict on local
// pointers and gives up on checking a dozen streams for aliasing, so the
// loops say so with ivdep.
struct Streams {
  explicit Streams(Particles& p)
      : x(p.x.data()), y(p.y.data()), vx(p.vx.data()), vy(p.vy.data()), w(p.omega.data()), sx(p.sx.data()),
        sy(p.sy.data()), sw(p.somega.data()), ax(p.ax_last.data()), ay(p.ay_last.data()), al(p.alpha_last.data()),
        fx(p.fx.data()), fy(p.fy.data()), tq(p.torque.data()) {}
  double *x, *y, *vx, *vy, *w, *sx, *sy, *sw, *ax, *ay, *al;
  const double *fx, *fy, *tq;
};

template <bool Gravity>
struct Accelerations {
  explicit Accelerations(const IntegratorContext& c)
      : inv_mass(c.inv_mass), inv_inertia(c.inv_inertia), gx(Gravity ? c.gx : 0.0), gy(Gravity ? c.gy : 0.0) {}
  double x(const Streams& s, int i) const { return s.fx[i] * inv_mass + gx; }
  double y(const Streams& s, int i) const { return s.fy[i] * inv_mass + gy; }
  double spin(const Streams& s, int i) const { return s.tq[i] * inv_inertia; }
  double inv_mass, inv_inertia, gx, gy;
};

// Eq. (14) in displacement form: with s_n = x_n - x_{n-1},
//   s_{n+1} = s_n + a_n dt^2,  x_{n+1} = x_n + s_{n+1},
// which is x_{n+1} = 2 x_n - x_{n-1} + a_n dt^2 exactly, without forming
// the difference of two nearly equal positions. The first step starts from
// v_0: s_0 = v_0 dt - a_0 dt^2 / 2, so that x_1 = x_0 + v_0 dt + a_0 dt^2/2.
// The velocity the next step's forces see is s_{n+1} / dt.
// Keep: store a_n and alpha_n for the next step's central dashpots (p.ax_last, p.alpha_last).
// Particles [lo, hi).
template <bool Gravity, bool Start, bool Keep>
void position_verlet(Particles& p, const IntegratorContext& c, int lo, int hi) {
  const double dt = c.dt, dt2 = dt * dt, inv_dt = 1.0 / dt;
  const Streams s(p);
  const Accelerations<Gravity> a(c);
#pragma GCC ivdep
  for (int i = lo; i < hi; ++i) {
    const double ax = a.x(s, i), ay = a.y(s, i), alpha = a.spin(s, i);
    const double sx_old = Start ? s.vx[i] * dt - 0.5 * ax * dt2 : s.sx[i];
    const double sy_old = Start ? s.vy[i] * dt - 0.5 * ay * dt2 : s.sy[i];
    const double sw_old = Start ? s.w[i] * dt - 0.5 * alpha * dt2 : s.sw[i];
    if constexpr (Keep) {
      s.ax[i] = ax;
      s.ay[i] = ay;
      s.al[i] = alpha;
    }
    s.sx[i] = sx_old + ax * dt2;
    s.sy[i] = sy_old + ay * dt2;
    s.sw[i] = sw_old + alpha * dt2;  // the angle itself is never needed, only its steps
    s.x[i] += s.sx[i];
    s.y[i] += s.sy[i];
    s.vx[i] = s.sx[i] * inv_dt;
    s.vy[i] = s.sy[i] * inv_dt;
    s.w[i] = s.sw[i] * inv_dt;
  }
}

// Kick-drift-kick with the two kicks of consecutive steps merged:
// v_{n+1/2} = v_{n-1/2} + a_n dt, x_{n+1} = x_n + v_{n+1/2} dt; the first
// step starts from v_0 with a half kick.
template <bool Gravity, bool Start, bool Keep>
void velocity_verlet(Particles& p, const IntegratorContext& c, int lo, int hi) {
  const double dt = c.dt, kick = Start ? 0.5 * dt : dt;
  const Streams s(p);
  const Accelerations<Gravity> a(c);
#pragma GCC ivdep
  for (int i = lo; i < hi; ++i) {
    const double ax = a.x(s, i), ay = a.y(s, i), alpha = a.spin(s, i);
    if constexpr (Keep) {
      s.ax[i] = ax;
      s.ay[i] = ay;
      s.al[i] = alpha;
    }
    s.vx[i] += ax * kick;
    s.vy[i] += ay * kick;
    s.w[i] += alpha * kick;
    s.x[i] += s.vx[i] * dt;
    s.y[i] += s.vy[i] * dt;
  }
}

// Each particle's update is its own: the blocks may go to any thread.
template <void (*Update)(Particles&, const IntegratorContext&, int, int)>
void over_particles(Particles& p, const IntegratorContext& c) {
  parallel_blocks(c.threads, static_cast<long>(p.size()),
                  [&](long lo, long hi) { Update(p, c, static_cast<int>(lo), static_cast<int>(hi)); });
}

template <bool Gravity, bool Keep>
void position_verlet_entry(Particles& p, const IntegratorContext& c, bool start) {
  if (start) over_particles<&position_verlet<Gravity, true, Keep>>(p, c);
  else over_particles<&position_verlet<Gravity, false, Keep>>(p, c);
}
template <bool Gravity, bool Keep>
void velocity_verlet_entry(Particles& p, const IntegratorContext& c, bool start) {
  if (start) over_particles<&velocity_verlet<Gravity, true, Keep>>(p, c);
  else over_particles<&velocity_verlet<Gravity, false, Keep>>(p, c);
}

template <bool Keep>
IntegratorKernel select(Integrator kind, bool gravity) {
  if (kind == Integrator::verlet)
    return gravity ? &position_verlet_entry<true, Keep> : &position_verlet_entry<false, Keep>;
  return gravity ? &velocity_verlet_entry<true, Keep> : &velocity_verlet_entry<false, Keep>;
}

}  // namespace

IntegratorKernel select_integrator(Integrator kind, bool gravity, bool keep_acceleration) {
  return keep_acceleration ? select<true>(kind, gravity) : select<false>(kind, gravity);
}

}  // namespace pneumap
