"""rnsim: reactionless control of free-floating space robots.

A thin layer over the C++ library (the module ``rnsim._rnsim``): robots from URDF or built
in code, the planar free-floating algorithms on (model, data, q[, v[, tau]]) in Pinocchio's
style, the controller registry, the simulator and sweeps. Arrays are NumPy, units SI and
radians as in the C++ API (the CSV columns carry their units in their names). See
docs/python.md for a tour.

    >>> import rnsim
    >>> result = rnsim.run("models/plans/capture.yaml")
    >>> result["base_phi_deg"].max()
"""
import csv as _csv
import io as _io
import json as _json
import os as _os

import numpy as _np

from ._errors import Error, ModelError, OutputError, PlanError, SimulationError
from . import _rnsim
from ._rnsim import (  # noqa: F401  (the public API)
    Data,
    FloatingBaseTerms,
    Law,
    Model,
    ModelBuilder,
    Phase,
    Plan,
    SweepPlan,
    __version__,
    accessible_area,
    centroidal_momentum,
    com,
    controllers,
    far_jacobian,
    floating_base_terms,
    forward_dynamics,
    forward_dynamics_aba,
    forward_kinematics,
    frame_jacobian,
    frame_position,
    generalized_jacobian,
    is_stalled,
    kinetic_energy,
    load_sweep,
    load_urdf,
    mass_matrix,
    nonlinear_effects,
    planar_chain,
    python_controller,
    reduced_dynamics,
    reduced_forward_dynamics,
    reduced_forward_dynamics_aba,
    rns_projector,
    smallest_singular_value,
    split_jacobian,
    split_joint_map,
)

__all__ = [
    "Error", "PlanError", "ModelError", "SimulationError", "OutputError",
    "Model", "Data", "ModelBuilder", "load_urdf", "planar_chain",
    "forward_kinematics", "mass_matrix", "nonlinear_effects", "forward_dynamics", "forward_dynamics_aba",
    "reduced_dynamics", "reduced_forward_dynamics", "reduced_forward_dynamics_aba", "generalized_jacobian",
    "frame_position", "frame_jacobian", "centroidal_momentum", "com", "kinetic_energy",
    "controllers", "make_controller", "python_controller", "Law", "FloatingBaseTerms", "floating_base_terms",
    "rns_projector", "far_jacobian", "split_joint_map", "split_jacobian", "smallest_singular_value",
    "is_stalled", "accessible_area",
    "Plan", "Phase", "load_plan", "plan_from_dict", "run", "Result", "spatial",
    "SweepPlan", "load_sweep", "sweep_from_dict", "sweep", "SweepResult",
]


def load_plan(path):
    """Reads and validates a plan file: a Plan, or an rnsim.spatial.Plan when the plan's
    robot is spatial (model.backend, or a URDF that leaves the xy plane). PlanError /
    ModelError with the CLI's FILE:LINE:COL: KEY messages."""
    path = _os.fspath(path)
    if _rnsim.spatial._plan_backend(path) == "spatial":
        return spatial.load_plan(path)
    return _rnsim.load_plan(path)


def plan_from_dict(plan, model=None, source="<dict>"):
    """A Plan from a dict with the keys of a plan file (docs/plan.md), validated as
    load_plan validates a file. Relative URDF paths are relative to the working
    directory. With ``model`` (a Model built in code) the dict has no 'model' key."""
    if not isinstance(plan, dict):
        raise TypeError(f"plan_from_dict: expected a dict, got {type(plan).__name__}")
    return _rnsim._plan_from_text(_json.dumps(plan, allow_nan=True), source, model)


def make_controller(model, name, duration=1.0, goal=None, **keys):
    """A registry controller's Law for ``model``: ``name`` as in plans (see controllers())
    and its keys as keyword arguments in plan units (e.g. ``kp=10``, ``joints=[2, 3]``,
    ``goal={"ee": [-0.4, 0.5], "frame": "A"}``), checked as a plan's phase is."""
    phase = {"name": name, "controller": name, "duration": duration, **keys}
    if goal is not None:
        phase["goal"] = goal
    return _rnsim._phase_from_text(_json.dumps(phase, allow_nan=True), f"<make_controller {name}>", model).law


def _as_plan(plan_or_path, model=None):
    if isinstance(plan_or_path, (Plan, spatial.Plan)):
        return plan_or_path
    if isinstance(plan_or_path, dict):
        # the backend chosen once, as for plan files: model.backend, else whether the URDF is planar
        if model is None and "model" in plan_or_path and _rnsim.spatial._plan_backend_text(
                _json.dumps(plan_or_path, allow_nan=True), "<dict>") == "spatial":
            return spatial.plan_from_dict(plan_or_path)
        return plan_from_dict(plan_or_path, model)
    if isinstance(plan_or_path, (str, _os.PathLike)):
        return load_plan(_os.fspath(plan_or_path))
    raise TypeError(f"expected a Plan, a plan file path or a dict, got {type(plan_or_path).__name__}")


