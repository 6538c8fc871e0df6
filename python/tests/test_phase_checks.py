"""The per-phase checks both backends make the same way (issue 28, one phase runner): the
plan's joint_limits and the URDF's, the task constraints (plan- and phase-level), the
momentum-drift check, --strict, and ending a stalled phase early (stall_stop_window)."""
import json
import subprocess

import pytest

import rnsim
from conftest import CLI, MODELS

# One joint-PD slew of joint 1 by 60 deg on each backend's robot (spatial: in 8 s, within
# sat7.urdf's 0.3 rad/s): the base turns (no wheels).
PLANAR = {"model": {"urdf": str(MODELS / "paper_3r.urdf")},
          "initial": {"joints_deg": [0, 30, 30]}, "simulation": {"mode": "dynamic", "output_dt": 0.01},
          "phases": [{"name": "swing", "duration": 3, "controller": "joint_pd_quintic", "joints": [1],
                      "goal": {"joints_deg": [60]}}]}
SPATIAL = {"model": {"urdf": str(MODELS / "sat7.urdf")},
           "initial": {"joints_deg": [0, 30, 0, -60, 0, 40, 0]}, "simulation": {"output_dt": 0.05},
           "integrator": {"rtol": 1e-9, "atol": 1e-11},
           "phases": [{"name": "swing", "duration": 8, "controller": "joint_pd",
                       "goal": {"joints_deg": [60, 30, 0, -60, 0, 40, 0]}, "kp": [400, 400, 100, 100, 20, 20, 2], "kd": [400, 400, 100, 100, 20, 20, 2], "ramp_time": 8}]}


def with_(plan, **top):
    p = json.loads(json.dumps(plan))
    p.update(top)
    return p


@pytest.mark.parametrize("plan", [PLANAR, SPATIAL], ids=["planar", "spatial"])
def test_joint_limits_from_the_plan_in_both_backends(plan):
    free = rnsim.run(plan)
    assert free.report[0]["limit_violations"] == [] and free.constraints_ok
    peak = max(abs(free["joint1_rate_deg_s"]))
    res = rnsim.run(with_(plan, joint_limits={"joint1": {"velocity_deg_s": peak / 2, "position_deg": [-30, 30]}}))
    ph = res.report[0]
    v = {x["kind"]: x for x in ph["limit_violations"]}
    assert set(v) == {"position", "velocity"} and not res.constraints_ok and ph["constraint_violated"]
    assert v["velocity"]["limit_si"] == pytest.approx(peak / 2 * 3.141592653589793 / 180)
    assert abs(v["velocity"]["worst_si"]) == pytest.approx(peak * 3.141592653589793 / 180, rel=1e-6)
    assert abs(v["position"]["worst_si"]) == pytest.approx(max(abs(free["joint1_deg"])) * 3.141592653589793 / 180, rel=1e-6)
    assert 0 < v["velocity"]["first_time_s"] < v["position"]["first_time_s"] < plan["phases"][0]["duration"]
    assert "joint 'joint1' position limit 30 deg exceeded from t = " in ph["constraint_message"]


@pytest.mark.parametrize("plan", [PLANAR, SPATIAL], ids=["planar", "spatial"])
def test_attitude_constraint_plan_and_phase_level(plan):
    turn = rnsim.run(plan).report[0]["max_attitude_deg"]
    assert turn > 0.01  # the arm's swing turns the free base
    res = rnsim.run(with_(plan, constraints={"max_attitude_error_deg": turn / 2}))
    assert not res.constraints_ok and res.report[0]["constraint_message"].startswith("max |base attitude| ")
    relaxed = with_(plan, constraints={"max_attitude_error_deg": turn / 2})
    relaxed["phases"][0]["constraints"] = {"max_attitude_error_deg": 2 * turn}  # a phase's own overrides the plan's
    assert rnsim.run(relaxed).constraints_ok


def test_spatial_momentum_drift_is_checked_as_in_the_planar_backend():
    loose = with_(SPATIAL, integrator={"rtol": 1e-3, "atol": 1e-3})
    ph = rnsim.run(loose).report[0]
    assert ph["max_L_drift_Nms"] > 1e-6 * ph["momentum_scale_Nms"]
    assert "angular momentum drift" in ph["constraint_message"] and "tighten integrator.rtol" in ph["constraint_message"]
    tight = rnsim.run(SPATIAL).report[0]
    assert tight["max_L_drift_Nms"] < 1e-6 * tight["momentum_scale_Nms"] and not tight["constraint_violated"]


@pytest.mark.parametrize("plan", [PLANAR, SPATIAL], ids=["planar", "spatial"])
def test_strict_means_the_same_in_both_backends(plan, tmp_path):
    path = tmp_path / "plan.yaml"
    path.write_text(json.dumps(with_(plan, joint_limits={"joint1": {"position_deg": [-30, 30]}})))  # JSON is YAML
    r = subprocess.run([CLI, str(path), "--no-csv", "--strict"], capture_output=True, text=True)
    assert r.returncode == 5 and "constraint violated: phase 'swing': joint 'joint1' position limit" in r.stdout
    assert "a constraint was violated or a goal missed" in r.stderr
    r = subprocess.run([CLI, str(path), "--no-csv"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("plan", [PLANAR, SPATIAL], ids=["planar", "spatial"])
def test_joint_goals_take_tolerance_deg_in_both_backends(plan, tmp_path):
    met = rnsim.run(plan).report[0]
    assert met["goal_met"]  # within the default 0.1 deg
    tight = json.loads(json.dumps(plan))
    tight["phases"][0]["goal"]["tolerance_deg"] = 1e-9
    ph = rnsim.run(tight).report[0]
    err = ph["final_error"] if "final_error" in ph else ph["final_joint_error"]
    assert not ph["goal_met"] and err > 1e-9 * 3.141592653589793 / 180
    path = tmp_path / "plan.yaml"
    path.write_text(json.dumps(tight))
    r = subprocess.run([CLI, str(path), "--no-csv", "--strict"], capture_output=True, text=True)
    assert r.returncode == 5 and "a constraint was violated or a goal missed" in r.stderr, (r.returncode, r.stderr)
