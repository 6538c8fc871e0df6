#!/usr/bin/env python3
"""check_report.py RNSIM PLAN MAX_ATTITUDE_DEG: runs a shipped plan with --strict and
--report-json and checks what the plan promises: exit 0, every phase with a goal met
(final error within its tolerance), the base attitude below MAX_ATTITUDE_DEG in every
phase, no constraint violated, and the CSV with one row per sample and a constant column
count."""
import csv, json, os, subprocess, sys, tempfile

rnsim, plan, max_att = sys.argv[1], sys.argv[2], float(sys.argv[3])
with tempfile.TemporaryDirectory() as d:
    out_csv, out_json = os.path.join(d, "run.csv"), os.path.join(d, "run.json")
    r = subprocess.run([rnsim, plan, "-o", out_csv, "--report-json", out_json, "--strict"],
                       capture_output=True, text=True)
    print(r.stdout)
    assert r.returncode == 0, f"exit {r.returncode}: {r.stderr}"
    rep = json.load(open(out_json))
    assert rep["constraints_ok"], rep
    assert rep["phases"], "no phase in the report"
    for p in rep["phases"]:
        assert p["max_attitude_deg"] < max_att, (p["name"], p["max_attitude_deg"], max_att)
        assert not p["constraint_violated"], (p["name"], p["constraint_message"])
        if p["has_goal"]:
            assert p["goal_met"], (p["name"], p["final_error"])
    rows = list(csv.reader(open(out_csv)))
    assert len(rows) > 2 and all(len(row) == len(rows[0]) for row in rows), "ragged CSV"
    t_end = rep["phases"][-1]["t_end_s"]
    assert abs(float(rows[-1][0]) - t_end) < 1e-9, (rows[-1][0], t_end)
print("ok")
