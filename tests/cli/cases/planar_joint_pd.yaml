# joint_pd is a spatial controller (the planar simulator has no torque-driven PD phase):
# on a planar robot a one-line error naming the backends
model:
  urdf: ../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
phases:
  - {name: slew, duration: 1, controller: joint_pd, kp: 10, kd: 10, goal: {joints_deg: [0, 0, 0]}}
