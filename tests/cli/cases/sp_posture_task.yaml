# Eq. (4) with its secondary joint task on the 7-DOF satellite: capture3d's approach from the
# posture it starts at, the joints pulled back towards that posture (posture_deg omitted: the
# phase start's) in the one RNS direction the 3-D path leaves free. check_reactionless3d.py
# checks it is reactionless and reaches the target in both modes.
name: sp_posture_task
model:
  urdf: ../../../models/sat7.urdf
initial:
  joints_deg: [0, 30, 0, -30, 20, 40, 10]
simulation:
  mode: dynamic
  output_dt: 0.05
integrator: {rtol: 1.0e-10, atol: 1.0e-12}
phases:
  - name: approach
    duration: 20
    controller: rns_pinv
    goal: {ee: [1.312, 0.305, 2.723], tolerance: 0.001}
    path_time: 15
    posture_gain: 1
