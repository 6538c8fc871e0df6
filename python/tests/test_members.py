"""The members of the classes hold what the algorithms and parsers computed."""
import numpy as np
import pytest

import rnsim
from conftest import CASES, MODELS


def test_data_holds_the_results(paper, rng):
    d = paper.create_data()
    q, v = rng.uniform(-1, 1, 6), rng.uniform(-0.3, 0.3, 6)
    tau = rng.uniform(-1, 1, 3)
    assert np.array_equal(rnsim.forward_kinematics(paper, d, q), d.origin)
    assert d.angle[0] == q[2] and np.array_equal(d.ee, rnsim.frame_position(paper, d, q, 0))
    assert np.array_equal(rnsim.nonlinear_effects(paper, d, q, v), d.c)
    assert np.array_equal(rnsim.forward_dynamics(paper, d, q, v, tau), d.qdd)
    Ht, ct = rnsim.reduced_dynamics(paper, d, q[2:], v[2:])
    assert np.array_equal(Ht, d.Ht) and np.array_equal(ct, d.ct)
    assert np.array_equal(rnsim.reduced_forward_dynamics(paper, d, q[2:], v[2:], tau), d.rdd)


def test_model_limits_and_frames(paper):
    lim = paper.joint_limits
    assert set(lim) == set(paper.joint_names)
    assert all(set(v) == {"lower", "upper", "velocity", "effort"} for v in lim.values())
    assert paper.frame_index("end_effector") == paper.frame_names.index("end_effector")
    m = rnsim.load_plan(str(CASES / "joint_limits.yaml")).model
    assert any(np.isfinite(v["lower"]) for v in m.joint_limits.values())


def test_terms_and_task_jacobians(paper):
    d = paper.create_data()
    r = np.array([0.2, 0.3, 1.0, -0.6])
    tA = rnsim.floating_base_terms(paper, d, r, frame="A")
    assert tA.frame == "A" and np.array_equal(tA.theta, r[1:]) and tA.x.shape == (2,)
    far = rnsim.make_controller(paper, "far_transpose", goal={"ee": [-0.4, 0.5], "frame": "A"})
    assert np.allclose(far.task_jacobian(tA), rnsim.far_jacobian(tA.J, rnsim.rns_projector(tA.Hwm[0])))
    split = rnsim.make_controller(paper, "split_ptp", goal={"ee": [-0.4, 0.5], "frame": "A"}, attitude_joints=1)
    G, _ = rnsim.split_joint_map(tA.Hw[0, 0], tA.Hwm[0], 1)
    assert np.allclose(split.task_jacobian(tA), rnsim.split_jacobian(tA.J, G))
    ti = rnsim.floating_base_terms(paper, d, r)
    assert ti.frame == "inertial" and not np.allclose(ti.x, tA.x)


def test_plan_and_phases():
    path = str(MODELS / "plans" / "capture.yaml")
    plan = rnsim.load_plan(path)
    assert plan.path == path and plan.name == "capture" and plan.model.name == "paper_3r"
    assert np.allclose(plan.theta0, np.radians([0, 30, 30]))
    assert [p.name for p in plan.phases] == ["I", "II", "III", "IV"]
    assert [p.duration for p in plan.phases] == [5, 15, 10, 15]
    assert [p.controller for p in plan.phases] == ["joint_pd_quintic", "rw_attitude", "split_ptp", "split_ptp"]
    assert plan.phases[2].law.kind == "split_ptp"
    assert any("outside the accessible area" in w for w in plan.warnings)
    assert plan.default_csv_path().endswith("capture.csv")
    res = rnsim.run(plan)
    assert res.phase_index[0] == 0 and res.phase_index[-1] == 3


def test_sweep_plan(tmp_path):
    sp = rnsim.load_sweep(str(CASES / "small_sweep.yaml"))
    assert sp.path.endswith("small_sweep.yaml") and sp.name == "small" and sp.model.nj == 3
    assert sp.case_count == 40 and sp.law_names == ["split_ptp", "far_transpose"]
    assert len(sp.fingerprint) == 16 and set(rnsim.sweep(sp, jobs=2)["sweep"]) == {sp.fingerprint}
    d = rnsim.sweep_from_dict({"model": {"urdf": str(MODELS / "paper_3r.urdf")}, "laws": [{"controller": "split_ptp"}],
                               "starts": {"random": {"count": 3}}, "targets": {"random": {"count": 5}}})
    assert d.case_count == 15
    with pytest.raises(TypeError):
        rnsim.sweep_from_dict("x.yaml")