class Result:
    """The trajectory and report of one run. ``result["base_phi_deg"]`` is a column (the
    CSV's names and units; ``phase`` gives phase names, ``phase_index`` their indices;
    NaN where the CSV has an empty field), ``result.t`` the sample times [s],
    ``result.report`` the per-phase report (list of dicts, the fields of --report-json),
    ``result.write_csv(path)`` the CLI's CSV, byte for byte."""

    def __init__(self, out):
        self._out = out
        self.columns = list(out.columns)
        self.table = _np.array(out.table)
        self.table.setflags(write=False)
        self._index = {c: i for i, c in enumerate(self.columns)}
        self.phase_names = list(out.phase_names)
        self.summary = _json.loads(out.report_json)
        self.report = self.summary["phases"]
        self.report_text = out.report_text

    @property
    def t(self):
        """Sample times [s]."""
        return self.table[:, 0]

    @property
    def phase_index(self):
        """Index of each sample's phase (into phase_names)."""
        return self.table[:, 1].astype(int)

    def __getitem__(self, column):
        if column == "phase":
            return _np.array(self.phase_names, dtype=object)[self.phase_index]
        try:
            return self.table[:, self._index[column]]
        except KeyError:
            raise KeyError(f"no column '{column}'; columns: {', '.join(self.columns)}") from None

    def __contains__(self, column):
        return column in self._index

    def __len__(self):
        return self.table.shape[0]

    def to_dict(self):
        """{column: array} for every column."""
        return {c: self[c] for c in self.columns}

    @property
    def constraints_ok(self):
        """No phase violated a task constraint (attitude, wheel torque, momentum drift, joint limits)."""
        return bool(self.summary["constraints_ok"])

    def write_csv(self, path):
        """Writes the trajectory CSV exactly as ``rnsim PLAN -o PATH`` does (atomically;
        never over the plan, its URDF, a device or a directory: OutputError)."""
        self._out.write_csv(_os.fspath(path))

    def __repr__(self):
        return f"<rnsim.Result: {len(self)} samples, {len(self.report)} phases, columns {self.columns[:4]}...>"


def run(plan_or_path, mode=None, controllers=None, model=None):
    """Simulates a plan of either backend (a Plan, a plan file path, or a dict as
    plan_from_dict takes; for files and dicts model.backend or the URDF choose the backend,
    as in the CLI) and returns a Result. ``mode`` overrides the plan's simulation mode
    ('kinematic' or 'dynamic', as ``rnsim run --mode``); ``controllers`` maps phase names
    to Laws (make_controller or python_controller) that replace a planar plan's. The GIL is released while C++ runs;
    Ctrl-C raises KeyboardInterrupt. Nothing is written to disk."""
    plan = _as_plan(plan_or_path, model)
    if isinstance(plan, spatial.Plan):
        if controllers:
            raise ValueError("controllers (Python laws replacing a phase's) are for planar plans (yet)")
        return spatial.run(plan, mode=mode)
    return Result(_rnsim._run(plan, mode, dict(controllers or {})))


class SweepResult:
    """The cases of a sweep: ``res["outcome"]`` etc. are the sweep CSV's columns (numbers as
    float arrays, NaN where the CSV is empty; case, steps, rhs_evals as int; law, region,
    outcome, sweep, shard as str), ``res.summary`` the CLI's summary table,
    ``res.csv_text()`` the CLI's CSV."""

    _TEXT = {"law", "region", "outcome", "sweep", "shard"}
    _INT = {"case", "steps", "rhs_evals"}

    def __init__(self, out):
        self.header = out.header
        self._rows = list(out.rows)
        self.summary = out.summary
        self.columns = next(_csv.reader([self.header]))
        cells = list(_csv.reader(self._rows)) if self._rows else []
        self._data = {}
        for j, c in enumerate(self.columns):
            col = [r[j] for r in cells]
            if c in self._TEXT:
                self._data[c] = _np.array(col, dtype=str)
            elif c in self._INT:
                self._data[c] = _np.array([int(v) for v in col], dtype=_np.int64)
            else:
                self._data[c] = _np.array([float(v) if v != "" else _np.nan for v in col], dtype=float)

    def __getitem__(self, column):
        try:
            return self._data[column]
        except KeyError:
            raise KeyError(f"no column '{column}'; columns: {', '.join(self.columns)}") from None

    def __len__(self):
        return len(self._rows)

    def to_dict(self):
        """{column: array} for every column."""
        return dict(self._data)

    def csv_text(self):
        """The sweep CSV as ``rnsim sweep`` writes it."""
        return self.header + "\n" + "".join(r + "\n" for r in self._rows)

    def __repr__(self):
        return f"<rnsim.SweepResult: {len(self)} cases>"


def sweep_from_dict(spec, source="<dict>"):
    """A SweepPlan from a dict with the keys of a sweep file (docs/sweeps.md)."""
    if not isinstance(spec, dict):
        raise TypeError(f"sweep_from_dict: expected a dict, got {type(spec).__name__}")
    return _rnsim._sweep_from_text(_json.dumps(spec), source)


def sweep(spec_or_path, jobs=None, shard=(1, 1)):
    """Runs a sweep (a SweepPlan, a sweep file path or a dict) on ``jobs`` threads
    (default: all cores), only shard ``(k, n)`` if given, and returns a SweepResult with
    the same rows as ``rnsim sweep`` (deterministic for any jobs). The GIL is released;
    Ctrl-C raises KeyboardInterrupt."""
    if isinstance(spec_or_path, SweepPlan):
        plan = spec_or_path
    elif isinstance(spec_or_path, dict):
        plan = sweep_from_dict(spec_or_path)
    elif isinstance(spec_or_path, (str, _os.PathLike)):
        plan = load_sweep(_os.fspath(spec_or_path))
    else:
        raise TypeError(f"expected a SweepPlan, a sweep file path or a dict, got {type(spec_or_path).__name__}")
    k, n = shard
    return SweepResult(_rnsim._sweep(plan, jobs or (_os.cpu_count() or 1), k, n))

from . import spatial  # noqa: E402  (the spatial backend; uses Result)
