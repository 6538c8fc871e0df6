# bad: a pose goal for eq. (4) on the 7-DOF satellite (RNS of dimension 4 < 6, no damping)
name: sp_pose_rns
model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
phases:
  - name: line
    duration: 5
    controller: rns_pinv
    goal: {ee: [1.0, 0.3, 3.0], orientation_rpy_deg: [0, 90, 0]}
