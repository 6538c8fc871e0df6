# joints 1, 3 and 5 of the 7-DOF satellite are about parallel axes at this posture (joints
# 2, 4 and 6 at 0): their block of H~_wm is singular, so they cannot absorb the reaction
# of eq. (7); the message names joints that can
model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [20, 0, 30, 0, -40, 0, 10]}
phases:
  - {name: ptp, duration: 5, controller: split_ptp, attitude_joints: [1, 3, 5], goal: {ee: [0.6, 0.1, 3.0]}}
