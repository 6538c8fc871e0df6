"""rnsim.spatial from Python: the algorithms' shapes and identities, errors, and runs that
equal the CLI's output byte for byte."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

import rnsim
import rnsim.spatial as sp

ROOT = pathlib.Path(os.environ.get("RNSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("RNSIM_CLI", "rnsim")
SAT7 = str(ROOT / "models/sat7.urdf")
PLAN = ROOT / "models/plans/sat7_slew.yaml"


def state(model, seed=0):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-1, 1, model.nq)
    q[3:7] /= np.linalg.norm(q[3:7])
    return q, rng.uniform(-1, 1, model.nv)


def test_model_and_shapes():
    m = sp.load_urdf(SAT7)
    assert (m.nq, m.nv, m.nr, m.nj, m.nb) == (14, 13, 10, 7, 8)
    assert m.end_effector == "tool" and m.frame_names == ["tool"]
    assert m.total_mass == pytest.approx(1340.0)
    d = sp.Data(m)
    q, v = state(m)
    H = sp.mass_matrix(m, d, q)
    assert H.shape == (13, 13) and np.allclose(H, H.T, atol=1e-12)
    assert sp.frame_jacobian(m, d, q, "tool").shape == (6, 13)
    assert sp.generalized_jacobian(m, d, q, 0).shape == (6, 7)
    assert sp.forward_kinematics(m, d, q).shape == (3, 8)


def test_rnea_crba_aba_and_energy_agree():
    m = sp.spatial_chain(6)
    d = sp.Data(m)
    q, v = state(m, 3)
    a = np.linspace(-1, 1, m.nv)
    H = sp.mass_matrix(m, d, q)
    tau = sp.inverse_dynamics(m, d, q, v, a)
    assert np.allclose(H @ a + sp.nonlinear_effects(m, d, q, v), tau, rtol=1e-12, atol=1e-10)
    assert np.allclose(sp.forward_dynamics_aba(m, d, q, v, tau), a, rtol=1e-10, atol=1e-10)
    assert sp.kinetic_energy(m, d, q, v) == pytest.approx(0.5 * v @ H @ v, rel=1e-12)


def test_wheels_and_momentum():
    w = [sp.Wheel("rw1", [0, 0, 2.0], 0.1, max_torque=0.2)]
    m = sp.with_wheels(sp.load_urdf(SAT7), w)
    assert m.nw == 1 and np.allclose(m.wheels[0].axis, [0, 0, 1])
    d = sp.Data(m)
    q, v = state(m)
    h0 = sp.centroidal_momentum(m, d, q, v)
    h1 = sp.centroidal_momentum(m, d, q, v, h=[3.0])
    R = sp.quaternion_to_matrix(q[3:7])
    assert np.allclose(h1[3:] - h0[3:], 3.0 * R[:, 2])
    with pytest.raises(rnsim.ModelError, match="axial inertia must be > 0"):
        sp.with_wheels(m, [sp.Wheel("bad", [1, 0, 0], 0.0)])


def test_shape_errors_and_urdf_errors():
    m = sp.load_urdf(SAT7)
    d = sp.Data(m)
    with pytest.raises(ValueError, match=r"mass_matrix: q must have shape \(14,\), got \(13,\)"):
        sp.mass_matrix(m, d, np.zeros(13))
    with pytest.raises(rnsim.ModelError, match="no frame named 'gripper'"):
        sp.frame_jacobian(m, d, state(m)[0], "gripper")
    with pytest.raises(rnsim.ModelError, match="cannot open URDF"):
        sp.load_urdf("/nonexistent.urdf")


def test_rotations_round_trip():
    rpy = np.array([0.3, -0.4, 2.0])
    R = sp.rpy_to_matrix(rpy)
    assert np.allclose(sp.matrix_to_rpy(R), rpy)
    assert np.allclose(sp.quaternion_to_matrix(sp.matrix_to_quaternion(R)), R)
    assert np.allclose(sp.rotation_vector_to_matrix(sp.matrix_to_rotation_vector(R)), R)
    q = sp.integrate_quaternion([0, 0, 0, 1], [0, 0, np.pi / 2], 1.0)
    assert np.allclose(q, [0, 0, np.sqrt(0.5), np.sqrt(0.5)])


def test_reduced_model_zero_momentum():
    m = sp.load_urdf(SAT7)
    d = sp.Data(m)
    s = np.r_[0, 0, 0, 1, np.linspace(-0.5, 0.5, m.nj)]
    rd = np.linspace(0.1, -0.1, m.nr)
    Ht, ct = sp.reduced_dynamics(m, d, s, rd, [1.0, 2.0, 3.0])
    assert Ht.shape == (10, 10) and ct.shape == (10,)
    P = sp.centroidal_momentum(m, d, d.q, d.v)[:3]
    assert np.abs(P).max() < 1e-12
    assert np.allclose(sp.com(m, d, d.q), [1, 2, 3])
    Hw, Hwm = sp.reduced_angular_terms(m, d, s, [1.0, 2.0, 3.0])
    assert np.allclose(Hw, Ht[:3, :3], rtol=1e-12) and np.allclose(Hwm, Ht[:3, 3:], rtol=1e-12, atol=1e-12)
    tau = np.linspace(-1, 1, m.nr)
    assert np.allclose(sp.reduced_forward_dynamics(m, d, s, rd, [1, 2, 3], tau),
                       sp.reduced_forward_dynamics_aba(m, d, s, rd, [1, 2, 3], tau), rtol=1e-10, atol=1e-12)


def test_run_equals_the_cli(tmp_path):
    res = rnsim.run(PLAN)
    assert isinstance(rnsim.load_plan(PLAN), sp.Plan)
    assert len(res) == 503 and res.constraints_ok
    assert res["P_drift_Ns"].max() < 1e-9
    py_csv = tmp_path / "py.csv"
    res.write_csv(py_csv)
    cli_csv = tmp_path / "cli.csv"
    subprocess.run([CLI, str(PLAN), "-o", str(cli_csv), "-q"], check=True)
    assert py_csv.read_bytes() == cli_csv.read_bytes()
    with pytest.raises(rnsim.PlanError, match="'joint_pd' is torque-driven: it needs mode='dynamic'"):
        rnsim.run(PLAN, mode="kinematic")


def test_plan_from_dict_errors_name_the_key():
    plan = {"model": {"urdf": SAT7}, "initial": {"joints_deg": [0] * 7},
            "phases": [{"name": "p", "duration": 1, "controller": "torque", "torques": [0] * 6}]}
    with pytest.raises(rnsim.PlanError, match=r"phases\[0\]\.torques: expected 7 numbers, got 6"):
        sp.plan_from_dict(plan)
    plan["phases"][0]["torques"] = [0] * 7
    res = sp.run(plan)
    assert res.report[0]["max_attitude_change_deg"] == 0
