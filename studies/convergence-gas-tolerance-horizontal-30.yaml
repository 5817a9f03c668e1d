# The gas solver's convergence tolerance (gas.tolerance) on the paper's
# horizontal 30 m/s / 0.16 case (Lim & Wang 2004 Fig. 2f, homogeneous), at
# the engine's defaults (50 DEM steps per collision, fluid_dt: auto at a CFL
# of 0.25, gas.algorithm: piso): the case where the gas step decided how
# much of the solids the flow holds in suspension
# (convergence-paper-horizontal-30.yaml). The base is 1e-6, the default
# before these studies; 1e-4 (the default since), the loosest that kept the 10 m/s and vertical
# reference cases within their seeds' spread
# (convergence-gas-tolerance-horizontal.yaml, -vertical.yaml), stands
# beside the spread of three seeds. The references are the base runs' own
# figures.
#
#   pneumap run studies/convergence-gas-tolerance-horizontal-30.yaml --db results/tol-horizontal-30.sqlite -j 2
#   pneumap report --db results/tol-horizontal-30.sqlite --out results/tol-horizontal-30
# About 8 minutes with -j 2.
study: convergence-gas-tolerance-horizontal-30
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.16, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 30.0, start: 0.5, cell: 4.0e-3, tolerance: 1.0e-6}
  time: {duration: 2.0, fluid_cfl: 0.25}
  output: {every: 0.01}
sweep_mode: one_at_a_time
sweep:
  gas.tolerance: [1.0e-4]
seeds: [1, 2, 3]
classify:
  from: 1.0
reference:
  - {metric: mean_axial_velocity, value: finest, source: "mean solids velocity"}
  - {metric: pressure_drop_mean, value: finest, source: "time-averaged pressure drop"}
  - {metric: suspended_share, value: finest, source: "classifier: share in suspension"}
  - {metric: largest_spanning_share, value: finest, source: "classifier: share in the largest plug"}
  - {metric: regime, value: finest}
