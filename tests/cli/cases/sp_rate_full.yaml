model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
simulation: {formulation: full}
phases:
  - {name: ptp, duration: 5, controller: far_transpose, goal: {ee: [0.6, 0.1, 3.0]}}
