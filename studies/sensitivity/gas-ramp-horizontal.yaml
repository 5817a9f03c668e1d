# Issue 13, the gas start: the paper's 8 horizontal cases (paper-horizontal.yaml's
# scene, Table 1 as the default reads it) with the gas switched on at full
# speed (gas.ramp 0, the paper's "before gas flow was initiated") or its
# inlet velocity raised linearly over 0.1 or 0.3 s (a blower's run-up; the
# longer ends 0.2 s before the classification window opens at 1.0 s). A
# step hits the heap with the start-up's pressure pulse (hundreds of times
# the steady drop in its first 0.2 s); a ramp lets it erode at each speed
# in turn. Two seeds.
study: gas-ramp-horizontal
scene:
  name: paper-horizontal
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, diameter: 2.8e-3, density: 1123, init: block, spacing: 1.2}
  contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
  gas: {density: 1.205, viscosity: 1.8e-5, velocity: 10.0, start: 0.5, ramp: 0, cell: 4.0e-3}
  time: {duration: 2.0}
  output: {every: 0.01}
sweep:
  gas.ramp: [0, 0.1, 0.3]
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
