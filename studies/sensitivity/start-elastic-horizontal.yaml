# Issue 13, the start: the paper's 8 horizontal cases (paper-horizontal.yaml's
# scene) from three initial heaps
# (particles.init; docs/scene.md): block, a lattice at the closed end;
# poured, the same count rained in from random places over the loose
# length from the end, settling into a disordered heap; random, spread
# over the whole pipe, settling into a flat bed. The paper says only that
# "particles were first allowed to settle freely under gravity for 0.5 s
# and form ... a heap in a horizontal pipe before gas flow was initiated":
# a heap, not a bed, and one formed by falling. Two seeds.
# This is start-horizontal.yaml (Table 1's contacts) under other ones.
# The contacts are those that gave the most of the paper's labels so far
# (pairs-horizontal.yaml: pairs at 0.9, the wall at 0.75); the block
# variant is then pairs-horizontal's wall.damping=0.75, the same scene.
study: start-elastic-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.9, damping_is: restitution, friction: 0.3}
  wall: {damping: 0.75, damping_is: restitution}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0}
  output: {every: 0.01}
sweep:
  particles.init: [block, poured, random]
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
