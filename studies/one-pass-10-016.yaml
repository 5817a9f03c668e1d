# Issue 29: the horizontal 10 m/s / 0.16 case with the gas step of one
# PISO pass (gas.outer_correctors: 1) at the CFL default 0.5 and at 0.25,
# three seeds, the window 1-2 s, to set beside the iterated steps of
# convergence-gas-step-10-016.yaml (CFL 0.0625 the finest) run at today's
# defaults into the same database.
#
#   pneumap run studies/convergence-gas-step-10-016.yaml --db results/gas-cfl.sqlite -j 2
#   pneumap run studies/one-pass-10-016.yaml --db results/gas-cfl.sqlite -j 2
study: one-pass-10-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3, outer_correctors: 1}
  time: {duration: 2.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.25]
seeds: [1, 2, 3]
classify:
  from: 1.0
