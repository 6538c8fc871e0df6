model: {urdf: ../../../models/ets_vii.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40]}
phases:
  - {name: hold, duration: 5, controller: rw_attitude, goal: {joints_deg: [0, 0, 0, 0, 0, 0]}}
