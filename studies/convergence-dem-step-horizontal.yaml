# Issue 30: the DEM step at today's defaults (central normal dashpot, the
# drift tangential one, fluid CFL 0.25, the smooth porosity kernel): the
# paper's horizontal reference case at 100 steps per collision (the base, the
# finest) and at 50 (the default), 25, 20 and 15, three seeds. The
# baseline for the tangential terms' central reading (issue 30).
#
#   pneumap run studies/convergence-dem-step-horizontal.yaml --db results/dem-step.sqlite -j 2
#   python3 studies/convergence_table.py results/dem-step.sqlite convergence-dem-step-horizontal time.steps_per_collision 100
study: convergence-dem-step-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0, dt: auto, steps_per_collision: 100, fluid_cfl: 0.25}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.steps_per_collision: [50, 25, 20, 15]
seeds: [1, 2, 3]
classify:
  from: 1.0
reference:
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_window_mean, value: finest, source: "time-averaged pressure drop over the window"}
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: largest_spanning_share, value: finest, source: "classifier: share in the largest plug"}
  - {metric: regime, value: finest}
