#!/usr/bin/env python3
"""check_capture3d.py RNSIM PLAN: runs models/plans/capture3d.yaml with --strict and
--report-json and checks what the plan must show (issue 14): in every reactionless phase
the base turns by less than 1e-6 deg (dynamic simulation: the servo of CONVENTIONS.md),
both end-effector targets are reached to 1 mm, the joint goal of the first phase is
reached, and from the CSV: the angular momentum stays at zero (relative to the momentum
scale) through the capture, the base's roll, pitch and yaw stay at zero."""
import csv, json, os, subprocess, sys, tempfile

rnsim, plan = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as d:
    out_csv, out_json = os.path.join(d, "run.csv"), os.path.join(d, "run.json")
    r = subprocess.run([rnsim, plan, "-o", out_csv, "--report-json", out_json, "--strict"], capture_output=True, text=True)
    print(r.stdout)
    assert r.returncode == 0, f"exit {r.returncode}: {r.stderr}"
    rep = json.load(open(out_json))
    phases = {p["name"]: p for p in rep["phases"]}
    assert [p["controller"] for p in rep["phases"]] == ["joint_pd_quintic", "rns_pinv", "split_ptp"], rep
    for p in rep["phases"]:
        assert p["max_attitude_change_deg"] < 1e-6, (p["name"], p["max_attitude_change_deg"])
        assert p["goal_reached"], p
    assert phases["unfold"]["final_joint_error"] < 1e-6, phases["unfold"]
    for name in ("approach", "return"):
        assert phases[name]["final_ee_error_m"] <= 1e-3, phases[name]
    assert rep["constraints_ok"], rep
    rows = list(csv.DictReader(open(out_csv)))
    scale = max(p["momentum_scale_Nms"] for p in rep["phases"])
    worst_L = max(abs(float(row["L_%s_Nms" % a])) for row in rows for a in "xyz")
    worst_rpy = max(abs(float(row["base_%s_deg" % a])) for row in rows for a in ("roll", "pitch", "yaw"))
    assert worst_L < 1e-8 * scale, (worst_L, scale)
    assert worst_rpy < 1e-6, worst_rpy
    print("capture3d: max base turn %.3g deg, ee errors %.3g m and %.3g m, |L| <= %.3g N m s (scale %.3g)" % (
        max(p["max_attitude_change_deg"] for p in rep["phases"]), phases["approach"]["final_ee_error_m"],
        phases["return"]["final_ee_error_m"], worst_L, scale))
