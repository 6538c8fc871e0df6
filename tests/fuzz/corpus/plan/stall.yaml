# A PTP run that stalls short of its target. Found by search (build/tests/rnsim_stall_search 1):
# the target lies outside the accessible disc (R_ex = 1 m around joint 1); the law (8)
# drives the arm to a singular posture of J^ where the remaining error lies in the null
# space of J^T (eq. 9). rnsim reports the phase as STALLED, not as reached.
name: stall
model:
  urdf: ../paper_3r.urdf
initial:
  joints_deg: [61.794, 33.501, 61.393]
simulation:
  mode: kinematic
  output_dt: 0.05
integrator: {method: bdf, rtol: 1.0e-10, atol: 1.0e-12}
phases:
  - name: ptp
    duration: 60
    controller: split_ptp
    kp: 10
    ramp_time: 2
    goal: {ee: [1.2387, -0.7667], frame: A, tolerance: 0.001}
