# Two massless tool frames and no model.end_effector.link: ambiguous.
model:
  urdf: ../../tests/cli/cases/two_tools.urdf
initial:
  joints_deg: [0, 30, 30]
phases:
  - {name: hold, duration: 1, controller: hold}
