# The README's main job: four small cases of the horizontal pipe (two gas
# velocities x two loadings, 0.2 s of settling then 0.3 s of gas), about
# half a minute on 2 cores. Leaves results/quick.sqlite and one folder per
# case under results/quick/; each case is labelled from t = 0.3 s on.
#   pneumap run studies/quick.yaml
#   pneumap report --db results/quick.sqlite --out results/quick-report
#   pneumap query --db results/quick.sqlite --format table
study: quick
scene:
  name: quick
  pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: closed_until_gas}
  particles: {loading: 0.08, init: block, spacing: 1.2}
  gas: {velocity: 10.0, start: 0.2, cell: 4.0e-3}
  time: {duration: 0.5}  # the accuracy defaults: dt and fluid_dt auto
  output: {every: 0.01}
sweep:
  gas.velocity: [10, 20]
  particles.loading: [0.08, 0.16]
classify:
  from: 0.3
