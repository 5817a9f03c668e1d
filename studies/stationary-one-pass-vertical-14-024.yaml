# Issue 29: the gas step of one PISO pass (gas.outer_correctors: 1, as
# DPMFoam) at the CFL default 0.5 and at 0.25, in the stationary window of
# stationary-long-vertical-14-024.yaml (6-8 s, three seeds), to set beside that
# study's tightly coupled finest (CFL 0.0625, iterated) in the same
# database.
#
#   pneumap run studies/stationary-one-pass-vertical-14-024.yaml --db results/stationary-long.sqlite -j 2
study: stationary-one-pass-vertical-14-024
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.24, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3, outer_correctors: 1}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.25]
seeds: [1, 2, 3]
classify:
  from: 6.0
