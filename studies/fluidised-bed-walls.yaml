# Issue 29: what carries a freely fluidised bed. The bed of
# fluidised-bed-exchange.yaml (1000 particles, 3 m vertical pipe, settled
# 0.5 s, 3.5 s of gas at 3 m/s, smooth porosity kernel), with Table 1's
# wall friction and with frictionless walls, two seeds. The momentum
# balance of the column over the window (1-4 s) is
#   drop = W/A + the gas column - wall stress
#          (+ the particles' and the gas's momentum change, small over 3 s),
# W/A + the gas column = 1130 + 35.5 = 1166 Pa, and the wall stress the
# walls' mean axial force on the particles over the cross-section
# (summary.json gas.wall_stress_window; + upwards). In this pipe of 14
# diameters the rising slugs rub on the walls, which hold them back: the
# drop then exceeds W/A by what the walls pull down. Without wall friction
# only the closed bottom carries part of the bed, from below.
#
#   pneumap run studies/fluidised-bed-walls.yaml --db results/fluidised-bed-walls.sqlite -j 2
#   pneumap query --db results/fluidised-bed-walls.sqlite "select r.case_key, m.name, m.value from runs r join metrics m on m.run_id = r.id where m.name in ('pressure_drop_window_mean', 'wall_stress_window', 'pressure_noise_window')" --format table
#
# Measured 2026-12-22 (one sitting, -j 2), drop against 1166 - wall stress:
#   friction 0.3: 1203.2 against 1193.7 (walls -27.7 Pa), 1203.4 against 1211.3 (-45.3)
#   friction 0:   1139.3 against 1144.8 (walls +21.2 Pa), 1149.1 against 1147.8 (+18.2)
# The balance closes within 1 % in all four; the walls' share is 2-4 %.
study: fluidised-bed-walls
scene:
  name: fluidised-bed-3m
  pipe: {orientation: vertical, length: 3.0, diameter: 0.04, ends: closed}
  particles: {count: 1000, init: block, spacing: 1.2}
  gas: {velocity: 3.0, start: 0.5, cell: 4.0e-3, porosity: smooth, pressure_gradient_force: true}
  time: {duration: 4.0, fluid_cfl: 0.25}
  output: {every: 0.05, frames: false, gas: false}
sweep:
  wall.friction: [0.3, 0.0]
seeds: [1, 2]
# The pressure window opens with the classification window, 0.5 s after
# the gas start, when the bed has risen. (The label of a vertical bed
# means nothing here.)
classify:
  from: 1.0
reference:
  - {metric: pressure_drop_window_mean, value: 1166, source: "W/A + rho g L, less the walls' share (wall_stress_window)"}
  - {metric: wall_stress_window, value: indicator, source: "the walls' mean axial force on the particles over A"}
