model: {urdf: ../paper_3r.urdf}
initial: {joints_deg: [0, 90, -90]}
simulation: {output_dt: 1e-300}
phases: [{name: a, controller: hold, duration: 1}]
