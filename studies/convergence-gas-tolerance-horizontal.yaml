# The gas solver's convergence tolerance (gas.tolerance) against run time
# on the paper's horizontal reference case (10.0 m/s / 0.16, the scene of
# convergence-paper-horizontal.yaml at the engine's defaults: 50 DEM steps per
# collision, fluid_dt: auto at a CFL of 0.25, gas.algorithm: piso). The
# base case is 1e-6, the default until this study set it to 1e-4 (both scaled residuals of each
# fluid step, docs/scene.md); each looser one stands beside the spread of
# three seeds. The references are the base runs' own figures.
#
#   pneumap run studies/convergence-gas-tolerance-horizontal.yaml --db results/tol-horizontal.sqlite -j 2
#   pneumap report --db results/tol-horizontal.sqlite --out results/tol-horizontal
study: convergence-gas-tolerance-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3, tolerance: 1.0e-6}
  time: {duration: 2.0, fluid_cfl: 0.25}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  gas.tolerance: [1.0e-5, 1.0e-4, 1.0e-3]
seeds: [1, 2, 3]
classify:
  from: 1.0
reference:
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_mean, value: finest, source: "time-averaged pressure drop"}
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: largest_spanning_share, value: finest, source: "classifier: share in the largest plug"}
  - {metric: regime, value: finest}
