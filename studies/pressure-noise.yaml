# The pressure noise of a freely fluidised bed, with each porosity kernel
# (gas.porosity): 1000 particles settle for 0.4 s in a closed vertical
# pipe, then gas enters through the bottom at 2 m/s, about 2.3 times the
# minimum fluidisation velocity and far under the Di Felice terminal slip
# of these particles (about 7.7 m/s): the bed lifts and bubbles but is
# neither blown out nor pinned against the closed top (at 3 m/s a 1 m
# pipe pins it, tests/gas_coupled_test.cpp). With the pressure-gradient
# force the mean drop of a free bed is its weight over the cross-section,
# W/A = 1000 m g / (D t) = 1131 Pa (m = 1.29e-5 kg, D = 0.04 m, t = d),
# plus the gas column rho g L = 12 Pa; the noise is the standard deviation
# of one fluid step's drop about that mean (summary.json stability.
# pressure_noise), over every fluid step from gas.start. About a minute a
# case on one idle core.
#   pneumap run studies/pressure-noise.yaml --db /tmp/noise.sqlite -j 1
study: pressure-noise
scene:
  name: pressure-noise
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed}
  particles: {count: 1000, init: block, spacing: 1.2}
  gas: {velocity: 2.0, start: 0.4, cell: 4.0e-3, pressure_gradient_force: true}
  time: {duration: 2.0, fluid_cfl: 0.25}  # the accuracy defaults: dt and fluid_dt auto
  output: {every: 0.05, frames: false, gas: false}
sweep:
  gas.porosity: [paper_3x3, smooth]
