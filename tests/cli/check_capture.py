#!/usr/bin/env python3
"""Runs the capture plan and checks its report against the paper's task (PAPER.md,
Table 2) and CONVENTIONS.md: reactionless phases I, III, IV within 0.05 deg, the wheel
inside 1 N m and the attitude inside 0.05 deg in Phase II, both PTP targets to 1 mm.
Also checks the CSV: header units, one row per sample, atomic (no temporary left)."""
import csv, json, os, subprocess, sys, tempfile

rnsim, plan, mode = sys.argv[1:4]
with tempfile.TemporaryDirectory() as d:
    out_csv, out_json = os.path.join(d, "capture.csv"), os.path.join(d, "capture.json")
    r = subprocess.run([rnsim, plan, "--mode", mode, "-o", out_csv, "--report-json", out_json, "--strict"],
                       capture_output=True, text=True)
    print(r.stdout)
    assert r.returncode == 0, f"exit {r.returncode}: {r.stderr}"
    rep = json.load(open(out_json))
    ph = {p["name"]: p for p in rep["phases"]}
    assert list(ph) == ["I", "II", "III", "IV"], list(ph)
    for name in ["I", "III", "IV"]:
        assert ph[name]["max_attitude_deg"] < 0.05, (name, ph[name]["max_attitude_deg"])
    # CONVENTIONS.md: ~1e-14 kinematic / < 1e-9 dynamic in Phase I, < 1e-6 in III and IV
    assert ph["I"]["max_attitude_deg"] < (1e-12 if mode == "kinematic" else 1e-9)
    assert ph["III"]["max_attitude_deg"] < 1e-6 and ph["IV"]["max_attitude_deg"] < 1e-6
    assert ph["II"]["peak_wheel_torque_Nm"] <= 1.0 and ph["II"]["time_saturated_s"] == 0
    assert abs(ph["II"]["peak_wheel_torque_Nm"] - 0.78) < 0.01, ph["II"]["peak_wheel_torque_Nm"]
    assert ph["II"]["max_attitude_deg"] < 0.05
    for name in ["III", "IV"]:
        assert ph[name]["goal_met"] and ph[name]["final_error"] < 1e-3, (name, ph[name]["final_error"])
        assert ph[name]["final_error"] < 1e-6
    assert rep["constraints_ok"]
    rows = list(csv.reader(open(out_csv)))
    header = rows[0]
    for col in ["t_s", "phase", "base_phi_deg", "joint1_deg", "ee_x_m", "ee_A_x_m", "tau_rw_Nm", "h_w_Nms",
                "L_total_Nms", "L_drift_Nms", "sigma_min_m"]:
        assert col in header, col
    t = [float(row[0]) for row in rows[1:]]
    assert t[0] == 0.0 and abs(t[-1] - 45.0) < 1e-9 and len(t) > 4500, (t[0], t[-1], len(t))
    i = header.index("joint1_deg")
    end_I = [row for row in rows[1:] if row[1] == "I"][-1]
    assert abs(float(end_I[i]) + 50.7) < 0.05, end_I[i]   # CONVENTIONS.md: theta_1 ~ -50.7 deg
    assert sorted(os.listdir(d)) == ["capture.csv", "capture.json"], os.listdir(d)
print("capture", mode, "ok")
