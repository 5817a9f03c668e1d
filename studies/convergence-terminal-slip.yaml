# Error against run time, the drag's reference: one particle (d 2.8 mm,
# 1123 kg/m3) in an upward stream of 12 m/s in a periodic vertical pipe,
# 10 mm gas cells. It rises at the stream speed less its terminal slip,
# where Di Felice's drag balances its weight: m g = beta(slip) slip, at the
# porosity it makes in its own 3 x 3 block (eq. 19, gas.porosity: paper_3x3
# pinned here: eps = 1 - V_p / (9 dV)
# = 0.99544), solved by bisection in tests/drag_law_test.cpp: 7.65868
# m/s. The run's `terminal_slip` is the slip averaged over its last
# quarter (study/run/slip_probe.hpp). A steady balance: a step changes it
# only through the particle's own wake in the gas it samples. Varied one
# at a time from a fine gas step (1e-4 s): the gas step, fluid_dt: auto,
# the integrator.
#
#   pneumap run studies/convergence-terminal-slip.yaml
#   pneumap report --db results/convergence-terminal-slip.sqlite --out results/convergence-report
study: convergence-terminal-slip
scene:
  name: terminal-slip
  pipe: {orientation: vertical, length: 0.4, diameter: 0.04, ends: periodic}
  particles:
    init: list
    list:
      - [0.2, 0.02, 4.3, 0.0, 0.0]
  gas: {velocity: 12.0, start: 0.0, cell: 0.01, porosity: paper_3x3, pressure_gradient_force: false}
  time: {duration: 2.0, fluid_dt: 1.0e-4}
  output: {every: 0.01, frames: false, gas: false}
sweep_mode: one_at_a_time
sweep:
  time.fluid_dt: [2.5e-4, 5.0e-4, 1.0e-3, 2.0e-3, auto]
  time.integrator: [velocity_verlet]
reference:
  - {metric: terminal_slip, value: 7.65868, source: "m g = beta_DiFelice(slip) slip, eps 0.99544"}
