#!/usr/bin/env python3
"""The reliability issue's attacks, replayed against an rnsim binary: bad outputs, signals,
absurd sizes, malformed inputs. Each attack runs in a fresh directory and is classified:

  clean     the documented outcome: an error (one line naming the problem, exit 2/3/5/6)
            or, where the input is valid, a correct run
  accepted  exit 0 (or a success) where the input is wrong: a silent misreading
  crash     killed by a signal other than the one sent, or exit 70 (internal error)
  hang      over the time limit (killed)
  damage    a file the run was not asked to write is changed, or an output is left
            partial/corrupt under its final name, or a temporary file is left behind

usage: attack.py RNSIM MODELS_DIR [--timeout S] [--only SUBSTRING] [--no-devices]
(--no-devices: skip -o /dev/null and /dev/full, e.g. for an old rnsim that replaces them)
Prints one line per attack and a table per category (the closing note of the issue);
exits 1 unless every attack is clean (ctest: cli.attacks).
Needs about a minute; some attacks need root (the device-node ones are skipped otherwise).
"""
import csv
import os
import signal
import stat
import subprocess
import sys
import tempfile
import time

RNSIM = os.path.abspath(sys.argv[1])
MODELS = os.path.abspath(sys.argv[2])
TIMEOUT = float(sys.argv[sys.argv.index("--timeout") + 1]) if "--timeout" in sys.argv else 20.0
ONLY = sys.argv[sys.argv.index("--only") + 1] if "--only" in sys.argv else ""
URDF = f"{MODELS}/paper_3r.urdf"
PLAN = (f"model: {{urdf: {URDF}}}\ninitial: {{joints_deg: [0, 30, 30]}}\n"
        "phases:\n  - {name: a, controller: hold, duration: 1}\n")
SWEEP = (f"model: {{urdf: {URDF}}}\ntime_limit: 0.2\nsample_dt: 0.1\nlaws: [{{controller: split_ptp}}]\n"
         "starts: {random: {count: 2, seed: 7}}\ntargets: {random: {count: 3, seed: 2}}\n")
LINK = ('<link name="{n}"><inertial><origin xyz="0.5 0 0"/><mass value="{m}"/>'
        '<inertia ixx="0" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="{izz}"/></inertial></link>')
JOINT = ('<joint name="{n}" type="revolute"><parent link="{p}"/><child link="{c}"/><origin xyz="1 0 0"/>'
         '<axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>')


def robot(links=3, m="2", izz="0.2", extra=""):
    body = LINK.format(n="l0", m=10, izz=10)
    for i in range(1, links + 1):
        body += LINK.format(n=f"l{i}", m=m, izz=izz) + JOINT.format(n=f"j{i}", p=f"l{i-1}", c=f"l{i}")
    return f'<robot name="r">{body}{extra}</robot>'


def plan_with(text):
    return PLAN.replace("phases:", text + "\nphases:") if not text.startswith("phases") else text


ATTACKS = []  # (category, name, setup(d) -> argv, expect: "error" | "ok", signal or None)


def attack(category, name, expect="error", sig=None):
    def deco(fn):
        ATTACKS.append((category, name, fn, expect, sig))
        return fn
    return deco


def w(d, name, text, mode="w"):
    p = os.path.join(d, name)
    with open(p, mode) as f:
        f.write(text)
    return p


# --- output writing ---
for dev in ["/dev/full", "/dev/null"]:
    attack("output", f"-o {dev}")(lambda d, dev=dev: [RNSIM, w(d, "p.yaml", PLAN), "-q", "-o", dev])
attack("output", "--report-json /dev/stdout")(lambda d: [RNSIM, w(d, "p.yaml", PLAN), "-q", "--report-json", "/dev/stdout"])
attack("output", "-o FIFO")(lambda d: (os.mkfifo(os.path.join(d, "fifo")), [RNSIM, w(d, "p.yaml", PLAN), "-q", "-o", os.path.join(d, "fifo")])[1])
attack("output", "symlink at the old temp name", expect="ok")(lambda d: (
    w(d, "victim.txt", "precious\n"),
    [os.symlink(os.path.join(d, "victim.txt"), os.path.join(d, f"out.csv.tmp-{pid}")) for pid in range(os.getpid(), os.getpid() + 300)],
    [RNSIM, w(d, "p.yaml", PLAN), "-q", "-o", os.path.join(d, "out.csv")])[2])
