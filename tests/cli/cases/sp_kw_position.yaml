# bad: kw (the orientation gain) for a goal without an orientation
name: sp_kw_position
model: {urdf: chain10.urdf}
initial: {joints_deg: [0, 30, 10, -60, 20, 40, -20, 30, 10, 20]}
phases:
  - name: ptp
    duration: 5
    controller: far_transpose
    kw: 3
    goal: {ee: [0.35, -0.1, 2.0], frame: A}
