"""Controllers from the registry and from Python, and the building blocks."""
import subprocess

import numpy as np
import pytest

import rnsim
from conftest import CLI, MODELS


def test_registry_listing_matches_the_cli():
    names = [c["name"] for c in rnsim.controllers()]
    out = subprocess.run([CLI, "controllers"], capture_output=True, text=True, check=True).stdout
    for n in names:
        assert f"`{n}`" in out or n in out
    split = next(c for c in rnsim.controllers() if c["name"] == "split_ptp")
    kp = next(k for k in split["keys"] if k["key"] == "kp")
    assert kp["unit"] == "m^-2 s^-1" and kp["default"] > 0 and split["goal"] == "ee"  # as docs/plan.md


def test_registry_laws_are_reactionless(paper, rng):
    d = paper.create_data()
    r = np.array([0.0, 0.2, 1.1, -0.7])
    for name, keys in [("split_ptp", {"goal": {"ee": [-0.4, 0.5], "frame": "A"}}),
                       ("far_transpose", {"goal": {"ee": [-0.4, 0.5], "frame": "A"}}),
                       ("rns_pinv", {"goal": {"ee": [-1.2, 1.4]}})]:
        law = rnsim.make_controller(paper, name, duration=5.0, **keys)
        assert law.kind == name
        dth = law.rates(paper, d, r, 0.7)
        terms = rnsim.floating_base_terms(paper, d, r, frame=law.task_frame)
        assert abs(terms.Hwm @ dth) < 1e-12 * np.linalg.norm(terms.Hwm) * max(1, np.linalg.norm(dth))
        state = law.begin(terms)
        assert np.allclose(law.rates_from_terms(terms, state, 0.7), dth, atol=1e-14)


def test_make_controller_errors_name_the_key(paper):
    with pytest.raises(rnsim.PlanError, match="kpp") as e:
        rnsim.make_controller(paper, "split_ptp", kpp=3, goal={"ee": [-0.4, 0.5], "frame": "A"})
    assert e.value.key == "kpp"
    with pytest.raises(rnsim.PlanError, match="unknown"):
        rnsim.make_controller(paper, "bogus")


def test_building_blocks(paper, rng):
    d = paper.create_data()
    terms = rnsim.floating_base_terms(paper, d, np.array([0.1, 0.3, 0.9, -0.4]))
    P = rnsim.rns_projector(terms.Hwm[0])
    assert np.allclose(P, P.T) and np.allclose(P @ P, P) and np.allclose(P @ terms.Hwm[0], 0, atol=1e-12)
    Jf = rnsim.far_jacobian(terms.J, P)
    assert np.allclose(Jf, terms.J @ P)
    G, gw = rnsim.split_joint_map(terms.Hw[0, 0], terms.Hwm[0], 1)
    assert G.shape == (3, 2) and np.allclose(terms.Hwm[0] @ G, 0, atol=1e-12)  # free joints: reactionless
    assert rnsim.split_jacobian(terms.J, G).shape == (2, 2)
    assert rnsim.smallest_singular_value(terms.J) == pytest.approx(np.linalg.svd(terms.J, compute_uv=False)[-1])
    assert rnsim.is_stalled(np.array([[1.0, 0.0], [0.0, 0.0]]), np.array([0.0, 1.0]), 1e-3)
    a = rnsim.accessible_area(paper)
    assert a["radius"] == pytest.approx(1.0) and a["valid"]
    with pytest.raises(ValueError, match="attitude_joint"):
        rnsim.split_joint_map(1.0, np.ones(3), 4)


def plan_dict(controller="hold", duration=2.0, mode="kinematic", **phase):
    return {"model": {"urdf": str(MODELS / "paper_3r.urdf")}, "initial": {"joints_deg": [0, 30, 30]},
            "simulation": {"mode": mode}, "integrator": {"rtol": 1e-10, "atol": 1e-12},
            "phases": [{"name": "a", "controller": controller, "duration": duration, **phase}]}


@pytest.mark.parametrize("mode", ["kinematic", "dynamic"])
def test_python_controller_is_a_phase_law(mode):
    """A reactionless Python law (RNS projection of a joint-space drift), run by the
    simulator: the base attitude must stay put, as for the C++ laws. It starts from rest
    (sin t), so in dynamic mode the servo tracks it exactly only if the finite-difference
    time derivative (the feed-forward) is right."""
    calls = []

    def law(t, theta, terms):
        calls.append(t)
        P = rnsim.rns_projector(terms.Hwm[0])
        return P @ np.array([0.2, -0.1, 0.15]) * np.sin(t)

    res = rnsim.run(rnsim.plan_from_dict(plan_dict(mode=mode)), controllers={"a": rnsim.python_controller(law)})
    assert calls and res["joint1_deg"][-1] != res["joint1_deg"][0]
    assert np.max(np.abs(res["base_phi_deg"])) < 1e-8
    assert res.report[0]["controller"] == "python"


def test_python_controller_errors_propagate_with_traceback():
    def bad(t, theta, terms):
        raise ZeroDivisionError("from the controller")

    with pytest.raises(ZeroDivisionError, match="from the controller") as e:
        rnsim.run(plan_dict(), controllers={"a": rnsim.python_controller(bad)})
    assert any(f.name == "bad" for f in e.traceback)

    with pytest.raises(ValueError, match="must have shape \\(3,\\), got \\(2,\\)"):
        rnsim.run(plan_dict(), controllers={"a": rnsim.python_controller(lambda t, th, te: np.zeros(2))})
    with pytest.raises(KeyError, match="no phase 'b'"):
        rnsim.run(plan_dict(), controllers={"b": rnsim.python_controller(lambda t, th, te: np.zeros(3))})
