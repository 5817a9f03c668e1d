# Error against run time on a freely fluidised bed (the scene of
# pressure-noise.yaml): 1000 particles settle for 0.4 s in a closed
# vertical pipe, then gas enters through the bottom at 2 m/s. With the
# pressure-gradient force the mean drop of a free bed is its weight over
# the cross-section plus the gas column, W/A + rho g L = 1131 + 12 = 1143
# Pa; the pressure noise (the standard deviation of one fluid step's drop
# over its mean, pressure_noise_ratio) is drawn beside it as an indicator.
# Varied one at a time from a base (4 mm cells, eq. 19's kernel,
# fluid_dt: auto at a CFL of 0.5, dt: auto at the default steps per collision,
# position Verlet, eq. 13 on):
# the gas cell (2 and 8 mm), the porosity kernel, the gas CFL target, the
# integrator, the contact-onset correction; two seeds each, for the
# spread of a bubbling bed's mean drop.
#
#   pneumap run studies/convergence-fluidised-bed.yaml
#   pneumap report --db results/convergence-fluidised-bed.sqlite --out results/convergence-report
study: convergence-fluidised-bed
scene:
  name: fluidised-bed
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed}
  particles: {count: 1000, init: block, spacing: 1.2}
  gas: {velocity: 2.0, start: 0.4, cell: 4.0e-3, pressure_gradient_force: true}
  time: {duration: 2.0, dt: auto, fluid_dt: auto, fluid_cfl: 0.5}
  output: {every: 0.05, frames: false, gas: false}
sweep_mode: one_at_a_time
sweep:
  gas.cell: [2.0e-3, 8.0e-3]
  gas.porosity: [smooth]
  time.fluid_cfl: [0.25, 1.0]
  time.integrator: [velocity_verlet]
  time.contact_onset: [false]
seeds: [1, 2]
reference:
  - {metric: pressure_drop_mean, value: 1143, source: "W/A + rho g L"}
  - {metric: pressure_noise_ratio, value: indicator, source: "noise / mean drop"}
