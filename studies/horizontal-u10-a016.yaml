# One of the paper's horizontal cases (Lim & Wang 2004, Fig. 2b: moving
# dunes): 1000 particles settle for 0.5 s in the closed pipe, then the gas
# blows at 10 m/s through the 250 x 10 grid and the ends turn periodic.
#   pneumap sim studies/horizontal-u10-a016.yaml --out results/horizontal-u10-a016
name: horizontal-u10-a016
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
  duration: 2.0
  dt: auto        # the collision time / time.steps_per_collision (50)
  fluid_dt: auto  # each gas step sized to time.fluid_cfl (0.25)
output:
  every: 0.01
