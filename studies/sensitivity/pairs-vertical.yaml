# Issue 13, the horizontal map's contacts on the vertical map, which must
# not be lost: the paper's 8 vertical cases (paper-vertical.yaml's scene)
# with the pairs' restitution at 0.9 and the wall's lowered, as in
# pairs-horizontal.yaml, where elastic pairs and a dissipative wall gave
# the most of the paper's horizontal labels. The baseline, both at 0.309
# (Table 1's damping ratio 0.35), is restitution-vertical.yaml's first
# variant. Two seeds.
study: pairs-vertical
scene:
  name: paper-vertical
  pipe: {orientation: vertical, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.9, damping_is: restitution, friction: 0.3}
  wall: {damping: 0.75, damping_is: restitution}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.5, cell: 4.0e-3}
  time: {duration: 2.0}  # the accuracy defaults: dt and fluid_dt auto (docs/scene.md)
  output: {every: 0.01}
sweep:
  wall.damping: [0.75]  # one value, the base's: the case keys name the wall, as pairs-horizontal's do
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
