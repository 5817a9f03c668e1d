# The stability map: a settling bed of 200 particles (Table 1 but for the
# spring) settling for 0.1 s, at 5 contact stiffnesses x 7 time steps, 35
# cases (about 2 minutes on 2 cores). The report draws them on stiffness x dt with the
# contact law's critical dt (reports/stability_map.cpp):
#   pneumap run studies/stability-map.yaml
#   pneumap report --db results/stability-map.sqlite --out results/stability-map-report
# The critical dt falls as 1/sqrt(stiffness), from 1.1e-5 s at 5e3 N/m to
# 1.1e-7 s at 5e7 N/m. A dt above it is refused in a scene unless
# time.run_above_critical_dt is set, as here: then the case runs and the
# engine's instability checks must stop it, so the map shows what a run
# does on each side of the line (unstable, never a result), and the
# study exits 3 for the unstable cases.
study: stability-map
scene:
  name: stability-map
  pipe: {orientation: horizontal, length: 0.1, diameter: 0.04}
  particles: {count: 200, init: block, spacing: 1.2}
  time: {duration: 0.1, run_above_critical_dt: true}
  output: {every: 0.01}
sweep:
  contact.stiffness: [5.0e3, 5.0e4, 5.0e5, 5.0e6, 5.0e7]
  time.dt: [3.0e-8, 1.0e-7, 3.0e-7, 1.0e-6, 3.0e-6, 1.0e-5, 3.0e-5]
