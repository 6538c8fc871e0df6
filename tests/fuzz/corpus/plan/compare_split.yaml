# The same start and target as compare_far.yaml, reached with the
# split-joint law (8). Both laws share their equilibria
# (the stall sets of (6) and (8) coincide) but take different paths: compare the CSVs.
name: compare_split
model:
  urdf: ../paper_3r.urdf
initial:
  joints_deg: [-20, 120, 60]
simulation:
  mode: kinematic
  output_dt: 0.02
integrator: {method: bdf, rtol: 1.0e-10, atol: 1.0e-12}
constraints: {max_attitude_error_deg: 0.05}
phases:
  - name: ptp
    duration: 20
    controller: split_ptp
    kp: 10
    ramp_time: 2
    goal: {ee: [-0.4, 0.6], frame: A, tolerance: 0.001}
