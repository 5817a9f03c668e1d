# Issue 13, the full horizontal map: 10 to 30 m/s every 5 m/s x loadings
# 0.08-0.32, two seeds (40 cases), the paper's scene and Table 1.
# The choices the paper leaves open (issue 13), each the paper as written;
# the evidence is in docs/sensitivity/README.md ("The choices made"), the
# counts below of the paper's 8 horizontal labels over two seeds:
# - contact.damping 0.35 is a damping ratio (damping_is: ratio, e = 0.309),
#   for the wall as for the pairs: Table 1's "viscous contact damping
#   coefficient". e = 0.45 (Tsuji's alpha for pairs) gives 1.5 against
#   2.0; only pairs at e = 0.9 (with the wall at 0.75: 4.0) carry the
#   30 m/s solids, no reading of 0.35 gives 0.9, and they cost the
#   vertical map 1.5 of 7.
# - wall.roughness 0 (smooth): 5 degrees gives 2.0 and lifts the 10 m/s
#   flow the paper keeps on the wall.
# - gas.lift [] (none; not in the paper's equations): Magnus 1.5,
#   Saffman-Mei 2.5 (one seed of one case).
# - gas.porosity paper_3x3, gas.porosity_3d slab: eq. 19's nine cells and
#   the paper's depth of one diameter. The smooth kernel gains half a case
#   (2.0 of 7 against 1.5) and holds the 30 m/s flow down.
#   Since issue 29 the engine's default kernel is the smooth one, which this
#   study takes: eq. 19's has no limit in the gas step (30 m/s / 0.16
#   suspended 0.10 to 0.50 as the step shortens; README, Accuracy against
#   run time). The map in docs/maps/ was drawn with paper_3x3 before that.
# - particles.init block, gas.ramp 0: the paper's settling heap and step;
#   poured or random heaps 1.0 of 7 against 1.5, ramps 1.5 and 2.0.
# - classify.from 1.0: the label is of the window 0.5 to 1.5 s after the
#   gas start (49 of 80 restitution runs still change label between 0.1 s
#   windows after 1.0 s).
study: map-horizontal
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
  gas.velocity: [10, 15, 20, 25, 30]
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
