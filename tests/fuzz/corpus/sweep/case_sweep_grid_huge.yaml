model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
laws: [{controller: split_ptp}]
starts: {random: {count: 2}}
targets: {grid: {x: [0, 1, 3e9], y: [0, 1, 1]}}
