# A zero-reaction manoeuvre of the ETS-VII approximation (models/ets_vii.urdf: a 6-DOF arm
# on a 2552 kg base; a position task leaves a 3-dimensional reaction null space): the tool
# goes to an inertial point and on to a second one along straight lines with the resolved
# rates of the FAR Jacobian (eq. 4), without turning the base (the report's "max turn"
# column). (The transposed-FAR law of eq. (6) converges slowly here: J_FAR is poorly
# conditioned around this posture, sigma_min ~ 0.015 m.)
# The servo of CONVENTIONS.md drives the joints (dynamic simulation, exact feed-forward).
# Run: rnsim models/plans/ets7_zero_reaction.yaml   (schema: docs/spatial.md)
name: ets7_zero_reaction
model:
  urdf: ../ets_vii.urdf
initial:
  joints_deg: [0, 30, -60, 40, 20, 10]
simulation:
  output_dt: 0.05
integrator:
  rtol: 1.0e-10
  atol: 1.0e-12
phases:
  - name: line
    duration: 15
    controller: rns_pinv
    goal: {ee: [-0.35, -0.25, 1.05], tolerance: 0.001}   # inertial frame [m]
    path_time: 12
  - name: line2
    duration: 15
    controller: rns_pinv
    goal: {ee: [-0.5, -0.2, 0.95], tolerance: 0.001}
    path_time: 12
