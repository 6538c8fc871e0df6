#!/usr/bin/env python3
"""check_planar_spatial.py RNSIM PLAN2D PLAN3D: the planar robot's task through the planar
laws (PLAN2D) and through the spatial laws (PLAN3D: the same plan with model.backend:
spatial and 3-D goals with z = 0), in the kinematic and the dynamic mode (--mode). Two
independent implementations (planar and spatial kinematics, momentum terms, laws, servo
and state layout) must give the same CSV: joints, joint rates, end-effector and base
positions, the goal error and, in the dynamic mode, the joint torques agree to 1e-9 (m,
rad, rad/s; the torques to 1e-9 of their largest value, >= 1 N m) or to the CSV's printed precision where that is coarser (2 units in the
10th significant digit: 2e-7 deg = 3.5e-9 rad for a joint at 100+ deg); the base's yaw equals the planar attitude to 1e-7 deg (both
are integration error, below 1e-6 deg); everything out of the plane (z, roll, pitch, the
x and y base rates) is zero to 1e-12."""
import csv, math, os, subprocess, sys, tempfile

rnsim, plan2d, plan3d = sys.argv[1:4]

def load(path):
    rows = list(csv.DictReader(open(path)))
    assert rows, path
    def num(s):
        try:
            return float(s)
        except ValueError:
            return math.nan
    return {k: [num(r[k]) for r in rows] for k in rows[0]}

# (planar column, spatial column)
SAME = [("t_s", "t_s"), ("base_x_m", "base_x_m"), ("base_y_m", "base_y_m"), ("ee_x_m", "end_effector_x_m"),
        ("ee_y_m", "end_effector_y_m"), ("ee_error_m", "ee_error_m")]
SAME += [(f"joint{k}{u}", f"joint{k}{u}") for k in (1, 2, 3) for u in ("_deg", "_rate_deg_s")]
TORQUES = [(f"tau_joint{k}_Nm", f"tau_joint{k}_Nm") for k in (1, 2, 3)]
ZERO = ["base_z_m", "end_effector_z_m", "base_roll_deg", "base_pitch_deg", "base_wx_deg_s", "base_wy_deg_s"]

def last_digit(v):  # one unit in the 10th significant digit of v
    return 10.0 ** (math.floor(math.log10(abs(v))) - 9) if v != 0 else 0.0

with tempfile.TemporaryDirectory() as d:
    for mode in ("kinematic", "dynamic"):
        out = {}
        for tag, plan in (("2d", plan2d), ("3d", plan3d)):
            path = os.path.join(d, f"{mode}{tag}.csv")
            r = subprocess.run([rnsim, plan, "--mode", mode, "--strict", "-q", "-o", path], capture_output=True, text=True)
            assert r.returncode == 0, f"{plan} --mode {mode}: exit {r.returncode}: {r.stderr}"
            out[tag] = load(path)
        a, b = out["2d"], out["3d"]
        assert len(a["t_s"]) == len(b["t_s"]), (len(a["t_s"]), len(b["t_s"]))
        worst = {}
        for ca, cb in SAME + (TORQUES if mode == "dynamic" else []):
            unit = math.radians(1) if "deg" in ca else 1.0  # the bound in SI: rad, m, N m
            scale = max(1.0, max(abs(v) for v in a[ca] if not math.isnan(v)) * unit) if ca.startswith("tau") else 1.0
            for i, (x, y) in enumerate(zip(a[ca], b[cb])):
                if math.isnan(x) and math.isnan(y):
                    continue
                tol = max(1e-9 * scale / unit, 2 * max(last_digit(x), last_digit(y)))
                assert abs(x - y) <= tol, f"{mode}: {ca} row {i} (t = {a['t_s'][i]} s): planar {x!r}, spatial {y!r}"
                worst[ca] = max(worst.get(ca, 0.0), abs(x - y) * unit)
        turn = max(abs(x - y) for x, y in zip(a["base_phi_deg"], b["base_yaw_deg"]))
        assert turn < 1e-7, f"{mode}: planar attitude and spatial yaw differ by {turn} deg"
        for c in ZERO:
            assert max(abs(v) for v in b[c]) < 1e-12, (mode, c, max(abs(v) for v in b[c]))
        print(f"{mode}: {len(a['t_s'])} rows agree; largest differences (SI):",
              ", ".join(f"{k} {v:.3g}" for k, v in worst.items()), f"base_phi/yaw {turn:.3g} deg")
print("planar laws and spatial laws give the same trajectory")
