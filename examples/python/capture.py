#!/usr/bin/env python3
"""The paper's capture task (models/plans/capture.yaml) run and plotted from Python with
rnsim.plot: the timeline of the paper's Fig. 6, a strobe view per phase, and a figure of
one's own composed from the panel functions.

    PYTHONPATH=build/python python3 examples/python/capture.py [OUT_DIR]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import rnsim  # noqa: E402
import rnsim.plot  # noqa: E402

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

res = rnsim.run(root / "models" / "plans" / "capture.yaml")
for p in res.report:
    print(f"phase {p['name']:>3} ({p['controller']}): max |phi_b| {p['max_attitude_deg']:.3g} deg, "
          f"peak |tau_RW| {p['peak_wheel_torque_Nm']:.3g} N m, goal {'met' if p['goal_met'] else 'missed'}")

# the paper's Fig. 6 and a strobe view per phase (rnsim.plot), as PDF for a paper
rnsim.plot.timeline(res, out / "capture-timeline.pdf", width="double")
rnsim.plot.strobe(res, out / "capture-strobe.pdf", urdf=root / "models" / "paper_3r.urdf")
# a figure of one's own from the panel functions: attitude and momentum drift, one column wide
with rnsim.plot.figure_style():
    fig, ax = plt.subplots(2, 1, sharex=True, figsize=(rnsim.plot.WIDTHS["single"], 3.0))
    run = rnsim.plot.load_run(res)
    for a in ax:
        rnsim.plot.phase_bands(a, run, labels=a is ax[0])
    rnsim.plot.attitude(ax[0], run, budget_deg=0.05)
    rnsim.plot.momentum_drift(ax[1], run)
    ax[1].set_xlabel("$t$ [s]")
    fig.savefig(out / "capture-attitude-momentum.svg")
print(f"figures: {out / 'capture-timeline.pdf'}, {out / 'capture-strobe.pdf'}, {out / 'capture-attitude-momentum.svg'}")
assert all(p["goal_met"] for p in res.report if p["has_goal"]), "a phase goal was missed"
assert res.constraints_ok
