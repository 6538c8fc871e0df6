#!/usr/bin/env python3
"""check_reactionless3d.py RNSIM PLAN [--kinematic] CONTROLLER...: runs a reactionless
spatial plan (models/plans/capture3d.yaml, ets7_zero_reaction.yaml) with --strict and
--report-json and checks what such a plan must show (issue 14): its phases use the
controllers given, in every phase the base turns by less than 1e-6 deg (dynamic
simulation: the servo of CONVENTIONS.md; with --kinematic the plan is run with
simulation.mode: kinematic, and the bound is 1e-8 deg), the only constraints violated
(if any) are joint limits (--strict: exit 5), every end-effector target is
reached to 1 mm (a pose goal's orientation to 0.1 deg) and every joint goal to 1e-6, a wheel-held phase (rw_attitude) never
saturates a wheel (kinematic: ideal wheels hold the base exactly, and their torques are
dh/dt: central differences of the CSV's h), and
from the CSV: the angular momentum stays
at zero (relative to the momentum scale, through a capture too) and the base's roll,
pitch and yaw stay at zero, and at each phase's end the CSV's target (inertial) is the
report's distance from the end-effector."""
import csv, json, os, subprocess, sys, tempfile

rnsim, plan, controllers = sys.argv[1], sys.argv[2], sys.argv[3:]
kinematic = controllers[:1] == ["--kinematic"]
controllers = controllers[1:] if kinematic else controllers
max_turn = 1e-8 if kinematic else 1e-6
with tempfile.TemporaryDirectory() as d:
    if kinematic:  # the same plan in the kinematic mode, its paths made absolute
        text = open(plan).read()
        models = os.path.dirname(os.path.dirname(os.path.abspath(plan)))
        assert "\nsimulation:\n" in text and "urdf: ../" in text
        if "  mode: dynamic" in text:
            text = text.replace("  mode: dynamic", "  mode: kinematic")
        else:
            text = text.replace("\nsimulation:\n", "\nsimulation:\n  mode: kinematic\n")
        text = text.replace("urdf: ../", "urdf: " + models + "/").replace("wheels: ../", "wheels: " + models + "/")

        plan = os.path.join(d, "kinematic.yaml")
        open(plan, "w").write(text)
    out_csv, out_json = os.path.join(d, "run.csv"), os.path.join(d, "run.json")
    r = subprocess.run([rnsim, plan, "-o", out_csv, "--report-json", out_json, "--strict"], capture_output=True, text=True)
    print(r.stdout)
    assert r.returncode in (0, 5), f"exit {r.returncode}: {r.stderr}"
    rep = json.load(open(out_json))
    # the only constraints these plans may violate are their URDF's joint limits (capture3d's
    # return and ets7's second line, sp_pose's ptp drive joints past <limit velocity>), each
    # named in the report; --strict then exits 5
    for p in rep["phases"]:
        parts = p["constraint_message"].split("; ") if p["constraint_message"] else []
        assert len(parts) == len(p["limit_violations"]) and all(x.startswith("joint '") for x in parts), p
    assert r.returncode == (0 if rep["constraints_ok"] else 5), (r.returncode, r.stderr)
    assert [p["controller"] for p in rep["phases"]] == controllers, rep
    for p in rep["phases"]:
        assert p["max_attitude_change_deg"] < max_turn, (p["name"], p["max_attitude_change_deg"])
        if p["controller"] == "rw_attitude":  # within the wheels' limits, never saturated, back at rest
            assert p["wheel_saturation_time_s"] == 0 and not p["wheel_momentum_exceeded"], p
        assert p["goal_reached"], p
        assert p["final_joint_error"] is None or p["final_joint_error"] < 1e-6, p
        assert p["final_ee_error_m"] is None or p["final_ee_error_m"] <= 1e-3, p
        assert p["final_orientation_error_deg"] is None or p["final_orientation_error_deg"] <= 0.1, p  # pose goals
        assert p["final_joint_error"] is not None or p["final_ee_error_m"] is not None, ("no goal", p)
    rows = list(csv.DictReader(open(out_csv)))
    scale = max(p["momentum_scale_Nms"] for p in rep["phases"])
    worst_L = max(abs(float(row["L_%s_Nms" % a])) for row in rows for a in "xyz")
    worst_rpy = max(abs(float(row["base_%s_deg" % a])) for row in rows for a in ("roll", "pitch", "yaw"))
    assert worst_L < 1e-8 * scale, (worst_L, scale)
    assert worst_rpy < max_turn, worst_rpy
    assert rep["mode"] == ("kinematic" if kinematic else "dynamic"), rep["mode"]
    for p in rep["phases"]:  # the CSV's target (inertial, {A} targets where {A} is) is the goal the report measures
        if p["final_ee_error_m"] is None:
            continue
        last = [row for row in rows if row["phase"] == p["name"]][-1]
        ee = rep["end_effector"]
        d = sum((float(last["target_%s_m" % a]) - float(last["%s_%s_m" % (ee, a)])) ** 2 for a in "xyz") ** 0.5
        assert abs(d - p["final_ee_error_m"]) < 1e-9, (p["name"], d, p["final_ee_error_m"])
    wheels = [c[len("h_"):-len("_Nms")] for c in rows[0] if c.startswith("h_") and c.endswith("_Nms")]
    held = [p["name"] for p in rep["phases"] if p["controller"] == "rw_attitude"]
    if kinematic and wheels and held:  # the ideal wheels' torques are dh/dt (central differences of h)
        worst, peak = 0.0, 0.0
        for a, b, c in zip(rows, rows[1:], rows[2:]):
            if not (a["phase"] == b["phase"] == c["phase"] and b["phase"] in held):
                continue
            dt = float(c["t_s"]) - float(a["t_s"])
            for w in wheels:
                fd = (float(c["h_%s_Nms" % w]) - float(a["h_%s_Nms" % w])) / dt
                worst = max(worst, abs(fd - float(b["tau_%s_Nm" % w])))
                peak = max(peak, abs(float(b["tau_%s_Nm" % w])))
        assert peak > 1e-3 and worst < 1e-3 * peak, (worst, peak)
        print("ideal wheels: peak |tau| %.4g N m, |tau - dh/dt| <= %.3g N m (central differences)" % (peak, worst))
    print("%s: max base turn %.3g deg, goal errors %s, |L| <= %.3g N m s (scale %.3g)" % (
        rep["plan"], max(p["max_attitude_change_deg"] for p in rep["phases"]),
        ", ".join("%s %.3g" % (p["name"], p["final_ee_error_m"] if p["final_ee_error_m"] is not None else p["final_joint_error"])
                  for p in rep["phases"]), worst_L, scale))
