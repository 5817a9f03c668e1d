# Issue 29: the vertical plug's gas-step dependence, the lag separated
# from the gas step (issue 29's first experiment): 14 m/s / 0.24, the
# fluid step held at CFL 0.25 (auto), the DEM
# step under it tc / 20 and tc / 120, three seeds, 1-2 s.
#
#   pneumap run studies/lag-vertical-14-024.yaml --db results/gas-cfl.sqlite -j 2
#   python3 studies/convergence_table.py results/gas-cfl.sqlite lag-vertical-14-024 time.steps_per_collision 20
#
# Measured 2026-12-22: 10.54 ± 0.02 m/s at tc / 20, 10.65 ± 0.07 at
# tc / 120 (the finest gas step, CFL 0.0625: 10.86 ± 0.03; README).
study: lag-vertical-14-024
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.24, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0, dt: auto, steps_per_collision: 20, fluid_dt: auto, fluid_cfl: 0.25}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  time.steps_per_collision: [120]
seeds: [1, 2, 3]
classify:
  from: 1.0
