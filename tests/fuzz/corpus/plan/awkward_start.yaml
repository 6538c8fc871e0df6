# PTP to a target inside the accessible area from an awkward start: links 2 and 3
# nearly aligned (theta_3 = 12 deg, close to the singular posture of the frozen 2-link
# Jacobian) and the arm folded back over the base. The split law (8) still reaches it.
name: awkward_start
model:
  urdf: ../paper_3r.urdf
initial:
  joints_deg: [150, -160, 12]
simulation:
  mode: dynamic
  output_dt: 0.02
integrator: {method: adams, rtol: 1.0e-11, atol: 1.0e-13}
constraints: {max_attitude_error_deg: 0.05}
phases:
  - name: ptp
    duration: 30
    controller: split_ptp
    kp: 10
    ramp_time: 2
    goal: {ee: [0.5, -0.3], frame: A, tolerance: 0.001}
