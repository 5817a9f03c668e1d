# Issue 29: the vertical 14 m/s / 0.24 plug of
# convergence-gas-cfl-vertical-14-024.yaml run on to 8 s (7.5 s of gas):
# over 1-2 s its solids run 10.86 m/s at the finest gas step (CFL 0.0625)
# against 10.54 at 0.25 and 10.71 at 0.5, not in the order of the steps.
# The finest against 0.25 and 0.5, three seeds each, the window the last
# two seconds (6-8 s), the frames for any other (window_series.py).
#
#   pneumap run studies/stationary-long-vertical-14-024.yaml --db results/stationary-long.sqlite -j 2
#   python3 studies/window_series.py results/stationary-long.sqlite stationary-long-vertical-14-024 --width 1.0 --from 1.0
#   python3 studies/convergence_table.py results/stationary-long.sqlite stationary-long-vertical-14-024 time.fluid_cfl 0.0625
study: stationary-long-vertical-14-024
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.24, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.0625}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.25, 0.5]
seeds: [1, 2, 3]
classify:
  from: 6.0
reference:
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_window_mean, value: finest, source: "time-averaged pressure drop over the window"}
  - {metric: largest_spanning_share, value: finest, source: "classifier: share in the largest plug"}
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: regime, value: finest}
