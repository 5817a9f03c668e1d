# Issue 29: the smooth kernel's limit in the gas step at 30 m/s / 0.08.
# There its suspension is 0.32 from a CFL target of 1 down to 0.125 and
# 0.36 at 0.0625, about two DEM steps per gas step
# (convergence-gas-step-30-008.yaml). Here the DEM step is halved (100
# steps per collision) with the gas at about one DEM step per gas step
# (CFL 0.03125), as convergence-gas-step-tight-30-016.yaml does at 0.16:
# the same suspension again says 0.36 is the limit. Two seeds.
#
#   pneumap run studies/convergence-gas-step-tight-30-008.yaml --db results/gas-step.sqlite -j 2
study: convergence-gas-step-tight-30-008
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0, steps_per_collision: 100, fluid_dt: auto, fluid_cfl: 0.03125}
  output: {every: 0.01}
sweep:
  gas.porosity: [smooth]
seeds: [1, 2]
classify:
  from: 1.0
