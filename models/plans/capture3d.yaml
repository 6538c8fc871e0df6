# A 3-D version of the paper's capture task on the spatial 7-DOF satellite robot
# (models/sat7.urdf), every phase reactionless: the joints move so that H~_wm theta_dot = 0
# and the base does not turn (see the report's "max turn" column).
#   unfold:   joint PD + quintic on joints 4-7; joints 1-3 take the reactionless rates of
#             eq. (7) (Phase I of the paper in 3D)
#   approach: eq. (4), resolved rates of the FAR Jacobian along a straight line to an
#             inertial target
#   return:   a 40 kg payload, at rest, is captured at the tool; eq. (8), split-joint PTP
#             (joints 1-3 absorb the reaction) back to a point of frame {A} (joint 1's
#             origin, base axes)
# The servo of CONVENTIONS.md drives the joints (dynamic simulation, exact feed-forward);
# `mode: kinematic` under simulation makes the joint rates the command exactly.
# Not here yet: the paper's wheel-held phase (3-axis reaction-wheel attitude control is
# the next step, docs/spatial.md).
# Run: rnsim models/plans/capture3d.yaml   (schema: docs/spatial.md)
name: capture3d
model:
  urdf: ../sat7.urdf
initial:
  joints_deg: [0, 30, 0, -60, 0, 40, 0]
simulation:
  output_dt: 0.05
  mode: dynamic                    # the servo; kinematic: ideal joint rates
  servo_time_constant: 0.02        # T_s [s]
integrator:
  rtol: 1.0e-10
  atol: 1.0e-12
phases:
  - name: unfold
    duration: 10
    controller: joint_pd_quintic
    attitude_joints: [1, 2, 3]       # absorb the reaction (their 3 x 3 block of H~_wm is checked at the start)
    goal: {joints_deg: [-30, 20, 40, 10]}   # joints 4-7
  - name: approach
    duration: 20
    controller: rns_pinv
    goal: {ee: [1.0, 0.3, 3.0], tolerance: 0.001}   # inertial frame [m]
    path_time: 15
  - name: return
    duration: 40
    controller: split_ptp
    attitude_joints: [1, 2, 3]
    goal: {ee: [0.45, 0.25, 1.6], frame: A, tolerance: 0.001}
    kp: 20
    ramp_time: 2
    payload: {mass: 40, frame: tool, com: [0, 0, 0.25], inertia: [1.2, 1.2, 0.8, 0, 0, 0]}
