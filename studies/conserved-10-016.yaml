# Issue 29: the horizontal 10 m/s / 0.16 case over 1-2 s at the defaults
# with gas.drag_reaction: conserved, three seeds, beside
# porosity-end-10-016.yaml (start, before the key), one-pass-10-016.yaml
# and the finest gas step of convergence-gas-step-10-016.yaml: the slow
# case must stay where it is (README, "The gas step").
#
#   pneumap run studies/conserved-10-016.yaml --db results/steady-drop-conserved.sqlite -j 2
study: conserved-10-016
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3, drag_reaction: conserved}
  time: {duration: 2.0, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.01}
seeds: [1, 2, 3]
classify:
  from: 1.0
