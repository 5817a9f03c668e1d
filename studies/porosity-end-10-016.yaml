# Issue 29: the horizontal 10 m/s / 0.16 case with the gas step taking
# the porosity of its end (gas.porosity_time: end) at the defaults (CFL
# 0.5, one outer pass), three seeds, the window 1-2 s, beside
# one-pass-10-016.yaml and convergence-gas-step-10-016.yaml's runs in the
# same database.
#
#   pneumap run studies/porosity-end-10-016.yaml --db results/gas-cfl.sqlite -j 2
study: porosity-end-10-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3, porosity_time: end}
  time: {duration: 2.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
seeds: [1, 2, 3]
classify:
  from: 1.0
