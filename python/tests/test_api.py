"""The API surface: every public name documented and in the type stubs."""
import ast
import pathlib
import re

import rnsim
from rnsim import _rnsim
from conftest import SOURCE


def test_every_public_name_has_a_docstring():
    missing = [n for n in rnsim.__all__ if not (getattr(rnsim, n).__doc__ or "").strip()]
    assert not missing, missing
    for cls in (rnsim.Model, rnsim.Data, rnsim.Law, rnsim.Result, rnsim.SweepResult, rnsim.Plan, rnsim.Phase,
                rnsim.FloatingBaseTerms, rnsim.SweepPlan, rnsim.ModelBuilder):
        for name, member in vars(cls).items():
            if not name.startswith("_") and callable(getattr(member, "fget", member)):
                assert (getattr(member, "__doc__", "") or "").strip(), f"{cls.__name__}.{name}"


def test_stubs_declare_the_extension():
    stub = ast.parse((pathlib.Path(rnsim.__file__).parent / "_rnsim.pyi").read_text())
    declared = {n.name for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    declared |= {n.target.id for n in stub.body if isinstance(n, ast.AnnAssign)}
    public = {n for n in dir(_rnsim) if not n.startswith("_")}
    assert public - declared == set()


def test_spatial_stubs_and_docstrings():
    import rnsim.spatial as sp
    stub = ast.parse((pathlib.Path(rnsim.__file__).parent / "spatial.pyi").read_text())
    declared = {n.name for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert set(sp.__all__) - declared == set()
    assert {n for n in dir(_rnsim.spatial) if not n.startswith("_")} - declared == set()
    missing = [n for n in sp.__all__ if not (getattr(sp, n).__doc__ or "").strip()]
    assert not missing, missing


def test_version_is_the_projects():
    cmake = (SOURCE / "CMakeLists.txt").read_text()
    assert rnsim.__version__ == re.search(r"project\(rnsim VERSION ([0-9.]+)", cmake).group(1)
