# Issue 29: the 30 m/s / 0.16 pressure drop over the stationary window
# (6-8 s) tightly coupled (CFL 0.0625, the gas step iterated, the porosity of its start: the reference of stationary-long-30-016.yaml),
# with gas.pressure_drop_window_steady beside the plain window mean: the
# drop less what sped the solids up over the window, whose seed spread is
# several times smaller (README, "The gas step").
#
#   pneumap run studies/steady-drop-tight-30-016.yaml --db results/steady-drop.sqlite -j 2
study: steady-drop-tight-30-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3, outer_correctors: auto, porosity_time: start, drag_reaction: start}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.0625}
  output: {every: 0.01}
seeds: [1, 2, 3, 4, 5, 6]
classify:
  from: 6.0
