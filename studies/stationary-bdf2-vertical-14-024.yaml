# Issue 29: the vertical 14 m/s / 0.24 plug's gas-step gap (10.95 m/s at
# CFL 0.0625 against 10.61 at 0.25 and 10.69 at 0.5, implicit Euler,
# stationary-long-vertical-14-024.yaml) with the gas's time derivatives second
# order (gas.time_scheme: bdf2) at 0.5 and 0.25, three seeds, the window
# 6-8 s, to set beside that study's finest in the same database.
#
#   pneumap run studies/stationary-bdf2-vertical-14-024.yaml --db results/stationary-long.sqlite -j 2
study: stationary-bdf2-vertical-14-024
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.24, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3, time_scheme: bdf2}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.25]
seeds: [1, 2, 3]
classify:
  from: 6.0