attack("output", "-o the plan itself")(lambda d: [RNSIM, w(d, "p.yaml", PLAN), "-q", "-o", os.path.join(d, "p.yaml")])
attack("output", "plan p.csv with the default output")(lambda d: [RNSIM, w(d, "p.csv", PLAN), "-q"])
attack("output", "-o the URDF")(lambda d: [RNSIM, w(d, "p.yaml", PLAN.replace(URDF, w(d, "r.urdf", open(URDF).read()))), "-q", "-o", os.path.join(d, "r.urdf")])
attack("output", "-o x.csv --report-json x.csv")(lambda d: (w(d, "x.csv", "old\n"), [RNSIM, w(d, "p.yaml", PLAN), "-q", "-o", os.path.join(d, "x.csv"), "--report-json", os.path.join(d, "x.csv")])[1])
attack("output", "-o a directory")(lambda d: (os.mkdir(os.path.join(d, "adir")), [RNSIM, w(d, "p.yaml", PLAN), "-q", "-o", os.path.join(d, "adir")])[1])
attack("output", "-o into a missing directory")(lambda d: [RNSIM, w(d, "p.yaml", PLAN), "-q", "-o", os.path.join(d, "no/such/x.csv")])
attack("output", "sweep -o the sweep file")(lambda d: [RNSIM, "sweep", w(d, "s.yaml", SWEEP), "-q", "-o", os.path.join(d, "s.yaml")])
attack("output", "phase name with comma and newline", expect="ok")(lambda d: [RNSIM, w(d, "p.yaml", PLAN.replace("name: a", 'name: "p,1\\nx"')), "-q", "-o", os.path.join(d, "o.csv")])
for sig in [signal.SIGINT, signal.SIGTERM, signal.SIGHUP]:
    attack("output", f"{signal.Signals(sig).name} mid-run", sig=sig)(
        lambda d: (w(d, "out.csv", "previous\n"), [RNSIM, w(d, "p.yaml", PLAN.replace("duration: 1", "duration: 30000")),
                                                  "-q", "-o", os.path.join(d, "out.csv"), "--report-json", os.path.join(d, "r.json")])[1])

# --- resource bounds ---
attack("bounds", "duration 1e12")(lambda d: [RNSIM, w(d, "p.yaml", PLAN.replace("duration: 1", "duration: 1e12")), "-q", "-o", os.path.join(d, "o.csv")])
attack("bounds", "output_dt 1e-300")(lambda d: [RNSIM, w(d, "p.yaml", plan_with("simulation: {output_dt: 1e-300}")), "-q", "-o", os.path.join(d, "o.csv")])
attack("bounds", "check /dev/zero")(lambda d: [RNSIM, "check", "/dev/zero"])
attack("bounds", "URDF /dev/zero")(lambda d: [RNSIM, "model", "/dev/zero"])
attack("bounds", "URDF 50,000-deep nesting")(lambda d: [RNSIM, "model", w(d, "deep.urdf", '<robot name="d">' + "<a>" * 50000 + "</a>" * 50000 + "</robot>")])
attack("bounds", "URDF 20,000 links")(lambda d: [RNSIM, "model", w(d, "big.urdf", robot(20000))])
attack("bounds", "URDF 2,000 links", expect="ok")(lambda d: [RNSIM, "model", w(d, "big.urdf", robot(2000))])

# --- validation ---
attack("validation", "truncated UTF-8 <r>x\\xcf")(lambda d: [RNSIM, "model", w(d, "t.urdf", b"<r>x\xcf", "wb")])
attack("validation", "URDF link cycle")(lambda d: [RNSIM, "model", w(d, "c.urdf", robot(2, extra=JOINT.format(n="jx", p="l2", c="l0")))])
attack("validation", 'ixx="abc"')(lambda d: [RNSIM, "model", w(d, "r.urdf", robot().replace('ixx="0"', 'ixx="abc"', 1))])
attack("validation", 'izz="nan"')(lambda d: [RNSIM, "model", w(d, "r.urdf", robot(izz="nan"))])
attack("validation", 'mass value="20kg"')(lambda d: [RNSIM, "model", w(d, "r.urdf", robot(m="20kg"))])
attack("validation", "duplicate key duration")(lambda d: [RNSIM, "check", w(d, "p.yaml", PLAN.replace("duration: 1", "duration: 2, duration: 1e12"))])
attack("validation", "second model:")(lambda d: [RNSIM, "check", w(d, "p.yaml", PLAN + f"model: {{urdf: {URDF}}}\n")])
attack("validation", "max_num_steps 1e19")(lambda d: [RNSIM, "check", w(d, "p.yaml", plan_with("integrator: {max_num_steps: 1e19}"))])
for key, val in [("count", "1e300"), ("count", "0.5"), ("seed", "1e300")]:
    attack("validation", f"sweep {key} {val}")(lambda d, key=key, val=val: [RNSIM, "sweep", w(d, "s.yaml", SWEEP.replace(f"{key}: 2" if key == "count" else "seed: 7", f"{key}: {val}")), "-o", os.path.join(d, "o.csv")])
