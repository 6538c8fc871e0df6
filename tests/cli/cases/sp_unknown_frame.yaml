model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
phases:
  - {name: catch, duration: 5, controller: torque, torques: [0, 0, 0, 0, 0, 0, 0], payload: {mass: 40, frame: gripper}}
