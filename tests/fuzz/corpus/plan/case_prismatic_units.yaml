# A prismatic joint 2: joints_deg and rates_deg_s give metres (and m/s) for it.
model:
  urdf: ../../tests/cli/cases/prismatic.urdf
initial:
  joints_deg: [10, 0.5, 20]
simulation: {mode: kinematic, output_dt: 0.5}
phases:
  - name: hold
    duration: 1
    controller: rns_joint_ptp
    goal: {joints_deg: [10, 0.25, 20]}
