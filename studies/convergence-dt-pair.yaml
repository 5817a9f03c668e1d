# Error against run time, first reference: one head-on impact of two of
# the paper's particles (Table 1: kappa 5e3 N/m, damping ratio 0.35, no
# friction) at 1 m/s. The contact law promises a restitution of
# exp(-pi z / sqrt(1 - z^2)) = 0.30919 and a duration of pi / omega_d =
# 1.2049e-4 s; the run's own figures are its `restitution` and
# `contact_duration` metrics (study/run/impact_probe.hpp). Swept: the DEM
# step, from the paper's 1e-7 s (1,200 steps per collision) to a 12th of
# the collision time, with and without the contact-onset correction, with
# the central dashpot (the default) and the drift one (LAMMPS' reading:
# with the onset correction off, LAMMPS' scheme; bench/peers-impact-pair.sh
# runs LAMMPS beside it).
#
#   pneumap run studies/convergence-dt-pair.yaml
#   pneumap report --db results/convergence-dt-pair.sqlite --out results/convergence-report
# (error-vs-runtime.png and .csv: each run's error against the references
# below, against its wall seconds).
study: convergence-dt-pair
scene:
  name: head-on-pair
  pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed}
  gravity: 0
  particles:
    init: list
    list:
      - [0.0980, 0.02, 0.5, 0.0, 0.0]
      - [0.1020, 0.02, -0.5, 0.0, 0.0]
  contact: {friction: 0}
  time: {duration: 0.004, dt: 1.0e-6}
  output: {every: 0.001, frames: false}
reference:
  - {metric: restitution, value: 0.30919, source: "exp(-pi z / sqrt(1 - z^2)), z = 0.35"}
  - {metric: contact_duration, value: 1.2049e-4, source: "pi / omega_d, m_eff = m/2"}
sweep:
  time.dt: [1.0e-7, 3.0e-7, 1.0e-6, 2.5e-6, 5.0e-6, 1.0e-5]
  time.contact_onset: [true, false]
  time.dashpot_velocity: [central, drift]
