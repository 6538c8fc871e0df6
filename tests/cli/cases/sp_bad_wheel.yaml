model:
  urdf: ../../../models/sat7.urdf
  wheels:
    - {name: rw1, axis: [0, 0, 0], inertia: 0.05}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
phases:
  - {name: push, duration: 5, controller: torque, torques: [0, 0, 0, 0, 0, 0, 0]}
