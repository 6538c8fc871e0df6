# bad: a quaternion that is not a unit quaternion
name: sp_pose_quat
model: {urdf: chain10.urdf}
initial: {joints_deg: [0, 30, 10, -60, 20, 40, -20, 30, 10, 20]}
phases:
  - name: ptp
    duration: 5
    controller: far_transpose
    goal: {ee: [0.35, -0.1, 2.0], quaternion: [0, 1, 0, 1], frame: A}
