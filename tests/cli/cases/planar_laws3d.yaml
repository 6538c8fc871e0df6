# The task of planar_laws2d.yaml through the spatial laws: the planar robot (z joint axes)
# read by the spatial backend. cli.planar_through_spatial compares the two CSVs.
name: planar_laws3d
model:
  urdf: ../../../models/paper_3r.urdf
  backend: spatial
initial:
  joints_deg: [-20, 120, 60]
simulation:
  mode: kinematic
  output_dt: 0.05
integrator: {method: bdf, rtol: 1.0e-12, atol: 1.0e-14}
phases:
  - name: line                     # eq. (4), damped least squares
    duration: 10
    controller: rns_pinv
    path_time: 8
    gain: 5
    damping: 0.01
    posture_gain: 2                # the secondary task (eq. 4): with damping, N = P - J_FAR^T (J_FAR J_FAR^T + lambda^2)^-1 J_FAR != 0
    posture_deg: [0, 90, 45]
    goal: {ee: [-1.2, 1.6, 0], frame: inertial}
  - name: ptp                      # eq. (6), a target of frame {A}
    duration: 20
    controller: far_transpose
    kv: 10
    ramp_time: 2
    goal: {ee: [-0.4, 0.6, 0], frame: A}
  - name: posture                  # the reactionless joint-space PTP
    duration: 30
    controller: rns_joint_ptp
    gain: 1.0
    joints: [2, 3]
    goal: {joints_deg: [140, 20]}
