# the full formulation (6-DOF base integrated) with a torque phase: `--mode kinematic`
# needs the reduced formulation (overrideSimMode)
model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
simulation: {formulation: full, output_dt: 0.5}
phases:
  - {name: coast, duration: 1, controller: torque, torques: [0, 0, 0, 0, 0, 0, 0]}