attack("validation", "grid steps 1e10")(lambda d: [RNSIM, "sweep", w(d, "s.yaml", SWEEP.replace("random: {count: 2, seed: 7}", "grid: {steps: [1e10, 1, 1]}")), "-o", os.path.join(d, "o.csv")])
attack("validation", "target grid 3e9")(lambda d: [RNSIM, "sweep", w(d, "s.yaml", SWEEP.replace("random: {count: 3, seed: 2}", "grid: {x: [0, 1, 3e9], y: [0, 1, 1]}")), "-o", os.path.join(d, "o.csv")])
attack("validation", "300-character URDF name")(lambda d: [RNSIM, "check", w(d, "p.yaml", PLAN.replace(URDF, "x" * 300 + ".urdf"))])
attack("validation", "non-scalar key ? [a]")(lambda d: [RNSIM, "check", w(d, "p.yaml", PLAN + "? [a]\n: 1\n")])
attack("validation", "rtol 0.5 (momentum drift) --strict")(lambda d: [RNSIM, w(d, "p.yaml", f"model: {{urdf: {URDF}}}\ninitial: {{joints_deg: [0, 30, 30]}}\nsimulation: {{mode: dynamic}}\nintegrator: {{method: adams, rtol: 0.5}}\nphases:\n  - {{name: a, controller: split_ptp, duration: 5, goal: {{ee: [-0.2, 0.5], frame: A}}}}\n"), "-q", "--strict", "-o", os.path.join(d, "o.csv")])
attack("validation", "payload 1e308")(lambda d: [RNSIM, w(d, "p.yaml", f"model: {{urdf: {URDF}}}\ninitial: {{joints_deg: [0, 30, 30]}}\nsimulation: {{mode: dynamic}}\nphases:\n  - {{name: a, controller: split_ptp, duration: 2, payload: {{mass: 1e308}}, goal: {{ee: [-0.2, 0.5], frame: A}}}}\n"), "-q", "--strict", "-o", os.path.join(d, "o.csv")])


def shards(d):
    s = w(d, "s.yaml", SWEEP)
    for k in (1, 2):
        subprocess.run([RNSIM, "sweep", s, "-q", "-j", "1", "--shard", f"{k}/2", "-o", os.path.join(d, f"s{k}.csv")], check=True)
    return s, [open(os.path.join(d, f"s{k}.csv")).read() for k in (1, 2)]


def merge_attack(name, mutate, expect="error", with_sweep=True):
    def setup(d):
        s, (a, b) = shards(d)
        a, b = mutate(d, a, b)
        w(d, "a.csv", a)
        w(d, "b.csv", b)
        return [RNSIM, "sweep-merge"] + (["--sweep", s] if with_sweep else []) + ["-o", os.path.join(d, "m.csv"), os.path.join(d, "a.csv"), os.path.join(d, "b.csv")]
    attack("validation", "sweep-merge: " + name, expect)(setup)


def row_edit(text, fn):
    lines = text.split("\n")
    lines[1] = fn(lines[1])
    return "\n".join(lines)


