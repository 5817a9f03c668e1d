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

#include "state_archive.hpp"

namespace pneumap {

// A wall element's inclination while a particle touches no wall there
// (any value outside [-pi, pi]).
inline constexpr double kNoWallContact = 10.0;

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
  // The angular acceleration (rad/s^2) the last step applied: the central
  // tangential dashpot's estimate of the contact points' velocity (likewise).
  std::vector<double> alpha_last;
  // Tangential spring displacement (m) of each particle's contact with each
  // of the four walls: y = 0, y = D, x = 0, x = L.
  std::vector<double> wall_history[4];
  // The normal force (N) of each wall contact at the last step, 0 when
  // there was none (the central dashpot and the release tail).
  std::vector<double> wall_normal_force[4];
  // And its tangential force (N, along t = z x n; the central tangential dashpot).
  std::vector<double> wall_tangential_force[4];
  // Rough pipe walls only (empty otherwise): the virtual wall element each
  // particle is in contact with at y = 0 and y = D
  // (engine/contact/wall_roughness.hpp): its inclination (rad, a turn of
  // the wall's normal towards +x; kNoWallContact when none), and where it
  // was met: the centre (m), the overlap there (m), and the direction of
  // travel along the wall's tangent (+1 or -1) the element lies ahead in.
  std::vector<double> wall_inclination[2], wall_anchor_x[2], wall_anchor_y[2], wall_anchor_overlap[2],
      wall_anchor_travel[2];
  // Scenes with gas only (empty otherwise): what the coupling sampled at
  // the last fluid step: gas velocity at the centre, porosity, the drag
  // coefficient beta = |f_f|/|u - v|, the pressure-gradient force
  // (engine/coupling/coupling.hpp).
  std::vector<double> gas_ux, gas_uy, gas_porosity, gas_beta, pressure_fx, pressure_fy;
  // The drag over the DEM sub-steps since the last fluid step, summed
  // (Coupling::apply_drag), and what the gas took for the particle over
  // that step per unit time (Coupling::record_gas_take) (N). At a fluid
  // step the sums become what the gas still owes each particle
  // (Coupling::settle_drag, gas.drag_reaction).
  std::vector<double> drag_x_sum, drag_y_sum, drag_x_start, drag_y_start;
  // Scenes with lift or the fluid torque only (empty otherwise): the gas
  // vorticity at the centre (1/s) and the coefficients of
  // engine/coupling/lift.hpp, all sampled at the last fluid step.
  std::vector<double> gas_vorticity, lift_magnus, lift_saffman, lift_torque;
  std::vector<std::int32_t> id;

  std::size_t size() const { return x.size(); }

  // Every array, in slot order, for a checkpoint.
  void checkpoint(StateArchive& a) {
    a.section("particles");
    for (auto* v : arrays()) a.io(*v);
    a.io(id);
  }

  void resize(std::size_t n) {
    for (auto* a : arrays()) a->assign(is_gas_array(a) || is_rough_array(a) || is_lift_array(a) ? 0 : n, 0.0);
    id.resize(n);
  }
  // Allocates the lift arrays (scenes with lift or the fluid torque).
  void enable_lift() {
    for (auto* a : {&gas_vorticity, &lift_magnus, &lift_saffman, &lift_torque}) a->assign(size(), 0.0);
  }
  // Allocates the wall elements (scenes with rough walls), none in contact.
  void enable_rough_walls() {
    for (int w = 0; w < 2; ++w) {
      wall_inclination[w].assign(size(), kNoWallContact);
      for (auto* a : {&wall_anchor_x[w], &wall_anchor_y[w], &wall_anchor_overlap[w], &wall_anchor_travel[w]})
        a->assign(size(), 0.0);
    }
  }
  // Allocates the gas arrays (scenes with gas).
  void enable_gas() {
    for (auto* a : arrays())
      if (is_gas_array(a)) a->assign(size(), 0.0);
  }

  // Every per-particle double array, for permuting together (the gas ones
  // are empty in scenes without gas).
  std::array<std::vector<double>*, 51> arrays() {
    return {&x,  &y,  &vx, &vy, &omega, &fx, &fy, &torque, &rolling_torque, &sx, &sy, &somega, &ax_last, &ay_last,
            &alpha_last, &wall_history[0], &wall_history[1], &wall_history[2], &wall_history[3],
            &wall_normal_force[0], &wall_normal_force[1], &wall_normal_force[2], &wall_normal_force[3],
            &wall_tangential_force[0], &wall_tangential_force[1], &wall_tangential_force[2], &wall_tangential_force[3],
            &wall_inclination[0], &wall_inclination[1], &wall_anchor_x[0], &wall_anchor_x[1],
            &wall_anchor_y[0], &wall_anchor_y[1], &wall_anchor_overlap[0], &wall_anchor_overlap[1],
            &wall_anchor_travel[0], &wall_anchor_travel[1], &gas_ux, &gas_uy, &gas_porosity, &gas_beta, &pressure_fx, &pressure_fy, &drag_x_sum,
            &drag_y_sum, &drag_x_start, &drag_y_start,
            &gas_vorticity, &lift_magnus, &lift_saffman, &lift_torque};
  }

 private:
  bool is_lift_array(const std::vector<double>* a) const {
    return a == &gas_vorticity || a == &lift_magnus || a == &lift_saffman || a == &lift_torque;
  }
  bool is_rough_array(const std::vector<double>* a) const {
    for (int w = 0; w < 2; ++w)
      if (a == &wall_inclination[w] || a == &wall_anchor_x[w] || a == &wall_anchor_y[w] ||
          a == &wall_anchor_overlap[w] || a == &wall_anchor_travel[w])
        return true;
    return false;
  }
  bool is_gas_array(const std::vector<double>* a) const {
    return a == &gas_ux || a == &gas_uy || a == &gas_porosity || a == &gas_beta || a == &pressure_fx ||
           a == &pressure_fy || a == &drag_x_sum || a == &drag_y_sum || a == &drag_x_start ||
           a == &drag_y_start;
  }

 public:
};

}  // namespace pneumap
