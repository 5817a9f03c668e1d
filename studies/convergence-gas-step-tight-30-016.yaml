# Issue 29: is eq. 19's kernel converged once the gas is advanced at every
# DEM step? At 30 m/s / 0.16 a CFL target of 0.0625 already gives about
# one DEM step per gas step (2.5e-6 s), so CFL 0.0625 and 0.03125 are the
# same run (the issue's 0.428 and 0.423). Here the DEM step is halved
# (100 steps per collision) with the gas still at about one DEM step per
# gas step (CFL 0.03125): a kernel whose answer has converged in the gas
# step gives the same suspension; one whose gas pulses sharpen as the
# step shortens (eq. 19's, which moves a ninth of a particle between cells
# within one step) does not. Each kernel, two seeds.
#
#   pneumap run studies/convergence-gas-step-tight-30-016.yaml --db results/gas-step.sqlite -j 2
study: convergence-gas-step-tight-30-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0, steps_per_collision: 100, fluid_dt: auto, fluid_cfl: 0.03125}
  output: {every: 0.01}
sweep:
  gas.porosity: [paper_3x3, smooth]
seeds: [1, 2]
classify:
  from: 1.0
