#!/usr/bin/env python3
"""Streaming sweeps (reliability issue).

1. A 10^7-case sweep starts at once: its first progress line on a non-terminal stderr
   comes within 2 s (the case list used to take 2.3 GB and minutes to build), SIGTERM
   then ends it with exit 143, leaving no CSV and no temporary file.
2. Memory does not grow with the number of cases: the peak RSS of a 20,000-case sweep is
   within 4 MB of a 200-case one (the in-memory case and result lists took ~460 bytes a
   case, +9 MB here). Skipped with --no-rss (sanitizer builds: ASan's quarantine holds
   freed memory).

usage: check_sweep_stream.py RNSIM MODELS_DIR [--no-rss]
"""
import os
import signal
import subprocess
import sys
import tempfile
import time

rnsim, models = sys.argv[1], os.path.abspath(sys.argv[2])
check_rss = "--no-rss" not in sys.argv


def sweep_file(d, name, starts, targets):
    path = os.path.join(d, name + ".yaml")
    with open(path, "w") as f:
        f.write(f"model: {{urdf: {models}/paper_3r.urdf}}\ntime_limit: 0.05\nsample_dt: 0.05\n"
                "laws: [{controller: split_ptp}]\n"
                f"starts: {{random: {{count: {starts}, seed: 1}}}}\n"
                f"targets: {{random: {{count: {targets}, seed: 2}}}}\n")
    return path


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


with tempfile.TemporaryDirectory() as d:
    big = sweep_file(d, "big", 1000, 10000)
    out = os.path.join(d, "big.csv")
    t0 = time.monotonic()
    p = subprocess.Popen([rnsim, "sweep", big, "-j", "2", "-o", out], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    line = p.stderr.readline()
    dt = time.monotonic() - t0
    print(f"10^7 cases: first progress line after {dt:.2f} s: {line.strip()}")
    if not line.startswith("rnsim sweep: 0% (") or "/10000000 cases" not in line:
        p.kill()
        fail("unexpected first line " + repr(line))
    if dt > 2.0:
        p.kill()
        fail(f"no progress within 2 s ({dt:.2f} s)")
    p.send_signal(signal.SIGTERM)
    rc = p.wait(timeout=30)
    left = os.listdir(d)
    print(f"SIGTERM: exit {rc}, left in the directory: {sorted(left)}")
    if rc != 143:
        fail(f"exit {rc} after SIGTERM, expected 143")
    if sorted(left) != ["big.yaml"]:
        fail("files left behind: " + ", ".join(sorted(left)))

    if check_rss:
        rss = {}
        for n in (200, 20000):
            s = sweep_file(d, f"s{n}", 100, n // 100)
            pid = os.spawnv(os.P_NOWAIT, rnsim, [rnsim, "sweep", s, "-j", "2", "-q", "-o", os.path.join(d, f"s{n}.csv")])
            _, status, usage = os.wait4(pid, 0)
            if status != 0:
                fail(f"{n}-case sweep: status {status}")
            rss[n] = usage.ru_maxrss / 1024.0
            print(f"{n} cases: peak RSS {rss[n]:.1f} MB")
        if rss[20000] > rss[200] + 4:
            fail(f"peak RSS grows with the cases: {rss[200]:.1f} MB -> {rss[20000]:.1f} MB")
print("ok")
