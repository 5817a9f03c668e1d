# The paper's horizontal 30 m/s / 0.16 case (Lim & Wang 2004 Fig. 2f,
# homogeneous) at 100 steps per collision: the gas CFL target from the
# finest, 0.125 (the base), to 0.25 and 0.5, and the time block the shipped
# study had before fluid_dt: auto (a fixed gas step of 2.5e-5 s, 50 steps
# per collision, the drift dashpot); two seeds each. Here the gas step decides how
# much of the solids the flow holds in suspension: at a CFL of 0.5 a third
# of what it holds at 0.25, which is why fluid_cfl's default was 0.25.
# That is eq. 19's porosity kernel (pinned here, gas.porosity: paper_3x3),
# whose answer has no limit in the gas step (issue 29; the default kernel
# is now the smooth one): convergence-gas-step-*.yaml.
#
#   pneumap run studies/convergence-paper-horizontal-30.yaml -j 1
#   pneumap report --db results/convergence-paper-horizontal-30.sqlite --out results/cv-horizontal-30
# About 25 minutes on one core.
study: convergence-paper-horizontal-30
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3, porosity: paper_3x3}
  time: {duration: 2.0, steps_per_collision: 100, fluid_dt: auto, fluid_cfl: 0.125}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.fluid_cfl: [0.25, 0.5]
  time:
    - {duration: 2.0, dt: auto, steps_per_collision: 50, fluid_dt: 2.5e-5, dashpot_velocity: drift}
seeds: [1, 2]
classify:
  from: 1.0
reference:
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
