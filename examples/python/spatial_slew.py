#!/usr/bin/env python3
"""The spatial backend from Python: the 7-DOF satellite robot's torque-driven plan, then
the reduced model's angular coupling H~_wm and its reaction null space at the end posture.

    PYTHONPATH=build/python python3 examples/python/spatial_slew.py [OUT_DIR]
"""
import pathlib
import sys

import numpy as np

import rnsim
import rnsim.spatial as sp

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

result = rnsim.run(root / "models/plans/sat7_slew.yaml")  # dispatches to rnsim.spatial.run
print(result.report_text)
for p in result.report:
    print(f"{p['name']:9s} base turned {p['max_attitude_change_deg']:.3f} deg, "
          f"|L - L0| <= {p['max_L_drift_Nms']:.1e} N m s of {p['momentum_scale_Nms']:.3g}")
result.write_csv(out / "sat7_slew.csv")

plan = rnsim.load_plan(root / "models/plans/sat7_slew.yaml")
model, data = plan.model, sp.Data(plan.model)
theta = np.radians([result[f"{j}_deg"][-1] for j in model.joint_names])
s = np.r_[0, 0, 0, 1, theta]  # base attitude, joints
Ht, ct = sp.reduced_dynamics(model, data, s, np.zeros(model.nr), np.zeros(3))
Hwm = Ht[:3, 3:]
sv = np.linalg.svd(Hwm, compute_uv=False)
print(f"H~_wm singular values {np.round(sv, 3)} kg m^2: reaction null space of dimension "
      f"{model.nj - int((sv > 1e-9 * sv[0]).sum())}")
