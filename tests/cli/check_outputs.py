#!/usr/bin/env python3
"""check_outputs.py RNSIM MODELS: output files never destroy or corrupt anything
(reliability issue). Each case runs in a fresh temporary directory:
  - a FIFO, a directory, a symbolic link, the plan itself, its URDF, one file named by
    two outputs, two outputs on standard output: exit 6, nothing replaced or created;
  - a destination in a missing directory: exit 6 before simulating (a long plan);
  - SIGINT / SIGTERM mid-run: exit 130 / 143, no temporary left, the previous CSV intact;
  - a file-size limit (ulimit -f) hit mid-run: exit 6, no temporary, the previous CSV intact;
  - a phase called "p,1" and a joint called "joint,2": every CSV row has the header's
    field count (RFC 4180 quoting)."""
import csv, os, signal, stat, subprocess, sys, tempfile, time

rnsim, models = sys.argv[1], sys.argv[2]
urdf_src = open(os.path.join(models, "paper_3r.urdf")).read()
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def plan(dirname, duration=5, output_dt=0.05, phase="posture"):
    with open(os.path.join(dirname, "robot.urdf"), "w") as f:
        f.write(urdf_src)
    text = f"""model: {{urdf: robot.urdf}}
initial: {{joints_deg: [0, 30, 30]}}
simulation: {{mode: kinematic, output_dt: {output_dt}, max_output_gb: 1000}}
integrator: {{method: bdf, rtol: 1.0e-8, atol: 1.0e-10}}
phases:
  - {{name: "{phase}", duration: {duration}, controller: joint_pd_quintic, joints: [2, 3], goal: {{joints_deg: [140, 20]}}}}
"""
    with open(os.path.join(dirname, "p.yaml"), "w") as f:
        f.write(text)
    return os.path.join(dirname, "p.yaml")


def run(args, cwd, **kw):
    return subprocess.run([rnsim] + args, cwd=cwd, capture_output=True, text=True, **kw)


def listing(d):
    return sorted(os.listdir(d))


with tempfile.TemporaryDirectory() as d:
    p = plan(d)
    os.mkfifo(os.path.join(d, "fifo"))
    os.mkdir(os.path.join(d, "adir"))
    with open(os.path.join(d, "target"), "w") as f:
        f.write("keep\n")
    os.symlink("target", os.path.join(d, "link"))
    with open(os.path.join(d, "x.csv"), "w") as f:
        f.write("previous\n")
    before = {n: open(os.path.join(d, n)).read() for n in ["p.yaml", "robot.urdf", "target", "x.csv"]}
    names = listing(d)
    for args, why in [(["-o", "fifo"], "not a regular file"), (["-o", "adir"], "is a directory"),
                      (["-o", "link"], "symbolic link"), (["-o", "p.yaml"], "is an input of this run"),
                      (["-o", "robot.urdf"], "is an input of this run"),
                      (["-o", "out.csv", "--report-json", "./out.csv"], "same file"),
                      (["-o", "x.csv", "--report-json", "x.csv"], "same file"),
                      (["-o", "-", "--report-json", "-"], "standard output")]:
        r = run(["p.yaml", "-q"] + args, d)
        check(r.returncode == 6 and why in r.stderr, f"{args}: exit {r.returncode}, {r.stderr.strip()}")
        check(listing(d) == names, f"{args}: directory changed: {listing(d)}")
    check(stat.S_ISFIFO(os.lstat(os.path.join(d, "fifo")).st_mode), "the FIFO was replaced")
    check(os.path.islink(os.path.join(d, "link")), "the symbolic link was replaced")
    for n, text in before.items():
        check(open(os.path.join(d, n)).read() == text, f"{n} changed")

with tempfile.TemporaryDirectory() as d:  # a missing directory fails before simulating
    plan(d, duration=1e6, output_dt=0.01)
    t0 = time.time()
    r = run(["p.yaml", "-q", "-o", "nodir/out.csv"], d)
    check(r.returncode == 6 and time.time() - t0 < 5, f"missing directory: exit {r.returncode} after {time.time() - t0:.1f} s")

for sig, code in [(signal.SIGINT, 130), (signal.SIGTERM, 143)]:
    with tempfile.TemporaryDirectory() as d:
        plan(d, duration=1e6, output_dt=0.01)
        with open(os.path.join(d, "out.csv"), "w") as f:
            f.write("previous run\n")
        proc = subprocess.Popen([rnsim, "p.yaml", "-q", "-o", "out.csv"], cwd=d, stderr=subprocess.PIPE)
        time.sleep(0.6)
        proc.send_signal(sig)
        proc.wait(timeout=20)
        check(proc.returncode == code, f"signal {sig}: exit {proc.returncode}, expected {code}")
        check(listing(d) == ["out.csv", "p.yaml", "robot.urdf"], f"signal {sig}: left {listing(d)}")
        check(open(os.path.join(d, "out.csv")).read() == "previous run\n", f"signal {sig}: out.csv changed")

with tempfile.TemporaryDirectory() as d:  # a write error mid-run: stop at once, nothing renamed
    plan(d, duration=200, output_dt=0.001)
    with open(os.path.join(d, "out.csv"), "w") as f:
        f.write("previous run\n")
    r = subprocess.run(["sh", "-c", f"ulimit -f 256; exec '{rnsim}' p.yaml -q -o out.csv"], cwd=d,
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 6 and "File too large" in r.stderr, f"ulimit -f: exit {r.returncode}: {r.stderr.strip()}")
    check(listing(d) == ["out.csv", "p.yaml", "robot.urdf"], f"ulimit -f: left {listing(d)}")
    check(open(os.path.join(d, "out.csv")).read() == "previous run\n", "ulimit -f: out.csv changed")

with tempfile.TemporaryDirectory() as d:  # RFC 4180 quoting of names
    plan(d, phase="p,1")
    with open(os.path.join(d, "robot.urdf"), "w") as f:
        f.write(urdf_src.replace('name="joint2"', 'name="joint,2"'))
    r = run(["p.yaml", "-q", "-o", "out.csv"], d)
    check(r.returncode == 0, f"quoting: exit {r.returncode}: {r.stderr.strip()}")
    if r.returncode == 0:
        rows = list(csv.reader(open(os.path.join(d, "out.csv"), newline="")))
        check(all(len(row) == len(rows[0]) for row in rows), "quoting: ragged CSV")
        check(rows[1][1] == "p,1" and "joint,2_deg" in rows[0], f"quoting: {rows[0][:8]} {rows[1][:2]}")

print("ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
