# Joint limits from the plan (overriding the URDF): joint 1 may move +-30 deg at up to
# 20 deg/s with 5 N m; the phase drives it to 60 deg in 2 s, past all three.
model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
joint_limits:
  joint1: {position_deg: [-30, 30], velocity_deg_s: 20, effort: 5}
initial:
  joints_deg: [0, 30, 30]
simulation: {mode: dynamic, output_dt: 0.01}
phases:
  - name: swing
    duration: 3
    controller: joint_pd_quintic
    joints: [1]
    goal: {joints_deg: [60]}
