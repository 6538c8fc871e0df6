"""rnsim.spatial's reactionless laws from Python: the terms, the projector and eq. (7)
with three attitude joints, and laws whose rates leave the base's angular momentum
untouched (H~_wm theta_dot = 0) on the 7-DOF satellite."""
import os
import pathlib

import numpy as np
import pytest

import rnsim
import rnsim.spatial as sp

ROOT = pathlib.Path(os.environ.get("RNSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SAT7 = str(ROOT / "models/sat7.urdf")


def posture(model, seed=1):
    rng = np.random.default_rng(seed)
    quat = rng.uniform(-1, 1, 4)
    return np.r_[quat / np.linalg.norm(quat), rng.uniform(-1.5, 1.5, model.nj)]


def test_terms_projector_and_split_map():
    m = sp.load_urdf(SAT7)
    d = sp.Data(m)
    s = posture(m)
    t = sp.floating_base_terms(m, d, s)
    assert t.Hw.shape == (3, 3) and t.Hwm.shape == (3, 7) and t.J.shape == (3, 7) and t.frame == "inertial"
    Hw, Hwm = sp.reduced_angular_terms(m, d, s, np.zeros(3))
    np.testing.assert_allclose(t.Hwm, Hwm, rtol=0, atol=1e-12 * np.abs(Hwm).max())
    P, rank = sp.rns_projector(t.Hwm)
    assert rank == 3 and np.trace(P) == pytest.approx(4)
    np.testing.assert_allclose(P @ P, P, atol=1e-12)
    np.testing.assert_allclose(t.Hwm @ P, 0, atol=1e-12 * np.abs(t.Hwm).max())
    joints, cond = sp.best_attitude_joints(t.Hwm)
    assert len(joints) == 3 and 0 < cond <= 1 and all(1 <= j <= 7 for j in joints)
    G, gw = sp.split_joint_map(t.Hw, t.Hwm, joints)
    assert G.shape == (7, 4) and gw.shape == (7, 3)
    wb, free = np.array([0.01, -0.02, 0.03]), np.array([0.1, -0.2, 0.3, 0.05])
    np.testing.assert_allclose(t.Hw @ wb + t.Hwm @ (G @ free + gw @ wb), 0, atol=1e-10)
    tA = sp.floating_base_terms(m, d, s, frame="A")
    assert tA.frame == "A"
    with pytest.raises(ValueError, match="frame must be"):
        sp.floating_base_terms(m, d, s, frame="B")
    with pytest.raises(ValueError, match="attitude_joints"):
        sp.split_joint_map(t.Hw, t.Hwm, (0, 1, 2))


def test_every_law_is_reactionless():
    m = sp.load_urdf(SAT7)
    d = sp.Data(m)
    s = posture(m, 3)
    t = sp.floating_base_terms(m, d, s)
    tA = sp.floating_base_terms(m, d, s, frame="A")
    joints, _ = sp.best_attitude_joints(t.Hwm)
    laws = [
        sp.far_transpose_law(t.x + [0.2, -0.1, 0.3]),
        sp.far_transpose_law(tA.x + [0.2, -0.1, 0.3], frame="A", K_v=[1, 2, 3]),
        sp.rns_pinv_law(t.x + [0.1, 0.1, 0], damping=0.01),
        sp.rns_pinv_law(t.x + [0.1, 0.1, 0], posture=np.zeros(7), posture_gain=2.0),
        sp.split_ptp_law(tA.x + [0.1, 0.2, 0.1], frame="A", attitude_joints=joints, ramp_time=0),
        sp.rns_joint_ptp_law(np.r_[np.zeros(6), np.nan]),
    ]
    for law in laws:
        rates = law.rates(m, d, s, 0.5)
        assert rates.shape == (7,) and np.linalg.norm(rates) > 0, law.kind
        assert np.linalg.norm(t.Hwm @ rates) <= 1e-10 * np.linalg.norm(t.Hwm) * np.linalg.norm(rates), law.kind
        terms = tA if law.task_frame == "A" else t
        np.testing.assert_allclose(law.rates_from_terms(terms, law.begin(terms), 0.5), rates, rtol=1e-14, atol=0)
        assert law.task_jacobian(terms).shape == ((3, 4) if law.kind == "split_ptp" else (3, 7))
    assert repr(laws[0]) == "<rnsim.spatial.Law 'far_transpose'>"
    # an attitude joint beyond the robot's joints: the law refuses it when it runs (a ControlError in C++)
    with pytest.raises(rnsim.SimulationError, match="out of range"):
        sp.split_ptp_law(t.x, attitude_joints=(1, 2, 9)).rates(m, d, s, 0.0)


def test_secondary_task_uses_the_free_part_of_the_rns():
    """Eq. (4)'s posture task: at the phase start (the path's rates are 0) the rates are
    N z, reactionless, leaving the path alone (J_FAR N z = 0), never against z."""
    m = sp.load_urdf(SAT7)
    d = sp.Data(m)
    s = posture(m, 5)
    t = sp.floating_base_terms(m, d, s)
    goal = np.linspace(-0.5, 0.5, 7)
    law = sp.rns_pinv_law(t.x + [0.1, 0.0, 0.1], posture=goal, posture_gain=2.0)
    np.testing.assert_allclose(sp.rns_pinv_law(t.x + [0.1, 0.0, 0.1]).rates(m, d, s, 0.0), 0, atol=0)
    Nz = law.rates(m, d, s, 0.0)
    z = 2.0 * (goal - s[4:])
    J = law.task_jacobian(t)
    assert np.linalg.norm(Nz) > 1e-3 * np.linalg.norm(z)  # sat7: one RNS direction is free of the path
    assert np.linalg.norm(t.Hwm @ Nz) <= 1e-10 * np.linalg.norm(t.Hwm) * np.linalg.norm(z)
    assert np.linalg.norm(J @ Nz) <= 1e-10 * np.linalg.norm(J) * np.linalg.norm(z)
    assert z @ Nz > 0
    with pytest.raises(rnsim.SimulationError, match="posture has 3 joints"):
        sp.rns_pinv_law(t.x, posture=np.zeros(3), posture_gain=1.0).rates(m, d, s, 0.0)


def test_pose_laws():
    """Goals with an orientation: PoseLaw on PoseTerms (6 x nj J_FAR) for the 10-joint test
    arm, reactionless; eq. (4)'s slerp starts at rest; a non-rotation is refused."""
    m = sp.load_urdf(str(ROOT / "tests/cli/cases/chain10.urdf"))
    d = sp.Data(m)
    s = np.r_[0, 0, 0, 1, np.radians([0, 30, 10, -60, 20, 40, -20, 30, 10, 20])]
    q = np.r_[0, 0, 0, s]  # the base at the origin: its CoM there
    t = sp.floating_base_terms(m, d, s, com=sp.com(m, d, q), pose=True)
    assert isinstance(t, sp.PoseTerms) and t.J.shape == (6, 10) and t.x.shape == (6,)
    R0, p0 = sp.frame_placement(m, d, q, "tool")
    np.testing.assert_allclose(t.R, R0, atol=1e-14)
    np.testing.assert_allclose(t.x[:3], p0, atol=1e-12)
    np.testing.assert_allclose(sp.floating_base_terms(m, d, s, com=sp.com(m, d, q)).J, t.J[:3], atol=0)
    Rd = sp.rotation_vector_to_matrix([0.1, -0.05, 0.2]) @ R0
    s_com = sp.com(m, d, q)
    laws = [sp.far_transpose_law(p0 + [0.05, 0, 0], orientation=Rd, K_w=[2, 2, 2]),
            sp.rns_pinv_law(p0 + [0.05, 0, 0], orientation=Rd),
            sp.split_ptp_law(p0 + [0.05, 0, 0], orientation=Rd, ramp_time=0)]
    for law in laws:
        assert isinstance(law, sp.PoseLaw) and law.task_jacobian(t).shape[0] == 6, law
        rates = law.rates(m, d, s, 0.5, com=s_com)
        assert np.linalg.norm(rates) > 0 and np.linalg.norm(t.Hwm @ rates) <= 1e-10 * np.linalg.norm(t.Hwm) * np.linalg.norm(rates)
        np.testing.assert_allclose(law.rates_from_terms(t, law.begin(t), 0.5), rates, rtol=1e-14, atol=0)
    np.testing.assert_allclose(laws[1].rates(m, d, s, 0.0, com=s_com), 0, atol=1e-12)  # the path starts at rest
    assert repr(laws[0]) == "<rnsim.spatial.PoseLaw 'far_transpose'>"
    assert isinstance(sp.far_transpose_law(p0), sp.Law)
    with pytest.raises(ValueError, match="rotation matrix"):
        sp.rns_pinv_law(p0, orientation=2 * np.eye(3))


def test_reactionless_plan_runs_from_python():
    plan = sp.load_plan(str(ROOT / "models/plans/capture3d.yaml"))
    assert [ph.controller for ph in plan.phases] == ["joint_pd_quintic", "rw_attitude", "rns_pinv", "split_ptp"]
    res = rnsim.run(plan)
    # the one constraint violated: the return drives joints past sat7.urdf's <limit velocity="0.3">
    bad = [ph for ph in res.report if ph["constraint_violated"]]
    assert not res.constraints_ok and [ph["name"] for ph in bad] == ["return"], res.report
    parts = bad[0]["constraint_message"].split("; ")
    assert len(parts) == len(bad[0]["limit_violations"]) > 0 and all(x.startswith("joint '") for x in parts), parts
    assert {v["kind"] for v in bad[0]["limit_violations"]} <= {"position", "velocity"}
    for ph in res.report:
        assert ph["max_attitude_change_deg"] < 1e-6 and ph["goal_reached"], ph
    assert res.report[2]["final_ee_error_m"] < 1e-3 and res.report[3]["final_ee_error_m"] < 1e-3
    assert res.report[1]["wheel_saturation_time_s"] == 0
    assert np.abs(res["base_yaw_deg"]).max() < 1e-6
    with pytest.raises(rnsim.PlanError, match="3 coordinates"):
        sp.plan_from_dict({"model": {"urdf": SAT7}, "initial": {"joints_deg": [0, 30, 0, -60, 0, 40, 0]},
                           "phases": [{"duration": 1, "controller": "far_transpose", "goal": {"ee": [1, 1]}}]})
