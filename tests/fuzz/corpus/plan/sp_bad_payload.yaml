model: {urdf: ../sat7.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40, 0]}
phases:
  - name: catch
    duration: 5
    controller: torque
    torques: [0, 0, 0, 0, 0, 0, 0]
    payload: {mass: 40, frame: tool, inertia: [1, 1, 3, 0, 0, 0]}
