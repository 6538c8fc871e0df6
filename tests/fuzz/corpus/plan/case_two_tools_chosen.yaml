# Two massless tool frames; the plan names the end-effector.
model:
  urdf: ../../tests/cli/cases/two_tools.urdf
  end_effector: {link: camera}
initial:
  joints_deg: [0, 30, 30]
phases:
  - {name: hold, duration: 1, controller: hold}
