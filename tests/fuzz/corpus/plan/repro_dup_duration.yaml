model: {urdf: ../paper_3r.urdf}
initial: {joints_deg: [0, 90, -90]}
phases: [{name: a, controller: hold, duration: 2, duration: 1e12}]
