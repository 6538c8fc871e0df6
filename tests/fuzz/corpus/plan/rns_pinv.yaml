# Reactionless path tracking with the FAR pseudoinverse (eq. 4): the end-effector follows
# a straight line with quintic timing from its start to the target while the base
# attitude stays fixed. A small damping factor keeps the rates bounded near singularities.
name: rns_pinv
model:
  urdf: ../paper_3r.urdf
initial:
  joints_deg: [-20, 120, 60]
simulation:
  mode: dynamic
  output_dt: 0.02
integrator: {method: adams, rtol: 1.0e-11, atol: 1.0e-13}
constraints: {max_attitude_error_deg: 0.05}
phases:
  - name: line
    duration: 10
    controller: rns_pinv
    path_time: 8                   # [s]; the last 2 s hold the target
    gain: 5                        # position feedback [1/s]
    damping: 0.01                  # damped least squares lambda [m]
    goal: {ee: [-1.2, 1.6], frame: inertial, tolerance: 0.001}
