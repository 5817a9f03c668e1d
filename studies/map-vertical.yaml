# Issue 13, the full vertical map: 14 to 24 m/s every 2 m/s x loadings
# 0.08-0.32, two seeds (48 cases), the paper's scene and Table 1. The
# choices are map-horizontal.yaml's, for the same reasons; on the paper's
# vertical cases Table 1's contacts give 6.0 of 7 labels over two seeds,
# elastic pairs (0.9, wall 0.75) 4.5.
study: map-vertical
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0}  # the accuracy defaults: dt and fluid_dt auto (docs/scene.md)
  output: {every: 0.01}
sweep:
  gas.velocity: [14, 16, 18, 20, 22, 24]
  particles.loading: [0.08, 0.16, 0.24, 0.32]
seeds: [1, 2]
classify:
  from: 1.0
expect:
  - {gas.velocity: 14, particles.loading: 0.08, regime: dispersed, source: "Lim & Wang 2004 Fig. 1a"}
  - {gas.velocity: 14, particles.loading: 0.24, regime: plug, source: "Lim & Wang 2004 Fig. 1b"}
  - {gas.velocity: 14, particles.loading: 0.32, regime: plug, source: "Lim & Wang 2004 Fig. 1c"}
  - {gas.velocity: 24, particles.loading: 0.08, regime: dispersed, source: "Lim & Wang 2004 Fig. 1d"}
  - {gas.velocity: 24, particles.loading: 0.16, regime: dispersed, source: "Lim & Wang 2004 Fig. 1e"}
  - {gas.velocity: 24, particles.loading: 0.24, regime: plug, source: "Lim & Wang 2004 Fig. 1f"}
  - {gas.velocity: 24, particles.loading: 0.32, regime: plug, source: "Lim & Wang 2004 Fig. 1g"}
