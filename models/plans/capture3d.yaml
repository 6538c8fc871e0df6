# A 3-D version of the paper's capture task (its Table 2) on the spatial 7-DOF satellite
# robot (models/sat7.urdf) with a 4-wheel pyramid (models/sat7_wheels.yaml): the base does
# not turn (see the report's "max turn" column).
#   unfold:   joint PD + quintic on joints 4-7; joints 1-3 take the reactionless rates of
#             eq. (7) (Phase I of the paper in 3D)
#   posture:  joints 1-3 back to [0, 30, 0] deg by joint PD + quintic; the wheels hold the
#             attitude (three-axis law: the joints' reaction fed forward, PD on the attitude
#             error, pseudo-inverse allocation; within the wheels' 0.2 N m and 25 N m s)
#   approach: eq. (4), resolved rates of the FAR Jacobian along a straight line to an
#             inertial target
#   return:   a 40 kg payload, at rest, is captured at the tool; eq. (8), split-joint PTP
#             (joints 1-3 absorb the reaction) back to a point of frame {A} (joint 1's
#             origin, base axes)
# The servo of CONVENTIONS.md drives the joints (dynamic simulation, exact feed-forward);
# `mode: kinematic` under simulation makes the joint rates the command exactly.
# (The kinematic mode runs the reactionless phases only: the wheels act through the dynamics.)
# Run: rnsim models/plans/capture3d.yaml   (schema: docs/spatial.md)
name: capture3d
model:
  urdf: ../sat7.urdf
  wheels: ../sat7_wheels.yaml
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
  - name: posture
    duration: 60
    controller: rw_attitude
    joints: [1, 2, 3]
    goal: {joints_deg: [0, 30, 0]}
    wheel: {kp: 1, kd: 2}            # [1/s^2], [1/s]
  - name: approach
    duration: 20
    controller: rns_pinv
    goal: {ee: [1.312, 0.305, 2.723], tolerance: 0.001}   # inertial frame [m]
    path_time: 15
  - name: return
    duration: 60
    controller: split_ptp
    attitude_joints: [1, 2, 3]
    goal: {ee: [0.45, 0.25, 1.6], frame: A, tolerance: 0.001}
    kp: 40
    ramp_time: 2
    payload: {mass: 40, frame: tool, com: [0, 0, 0.25], inertia: [1.2, 1.2, 0.8, 0, 0, 0]}
