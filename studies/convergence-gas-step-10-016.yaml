# The gas step's axis (issue 29) on the paper's horizontal 10 m/s / 0.16 case
# (the scene of convergence-paper-horizontal.yaml) at the engine's
# defaults otherwise: the fluid CFL target (time.fluid_cfl) from the finest,
# 0.0625 (the base; at 30 m/s its gas step is about one DEM step, so the
# gas is advanced at nearly every DEM step), to 0.125, 0.25 (the default
# before issue 29), 0.5 and 1; three seeds each. The references are the
# base runs' own figures: the share of solids in suspension, the mean
# solids velocity, the mean pressure drop (over the 1 m pipe: the mean
# pressure gradient in Pa/m) and the label.
#
#   pneumap run studies/convergence-gas-step-10-016.yaml --db results/gas-step.sqlite -j 2
#   pneumap report --db results/gas-step.sqlite --out results/gas-step-report
study: convergence-gas-step-10-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0, fluid_dt: auto, fluid_cfl: 0.0625}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.125, 0.25, 0.5, 1.0]
seeds: [1, 2, 3]
classify:
  from: 1.0
reference:
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_mean, value: finest, source: "time-averaged pressure drop over 1 m"}
  - {metric: regime, value: finest}
