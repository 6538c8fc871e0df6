#!/usr/bin/env python3
"""check_spatial.py RNSIM PLAN: runs a spatial plan (models/plans/sat7_slew.yaml) with
--report-json and checks the physics in its CSV: zero linear momentum and a fixed CoM
(reduced formulation), the angular momentum constant through every phase and across the
capture (relative to the momentum scale), a unit quaternion whose roll-pitch-yaw columns
agree with it, the PD phase reaching its goal, one row per sample, and the run again in
the full formulation giving the same trajectory."""
import csv, json, math, os, subprocess, sys, tempfile

rnsim, plan = sys.argv[1], sys.argv[2]


def run(d, extra_yaml=None):
    src = plan
    if extra_yaml is not None:  # the same plan with formulation: full, in the temporary directory
        src = os.path.join(d, "full.yaml")
        models = os.path.dirname(os.path.dirname(os.path.abspath(plan)))
        text = open(plan).read().replace("formulation: reduced", "formulation: full").replace("../sat7", models + "/sat7")
        assert "formulation: full" in text
        open(src, "w").write(text)
    out_csv, out_json = os.path.join(d, "run.csv"), os.path.join(d, "run.json")
    r = subprocess.run([rnsim, src, "-o", out_csv, "--report-json", out_json, "--strict"],
                       capture_output=True, text=True)
    print(r.stdout)
    assert r.returncode == 0, f"exit {r.returncode}: {r.stderr}"
    rows = list(csv.DictReader(open(out_csv)))
    return rows, json.load(open(out_json))


def col(rows, name):
    return [float(r[name]) for r in rows]


with tempfile.TemporaryDirectory() as d:
    rows, rep = run(d)
    assert rep["backend"] == "spatial" and rep["formulation"] == "reduced", rep
    assert len(rows) == 503, len(rows)  # 50 s at 0.1 s, plus each phase's start and end
    scale = max(p["momentum_scale_Nms"] for p in rep["phases"])
    L0 = [col(rows, "L_%s_Nms" % a)[0] for a in "xyz"]
    for r in rows:
        P = [float(r["P_%s_Ns" % a]) for a in "xyz"]
        L = [float(r["L_%s_Nms" % a]) for a in "xyz"]
        assert max(map(abs, P)) < 1e-9, ("P", r["t_s"], P)
        assert math.dist(L, L0) < 1e-8 * scale, ("L", r["t_s"], L, L0)
        assert abs(float(r["quat_norm_error"])) < 1e-9, r["quat_norm_error"]
        q = [float(r["base_q" + a]) for a in "xyzw"]
        x, y, z, w = q
        roll = math.degrees(math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)))
        pitch = math.degrees(math.asin(max(-1, min(1, 2 * (w * y - z * x)))))
        yaw = math.degrees(math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
        for a, b in ((roll, "base_roll_deg"), (pitch, "base_pitch_deg"), (yaw, "base_yaw_deg")):
            assert abs(a - float(r[b])) < 1e-6, (b, a, r[b])
    com = [col(rows, "com_%s_m" % a) for a in "xyz"]
    for a in range(3):  # fixed until the capture, then fixed again (the payload joins)
        cap = [c for c, r in zip(com[a], rows) if r["phase"] == "captured"]
        pre = [c for c, r in zip(com[a], rows) if r["phase"] != "captured"]
        assert max(pre) - min(pre) < 1e-12 and max(cap) - min(cap) < 1e-12, a
    slew = [p for p in rep["phases"] if p["name"] == "slew"][0]
    assert slew["final_joint_error"] < 1e-4, slew
    assert slew["max_attitude_change_deg"] > 1, slew  # no reactionless law: the base turns

    rows_full, rep_full = run(d, "full")
    assert rep_full["formulation"] == "full"
    for a, b in zip(rows, rows_full):
        for k in ("base_qx", "base_qy", "base_qz", "joint4_deg", "tool_x_m", "tool_z_m", "base_x_m"):
            assert abs(float(a[k]) - float(b[k])) < 1e-6, (k, a["t_s"], a[k], b[k])
    print("P max %.2g, L drift %.2g of scale %.3g, phases %s" % (
        max(max(abs(float(r["P_%s_Ns" % a])) for a in "xyz") for r in rows),
        max(p["max_L_drift_Nms"] for p in rep["phases"]), scale,
        [(p["name"], round(p["max_attitude_change_deg"], 3)) for p in rep["phases"]]))
print("ok")
