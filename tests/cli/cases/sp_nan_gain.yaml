model: {urdf: ../../../models/ets_vii.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40]}
phases:
  - {name: move, duration: 5, controller: joint_pd, goal: {joints_deg: [1, 2, 3, 4, 5, 6]}, kp: .nan, kd: 1}
