# Issue 29: the gas step taking the porosity of its end (gas.porosity_time:
# end, the particles moved on by v fluid_dt) instead of its start, at the
# defaults (CFL 0.5, one outer pass), three seeds, the window
# 6-8 s of stationary-long-30-016.yaml, to set beside that study's tightly
# coupled finest (CFL 0.0625) and stationary-one-pass-30-016.yaml (start)
# in the same database.
#
#   pneumap run studies/stationary-porosity-end-30-016.yaml --db results/stationary-long.sqlite -j 2
study: stationary-porosity-end-30-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3, porosity_time: end}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
seeds: [1, 2, 3]
classify:
  from: 6.0
