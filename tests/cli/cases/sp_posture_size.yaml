# bad: posture_deg needs one value per joint (7)
name: sp_posture_task
model:
  urdf: ../../../models/sat7.urdf
initial:
  joints_deg: [0, 30, 0, -30, 20, 40, 10]
simulation:
  mode: kinematic
  output_dt: 0.05
integrator: {rtol: 1.0e-10, atol: 1.0e-12}
phases:
  - name: approach
    duration: 20
    controller: rns_pinv
    goal: {ee: [1.312, 0.305, 2.723], tolerance: 0.001}
    path_time: 15
    posture_gain: 1
    posture_deg: [0, 30, 0]
