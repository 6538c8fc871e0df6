# Reaction wheels of models/sat7.urdf (a URDF has no wheel element): four wheels in the
# classic pyramid, spin axes 54.7356 deg from the base's +z (any three independent), so
# every body-axis torque can be made with margin after one wheel fails.
# Values typical of a 25 N m s class wheel for a 1.2 t satellite (assumed, not one product):
# axial inertia 0.05 kg m^2 (h = 25 N m s at ~4800 rpm), torque 0.2 N m.
# Axes are in the base frame and need not be unit (they are normalised).
wheels:
  - {name: rw1, axis: [0.816497, 0, 0.577350], inertia: 0.05, max_torque: 0.2, max_momentum: 25}
  - {name: rw2, axis: [0, 0.816497, 0.577350], inertia: 0.05, max_torque: 0.2, max_momentum: 25}
  - {name: rw3, axis: [-0.816497, 0, 0.577350], inertia: 0.05, max_torque: 0.2, max_momentum: 25}
  - {name: rw4, axis: [0, -0.816497, 0.577350], inertia: 0.05, max_torque: 0.2, max_momentum: 25}
