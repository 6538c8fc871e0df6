# Pose goals (position and orientation) on a 10-DOF arm (tests/cli/cases/chain10.urdf: an RNS
# of dimension 7 >= 6): eq. (4) along a straight line and a slerp to an inertial pose, then
# eq. (6) and eq. (8) on the position and orientation error to poses in frame {A}.
name: sp_pose
model:
  urdf: ../../tests/cli/cases/chain10.urdf
initial:
  joints_deg: [0, 30, 10, -60, 20, 40, -20, 30, 10, 20]
simulation:
  mode: dynamic
  output_dt: 0.05
integrator: {rtol: 1.0e-10, atol: 1.0e-12}
phases:
  - name: line
    duration: 12
    controller: rns_pinv
    path_time: 10
    goal: {ee: [0.9597, 0.139, 3.335], orientation_rpy_deg: [-15.978, 51.999, 20.369], tolerance: 0.001,
           orientation_tolerance_deg: 0.1}
  - name: ptp
    duration: 40
    controller: far_transpose
    kv: 40
    kw: 20
    ramp_time: 2
    goal: {ee: [0.35, -0.1, 2.0], quaternion: [0, 0.3826834, 0, 0.9238795], frame: A}
  - name: back
    duration: 40
    controller: split_ptp          # eq. (8) with joints 1-3 absorbing the reaction
    kp: 40
    ramp_time: 2
    goal: {ee: [0.3, 0.1, 2.1], orientation_rpy_deg: [10, 30, 0], frame: A}
