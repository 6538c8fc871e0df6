#!/usr/bin/env python3
"""Overhead of the Python bindings: mass_matrix, forward_dynamics and forward_dynamics_aba
called from Python against the same calls in C++ (build/benchmarks/rnsim_bench_dynamics,
run here in the same session), for the paper's robot (3 joints) and 12- and 48-link
chains; and Pinocchio's Python pin.aba on the same model when `pinocchio` is importable.
Medians of repeated timings (the machines are shared and noisy). A benchmark, not a test.

    PYTHONPATH=build/python python3 benchmarks/python_overhead.py [BUILD_DIR]
"""
import json
import pathlib
import statistics
import subprocess
import sys
import timeit

import numpy as np

import rnsim

root = pathlib.Path(__file__).resolve().parents[1]
build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else root / "build")


def model_for(n):
    return rnsim.load_urdf(str(root / "models" / "paper_3r.urdf")) if n == 3 else rnsim.planar_chain(n)


def ns_per_call(fn, number=20000, repeat=9):
    return 1e9 * statistics.median(timeit.repeat(fn, number=number, repeat=repeat)) / number


def cpp_times():
    out = subprocess.run([str(build / "benchmarks" / "rnsim_bench_dynamics"),
                          "--benchmark_filter=BM_(MassMatrix|ForwardDynamics|ForwardDynamicsAba)/(3|12|48)$",
                          "--benchmark_repetitions=9", "--benchmark_report_aggregates_only=true",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            name, n = b["run_name"].split("/")
            times[(name.removeprefix("BM_"), int(n))] = b["real_time"]  # ns
    return times


try:
    import pinocchio as pin
    if not hasattr(pin, "aba"):  # benchmarks/pinocchio/ (a folder beside this script) is not Pinocchio
        pin = None
except ImportError:
    pin = None


def pin_aba_time(q, v, tau):
    """pin.aba from Python on the paper's robot (planar base joint; URDF continuous joints as cos, sin)."""
    pm = pin.buildModelFromUrdf(str(root / "models" / "paper_3r.urdf"), pin.JointModelPlanar())
    pm.gravity.linear[:] = 0
    pd = pm.createData()
    qp = [q[0], q[1], np.cos(q[2]), np.sin(q[2])]
    for joint, th in zip(list(pm.joints)[2:], q[3:]):
        qp += [np.cos(th), np.sin(th)] if joint.nq == 2 else [th]
    qp = np.array(qp)
    tp = np.concatenate([[0, 0, 0.1], tau])
    return ns_per_call(lambda: pin.aba(pm, pd, qp, v, tp))


def main():
    cpp = cpp_times()
    rng = np.random.default_rng(1)
    rows = []
    for n in (3, 12, 48):
        m = model_for(n)
        d = m.create_data()
        q = rng.uniform(-1, 1, m.nq)
        v = 0.1 * rng.uniform(-1, 1, m.nv)
        tau = rng.uniform(-1, 1, m.nj)
        py = {
            "MassMatrix": ns_per_call(lambda: rnsim.mass_matrix(m, d, q)),
            "ForwardDynamics": ns_per_call(lambda: rnsim.forward_dynamics(m, d, q, v, tau, 0.1)),
            "ForwardDynamicsAba": ns_per_call(lambda: rnsim.forward_dynamics_aba(m, d, q, v, tau, 0.1)),
        }
        for k, t in py.items():
            c = cpp[(k, n)]
            rows.append((k, n, t, c, t / c, t - c))
        if pin is not None and n == 3:
            tp = pin_aba_time(q, v, tau)
            rows.append(("pin.aba (Python)", n, tp, cpp[("ForwardDynamicsAba", n)], tp / cpp[("ForwardDynamicsAba", n)],
                         tp - cpp[("ForwardDynamicsAba", n)]))
    print(f"{'call':22} {'n':>3} {'Python [ns]':>12} {'C++ [ns]':>10} {'ratio':>7} {'overhead [ns]':>14}")
    for k, n, t, c, r, o in rows:
        print(f"{k:22} {n:>3} {t:12.0f} {c:10.0f} {r:7.2f} {o:14.0f}")
    if pin is None:
        print("(pinocchio not importable: pin.aba not timed; pip install pin)")


if __name__ == "__main__":
    main()
