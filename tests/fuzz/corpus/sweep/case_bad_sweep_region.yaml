name: bad
model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
laws: [{controller: split_ptp}]
starts: {random: {count: 4, seed: 7}}
targets: {random: {count: 3, seed: 2, region: middle}}
