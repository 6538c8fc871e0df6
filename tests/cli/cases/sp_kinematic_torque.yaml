model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
simulation: {mode: kinematic}
phases:
  - {name: push, duration: 5, controller: torque, torques: [1, 0, 0, 0, 0, 0, 0]}
