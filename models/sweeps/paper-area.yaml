# The paper's claim for eq. (10), measured: from random starts (|theta_3| in [10, 170]
# deg), does the split PTP law (8) reach every target inside the accessible disc
# R_ex = 1 m around joint 1, and how does the transposed-FAR law (6) do on the same
# cases? 100 starts x (100 targets inside the disc + 50 between the disc and the full
# reach + 10 outside the reach) x 2 laws = 32,000 cases.
# Run: rnsim sweep models/sweeps/paper-area.yaml   (then: tools/plot --sweep models/sweeps/paper-area.csv)
name: paper-area
model:
  urdf: ../paper_3r.urdf
mode: kinematic
integrator: {method: bdf, rtol: 1.0e-10, atol: 1.0e-12}
time_limit: 60          # [s] per case
tolerance: 0.001        # [m] success
sample_dt: 0.1          # [s] resolution of time_to_tol
laws:
  - {controller: split_ptp, kp: 10, ramp_time: 2, attitude_joints: 1}
  - {controller: far_transpose, kv: 10, ramp_time: 2}
starts:
  random: {count: 100, seed: 1}
  exclude: {joint: 3, min_abs_deg: 10, max_abs_deg: 170}
targets:                # frame {A}
  - random: {count: 100, seed: 2, region: inside}
  - random: {count: 50, seed: 3, region: between}
  - random: {count: 10, seed: 4, region: outside}
