# Issue 13, porosity, for the vertical map, which must not be lost: the
# paper's 8 vertical cases (paper-vertical.yaml's scene, Table 1's contacts
# as the default reads them) with eq. 19's kernel (paper_3x3) or the smooth
# one (gas.porosity; docs/scene.md), the paper's pseudo-3D slab. Two seeds.
# The smooth kernel is the one porosity choice here that keeps to the
# paper's text (the same nine cells, each particle's volume weighted by its
# overlap rather than spread evenly); Hoomans's conversion replaces the
# slab the paper states, and is varied in porosity-horizontal.yaml only.
study: porosity-vertical
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0}  # the accuracy defaults: dt and fluid_dt auto (docs/scene.md)
  output: {every: 0.01}
sweep:
  gas.porosity: [paper_3x3, smooth]
  gas.velocity: [14, 24]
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
