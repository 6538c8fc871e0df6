model: {urdf: ../paper_3r.urdf}
laws: [{controller: split_ptp}]
starts: {random: {count: 100000000}, ranges_deg: [[0, 1], [0, 0], [0, 0]], exclude: {joint: 1, min_abs_deg: 90, max_abs_deg: 100}}
targets: {random: {count: 2}}
