# Lim & Wang (2004), horizontal pneumatic conveying (their Fig. 2): the
# paper's pipe and Table 1, 0.5 s of settling then gas; 10 and 30 m/s x
# loadings 0.08-0.32. The expected labels are the paper's
# (docs/reference/paper-regimes.csv). Loadings are by the paper's
# definition: 0.16 is 1013 particles (the paper rounds 1000 to 0.16).
study: paper-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3}
  # fluid_dt: at 30 m/s the gas that starts over the settled heap jets
  # through it at up to ~200 m/s in the first 10 ms: at 5e-5 s that is a
  # CFL of 2 and the run stops as unstable; at 2.5e-5 s the worst CFL of the
  # start-up is 1.2 (measured on the 0.32 case).
  time: {duration: 2.0, dt: auto, fluid_dt: 2.5e-5}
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
