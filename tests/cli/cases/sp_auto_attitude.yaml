# attitude_joints: auto at a posture where joints 1, 3 and 5 cannot absorb the reaction:
# the best-conditioned block of H~_wm there (joints 1, 2, 4) is chosen and reported
model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [20, 0, 30, 0, -40, 0, 10]}
simulation: {mode: kinematic}
phases:
  - {name: ptp, duration: 2, controller: split_ptp, attitude_joints: auto, goal: {ee: [0.6, 0.1, 3.0]}}
