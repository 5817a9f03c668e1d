# Lim & Wang (2004), vertical pneumatic conveying (their Fig. 1): the
# paper's pipe and Table 1, 0.5 s of settling then gas; 14 and 24 m/s x
# loadings 0.08-0.32. The expected labels are the paper's
# (docs/reference/paper-regimes.csv; it reports no label for 14 m/s
# at 0.16).
# The choices the paper leaves open are each taken as the paper has them,
# for the reasons named in map-horizontal.yaml (issue 13; the evidence in
# docs/sensitivity/README.md).
study: paper-vertical
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0}  # the accuracy defaults: dt and fluid_dt auto (docs/scene.md)
  output: {every: 0.01}
sweep:
  gas.velocity: [14, 24]
  particles.loading: [0.08, 0.16, 0.24, 0.32]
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
