model: {urdf: ../paper_3r.urdf}
laws: [{controller: split_ptp}, {controller: far_transpose}]
starts: {random: {count: 100000000}}
targets: [{random: {count: 100000000}}, {grid: {x: [0, 1, 3], y: [0, 1, 3]}}]
