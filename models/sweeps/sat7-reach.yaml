# Reactionless point-to-point reach of the spatial 7-DOF satellite robot (models/sat7.urdf):
# from random starts around the capture posture, does the split-joint PTP law (eq. 8 in
# 3-D: joints 1-3 absorb the reaction, joints 4-7 follow J^^T dx) or the transposed-FAR law
# (eq. 6 in 3-D: the RNS-projected J_v) bring the tool to a point of frame {A} (joint 1's
# origin, base axes) while the base does not turn? Targets: a box in front of the arm (a
# 5 x 3 x 4 grid, for the success map per z slice), uniform in the reach ball, and in the
# shell beyond the reach (never reachable). 40 starts x (60 + 50 + 15) targets x 2 laws =
# 10,000 cases.
# Run: rnsim sweep models/sweeps/sat7-reach.yaml   (then: tools/plot --sweep models/sweeps/sat7-reach.csv)
name: sat7-reach
model:
  urdf: ../sat7.urdf
mode: kinematic
integrator: {method: bdf, rtol: 1.0e-10, atol: 1.0e-12}
time_limit: 60          # [s] per case
tolerance: 0.001        # [m] success
sample_dt: 0.1          # [s] resolution of time_to_tol
laws:
  - {controller: split_ptp, kp: 100, ramp_time: 2, attitude_joints: [1, 2, 3]}
  - {controller: far_transpose, kv: 100, ramp_time: 2}
starts:
  random: {count: 40, seed: 1}
  ranges_deg: [[-30, 30], [0, 60], [-30, 30], [-90, -30], [-30, 30], [10, 70], [-30, 30]]
targets:                # frame {A} [m]
  - grid: {x: [-1, 1, 5], y: [-1, 1, 3], z: [0.8, 2.0, 4]}
  - random: {count: 50, seed: 2, region: inside}
  - random: {count: 15, seed: 3, region: outside}
