model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 0, 0, 0, 0, 0, 0]}
phases:
  - {name: a, duration: 1, controller: torque, torques: [0, 0, 0, 0, 0, 0, 0]}
  - {name: a, duration: 1, controller: torque, torques: [0, 0, 0, 0, 0, 0, 0]}
