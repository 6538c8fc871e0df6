# at zero joint angles the 7-DOF satellite's H~_wm has rank 2 (`rnsim model` says so):
# no three joints can absorb a 3-D reaction there
model: {urdf: ../../../models/sat7.urdf}
initial: {joints_deg: [0, 0, 0, 0, 0, 0, 0]}
phases:
  - {name: ptp, duration: 5, controller: split_ptp, goal: {ee: [0.6, 0.1, 3.0]}}
