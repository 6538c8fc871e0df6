model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
laws: [{controller: split_ptp}]
starts: {random: {count: 0.5}}
targets: {random: {count: 2}}
