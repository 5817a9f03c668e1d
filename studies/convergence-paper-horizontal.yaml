# Error against run time on the paper's horizontal 10 m/s / 0.16 case (Lim
# & Wang 2004, Fig. 2b; the scene of paper-horizontal.yaml): each accuracy
# setting varied alone from the finest settings (the base case: 200 DEM
# steps per collision, fluid_dt: auto at a CFL of 0.25), three seeds each,
# so that every error stands beside the seed-to-seed spread. The
# references are the finest runs' own figures (value: finest): the mean
# solids velocity, the mean pressure drop, the classifier's suspended and
# dense shares and the label. `time` sets the whole time block: as the
# shipped study had it before fluid_dt: auto (a fixed gas step of
# 2.5e-5 s, 50 steps per collision, the drift dashpot), and at 100 steps
# per collision with a gas CFL of 0.5 and the drift dashpot (the defaults
# first chosen, before the 30 m/s case, convergence-paper-horizontal-30.yaml,
# moved the CFL to 0.25 and the central dashpot let the steps fall to 20;
# 20 steps at a CFL of 0.25, the defaults until the CFL target became
# 0.5, are the steps_per_collision=20 point).
#
#   pneumap run studies/convergence-paper-horizontal.yaml -j 1
#   pneumap report --db results/convergence-paper-horizontal.sqlite --out results/cv-horizontal
# About 30 minutes on one core.
study: convergence-paper-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0, dt: auto, steps_per_collision: 200, fluid_dt: auto, fluid_cfl: 0.25}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.steps_per_collision: [100, 50, 25, 20]
  time.fluid_cfl: [0.5, 1.0, 1.5]
  time:
    - {duration: 2.0, dt: auto, steps_per_collision: 50, fluid_dt: 2.5e-5, dashpot_velocity: drift}
    - {duration: 2.0, steps_per_collision: 100, fluid_dt: auto, fluid_cfl: 0.5, dashpot_velocity: drift}
seeds: [1, 2, 3]
classify:
  from: 1.0
reference:
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_mean, value: finest, source: "time-averaged pressure drop"}
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: dense_share, value: finest, source: "classifier: share in dense regions"}
  - {metric: regime, value: finest}
