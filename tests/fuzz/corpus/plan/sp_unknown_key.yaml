model: {urdf: ../sat7.urdf, wheels: ../../../models/sat7_wheels.yaml}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
phases:
  - name: slew
    duration: 5
    controller: joint_pd
    goal: {joints_deg: [40, 10, -20, -90, 30, 60, 45]}
    kp: 100
    kdd: 100
