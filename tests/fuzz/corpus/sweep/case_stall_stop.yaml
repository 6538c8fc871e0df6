# A small sweep for the tests: 4 starts x 5 targets x 2 laws = 40 cases.
name: small
model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
time_limit: 30
stall_stop_window: 0.5
laws:
  - {controller: split_ptp}
  - {controller: far_transpose, kv: 10}
starts:
  random: {count: 4, seed: 7}
  exclude: {joint: 3, min_abs_deg: 10, max_abs_deg: 170}
targets:
  - random: {count: 3, seed: 2, region: inside}
  - random: {count: 2, seed: 3, region: between}
