model: {urdf: ../paper_3r.urdf}
initial: {joints_deg: [0, 90, -90]}
phases: [{name: "p,1\nx", controller: hold, duration: 1}]
