# Issue 13, the pairs apart from the wall: the paper's 8 horizontal cases
# (paper-horizontal.yaml's scene) with the pairs' restitution at 0.9,
# the value that alone carries the 30 m/s solids in suspension
# (restitution-horizontal: homogeneous at 0.08 and 0.16), and the wall's
# lowered to 0.309 (the damping-ratio reading of Table 1), 0.6 or 0.75. With
# the pairs at 0.309 the wall's restitution moved little
# (wall-horizontal); this asks the converse: do the pairs carry the 30 m/s
# flow, and can a dissipative wall keep the 10 m/s beds on it (the paper's
# stratified layer, dunes and slugs) where e = 0.9 throughout lifted them?
# Two seeds.
study: pairs-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.9, damping_is: restitution, friction: 0.3}
  wall: {damping: 0.309, damping_is: restitution}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0}
  output: {every: 0.01}
sweep:
  wall.damping: [0.309, 0.6, 0.75]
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
