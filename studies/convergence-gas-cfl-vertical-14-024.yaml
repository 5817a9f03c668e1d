# Issue 29: the gas step on the paper's vertical 14 m/s / 0.24 case (the
# plug of paper-vertical.yaml, Fig. 1b): the finest gas step (CFL 0.0625,
# 3 DEM steps a gas step at 14 m/s) against 0.25 and 0.5, three seeds,
# the accuracy defaults otherwise, the window 1-2 s.
#
#   pneumap run studies/convergence-gas-cfl-vertical-14-024.yaml --db results/gas-cfl.sqlite -j 2
#   python3 studies/convergence_table.py results/gas-cfl.sqlite convergence-gas-cfl-vertical-14-024 time.fluid_cfl 0.0625
study: convergence-gas-cfl-vertical-14-024
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.24, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0, fluid_dt: auto, fluid_cfl: 0.0625}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.25, 0.5]
seeds: [1, 2, 3]
classify:
  from: 1.0
reference:
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_window_mean, value: finest, source: "time-averaged pressure drop over the window"}
  - {metric: largest_spanning_share, value: finest, source: "classifier: share in the largest plug"}
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: regime, value: finest}
