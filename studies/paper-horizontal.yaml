# Lim & Wang (2004), horizontal pneumatic conveying (their Fig. 2): the
# paper's pipe and Table 1, 0.5 s of settling then gas; 10 and 30 m/s x
# loadings 0.08-0.32. The expected labels are the paper's
# (docs/reference/paper-regimes.csv). Loadings are by the paper's
# definition: 0.16 is 1013 particles (the paper rounds 1000 to 0.16).
# The choices the paper leaves open are each taken as the paper has them,
# for the reasons named in map-horizontal.yaml (issue 13; the evidence in
# docs/sensitivity/README.md).
study: paper-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3}
  # The engine's accuracy defaults (docs/scene.md): dt: auto at 20 steps
  # per collision, fluid_dt: auto at a CFL of 0.5, which rides the start-up
  # jet (up to ~200 m/s through the settled heap at 30 m/s) with short gas
  # steps and lengthens them once the flow settles.
  time: {duration: 2.0}
  output: {every: 0.01}
sweep:
  gas.velocity: [10, 30]
  particles.loading: [0.08, 0.16, 0.24, 0.32]
classify:
  from: 1.0
expect:
  - {gas.velocity: 10, particles.loading: 0.08, regime: stratified, source: "Lim & Wang 2004 Fig. 2a"}
  - {gas.velocity: 10, particles.loading: 0.16, regime: dunes, source: "Lim & Wang 2004 Fig. 2b"}
  - {gas.velocity: 10, particles.loading: 0.24, regime: slug, source: "Lim & Wang 2004 Fig. 2c"}
  - {gas.velocity: 10, particles.loading: 0.32, regime: slug, source: "Lim & Wang 2004 Fig. 2d"}
  - {gas.velocity: 30, particles.loading: 0.08, regime: homogeneous, source: "Lim & Wang 2004 Fig. 2e"}
  - {gas.velocity: 30, particles.loading: 0.16, regime: homogeneous, source: "Lim & Wang 2004 Fig. 2f"}
  - {gas.velocity: 30, particles.loading: 0.24, regime: slug, source: "Lim & Wang 2004 text (slug remains dominant up to 30 m/s)"}
  - {gas.velocity: 30, particles.loading: 0.32, regime: slug, source: "Lim & Wang 2004 text (slug remains dominant up to 30 m/s)"}
