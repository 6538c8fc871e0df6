model: {urdf: ../paper_3r.urdf}
laws: [{controller: split_ptp}]
starts: {grid: {steps: [1e10, 1, 1]}}
targets: {random: {count: 2}}
