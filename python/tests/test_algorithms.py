"""The algorithms from Python: shapes, ValueErrors, and physics cross-checks between
independent formulations (they must agree as the C++ tests require)."""
import numpy as np
import pytest

import rnsim


def state(model, rng):
    return rng.uniform(-1.2, 1.2, model.nq), rng.uniform(-0.5, 0.5, model.nv)


@pytest.mark.parametrize("which", ["paper", "branched"])
def test_dynamics_cross_checks(which, request, rng):
    m = request.getfixturevalue(which)
    d = m.create_data()
    q, v = state(m, rng)
    tau = rng.uniform(-2, 2, m.nj)
    H = rnsim.mass_matrix(m, d, q)
    assert np.allclose(H, H.T, atol=1e-12) and np.all(np.linalg.eigvalsh(H) > 0)
    assert np.array_equal(H, d.H)  # left in data
    c = rnsim.nonlinear_effects(m, d, q, v)
    qdd = rnsim.forward_dynamics(m, d, q, v, tau, tau_rw=0.3)
    gen = np.concatenate([[0.0, 0.0, 0.3], tau])
    assert np.allclose(H @ qdd + c, gen, atol=1e-9)
    assert np.allclose(rnsim.forward_dynamics_aba(m, d, q, v, tau, tau_rw=0.3), qdd, atol=1e-9)
    # kinetic energy summed body by body = v^T H v / 2; linear momentum = H[:2] v
    assert rnsim.kinetic_energy(m, d, q, v) == pytest.approx(0.5 * v @ H @ v, rel=1e-12)
    p, L = rnsim.centroidal_momentum(m, d, q, v)
    assert np.allclose(p, H[:2] @ v, atol=1e-10)
    # H[2] v, the momentum conjugate to phi_b, is the angular momentum about the base
    # frame's origin o; about the CoM c: L_c = L_o + (o - c) x p
    cm = rnsim.com(m, d, q)
    o = rnsim.forward_kinematics(m, d, q)[:, 0]
    r = o - cm
    assert L == pytest.approx(H[2] @ v + (r[0] * p[1] - r[1] * p[0]), abs=1e-9)


def test_frame_jacobian_finite_differences(branched, rng):
    d = branched.create_data()
    q, _ = state(branched, rng)
    for frame in branched.frame_names:
        J = rnsim.frame_jacobian(branched, d, q, frame)
        assert J.shape == (2, branched.nq)
        h = 1e-6
        for k in range(branched.nq):
            e = np.zeros(branched.nq)
            e[k] = h
            fd = (rnsim.frame_position(branched, d, q + e, frame) - rnsim.frame_position(branched, d, q - e, frame)) / (2 * h)
            assert np.allclose(J[:, k], fd, atol=1e-8)


def test_reduced_dynamics_and_generalized_jacobian(paper, rng):
    d = paper.create_data()
    r = rng.uniform(-1, 1, paper.nj + 1)
    rd = rng.uniform(-0.3, 0.3, paper.nj + 1)
    Ht, ct = rnsim.reduced_dynamics(paper, d, r, rd)
    assert Ht.shape == (4, 4) and ct.shape == (4,)
    tau = rng.uniform(-1, 1, paper.nj)
    rdd = rnsim.reduced_forward_dynamics(paper, d, r, rd, tau, tau_rw=0.2)
    assert np.allclose(Ht @ rdd + ct, np.concatenate([[0.2], tau]), atol=1e-9)
    assert np.allclose(rnsim.reduced_forward_dynamics_aba(paper, d, r, rd, tau, tau_rw=0.2), rdd, atol=1e-9)
    # generalized Jacobian: the end-effector velocity of a motion with zero total momentum
    Jg = rnsim.generalized_jacobian(paper, d, r)
    dth = rng.uniform(-0.2, 0.2, paper.nj)
    wb = -(Ht[0, 1:] @ dth) / Ht[0, 0]  # eq. (2): zero angular momentum
    rd0 = np.concatenate([[wb], dth])
    rnsim.reduced_dynamics(paper, d, r, rd0)
    q, qd = np.array(d.q), np.array(d.qd)  # the full state with zero linear momentum
    ve = rnsim.frame_jacobian(paper, d, q, paper.end_effector) @ qd
    assert np.allclose(Jg @ dth, ve, atol=1e-10)


@pytest.mark.parametrize("call", [
    lambda m, d: rnsim.mass_matrix(m, d, np.zeros(5)),
    lambda m, d: rnsim.nonlinear_effects(m, d, np.zeros(6), np.zeros(4)),
    lambda m, d: rnsim.forward_dynamics(m, d, np.zeros(6), np.zeros(6), np.zeros(2)),
    lambda m, d: rnsim.reduced_dynamics(m, d, np.zeros(3), np.zeros(4)),
    lambda m, d: rnsim.generalized_jacobian(m, d, np.zeros(6)),
    lambda m, d: rnsim.frame_jacobian(m, d, np.zeros(7), 0),
])
def test_wrong_shapes_are_value_errors(paper, call):
    with pytest.raises(ValueError, match=r"must have shape \(\d+,\), got \(\d+,\)"):
        call(paper, paper.create_data())


def test_wrong_types_are_type_errors(paper):
    with pytest.raises(TypeError):
        rnsim.mass_matrix(paper, paper.create_data(), "abc")
