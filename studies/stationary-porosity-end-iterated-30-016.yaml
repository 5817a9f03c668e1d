# Issue 29: 30 m/s / 0.16 with the porosity of the step's end and each
# step iterated (outer_correctors: auto), three seeds, 6-8 s: whether the
# pressure gradient's shortfall at the defaults (one pass, end) is the
# single pass's or the porosity's. Beside stationary-porosity-end-30-016
# and stationary-long-30-016 in the same database.
#
#   pneumap run studies/stationary-porosity-end-iterated-30-016.yaml --db results/stationary-long.sqlite -j 2
study: stationary-porosity-end-iterated-30-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3, porosity_time: end, outer_correctors: auto}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
seeds: [1, 2, 3]
classify:
  from: 6.0
