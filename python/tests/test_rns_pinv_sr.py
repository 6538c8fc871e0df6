"""The controller rns_pinv_sr (src/controllers/rns_pinv_sr.cpp): eq. (4) with
singularity-robust damping, in both backends through the one registry. Checked against
an independent evaluation of its definition (J_FAR = J P_RNS from the floating-base terms
and NumPy's projector, w = sqrt(det(J_FAR J_FAR^T)), lambda = lambda_max (1 - w/w_0)^2) through
rns_pinv with that constant damping; rns_pinv exactly where w >= w_0; reactionless rates;
bounded rates at a singular posture where undamped eq. (4) is refused; and plans in both
backends that reach their goal without turning the base."""
import os
import pathlib

import numpy as np
import pytest

import rnsim
import rnsim.spatial as sp

ROOT = pathlib.Path(os.environ.get("RNSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SAT7 = str(ROOT / "models/sat7.urdf")
PAPER = str(ROOT / "models/paper_3r.urdf")


def _planar():
    m = rnsim.load_urdf(PAPER)
    return m, rnsim.Data(m), rnsim.floating_base_terms, rnsim.make_controller


def _spatial():
    m = sp.load_urdf(SAT7)
    return m, sp.Data(m), sp.floating_base_terms, sp.make_controller


def _state(backend, model, rng):
    theta = rng.uniform(-1.2, 1.2, model.nj)
    if backend == "planar":
        return np.r_[rng.uniform(-0.5, 0.5), theta]
    quat = rng.uniform(-1, 1, 4)
    return np.r_[quat / np.linalg.norm(quat), theta]


def _manipulability(terms):
    Hwm = np.atleast_2d(terms.Hwm)
    P = np.eye(Hwm.shape[1]) - np.linalg.pinv(Hwm) @ Hwm  # the RNS projector, eq. (3), in NumPy
    J_far = np.asarray(terms.J) @ P
    return np.sqrt(max(np.linalg.det(J_far @ J_far.T), 0.0))


def test_registered_for_both_backends():
    c = {c["name"]: c for c in rnsim.controllers()}["rns_pinv_sr"]
    assert c["backends"] == ["planar", "spatial"] and c["goal"] == "ee"
    assert {k["key"] for k in c["keys"]} == {"gain", "path_time", "damping_max", "manipulability_min"}


@pytest.mark.parametrize("backend", ["planar", "spatial"])
def test_matches_its_definition(backend):
    m, d, terms_at, make = _planar() if backend == "planar" else _spatial()
    rng = np.random.default_rng(11)
    lam_max = 0.08
    for _ in range(5):
        s0, s = _state(backend, m, rng), _state(backend, m, rng)
        t0 = terms_at(m, d, s0)
        goal = {"ee": list(np.asarray(t0.x) + 0.1)}
        w = _manipulability(terms_at(m, d, s))
        for w0, lam in ((0.5 * w, 0.0), (3.0 * w, lam_max * (1 - 1 / 3.0) ** 2)):
            sr = make(m, "rns_pinv_sr", duration=2, goal=goal, damping_max=lam_max, manipulability_min=w0)
            ref = make(m, "rns_pinv", duration=2, goal=goal, damping=lam) if lam > 0 else \
                make(m, "rns_pinv", duration=2, goal=goal)
            st = sr.begin(t0)
            for time in (0.3, 1.1):
                got = sr.rates(m, d, s, time, st)
                np.testing.assert_allclose(got, ref.rates(m, d, s, time, ref.begin(t0)), rtol=1e-11, atol=1e-14)
                # reactionless: H~_wm theta_dot = 0
                Hwm = np.atleast_2d(terms_at(m, d, s).Hwm)
                assert np.linalg.norm(Hwm @ got) <= 1e-10 * np.linalg.norm(Hwm) * max(np.linalg.norm(got), 1e-12)


def test_bounded_at_a_singular_posture():
    """The stretched planar arm: J_FAR has rank 1 (w = 0). Undamped eq. (4) is refused;
    rns_pinv_sr takes lambda = lambda_max there and its rates are finite and reactionless."""
    m, d, terms_at, make = _planar()
    s0 = np.r_[0.0, np.radians([10, 40, 40])]
    singular = np.r_[0.0, np.radians([30, 0, 0])]
    t0 = terms_at(m, d, s0)
    assert _manipulability(terms_at(m, d, singular)) < 1e-12
    goal = {"ee": list(np.asarray(t0.x) + [0.2, -0.3])}
    plain = make(m, "rns_pinv", duration=2, goal=goal)
    with pytest.raises(rnsim.SimulationError, match="singular"):
        plain.rates(m, d, singular, 1.0, plain.begin(t0))
    sr = make(m, "rns_pinv_sr", duration=2, goal=goal, damping_max=0.05)
    got = sr.rates(m, d, singular, 1.0, sr.begin(t0))
    damped = make(m, "rns_pinv", duration=2, goal=goal, damping=0.05)
    np.testing.assert_allclose(got, damped.rates(m, d, singular, 1.0, damped.begin(t0)), rtol=1e-12, atol=1e-15)
    assert np.all(np.isfinite(got)) and np.linalg.norm(got) > 0
    Hwm = np.atleast_2d(terms_at(m, d, singular).Hwm)
    assert abs((Hwm @ got).item()) <= 1e-12 * np.linalg.norm(Hwm) * np.linalg.norm(got)


@pytest.mark.parametrize("mode", ["kinematic", "dynamic"])
def test_plans_reach_the_goal_reactionlessly(mode):
    planar = rnsim.run({"model": {"urdf": PAPER}, "initial": {"joints_deg": [10, 60, 60]},
                        "simulation": {"mode": mode, "output_dt": 0.05},
                        "integrator": {"rtol": 1e-10, "atol": 1e-12},
                        "phases": [{"name": "line", "duration": 3, "controller": "rns_pinv_sr",
                                    "path_time": 2, "manipulability_min": 0.5,
                                    "goal": {"ee": [-0.43, -1.25], "tolerance": 1e-3}}]})
    rep = planar.report[0]
    assert rep["goal_met"], rep
    assert np.max(np.abs(planar["base_phi_deg"])) < 1e-6
    spatial = sp.run({"model": {"urdf": SAT7}, "initial": {"joints_deg": [0, 30, 0, -60, 0, 40, 0]},
                      "simulation": {"mode": mode, "output_dt": 0.05},
                      "integrator": {"rtol": 1e-10, "atol": 1e-12},
                      "phases": [{"name": "line", "duration": 3, "controller": "rns_pinv_sr", "path_time": 2,
                                  "goal": {"ee": [0.58, 0.11, 2.68], "tolerance": 1e-3}}]})
    assert spatial.report[0]["goal_reached"], spatial.report[0]
    for axis in ("roll", "pitch", "yaw"):
        assert np.max(np.abs(spatial[f"base_{axis}_deg"])) < 1e-6
