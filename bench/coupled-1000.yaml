# Speed benchmark (issue 3): the coupled engine on the paper's horizontal
# pipe, 1000 particles, Table 1, 0.5 s of settling then 1.0 s of gas at
# 10 m/s through the 250 x 10 grid. summary.json gives wall seconds per
# simulated second and the share spent in the gas stages.
name: coupled-1000
pipe:
  orientation: horizontal
  length: 1.0
  diameter: 0.04
  ends: closed_until_gas
particles:
  count: 1000
  init: block
  spacing: 1.2
gas:
  velocity: 10.0
  start: 0.5
  cell: 4.0e-3
time:
  duration: 1.5
  dt: auto
  steps_per_collision: 50   # as measured in bench/README.md (the default is now 100)
  fluid_dt: 1.0e-4
output:
  every: 0.5
  frames: false
  gas: false
