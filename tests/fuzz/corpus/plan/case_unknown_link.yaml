model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
  end_effector: {link: gripper}
initial:
  joints_deg: [0, 30, 30]
phases:
  - {name: hold, duration: 1, controller: hold}
