# Issue 13, the wall apart from the pairs: the paper's 8 horizontal cases
# (paper-horizontal.yaml's scene) with the pairs as the default reads
# Table 1 (damping ratio 0.35: restitution 0.309) and the wall varied on
# its own, in both of the ways the paper leaves open: its restitution
# (wall.damping, as a coefficient of restitution: 0.309 the pairs' own,
# 0.9 a hard steel or glass pipe wall) crossed with its roughness
# (Sommerfeld's virtual wall, wall.roughness in degrees: 0 the paper's
# smooth wall, 5 within Sommerfeld & Huber's 1.3-6.5 for glass beads on
# steel). A smooth wall returns only e v_y, so a particle's bouncing is
# what the wall's restitution keeps of it; a rough one also turns axial
# momentum into vertical. Which of the two, if either, keeps the 30 m/s
# solids in suspension without lifting the 10 m/s beds? Two seeds.
study: wall-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.309, damping_is: restitution, friction: 0.3}
  wall: {damping: 0.309, damping_is: restitution, roughness: 0.0}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0}
  output: {every: 0.01}
sweep:
  wall.damping: [0.309, 0.9]
  wall.roughness: [0.0, 5.0]
  gas.velocity: [10, 30]
  particles.loading: [0.08, 0.16, 0.24, 0.32]
seeds: [1, 2]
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
