model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
laws: [{controller: split_ptp}]
starts: {random: {count: 2, seed: 1e300}}
targets: {random: {count: 2}}
