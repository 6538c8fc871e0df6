#!/usr/bin/env python3
"""Why reactionless PTP stalls on a spatial robot: reads a spatial sweep CSV (default: the
CSV of `rnsim sweep models/sweeps/sat7-reach.yaml` kept in docs/results/sat7-reach.csv) and,
from each case's start and final postures, measures
  - the success rate against the start's distance from the target,
  - sigma_min / sigma_max of the law's Jacobian J_FAR = J_v P at every stall's final
    posture (a transposed-Jacobian law stops short of its target only where J^T dx = 0
    with dx != 0, i.e. where the Jacobian has lost rank),
  - how often the two laws (eqs. 6 and 8, whose stall sets coincide) stall on the same case.
Writes OUT_DIR/spatial-sweep-stalls.txt.

    PYTHONPATH=build/python python3 examples/python/spatial_sweep_stalls.py [OUT_DIR] [SWEEP.csv]
"""
import csv
import pathlib
import sys

import numpy as np

import rnsim.spatial as sp

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)
path = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else root / "docs" / "results" / "sat7-reach.csv"
rows = list(csv.DictReader(open(path, newline="")))
model = sp.load_urdf(str(root / "models" / "sat7.urdf"))
data = sp.Data(model)
n = model.nj
joint = [c[len("start_"):-len("_deg")] for c in rows[0] if c.startswith("start_")]


def posture(r, which):
    return np.radians([float(r[f"{which}_{j}_deg"]) for j in joint])


def terms(theta):
    return sp.floating_base_terms(model, data, np.r_[0, 0, 0, 1, theta], frame="A")


def target(r):
    return np.array([float(r[f"target_A_{a}_m"]) for a in "xyz"])


lines = [f"{path.name}: {len(rows)} cases"]
bins = [0, 0.25, 0.5, 1.0, 1.5, 2.0, 10]
for law in dict.fromkeys(r["law"] for r in rows):
    sel = [r for r in rows if r["law"] == law and r["region"] == "inside"]
    dist = np.array([np.linalg.norm(terms(posture(r, "start")).x - target(r)) for r in sel])
    ok = np.array([r["outcome"] == "reached" for r in sel])
    lines.append(f"\n{law}: {len(sel)} targets inside the reach, {ok.sum()} reached")
    lines.append("  start-to-target distance [m]   cases   reached")
    for lo, hi in zip(bins[:-1], bins[1:]):
        k = (dist >= lo) & (dist < hi)
        if k.any():
            lines.append(f"  [{lo:4.2f}, {hi:5.2f})  {k.sum():20d}   {ok[k].sum():5d} ({100 * ok[k].mean():5.1f} %)")
    ratio = []
    for r in sel:
        if r["outcome"] != "stalled":
            continue
        t = terms(posture(r, "final"))
        P, _ = sp.rns_projector(t.Hwm)
        s = np.linalg.svd(t.J @ P, compute_uv=False)
        ratio.append(s[-1] / s[0])
    ratio = np.array(ratio)
    if len(ratio):
        lines.append(f"  stalled: {len(ratio)}; sigma_min/sigma_max of J_FAR at the stall: median {np.median(ratio):.2e}, "
                     f"95th percentile {np.percentile(ratio, 95):.2e}, max {ratio.max():.2e}")
pairs = {}
for r in rows:
    pairs.setdefault(int(r["case"]) // 2, {})[r["law"]] = r["outcome"]
both = sum(1 for p in pairs.values() if list(p.values()).count("stalled") == 2)
either = sum(1 for p in pairs.values() if "stalled" in p.values())
lines.append(f"\nstart-target pairs with a stall: {either}; both laws stalled: {both}")
text = "\n".join(lines) + "\n"
(out / "spatial-sweep-stalls.txt").write_text(text)
print(text, end="")
