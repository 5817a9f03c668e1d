# Issue 29: the 30 m/s / 0.16 case as stationary-gas-step-30-008.yaml has
# the 0.08 one: 3.5 s of gas, the window the last second (3.0-4.0 s), the
# finest gas step (CFL 0.0625, about one DEM step a gas step) against the
# default 0.25, three seeds each; the frames give any other window.
#
#   pneumap run studies/stationary-gas-step-30-016.yaml --db results/stationary.sqlite -j 2
#   python3 studies/window_series.py results/stationary.sqlite stationary-gas-step-30-016
study: stationary-gas-step-30-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 4.0, fluid_dt: auto, fluid_cfl: 0.0625}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.25]
seeds: [1, 2, 3]
classify:
  from: 3.0
reference:
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_window_mean, value: finest, source: "time-averaged pressure drop over the window"}
  - {metric: regime, value: finest}
