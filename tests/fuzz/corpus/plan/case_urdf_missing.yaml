model:
  urdf: ../../tests/cli/cases/no_such_robot.urdf
initial:
  joints_deg: [0, 30, 30]
phases:
  - {name: hold, duration: 1, controller: hold}
