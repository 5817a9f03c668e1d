# Issue 13, porosity: the paper's 8 horizontal cases (paper-horizontal.yaml's
# scene) with eq. 19's kernel (paper_3x3) or the smooth one, each with the
# paper's pseudo-3D slab or Hoomans et al.'s 2D-to-3D conversion
# (gas.porosity, gas.porosity_3d; docs/scene.md). Two seeds.
# This is porosity-horizontal.yaml (Table 1's contacts) under other ones.
# The contacts are those that gave the most of the paper's labels so far
# (pairs-horizontal.yaml: pairs at 0.9, the wall at 0.75), so that the
# porosity is judged where it could still decide a case; the first variant
# (paper_3x3, slab) is then pairs-horizontal's wall.damping=0.75, the same
# scene.
study: porosity-elastic-horizontal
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
  gas.porosity: [paper_3x3, smooth]
  gas.porosity_3d: [slab, hoomans]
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
