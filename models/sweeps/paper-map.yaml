# A map of where the PTP laws (6) and (8) reach their target on the paper's robot (like
# the paper's Fig. 4, but measured): 20 random starts (|theta_3| in [10, 170] deg) x a
# 25 x 25 grid of targets over the full reach in frame {A} x 2 laws = 25,000 cases.
# Run: rnsim sweep models/sweeps/paper-map.yaml && tools/plot --sweep models/sweeps/paper-map.csv
name: paper-map
model:
  urdf: ../paper_3r.urdf
mode: kinematic
integrator: {method: bdf, rtol: 1.0e-10, atol: 1.0e-12}
time_limit: 60
tolerance: 0.001
laws:
  - {controller: split_ptp, kp: 10, ramp_time: 2, attitude_joints: 1}
  - {controller: far_transpose, kv: 10, ramp_time: 2}
starts:
  random: {count: 20, seed: 11}
  exclude: {joint: 3, min_abs_deg: 10, max_abs_deg: 170}
targets:
  grid: {x: [-3.3, 3.3, 25], y: [-3.3, 3.3, 25]}
