# Issue 29: the coupling through the porosity kernel's weights. A freely
# fluidised bed: 1000 particles in a 3 m vertical pipe, settled 0.5 s, then
# 3.5 s of gas at 3 m/s, the smooth porosity kernel. The time-mean
# pressure drop should carry the bed's weight over the cross-section plus
# the gas column (1130 + 35.5 = 1166 Pa); the pressure noise (the
# standard deviation of one fluid step's drop) is the error indicator.
# eq. 18 as written (drag into the cell holding the centre, that cell's
# porosity seen) against the kernel's cells and weights for both
# (gas.drag_exchange), two seeds.
#
#   pneumap run studies/fluidised-bed-exchange.yaml --db results/fluidised-bed-exchange.sqlite -j 2
#   pneumap query --db results/fluidised-bed-exchange.sqlite "select r.case_key, m.name, m.value from runs r join metrics m on m.run_id = r.id where m.name in ('pressure_drop_mean', 'pressure_noise', 'pressure_noise_ratio')" --format table
study: fluidised-bed-exchange
scene:
  name: fluidised-bed-3m
  pipe: {orientation: vertical, length: 3.0, diameter: 0.04, ends: closed}
  particles: {count: 1000, init: block, spacing: 1.2}
  gas: {velocity: 3.0, start: 0.5, cell: 4.0e-3, porosity: smooth, pressure_gradient_force: true}
  time: {duration: 4.0, fluid_cfl: 0.25}
  output: {every: 0.05, frames: false, gas: false}
sweep:
  gas.drag_exchange: [cell, kernel]
seeds: [1, 2]
# The pressure drop's window (summary.json gas.pressure_drop_window_mean,
# gas.pressure_noise_window) opens 0.5 s after the gas start, when the bed
# has risen: the means since gas.start carry the start's blow through the
# settled bed. (The label of a vertical bed means nothing here.)
classify:
  from: 1.0
reference:
  - {metric: pressure_drop_mean, value: 1166, source: "W/A + rho g L"}
  - {metric: pressure_noise_ratio, value: indicator, source: "noise / mean drop"}
