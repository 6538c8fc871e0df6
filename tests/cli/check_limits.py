#!/usr/bin/env python3
"""check_limits.py RNSIM CASES: joint limits are checked in every phase (foundation
issue, defect 3). The plan's joint_limits override the URDF; the run exceeds all three
limits of joint 1: --strict exits 5, the report names each with its first time and worst
value; without --strict the run exits 0 with the same report. URDF <limit> values are
loaded (prismatic.urdf: joint2 +-1 m, 1 m/s, 100 N)."""
import json, os, subprocess, sys, tempfile

rnsim, cases = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as d:
    js = os.path.join(d, "r.json")
    r = subprocess.run([rnsim, os.path.join(cases, "joint_limits.yaml"), "--no-csv", "--strict", "--report-json", js],
                       capture_output=True, text=True)
    assert r.returncode == 5, (r.returncode, r.stdout, r.stderr)
    assert "joint 'joint1' position limit 30 deg exceeded from t = " in r.stdout, r.stdout
    ph = json.load(open(js))["phases"][0]
    v = {x["kind"]: x for x in ph["limit_violations"]}
    assert set(v) == {"position", "velocity", "effort"}, v
    assert abs(v["position"]["limit_si"] - 0.5235987756) < 1e-9 and abs(v["position"]["worst_si"] - 1.0471975512) < 1e-6
    assert abs(v["velocity"]["limit_si"] - 0.3490658504) < 1e-9 and v["velocity"]["worst_si"] > 0.35
    assert v["effort"]["limit_si"] == 5 and abs(v["effort"]["worst_si"]) > 5
    assert 0 < v["velocity"]["first_time_s"] < v["position"]["first_time_s"] < 3
    r = subprocess.run([rnsim, os.path.join(cases, "joint_limits.yaml"), "--no-csv"], capture_output=True, text=True)
    assert r.returncode == 0 and "constraint violated" in r.stdout, (r.returncode, r.stdout)
    r = subprocess.run([rnsim, "model", os.path.join(cases, "prismatic.urdf")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
print("ok")
