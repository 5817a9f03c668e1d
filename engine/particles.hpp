#pragma once
// The particle state, structure-of-arrays: one contiguous array per
// component, so the contact and integration loops stream through memory.
//
// Particles are spheres of one size moving in the x-y plane with one
// angular velocity about z (the pseudo-3D reading, docs/scene.md). The arrays are kept in cell order
// (re-sorted at every neighbour-list rebuild); `id` maps a slot back to the
// particle's stable number.

#include <array>
#include <cstdint>
#include <vector>

namespace pneumap {

struct Particles {
  // Positions (m), velocities (m/s) and spin (rad/s, counter-clockwise).
  // v and omega are the velocity at the current time level: what the
  // dashpots, the friction history and the output see.
  std::vector<double> x, y, vx, vy, omega;
  // Forces (N) and torques (N m) of the current step.
  std::vector<double> fx, fy, torque;
  // Sum of the rolling-friction torque magnitudes mu_r |f_cn| (N m) of the
  // current step, applied against the spin by the rolling stage.
  std::vector<double> rolling_torque;
  // Integrator state. Position Verlet: the displacement over the last step
  // (x_n - x_{n-1}, likewise for the angle). Velocity Verlet: the half-step
  // velocities v_{n-1/2}.
  std::vector<double> sx, sy, somega;
  // The translational acceleration (m/s^2) the last step applied, a_{n-1}:
  // the central dashpot's velocity estimate extrapolates it
  // (engine/contact/dashpot_velocity.hpp; kept only when a scene uses it).
  std::vector<double> ax_last, ay_last;
  // Tangential spring displacement (m) of each particle's contact with each
  // of the four walls: y = 0, y = D, x = 0, x = L.
  std::vector<double> wall_history[4];
  // The normal force (N) of each wall contact at the last step, 0 when
  // there was none (the central dashpot and the release tail).
  std::vector<double> wall_normal_force[4];
  // Scenes with gas only (empty otherwise): what the coupling sampled at
  // the last fluid step: gas velocity at the centre, porosity, the drag
  // coefficient beta = |f_f|/|u - v|, the pressure-gradient force
  // (engine/coupling/coupling.hpp).
  std::vector<double> gas_ux, gas_uy, gas_porosity, gas_beta, pressure_fx, pressure_fy;
  std::vector<std::int32_t> id;

  std::size_t size() const { return x.size(); }

  void resize(std::size_t n) {
    for (auto* a : arrays()) a->assign(is_gas_array(a) ? 0 : n, 0.0);
    id.resize(n);
  }
  // Allocates the gas arrays (scenes with gas).
  void enable_gas() {
    for (auto* a : arrays())
      if (is_gas_array(a)) a->assign(size(), 0.0);
  }

  // Every per-particle double array, for permuting together (the gas ones
  // are empty in scenes without gas).
  std::array<std::vector<double>*, 28> arrays() {
    return {&x,  &y,  &vx, &vy, &omega, &fx, &fy, &torque, &rolling_torque, &sx, &sy, &somega, &ax_last, &ay_last,
            &wall_history[0], &wall_history[1], &wall_history[2], &wall_history[3],
            &wall_normal_force[0], &wall_normal_force[1], &wall_normal_force[2], &wall_normal_force[3],
            &gas_ux, &gas_uy, &gas_porosity, &gas_beta, &pressure_fx, &pressure_fy};
  }

 private:
  bool is_gas_array(const std::vector<double>* a) const {
    return a == &gas_ux || a == &gas_uy || a == &gas_porosity || a == &gas_beta || a == &pressure_fx ||
           a == &pressure_fy;
  }

 public:
};

}  // namespace pneumap
