# Issue 29's candidates, one at a time: does the gas step's dependence at
# 30 m/s / 0.16 come from the porosity field? Eq. 19's kernel moves a ninth
# of a particle's volume between cells as its centre crosses a face, so a
# cell's porosity jumps within one fluid step and the incompressible gas
# answers with a velocity pulse of about (jump) h / fluid_dt: the shorter
# the step, the sharper the pulse. The smooth kernel moves the solid
# continuously with the particle. Each kernel at the old default CFL target
# (0.25) and at the finest (0.0625, about one DEM step per gas step at
# 30 m/s), two seeds.
#
#   pneumap run studies/convergence-gas-step-porosity-30-016.yaml --db results/gas-step.sqlite -j 2
study: convergence-gas-step-porosity-30-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0, fluid_dt: auto}
  output: {every: 0.01}
sweep:
  gas.porosity: [smooth, paper_3x3]
  time.fluid_cfl: [0.0625, 0.25]
seeds: [1, 2]
classify:
  from: 1.0
