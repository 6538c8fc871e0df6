model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
initial: {joints_deg: [0, 30, 30]}
simulation: {mode: dynamic}
phases:
  - {name: a, controller: split_ptp, duration: 2, goal: {ee: [-0.2, 0.5], frame: A}}
  - {name: b, controller: split_ptp, duration: 2, payload: {mass: 1e308}, goal: {ee: [-0.2, 0.5], frame: A}}
