model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
simulation: {output_dt: 1.0e-9}
phases:
  - {name: push, duration: 100, controller: torque, torques: [0, 0, 0, 0, 0, 0, 0]}
