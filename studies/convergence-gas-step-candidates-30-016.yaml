# Issue 29's candidates, one at a time, on the paper's horizontal
# 30 m/s / 0.16 case with the smooth porosity kernel (which removes the
# gas step's dependence that eq. 19's kernel has:
# convergence-gas-step-porosity-30-016.yaml), at the old default CFL
# target of 0.25: each remedy alone, two seeds, to set beside the same
# kernel at a CFL of 0.0625 (about one DEM step per gas step). The base
# is not the finest here; what each axis moves is read against the fine
# runs of the porosity study.
#
#   pneumap run studies/convergence-gas-step-candidates-30-016.yaml --db results/gas-step.sqlite -j 2
study: convergence-gas-step-candidates-30-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3, porosity: smooth}
  time: {duration: 2.0, fluid_dt: auto, fluid_cfl: 0.25}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  gas.time_scheme: [bdf2]
  gas.convection: [limited_linear]
  gas.drag_exchange: [kernel]
  gas.tolerance: [1.0e-6]
  time.fluid_cfl: [0.5, 0.125]
seeds: [1, 2]
classify:
  from: 1.0
