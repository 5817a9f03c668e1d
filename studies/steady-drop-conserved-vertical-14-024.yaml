# Issue 29: the vertical 14 m/s / 0.24 plug at the defaults (CFL 0.5, one
# outer pass, the porosity of its end) with gas.drag_reaction: conserved,
# three seeds, 6-8 s, beside stationary-porosity-end-vertical-14-024.yaml
# (drag_reaction: start, before the key) and the tightly coupled
# stationary-long-vertical-14-024.yaml (README, "The gas step").
#
#   pneumap run studies/steady-drop-conserved-vertical-14-024.yaml --db results/steady-drop-conserved.sqlite -j 2
study: steady-drop-conserved-vertical-14-024
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.24, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3, drag_reaction: conserved}
  time: {duration: 8.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
seeds: [1, 2, 3]
classify:
  from: 6.0
