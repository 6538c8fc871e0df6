model: {urdf: ../../../models/ets_vii.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40]}
phases:
  - {name: ptp, duration: 5, controller: split_ptp, goal: {ee: [1, 1]}}
