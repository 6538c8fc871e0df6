#!/usr/bin/env python3
"""The paper's capture task (models/plans/capture.yaml) run and plotted from Python:
base attitude, wheel torque and joint angles over the four phases.

    PYTHONPATH=build/python python3 examples/python/capture.py [OUT_DIR]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import rnsim  # noqa: E402

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

res = rnsim.run(root / "models" / "plans" / "capture.yaml")
for p in res.report:
    print(f"phase {p['name']:>3} ({p['controller']}): max |phi_b| {p['max_attitude_deg']:.3g} deg, "
          f"peak |tau_RW| {p['peak_wheel_torque_Nm']:.3g} N m, goal {'met' if p['goal_met'] else 'missed'}")

fig, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
ax[0].plot(res.t, res["base_phi_deg"])
ax[0].set_ylabel("base attitude [deg]")
ax[1].plot(res.t, res["tau_rw_Nm"])
ax[1].set_ylabel("wheel torque [N m]")
for j in res.columns:
    if j.endswith("_deg") and j.startswith("joint") and "rate" not in j:
        ax[2].plot(res.t, res[j], label=j.removesuffix("_deg"))
ax[2].set_ylabel("joint angle [deg]")
ax[2].set_xlabel("t [s]")
ax[2].legend()
for p in res.report[1:]:
    for a in ax:
        a.axvline(p["t_start_s"], color="0.8", lw=0.8)
fig.tight_layout()
fig.savefig(out / "capture-python.png", dpi=100)
print(f"figure: {out / 'capture-python.png'}")
assert all(p["goal_met"] for p in res.report if p["has_goal"]), "a phase goal was missed"
assert res.constraints_ok
