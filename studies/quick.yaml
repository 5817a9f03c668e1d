# The README's main job: a small map across the vertical pipe's boundary
# between dispersed flow and plugs. Two gas velocities x two loadings of
# the paper's vertical scene (Table 1), on half its pipe (0.5 m) and half
# its time (0.2 s of settling, 0.8 s of gas), each case labelled from
# t = 0.5 s on. About three minutes on 2 cores (README). The full map is
# studies/map-vertical.yaml (1 m, 2 s), which gives the same labels at
# these four points on both its seeds.
#
# Leaves results/quick.sqlite and one folder per case under results/quick/:
#   pneumap run studies/quick.yaml
#   pneumap report --db results/quick.sqlite --out results/quick-report
#   pneumap query --db results/quick.sqlite --format table
study: quick
scene:
  name: quick-vertical
  pipe: {orientation: vertical, length: 0.5, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 14.0, start: 0.2, cell: 4.0e-3}
  time: {duration: 1.0}  # the accuracy defaults: dt and fluid_dt auto (docs/scene.md)
  output: {every: 0.01}
sweep:
  gas.velocity: [14, 24]
  particles.loading: [0.08, 0.32]
classify:
  from: 0.5
# The paper's labels at these points (its 1 m pipe).
expect:
  - {gas.velocity: 14, particles.loading: 0.08, regime: dispersed, source: "Lim & Wang 2004 Fig. 1a"}
  - {gas.velocity: 14, particles.loading: 0.32, regime: plug, source: "Lim & Wang 2004 Fig. 1c"}
  - {gas.velocity: 24, particles.loading: 0.08, regime: dispersed, source: "Lim & Wang 2004 Fig. 1d"}
  - {gas.velocity: 24, particles.loading: 0.32, regime: plug, source: "Lim & Wang 2004 Fig. 1g"}
