# Error against run time, the wall's references: one of the paper's
# particles (Table 1: kappa 5e3 N/m, damping ratio 0.35, friction 0.3)
# strikes the lower wall at 1 m/s with 3 m/s along it. At the wall the
# effective mass is the particle's own, so the contact law promises the
# restitution exp(-pi z / sqrt(1 - z^2)) = 0.30919 of the pair (the
# damping is a fraction of the contact's critical damping) and a duration
# of pi / omega_d = 1.7040e-4 s, sqrt(2) times the pair's. The
# tangential approach, above 7/2 mu (1 + e) = 1.37 times the normal one,
# keeps the contact sliding throughout, so Coulomb's law integrated over
# the impact gives a tangential over normal change of velocity of
# mu = 0.3: the sliding impulse (impulse_ratio, study/run/impact_probe.hpp).
# Swept: the DEM step from the paper's 1e-7 s to the limit (critical dt
# 1.1e-5 s), with and without the contact-onset correction.
#
#   pneumap run studies/convergence-dt-wall.yaml
#   pneumap report --db results/convergence-dt-wall.sqlite --out results/convergence-report
study: convergence-dt-wall
scene:
  name: oblique-wall-impact
  pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed}
  gravity: 0
  particles:
    init: list
    list:
      - [0.05, 0.0015, 3.0, -1.0, 0.0]
  contact: {friction: 0.3}
  time: {duration: 0.002, dt: 1.0e-6}
  output: {every: 0.001, frames: false}
reference:
  - {metric: restitution, value: 0.30919, source: "exp(-pi z / sqrt(1 - z^2)), z = 0.35"}
  - {metric: contact_duration, value: 1.7040e-4, source: "pi / omega_d, m_eff = m"}
  - {metric: impulse_ratio, value: 0.3, source: "Coulomb sliding throughout: mu"}
sweep:
  time.dt: [1.0e-7, 3.0e-7, 1.0e-6, 2.5e-6, 5.0e-6, 1.0e-5]
  time.contact_onset: [true, false]
  time.dashpot_velocity: [central, drift]
