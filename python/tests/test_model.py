"""Models from URDF and from code, their properties, and the errors of bad robots."""
import numpy as np
import pytest

import rnsim
from conftest import CASES, MODELS


def test_paper_robot_properties(paper):
    assert (paper.nq, paper.nv, paper.nj, paper.nb) == (6, 6, 3, 4)
    assert paper.joint_names == ["joint1", "joint2", "joint3"]
    assert paper.joint_types == ["revolute"] * 3
    assert paper.end_effector == "end_effector" and "end_effector" in paper.frame_names
    assert paper.total_mass == pytest.approx(paper.masses.sum())
    assert paper.masses[0] == pytest.approx(1000.0)  # CONVENTIONS.md: the base plate
    assert paper.joint_index("joint2") == 1
    d = paper.create_data()
    assert isinstance(d, rnsim.Data) and d.H.shape == (6, 6)
    assert "paper_3r" in repr(paper)


def test_builder_tree(branched):
    assert branched.nj == 5  # jb2 is fixed
    assert branched.joint_types == ["revolute", "prismatic", "revolute", "revolute", "revolute"]
    assert branched.frame_names == ["tip", "camera"] and branched.end_effector == "tip"
    assert branched.body_names[0] == "base"


def test_builder_and_urdf_errors(tmp_path):
    b = rnsim.ModelBuilder("r", "base", mass=10.0, izz=1.0)
    with pytest.raises(ValueError, match="type must be 'revolute', 'prismatic' or 'fixed', got 'ball'"):
        b.add_body("l1", "base", "j1", "ball", mass=1.0)
    with pytest.raises(rnsim.ModelError, match="nope"):
        b.add_body("l1", "nope", "j1", mass=1.0)
    with pytest.raises(rnsim.ModelError, match="<inertia ixx=\"abc\">: expected finite numbers"):
        rnsim.load_urdf(str(CASES / "bad_ixx.urdf"))
    with pytest.raises(rnsim.ModelError, match="cannot open URDF file"):
        rnsim.load_urdf(str(tmp_path / "missing.urdf"))
    assert issubclass(rnsim.ModelError, rnsim.Error) and issubclass(rnsim.PlanError, rnsim.Error)


def test_end_effector_options():
    m = rnsim.load_urdf(str(MODELS / "paper_3r.urdf"), end_effector_link="link2", end_effector_offset=[0.5, 0.0])
    d = m.create_data()
    q = np.zeros(m.nq)
    rnsim.forward_kinematics(m, d, q)
    assert np.allclose(d.ee, rnsim.frame_position(m, d, q, m.end_effector))


def test_frame_lookup_errors(paper):
    d = paper.create_data()
    with pytest.raises(rnsim.ModelError):
        rnsim.frame_position(paper, d, np.zeros(6), "nope")
    with pytest.raises(IndexError):
        rnsim.frame_position(paper, d, np.zeros(6), 5)
