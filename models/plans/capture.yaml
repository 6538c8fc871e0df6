# The capture task of Sone, Sato, Kanamiya & Nenchev (PAPER.md, Section 5, Table 2),
# with the open parameters fixed by CONVENTIONS.md. Run: rnsim models/plans/capture.yaml
name: capture
model:
  urdf: ../paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]          # at rest
simulation:
  mode: dynamic                    # computed-torque servo on eq. (1); 'kinematic' for ideal rates
  servo_time_constant: 0.02        # T_s [s]
  output_dt: 0.01                  # CSV sample period [s]
integrator:
  method: adams
  nonlinear_solver: newton         # the servo poles at -1/T_s make fixed-point iteration hold
                                   # h at ~4 ms in Phase II; Newton: 3299 steps instead of 8402
  rtol: 1.0e-12                    # the attitude budget is 0.05 deg; 1e-12 keeps drift ~1e-8 deg
  atol: 1.0e-14
constraints:                       # the paper's work constraints, checked in every phase
  max_attitude_error_deg: 0.05
  max_wheel_torque: 1.0            # [N m]
phases:
  - name: I                        # reactionless joint motion to the intermediate posture
    duration: 5
    controller: joint_pd_quintic   # eq. (11) on joints 2, 3 ...
    joints: [2, 3]
    attitude_joints: 1              # ... and joint 1 from eq. (7) with w_b = 0
    gain: 3                        # K_ptheta [1/s]
    goal: {joints_deg: [170, 0]}
  - name: II                       # posture change; the reaction wheel holds the attitude
    duration: 15
    controller: rw_attitude
    gain: 3
    goal: {joints_deg: [29, 170, 10]}
    wheel: {kp: 1, kd: 2, tau_max: 1.0}
  - name: III                      # reactionless PTP to the target (inertial frame)
    duration: 10
    controller: split_ptp          # eq. (8)
    attitude_joints: 1
    kp: 10                         # [m^-2 s^-1]
    ramp_time: 2                   # alpha(t) quintic ramp [s]
    goal: {ee: [-0.174, 2.69], frame: inertial, tolerance: 0.001}
  - name: IV                       # bring the captured target back near the base
    duration: 15
    controller: split_ptp
    payload: {mass: 10}            # captured point mass added at the end-effector at t = 30 s
    attitude_joints: 1
    kp: 10
    ramp_time: 2
    goal: {ee: [-0.2, -0.2], frame: A, tolerance: 0.001}