merge_attack("shard cut mid-number", lambda d, a, b: (a, b[:-7]))
merge_attack("case id 3abc", lambda d, a, b: (a, row_edit(b, lambda l: "3abc" + l[l.index(","):])))
merge_attack("case id -5", lambda d, a, b: (a, row_edit(b, lambda l: "-5" + l[l.index(","):])))
merge_attack("law bogus", lambda d, a, b: (a, row_edit(b, lambda l: l.replace(",split_ptp,", ",bogus,"))))
merge_attack("shard of another seed", lambda d, a, b: (a, open(subprocess.run([RNSIM, "sweep", w(d, "o.yaml", SWEEP.replace("seed: 7", "seed: 8")), "-q", "-j", "1", "--shard", "2/2", "-o", os.path.join(d, "o.csv")], check=True) and os.path.join(d, "o.csv")).read()), with_sweep=False)
merge_attack("the same shard twice", lambda d, a, b: (a, a), with_sweep=False)
merge_attack("a row deleted", lambda d, a, b: (a, "\n".join(b.split("\n")[:2] + b.split("\n")[3:])), with_sweep=False)
merge_attack("CRLF shard", lambda d, a, b: (a, b.replace("\n", "\r\n")), expect="ok")


def snapshot(d):
    """path -> (file type, content of regular files)"""
    snap = {}
    for root, dirs, files in os.walk(d):
        for f in files + dirs:
            p = os.path.join(root, f)
            st = os.lstat(p)
            kind = stat.S_IFMT(st.st_mode)
            snap[p] = (kind, open(p, "rb").read() if stat.S_ISREG(st.st_mode) else None)
    return snap


def csv_consistent(path):
    """every row of a CSV has the header's field count (RFC 4180)"""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return all(len(r) == len(rows[0]) for r in rows)


def devices_ok():
    return all(os.path.exists(p) and not os.path.isfile(p) for p in ["/dev/null", "/dev/full"])


def run(category, name, setup, expect, sig):
    with tempfile.TemporaryDirectory() as d:
        argv = setup(d)
        before = snapshot(d)
        t0 = time.monotonic()
        p = subprocess.Popen(argv, cwd=d, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
        if sig is not None:
            time.sleep(1.0)
            p.send_signal(sig)
        try:
            out, err = p.communicate(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
            return "hang", f"> {TIMEOUT:.0f} s"
        rc = p.returncode
        err = err.decode(errors="replace").strip().splitlines()
        msg = err[-1] if err else ""
        after = snapshot(d)
        outputs = ("out.csv", "o.csv", "m.csv") if sig is None else ()  # a run may replace its own outputs
        damage = [f for f in before if after.get(f) != before[f] and not f.endswith(outputs)]
        left = [f for f in after if f not in before and ".tmp" in os.path.basename(f)]
        if not devices_ok():
            return "damage", "a device node was replaced"
        if rc is not None and (rc == 70 or (rc < 0 and rc != -(sig or 0)) or (rc >= 128 and rc != 128 + (sig or 0))):
            return "crash", f"exit {rc}: {msg[:90]}"
        if damage or left:
            return "damage", "changed or left: " + ", ".join(os.path.basename(f) for f in damage + left)[:90]
        if sig is not None:
            partial = [f for f in after if f.endswith(("o.csv", "r.json")) and f not in before]
            if partial:
                return "damage", "partial output " + ", ".join(os.path.basename(f) for f in partial)
            return ("clean" if rc == 128 + sig else "accepted"), f"exit {rc}"
        produced = [f for f in after if f.endswith("o.csv") and f not in before and stat.S_ISREG(after[f][0])]
        if any(not csv_consistent(f) for f in produced):
            return "damage", f"exit {rc}: the CSV's rows do not have the header's field count"
        if expect == "ok":
            return ("clean" if rc == 0 else "accepted"), f"exit {rc}: {msg[:90]}"
        if rc == 0:
            return "accepted", "exit 0: " + (msg[:90] or "no error")
        return "clean", f"exit {rc}: {msg[:110]}"


def main():
    results = {}
    for category, name, setup, expect, sig in ATTACKS:
        if ONLY and ONLY not in name:
            continue
        if (name.startswith("-o /dev/") or "/dev/stdout" in name) and (os.geteuid() != 0 or "--no-devices" in sys.argv):
            continue
        outcome, detail = run(category, name, setup, expect, sig)
        results.setdefault(category, []).append(outcome)
        print(f"{outcome:8} {category:10} {name:40} {detail}", flush=True)
    print()
    print("| category | tried | clean | accepted | crash | hang | damage |")
    print("|---|---|---|---|---|---|---|")
    for c, outs in results.items():
        print(f"| {c} | {len(outs)} | " + " | ".join(str(outs.count(k)) for k in ("clean", "accepted", "crash", "hang", "damage")) + " |")
    return 0 if all(o == "clean" for outs in results.values() for o in outs) else 1


if __name__ == "__main__":
    sys.exit(main())
