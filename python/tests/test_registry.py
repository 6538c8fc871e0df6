"""One controller registry for both backends (issue 28): the registry lists which backends
have each controller and key, rnsim.spatial.make_controller builds laws through it exactly
as a spatial plan does (cross-checked against the direct law constructors, which take
their defaults from it), the deprecated key spelling still works with a note, and the
controllers that were planar-only (hold) or spatial-only in their keys now work in both."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import rnsim
import rnsim.spatial as sp

ROOT = pathlib.Path(os.environ.get("RNSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SAT7 = str(ROOT / "models/sat7.urdf")
PAPER = str(ROOT / "models/paper_3r.urdf")


def _state(model, seed):
    rng = np.random.default_rng(seed)
    quat = rng.uniform(-1, 1, 4)
    return np.r_[quat / np.linalg.norm(quat), rng.uniform(-1.5, 1.5, model.nj)]


def test_registry_lists_backends_and_keys():
    by_name = {c["name"]: c for c in rnsim.controllers()}
    for name in ["far_transpose", "rns_pinv", "split_ptp", "joint_pd_quintic", "rw_attitude", "rns_joint_ptp",
                 "hold", "torque"]:
        assert by_name[name]["backends"] == ["planar", "spatial"], name
    assert by_name["joint_pd"]["backends"] == ["spatial"] and by_name["joint_pd"]["needs_dynamic"]
    keys = {k["key"]: k for k in by_name["far_transpose"]["keys"]}
    assert keys["kw"]["backends"] == ["spatial"] and keys["kv"]["backends"] == ["planar", "spatial"]
    split = {k["key"]: k for k in by_name["split_ptp"]["keys"]}
    assert split["attitude_joints"]["deprecated_alias"] == "attitude_joint"


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_make_controller_equals_the_direct_laws(seed):
    """The registry's spatial factories (as a plan reads them) and the Python constructors
    give the same rates for the same parameters, in both frames, with and without an
    orientation (a PoseLaw)."""
    m = sp.load_urdf(SAT7)
    d = sp.Data(m)
    s = _state(m, seed)
    t = sp.floating_base_terms(m, d, s)
    tA = sp.floating_base_terms(m, d, s, frame="A")
    goal_i = t.x + [0.1, -0.05, 0.08]
    goal_a = tA.x + [0.1, 0.05, -0.05]
    R = sp.rpy_to_matrix([0.1, -0.2, 0.3])
    rpy = list(np.degrees([0.1, -0.2, 0.3]))
    pairs = [
        (sp.make_controller(m, "far_transpose", goal={"ee": list(goal_a), "frame": "A"}, kv=[4, 5, 6], ramp_time=0.5),
         sp.far_transpose_law(goal_a, frame="A", K_v=[4, 5, 6], ramp_time=0.5)),
        (sp.make_controller(m, "far_transpose", goal={"ee": list(goal_i), "orientation_rpy_deg": rpy}, kv=8),
         sp.far_transpose_law(goal_i, K_v=[8, 8, 8], orientation=R)),
        (sp.make_controller(m, "rns_pinv", duration=3, goal={"ee": list(goal_i)}, damping=0.02, posture_gain=1.5),
         sp.rns_pinv_law(goal_i, path_time=3, damping=0.02, posture_gain=1.5)),
        (sp.make_controller(m, "split_ptp", goal={"ee": list(goal_a), "frame": "A"}, attitude_joints=[1, 2, 4], kp=7),
         sp.split_ptp_law(goal_a, frame="A", attitude_joints=(1, 2, 4), K_p=7)),
        (sp.make_controller(m, "rns_joint_ptp", goal={"joints_deg": [10, 20, 30]}, joints=[1, 3, 5], gain=2),
         sp.rns_joint_ptp_law(np.radians([10, np.nan, 20, np.nan, 30, np.nan, np.nan]), gain=2)),
    ]
    for via_registry, direct in pairs:
        assert type(via_registry) is type(direct) and via_registry.kind == direct.kind
        for time in (0.0, 0.7, 2.5):
            np.testing.assert_allclose(via_registry.rates(m, d, s, time), direct.rates(m, d, s, time),
                                       rtol=1e-13, atol=1e-15, err_msg=direct.kind)


def test_auto_attitude_joints_from_python():
    m = sp.load_urdf(SAT7)
    d = sp.Data(m)
    s = _state(m, 5)
    theta = s[4:]
    t = sp.floating_base_terms(m, d, s)
    best, _ = sp.best_attitude_joints(t.Hwm)
    tA = sp.floating_base_terms(m, d, s, frame="A")
    goal = {"ee": list(tA.x + [0.05, 0.05, 0.0]), "frame": "A"}
    law = sp.make_controller(m, "split_ptp", goal=goal, attitude_joints="auto", theta=theta)
    direct = sp.split_ptp_law(goal["ee"], frame="A", attitude_joints=best)
    np.testing.assert_allclose(law.rates(m, d, s, 1.0), direct.rates(m, d, s, 1.0), rtol=1e-13, atol=1e-15)
    with pytest.raises(rnsim.PlanError, match="auto needs the phase's start posture"):
        sp.make_controller(m, "split_ptp", goal=goal, attitude_joints="auto")
    with pytest.raises(ValueError, match="torque-driven: it has no joint-rate law"):
        sp.make_controller(m, "torque", torques=[0] * 7)


def test_hold_on_a_spatial_robot():
    """`hold` (planar-only before): zero joint rates; in a plan the joints stay where they
    start and, the system at rest, so does the base."""
    m = sp.load_urdf(SAT7)
    d = sp.Data(m)
    s = _state(m, 4)
    np.testing.assert_array_equal(sp.make_controller(m, "hold").rates(m, d, s, 0.3), np.zeros(7))
    theta0 = [10, -20, 30, -40, 50, -60, 70]
    for mode in ("dynamic", "kinematic"):
        res = sp.run({"model": {"urdf": SAT7}, "initial": {"joints_deg": theta0},
                      "simulation": {"mode": mode, "output_dt": 0.5},
                      "phases": [{"name": "still", "duration": 2, "controller": "hold"}]})
        names = m.joint_names
        for k, j in enumerate(names):
            np.testing.assert_allclose(res[f"{j}_deg"], theta0[k], atol=1e-9, err_msg=mode)
        np.testing.assert_allclose(res["base_roll_deg"], 0, atol=1e-9)


def test_deprecated_attitude_joint_still_works(paper):
    """The planar spelling attitude_joint reads as attitude_joints (same law) with a note;
    giving both is an error."""
    goal = {"ee": [-0.4, 0.5], "frame": "A"}
    old = rnsim.make_controller(paper, "split_ptp", goal=goal, attitude_joint=2)
    new = rnsim.make_controller(paper, "split_ptp", goal=goal, attitude_joints=2)
    listed = rnsim.make_controller(paper, "split_ptp", goal=goal, attitude_joints=[2])
    d = rnsim.Data(paper)
    r = np.radians([5, 20, 40, 30])
    for law in (old, listed):
        np.testing.assert_array_equal(law.rates(paper, d, r, 0.5), new.rates(paper, d, r, 0.5))
    with pytest.raises(rnsim.PlanError, match="give 'attitude_joints' only"):
        rnsim.make_controller(paper, "split_ptp", goal=goal, attitude_joint=2, attitude_joints=2)
    plan = rnsim.plan_from_dict({"model": {"urdf": PAPER}, "initial": {"joints_deg": [0, 30, 30]},
                                 "phases": [{"duration": 1, "controller": "split_ptp", "attitude_joint": 1,
                                             "goal": goal}]})
    assert any("deprecated spelling of 'attitude_joints'" in w for w in plan.warnings)


def test_planar_auto_attitude_joint(paper):
    """attitude_joints: auto (spatial-only before) picks the joint whose m~wm entry is
    largest relative to the row at the start posture, and says so."""
    theta = np.radians([0, 30, 30])
    d = rnsim.Data(paper)
    t = rnsim.floating_base_terms(paper, d, np.r_[0, theta])
    best = int(np.argmax(np.abs(t.Hwm[0]))) + 1
    plan = rnsim.plan_from_dict({"model": {"urdf": PAPER}, "initial": {"joints_deg": [0, 30, 30]},
                                 "phases": [{"name": "p", "duration": 1, "controller": "split_ptp",
                                             "attitude_joints": "auto", "goal": {"ee": [-0.4, 0.5], "frame": "A"}}]})
    assert any(f"attitude_joints auto: [{paper.joint_names[best - 1]}]" in n for n in plan.notes)


def test_one_vocabulary_in_both_backends(paper):
    """The same names for the same things: Plan.warnings and Plan.notes, the report's
    goal_met (spatial reports keep goal_reached, its old spelling), Model.create_data()."""
    sat7 = sp.load_urdf(SAT7)
    assert isinstance(sat7.create_data(), sp.Data) and isinstance(paper.create_data(), rnsim.Data)
    spatial = sp.plan_from_dict({"model": {"urdf": SAT7}, "initial": {"joints_deg": [0, 30, 0, -60, 0, 40, 0]},
                                 "phases": [{"name": "p", "duration": 1, "controller": "split_ptp",
                                             "attitude_joint": "auto", "goal": {"ee": [0.4, 0.2, 1.5], "frame": "A"}}]})
    assert any("deprecated spelling of 'attitude_joints'" in w for w in spatial.warnings)
    assert any("attitude_joints auto:" in n for n in spatial.notes)
    planar = rnsim.plan_from_dict({"model": {"urdf": PAPER}, "initial": {"joints_deg": [0, 30, 30]},
                                   "phases": [{"duration": 1, "controller": "hold"}]})
    assert planar.warnings == [] and planar.notes == []
    rep = sp.run(spatial).report[0]
    assert rep["goal_met"] == rep["goal_reached"]
    assert "goal_met" in rnsim.run(planar).report[0]


def test_one_mode_override_in_both_backends(paper):
    """rnsim.run(mode=...) overrides the simulation mode of spatial plans too (it was
    refused), with the same check as `rnsim run --mode` (overrideSimMode): a torque-driven
    phase needs the dynamic mode. The kinematic mode holds the base exactly."""
    plan = {"model": {"urdf": SAT7}, "initial": {"joints_deg": [0, 30, 0, -60, 0, 40, 0]},
            "simulation": {"mode": "dynamic", "output_dt": 0.5},
            "phases": [{"name": "line", "duration": 2, "controller": "rns_pinv",
                        "goal": {"ee": [0.58, 0.11, 2.68]}}]}
    kin, dyn = rnsim.run(plan, mode="kinematic"), rnsim.run(plan)
    taus = [c for c in kin.columns if c.startswith("tau_joint")]
    assert len(taus) == 7
    # the kinematic mode reports zero joint torques; the dynamic one the servo's
    assert all(np.all(kin[c] == 0) for c in taus) and any(np.any(dyn[c] != 0) for c in taus)
    assert kin.report[0]["max_attitude_change_deg"] < 1e-9
    np.testing.assert_allclose(kin["ee_error_m"][-1], dyn["ee_error_m"][-1], atol=1e-4)
    torque = dict(plan, phases=[{"name": "push", "duration": 1, "controller": "torque", "torques": [0] * 7}])
    with pytest.raises(rnsim.PlanError, match="phase 'push': controller 'torque' is torque-driven: it needs mode='dynamic'"):
        sp.run(torque, mode="kinematic")
    with pytest.raises(ValueError, match="mode must be 'kinematic' or 'dynamic'"):
        sp.run(plan, mode="fast")


def test_column_sets(paper):
    """Each backend's trajectory columns, declared once (issue 28 item 4): the names in
    order, their count (planar 19 + 5 n; spatial 34 + 3 n + 3 frames + 2 wheels, which the
    output-size check uses), and the columns that are blank (NaN) outside a goal."""
    planar = rnsim.run({"model": {"urdf": PAPER}, "initial": {"joints_deg": [0, 30, 30]},
                        "simulation": {"output_dt": 0.5},
                        "phases": [{"name": "still", "duration": 1, "controller": "hold"}]})
    j = paper.joint_names
    assert planar.columns == (["t_s", "phase", "base_x_m", "base_y_m", "base_phi_deg", "base_w_deg_s"] +
                              [f"{n}_deg" for n in j] + [f"{n}_rate_deg_s" for n in j] +
                              ["ee_x_m", "ee_y_m", "ee_A_x_m", "ee_A_y_m", "ee_error_m"] + [f"tau_{n}_Nm" for n in j] +
                              ["tau_rw_Nm", "rw_saturated", "h_w_Nms", "L_total_Nms", "L_drift_Nms", "sigma_min_m",
                               "target_x_m", "target_y_m"] + [f"{n}_{a}_m" for n in j for a in "xy"])
    assert len(planar.columns) == 19 + 5 * paper.nj
    assert all(np.isnan(planar[c]).all() for c in ("ee_error_m", "target_x_m", "target_y_m"))
    res = sp.run(str(ROOT / "models/plans/capture3d.yaml"))
    m = sp.load_plan(str(ROOT / "models/plans/capture3d.yaml")).model
    assert len(res.columns) == 34 + 3 * m.nj + 3 * len(m.frame_names) + 2 * m.nw
    wheels = [w.name for w in m.wheels]
    i = res.columns.index("com_x_m")
    assert res.columns[i - 2 * len(wheels):i] == [f"h_{w}_Nms" for w in wheels] + [f"tau_{w}_Nm" for w in wheels]
    assert res.columns[-6:] == ["ee_error_m", "sigma_min_m", "ee_orientation_error_deg", "target_x_m", "target_y_m",
                                "target_z_m"]
    unfold = res["phase"] == res.report[0]["name"]  # a joint-goal phase: no end-effector target
    assert np.isnan(res["target_x_m"][unfold]).all() and not np.isnan(res["target_x_m"]).all()
