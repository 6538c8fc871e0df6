"""Shared fixtures: the repository's models and cases, and the CLI built beside the module."""
import os
import pathlib

import numpy as np
import pytest

import rnsim

SOURCE = pathlib.Path(os.environ.get("RNSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
MODELS = SOURCE / "models"
CASES = SOURCE / "tests" / "cli" / "cases"
CLI = os.environ.get("RNSIM_CLI", str(SOURCE / "build" / "apps" / "rnsim" / "rnsim"))


@pytest.fixture
def paper():
    return rnsim.load_urdf(str(MODELS / "paper_3r.urdf"))


@pytest.fixture
def branched():
    """A tree with revolute, prismatic and fixed joints, built in code."""
    b = rnsim.ModelBuilder("branched", "base", mass=300.0, com=[0.05, -0.02], izz=25.0)
    b.add_body("a1", "base", "ja1", "revolute", xy=[0.0, 0.4], angle=0.3, mass=12.0, com=[0.4, 0.05], izz=0.9)
    b.add_body("a2", "a1", "ja2", "prismatic", xy=[0.8, 0.0], mass=6.0, com=[0.1, 0.0], izz=0.2, axis=[1.0, 0.2])
    b.add_body("a3", "a2", "ja3", "revolute", xy=[0.3, 0.0], angle=-0.2, mass=4.0, com=[0.25, -0.03], izz=0.1,
               axis_sign=-1.0)
    b.add_body("b1", "base", "jb1", "revolute", xy=[0.1, -0.4], angle=-1.2, mass=10.0, com=[0.35, 0.0], izz=0.6)
    b.add_body("b2", "b1", "jb2", "fixed", xy=[0.7, 0.0], angle=0.5, mass=3.0, com=[0.1, 0.1], izz=0.05)
    b.add_body("b3", "b2", "jb3", "revolute", xy=[0.2, 0.0], mass=5.0, com=[0.3, 0.0], izz=0.15)
    b.set_end_effector("a3", [0.5, 0.0], "tip")
    b.add_frame("camera", "b3", [0.2, 0.1])
    return b.build()


@pytest.fixture
def rng():
    return np.random.default_rng(7)
