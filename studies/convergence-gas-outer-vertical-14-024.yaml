# Issue 29: how many outer iterations a gas step needs. The base iterates
# each step to gas.tolerance (1e-4, outer_correctors: auto); the axis takes
# a fixed number of PISO outer iterations whatever the residuals (1:
# Issa's non-iterative PISO, as DPMFoam runs), at the default CFL target.
# Three seeds; the finest here is the base.
#
#   pneumap run studies/convergence-gas-outer-vertical-14-024.yaml --db results/gas-outer.sqlite -j 2
#   python3 studies/convergence_table.py results/gas-outer.sqlite convergence-gas-outer-vertical-14-024 gas.outer_correctors auto
study: convergence-gas-outer-vertical-14-024
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.24, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3, outer_correctors: auto}
  time: {duration: 2.0, fluid_cfl: 0.25}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  gas.outer_correctors: [1, 2]
seeds: [1, 2, 3]
classify:
  from: 1.0
reference:
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_window_mean, value: finest, source: "time-averaged pressure drop over the window"}
  - {metric: largest_spanning_share, value: finest, source: "classifier: share in the largest plug"}
  - {metric: regime, value: finest}
