#!/usr/bin/env python3
"""A controller written in Python: a reactionless joint-space PD law. Its command
P_RNS K (theta_goal - theta) is projected onto the reaction null space of eq. (3), so
the base attitude does not move, in kinematic and in dynamic mode.

    PYTHONPATH=build/python python3 examples/python/custom_controller.py
"""
import pathlib

import numpy as np

import rnsim

root = pathlib.Path(__file__).resolve().parents[2]
goal = np.radians([20.0, 60.0, -40.0])
gain = 0.8  # [1/s]


def reactionless_pd(t, theta, terms):
    """theta_dot = P_RNS K (goal - theta), ramped in over the first second."""
    ramp = min(t, 1.0) ** 2 * (3 - 2 * min(t, 1.0))
    return ramp * rnsim.rns_projector(terms.Hwm[0]) @ (gain * (goal - theta))


plan = {
    "model": {"urdf": str(root / "models" / "paper_3r.urdf")},
    "initial": {"joints_deg": [0, 30, 30]},
    "integrator": {"rtol": 1e-10, "atol": 1e-12},
    "phases": [{"name": "pd", "controller": "hold", "duration": 15}],
}
for mode in ("kinematic", "dynamic"):
    res = rnsim.run(plan, mode=mode, controllers={"pd": rnsim.python_controller(reactionless_pd, name="py_pd")})
    err = np.degrees(goal) - np.array([res[f"joint{k}_deg"][-1] for k in (1, 2, 3)])
    att = np.abs(res["base_phi_deg"]).max()
    print(f"{mode:9}: max |phi_b| {att:.2e} deg, final joint error {np.round(err, 2)} deg "
          f"(the RNS is 2-dimensional: one combination of the joints cannot be driven)")
    assert att < 1e-6, "a reactionless law must not move the base"
