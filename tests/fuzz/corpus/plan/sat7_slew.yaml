# A torque-driven run of the spatial 7-DOF satellite robot (models/sat7.urdf, wheels in
# models/sat7_wheels.yaml): the arm slews under joint PD, the wheels push back on the
# base, then everything coasts and a 40 kg payload is captured at the tool.
# Run: rnsim models/plans/sat7_slew.yaml   (schema: docs/spatial.md)
# The spatial reactionless laws come next; here the base turns freely (see the report's
# "max turn"), and the momentum drift columns measure the integration.
name: sat7_slew
model:
  urdf: ../sat7.urdf
  backend: spatial                 # also detected from the URDF (its joints leave the xy plane)
  wheels: ../sat7_wheels.yaml
initial:
  joints_deg: [0, 30, 0, -60, 0, 40, 0]
  wheel_momentum_Nms: [2, -1, 0.5, 1]
simulation:
  formulation: reduced             # base translation eliminated (zero linear momentum); 'full' integrates it
  output_dt: 0.1
integrator:
  rtol: 1.0e-10
  atol: 1.0e-12
phases:
  - name: slew                     # quintic joint reference over 20 s, tracked by PD
    duration: 25
    controller: joint_pd
    goal: {joints_deg: [40, 10, -20, -90, 30, 60, 45]}
    kp: [400, 400, 100, 100, 20, 20, 2]        # N m/rad (about 4 x the joint inertias)
    kd: [400, 400, 100, 100, 20, 20, 2]        # N m s/rad
    ramp_time: 20
    wheel_torques_Nm: [0.05, -0.05, 0.05, -0.05]
  - name: coast
    duration: 10
    controller: torque
    torques: [0, 0, 0, 0, 0, 0, 0]
  - name: captured                 # a 40 kg box caught at the tool, at rest before
    duration: 15
    controller: torque
    torques: [0, 0, 0, 0, 0, 0, 0]
    payload: {mass: 40, frame: tool, com: [0, 0, 0.25], inertia: [1.2, 1.2, 0.8, 0, 0, 0]}
