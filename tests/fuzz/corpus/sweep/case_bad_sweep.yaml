name: bad
model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
time_limit: 30
laws:
  - {controller: split_ptp, kpp: 10}
starts:
  random: {count: 4, seed: 7}
targets:
  random: {count: 3, seed: 2, region: inside}
