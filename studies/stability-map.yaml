# The stability map: a settling bed of 200 particles (Table 1 but for the
# spring) at 5 contact stiffnesses x 3 time steps, 15 short cases (a few
# seconds on 2 cores). The report draws them on stiffness x dt with
# the contact law's critical dt (reports/stability_map.cpp):
#   pneumap run studies/stability-map.yaml
#   pneumap report --db results/stability-map.sqlite --out results/stability-map-report
# The critical dt falls as 1/sqrt(stiffness), from 1.1e-5 s at 5e3 N/m to
# 1.1e-7 s at 5e7 N/m. A dt above it is refused when the study is read, and
# a study with one refused case runs none, so every swept dt here is below
# the stiffest spring's limit: the map shows how far under the line each
# case ran, and the line where the refused region starts.
study: stability-map
scene:
  name: stability-map
  pipe: {orientation: horizontal, length: 0.1, diameter: 0.04}
  particles: {count: 200, init: block, spacing: 1.2}
  time: {duration: 0.005}
  output: {every: 0.001}
sweep:
  contact.stiffness: [5.0e3, 5.0e4, 5.0e5, 5.0e6, 5.0e7]
  time.dt: [1.0e-8, 3.0e-8, 1.1e-7]
