#!/usr/bin/env python3
"""rnsim's spatial dynamics against Pinocchio's (an independent library) on the shipped
spatial robots, when `pin` is importable (pip install pin); skipped otherwise (exit 77).

rnsim's spatial coordinates are Pinocchio's free-flyer ones (q = [p, quaternion (x, y, z,
w), theta], v = [v_b, w_b in the base frame, theta_dot]), so the same URDF built with
JointModelFreeFlyer must give the same mass matrix (crba), nonlinear effects
(nonLinearEffects, with gravity set to zero: in orbit), articulated-body accelerations
(aba) and centroidal momentum at any state.

    PYTHONPATH=build/python python3 examples/python/pinocchio_spatial_crosscheck.py
"""
import pathlib
import sys

import numpy as np

try:
    import pinocchio as pin
except ImportError:
    print("pinocchio is not importable (pip install pin): skipped")
    sys.exit(77)

import rnsim.spatial as sp  # noqa: E402

root = pathlib.Path(__file__).resolve().parents[2]
worst_all = 0.0
for name in ("sat7", "ets_vii"):
    urdf = str(root / "models" / f"{name}.urdf")
    pm = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    pm.gravity = pin.Motion.Zero()  # in orbit
    pd = pm.createData()
    model = sp.load_urdf(urdf)
    data = sp.Data(model)
    assert (pm.nq, pm.nv) == (model.nq, model.nv)
    rng = np.random.default_rng(1)
    worst = dict.fromkeys(("crba", "nonLinearEffects", "aba", "centroidal"), 0.0)
    for _ in range(50):
        q = rng.uniform(-1, 1, model.nq)
        q[3:7] /= np.linalg.norm(q[3:7])
        v = rng.uniform(-1, 1, model.nv)
        tau = rng.uniform(-5, 5, model.nv)
        Hp = pin.crba(pm, pd, q)
        Hp = np.triu(Hp) + np.triu(Hp, 1).T  # Pinocchio fills the upper triangle
        pin.computeCentroidalMomentum(pm, pd, q, v)
        pairs = {
            "crba": (sp.mass_matrix(model, data, q), Hp),
            "nonLinearEffects": (sp.nonlinear_effects(model, data, q, v), pin.nonLinearEffects(pm, pd, q, v)),
            "aba": (sp.forward_dynamics_aba(model, data, q, v, tau), pin.aba(pm, pd, q, v, tau)),
            "centroidal": (sp.centroidal_momentum(model, data, q, v), pd.hg.vector.copy()),
        }
        for k, (ours, theirs) in pairs.items():
            worst[k] = max(worst[k], np.abs(ours - theirs).max() / max(1.0, np.abs(theirs).max()))
    print(f"{name}: worst relative difference over 50 random states: " +
          ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    worst_all = max(worst_all, *worst.values())
assert worst_all < 1e-10, worst_all
print("ok: rnsim.spatial agrees with Pinocchio", pin.__version__)
