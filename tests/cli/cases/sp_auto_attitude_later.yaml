# attitude_joints: auto needs the phase's start posture: known for the first phase only
model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [20, 30, 30, -60, -40, 40, 10]}
simulation: {mode: kinematic}
phases:
  - {name: first, duration: 1, controller: split_ptp, goal: {ee: [0.6, 0.1, 3.0]}}
  - {name: second, duration: 1, controller: split_ptp, attitude_joints: auto, goal: {ee: [0.6, 0.1, 3.0]}}
