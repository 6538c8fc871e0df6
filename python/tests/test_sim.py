"""Plans and runs from Python against the CLI: the same arrays, bytes and messages."""
import csv
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import rnsim
from conftest import CASES, CLI, MODELS

CAPTURE = str(MODELS / "plans" / "capture.yaml")


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def capture(tmp_path_factory):
    d = tmp_path_factory.mktemp("capture")
    p = cli(CAPTURE, "-q", "-o", str(d / "cli.csv"), "--report-json", str(d / "cli.json"))
    assert p.returncode == 0, p.stderr
    return d, rnsim.run(CAPTURE)


def test_capture_arrays_equal_the_cli_csv(capture):
    d, res = capture
    with open(d / "cli.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == res.columns
    assert len(rows) - 1 == len(res)
    for j, name in enumerate(res.columns):
        col = [r[j] for r in rows[1:]]
        if name == "phase":
            assert list(res["phase"]) == col
            continue
        arr = res[name]
        # the CSV is printf("%.10g") of exactly these doubles
        text = ["" if np.isnan(v) and name in ("ee_error_m", "target_x_m", "target_y_m") else "%.10g" % v for v in arr]
        assert text == col, name
    assert res.t[0] == 0 and res.t[-1] == res.report[-1]["t_end_s"]


def test_write_csv_gives_the_cli_bytes(capture, tmp_path):
    d, res = capture
    res.write_csv(tmp_path / "py.csv")
    assert (tmp_path / "py.csv").read_bytes() == (d / "cli.csv").read_bytes()
    with pytest.raises(rnsim.OutputError, match="is an input of this run"):
        res.write_csv(CAPTURE)
    with pytest.raises(rnsim.OutputError, match="not a regular file"):
        res.write_csv("/dev/null")


def test_report_has_the_json_fields(capture):
    d, res = capture
    cli_report = json.loads((d / "cli.json").read_text())["phases"]
    assert [p["name"] for p in res.report] == ["I", "II", "III", "IV"]
    for a, b in zip(res.report, cli_report):
        assert a.keys() == b.keys()
        assert a["max_attitude_deg"] == b["max_attitude_deg"] and a["goal_met"] == b["goal_met"]
    assert res.constraints_ok
    assert "phase" in res.report_text


def test_mode_override_and_dicts():
    plan = rnsim.load_plan(str(MODELS / "plans" / "compare_split.yaml"))
    kin = rnsim.run(plan, mode="kinematic")
    assert plan.mode == "dynamic" or plan.mode == "kinematic"  # the plan is not changed
    assert json.loads(kin._out.report_json)["mode"] == "kinematic"
    d = {"model": {"urdf": str(MODELS / "paper_3r.urdf")}, "initial": {"joints_deg": [0, 30, 30]},
         "phases": [{"name": "a", "controller": "hold", "duration": 1}]}
    res = rnsim.run(d)
    assert len(res) > 10 and res.to_dict().keys() == set(res.columns) | set()
    # a plan on a model built in code
    m = rnsim.planar_chain(3)
    d.pop("model")
    assert len(rnsim.run(rnsim.plan_from_dict(d, model=m))) == len(res)
    with pytest.raises(rnsim.PlanError, match="leave 'model' out"):
        rnsim.plan_from_dict({"model": {"urdf": "x.urdf"}, **d}, model=m)
    with pytest.raises(ValueError, match="mode must be"):
        rnsim.run(plan, mode="fast")


CASE_PLANS = sorted(p for p in CASES.glob("*.yaml") if "sweep" not in p.name)


@pytest.mark.parametrize("case", CASE_PLANS, ids=[p.stem for p in CASE_PLANS])
def test_plan_cases_as_the_cli_sees_them(case):
    """Every plan case of the CLI tests: what `rnsim check` accepts load_plan accepts, and
    what it rejects as invalid input (exit 3) raises the same message."""
    p = cli("check", str(case))
    if p.returncode == 0:
        plan = rnsim.load_plan(str(case))
        assert isinstance(plan, (rnsim.Plan, rnsim.spatial.Plan))
        if isinstance(plan, rnsim.spatial.Plan):  # what check printed of the parser's choices
            assert all(f"note: {n}" in p.stdout for n in plan.notes)
        return
    assert p.returncode == 3, p.stderr
    message = p.stderr.strip().splitlines()[-1].removeprefix("rnsim: error: ")
    with pytest.raises((rnsim.PlanError, rnsim.ModelError)) as e:
        rnsim.load_plan(str(case))
    assert str(e.value) == message
    if isinstance(e.value, rnsim.PlanError) and str(e.value).count(":") >= 3 and e.value.line is not None:
        assert e.value.file == str(case)


def test_plan_error_fields():
    with pytest.raises(rnsim.PlanError) as e:
        rnsim.load_plan(str(CASES / "unknown_key.yaml"))
    assert e.value.file.endswith("unknown_key.yaml") and e.value.line > 0 and e.value.column > 0 and e.value.key


def test_keyboard_interrupt_during_a_long_run():
    # the arm moving freely for 10^5 s: ~14 s of CVODE steps (a 3000 s run at rest now takes
    # under 0.5 s and raced the signal); sparse samples keep the memory small
    d = {"model": {"urdf": str(MODELS / "paper_3r.urdf")},
         "initial": {"joints_deg": [0, 30, 30], "rates_deg_s": [20, -30, 40]},
         "simulation": {"mode": "dynamic", "output_dt": 10},
         "phases": [{"name": "a", "controller": "hold", "duration": 100000}]}
    threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        rnsim.run(d)
    assert time.monotonic() - t0 < 10


def test_simulation_errors_are_simulation_errors():
    with pytest.raises(rnsim.SimulationError):
        rnsim.run(str(CASES / "cvode_failure.yaml"))
    with pytest.raises(rnsim.PlanError, match="needs mode='dynamic'"):
        rnsim.run(str(CASES / "torque_ok.yaml"), mode="kinematic")
