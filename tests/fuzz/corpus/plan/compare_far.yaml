# The same start and target as compare_split.yaml, reached with the
# transposed-FAR law (6). Both laws share their equilibria
# (the stall sets of (6) and (8) coincide) but take different paths: compare the CSVs.
name: compare_far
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
    controller: far_transpose
    kv: 10                         # K_v [m^-2 s^-1] (scalar, or [kx, ky])
    ramp_time: 2
    goal: {ee: [-0.4, 0.6], frame: A, tolerance: 0.001}
