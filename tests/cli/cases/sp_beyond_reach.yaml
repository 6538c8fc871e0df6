# a target of frame {A} 2.5 m from joint 1: the 7-DOF satellite's arm reaches 2.297 m at most
model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
phases:
  - {name: ptp, duration: 5, controller: far_transpose, goal: {ee: [0.5, 0.5, 2.4], frame: A}}
