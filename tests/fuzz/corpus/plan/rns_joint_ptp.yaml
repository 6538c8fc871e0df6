# Reactionless joint-space PTP (the registry's example controller): the arm moves
# towards a goal posture with dtheta = P_RNS K (theta_des - theta), the RNS projection of
# a joint P law. The base does not rotate; the posture error never grows, and it stops
# shrinking only where the error is parallel to m~wm^T. With all three joints controlled
# that happens short of almost any goal (the reaction null space is 2-dimensional); with
# joint 1 left free, as here, the goal of joints 2 and 3 is reached and joint 1 ends
# wherever the reactionless motion takes it (Phase I of the paper, by another law).
name: rns_joint_ptp
model:
  urdf: ../paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
simulation:
  mode: kinematic
  output_dt: 0.05
integrator: {method: bdf, rtol: 1.0e-10, atol: 1.0e-12}
constraints: {max_attitude_error_deg: 0.05}
phases:
  - name: posture
    duration: 30
    controller: rns_joint_ptp
    gain: 1.0
    joints: [2, 3]
    goal: {joints_deg: [140, 20], tolerance_deg: 0.01}
