# A small spatial sweep for the tests (the 7-DOF satellite): 4 starts x 5 targets x 2 laws = 40 cases.
name: small3d
model: {urdf: ../sat7.urdf}
time_limit: 10
laws:
  - {controller: split_ptp, kp: 10, attitude_joints: [1, 2, 3]}
  - {controller: far_transpose, kv: 10}
starts:
  random: {count: 4, seed: 7}
  ranges_deg: [[-20, 20], [10, 50], [-20, 20], [-80, -40], [-20, 20], [20, 60], [-20, 20]]
targets:
  - random: {count: 3, seed: 2, region: inside}
  - grid: {x: [0.3, 0.3, 1], y: [-0.2, 0.2, 2], z: [1.7, 1.7, 1]}
