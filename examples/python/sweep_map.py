#!/usr/bin/env python3
"""A small accessible-area sweep from Python and its success map: where the split PTP
law (eq. 8) reaches its target from random starts, against the R_ex disc of eq. (10).

    PYTHONPATH=build/python python3 examples/python/sweep_map.py [OUT_DIR]
"""
import pathlib
import sys

import numpy as np

import rnsim
import rnsim.plot

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

spec = {
    "name": "example-map",
    "model": {"urdf": str(root / "models" / "paper_3r.urdf")},
    "time_limit": 30,
    "laws": [{"controller": "split_ptp", "kp": 10, "ramp_time": 2, "attitude_joints": 1}],
    "starts": {"random": {"count": 4, "seed": 1}, "exclude": {"joint": 3, "min_abs_deg": 10, "max_abs_deg": 170}},
    "targets": {"grid": {"x": [-3.0, 3.0, 9], "y": [-3.0, 3.0, 9]}},
}
s = rnsim.sweep(spec, jobs=2)
print(s.summary)
reached = s["outcome"] == "reached"
x, y = s["target_A_x_m"], s["target_A_y_m"]
area = rnsim.accessible_area(rnsim.load_urdf(str(root / "models" / "paper_3r.urdf")))

# one cell per grid target, R_ex and the reach of the robot swept (rnsim.plot)
rnsim.plot.sweep_map(s, out / "sweep-map-python.png", width="single")
print(f"{reached.sum()} of {len(s)} cases reached; figure: {out / 'sweep-map-python.png'}")
inside = np.hypot(x, y) < area["radius"]
assert reached[inside].mean() > 0.9, "the split PTP law should reach (almost) every target inside R_ex"
