# Issue 29: the 30 m/s / 0.16 pressure drop over the stationary window
# (6-8 s) at the defaults (CFL 0.5, one outer pass, the porosity of its end,
# drag_reaction: conserved: the gas takes what the sub-steps gave beyond
# its step's exchange), with gas.pressure_drop_window_steady: the
# drop less what sped the solids up over the window, whose seed spread is
# several times smaller (README, "The gas step").
#
#   pneumap run studies/steady-drop-conserved-30-016.yaml --db results/steady-drop-conserved.sqlite -j 2
study: steady-drop-conserved-30-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3, drag_reaction: conserved}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
seeds: [1, 2, 3, 4, 5, 6]
classify:
  from: 6.0
