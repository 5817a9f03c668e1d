# Issue 29: the 30 m/s / 0.08 case run on to 8 s (7.5 s of gas), as
# stationary-long-30-016.yaml has the 0.16 one: over 3-4 s its solids
# still slow (21.8 to 21.4 m/s over 1-4 s,
# stationary-gas-step-30-008.yaml). The finest gas step (CFL 0.0625, one
# DEM step a gas step) against the default 0.25 and 0.5, three seeds
# each; the window the last two seconds (6-8 s).
#
#   pneumap run studies/stationary-long-30-008.yaml --db results/stationary-long.sqlite -j 2
#   python3 studies/window_series.py results/stationary-long.sqlite stationary-long-30-008 --width 1.0 --from 1.0
#   python3 studies/convergence_table.py results/stationary-long.sqlite stationary-long-30-008 time.fluid_cfl 0.0625
study: stationary-long-30-008
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.0625}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.25, 0.5]
seeds: [1, 2, 3]
classify:
  from: 6.0
reference:
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_window_mean, value: finest, source: "time-averaged pressure drop over the window"}
  - {metric: regime, value: finest}
