"""rnsim.spatial: the spatial (3D) backend.

A 6-DOF free-floating base (Pinocchio's free-flyer convention: q = [p_b, quaternion
(x, y, z, w), theta], v = [v_b, w_b in the base frame, theta_dot]) carrying a tree of
revolute, prismatic and fixed joints, reaction wheels in the base, and torque-driven plans.
The algorithms have the planar module's names, on (model, data, q[, v[, tau]]):

    >>> import numpy as np, rnsim.spatial as sp
    >>> model = sp.load_urdf("models/sat7.urdf")
    >>> data = sp.Data(model)
    >>> q = np.r_[0, 0, 0, 0, 0, 0, 1, np.zeros(model.nj)]
    >>> H = sp.mass_matrix(model, data, q)          # Pinocchio's crba, same coordinates
    >>> result = sp.run("models/plans/sat7_slew.yaml")   # rnsim.run dispatches here too

See docs/spatial.md.
"""
import json as _json
import os as _os

from ._rnsim import spatial as _sp
from ._rnsim.spatial import (  # noqa: F401  (the public API)
    Data,
    FloatingBaseTerms,
    Law,
    PoseLaw,
    PoseTerms,
    Model,
    Phase,
    Plan,
    Wheel,
    centroidal_momentum,
    com,
    com_jacobian,
    forward_dynamics,
    forward_dynamics_aba,
    forward_kinematics,
    frame_jacobian,
    frame_placement,
    generalized_jacobian,
    integrate_quaternion,
    inverse_dynamics,
    kinetic_energy,
    load_plan,
    load_urdf,
    mass_matrix,
    matrix_to_quaternion,
    matrix_to_rotation_vector,
    matrix_to_rpy,
    nonlinear_effects,
    quaternion_to_matrix,
    reduced_angular_terms,
    reduced_dynamics,
    reduced_forward_dynamics,
    reduced_forward_dynamics_aba,
    rotation_vector_to_matrix,
    rpy_to_matrix,
    spatial_chain,
    wheel_base_moment,
    with_wheels,
    floating_base_terms,
    rns_projector,
    best_attitude_joints,
    split_joint_map,
    far_transpose_law,
    rns_pinv_law,
    split_ptp_law,
    rns_joint_ptp_law,
)

__all__ = [
    "Model", "Data", "Wheel", "load_urdf", "with_wheels", "spatial_chain",
    "quaternion_to_matrix", "matrix_to_quaternion", "rpy_to_matrix", "matrix_to_rpy",
    "rotation_vector_to_matrix", "matrix_to_rotation_vector", "integrate_quaternion",
    "forward_kinematics", "mass_matrix", "nonlinear_effects", "inverse_dynamics", "forward_dynamics",
    "forward_dynamics_aba", "wheel_base_moment", "com", "com_jacobian", "centroidal_momentum",
    "kinetic_energy", "frame_placement", "frame_jacobian", "reduced_angular_terms", "reduced_dynamics", "reduced_forward_dynamics",
    "reduced_forward_dynamics_aba", "generalized_jacobian",
    "FloatingBaseTerms", "PoseTerms", "floating_base_terms", "rns_projector", "best_attitude_joints", "split_joint_map",
    "Law", "PoseLaw", "make_controller", "far_transpose_law", "rns_pinv_law", "split_ptp_law", "rns_joint_ptp_law",
    "Plan", "Phase", "load_plan", "plan_from_dict", "run",
]


def make_controller(model, name, duration=1.0, goal=None, theta=None, **keys):
    """A registry controller's law for the spatial ``model``, through the same registry and
    checks as a plan's phase (rnsim.controllers() lists the controllers and their keys):
    ``name`` as in plans, its keys as keyword arguments in plan units (e.g. ``kv=[10, 10, 5]``,
    ``attitude_joints=[1, 2, 4]``, ``goal={"ee": [0.5, 0.2, 1.5], "frame": "A"}``; a goal
    with ``orientation_rpy_deg`` or ``quaternion`` gives a PoseLaw). ``theta`` [rad, m]: the
    start posture, where ``attitude_joints="auto"`` chooses and the attitude joints are
    checked (None: unknown). Returns a Law (position task) or a PoseLaw."""
    phase = {"name": name, "controller": name, "duration": duration, **keys}
    if goal is not None:
        phase["goal"] = goal
    return _sp._law_from_phase_text(_json.dumps(phase, allow_nan=True, default=_tolist),
                                    f"<make_controller {name}>", model, theta)


def _tolist(x):
    # NumPy arrays and scalars in keyword arguments, as JSON lists and numbers
    if hasattr(x, "tolist"):
        return x.tolist()
    raise TypeError(f"make_controller: cannot pass a {type(x).__name__} as a plan value")


def plan_from_dict(plan, source="<dict>"):
    """A spatial Plan from a dict with the keys of a spatial plan file (docs/spatial.md),
    checked as load_plan checks a file; relative paths are relative to the working directory."""
    if not isinstance(plan, dict):
        raise TypeError(f"plan_from_dict: expected a dict, got {type(plan).__name__}")
    return _sp._plan_from_text(_json.dumps(plan, allow_nan=True), source)


def run(plan_or_path, mode=None):
    """Simulates a spatial plan (a Plan, a plan file path or a dict) and returns an
    rnsim.Result (the CSV's columns, e.g. result["base_roll_deg"], result["L_drift_Nms"];
    result.report: the per-phase figures). ``mode`` overrides the plan's simulation mode
    ('kinematic' or 'dynamic'), as for planar plans and ``rnsim run --mode``. Nothing is
    written to disk."""
    from . import Result

    if isinstance(plan_or_path, dict):
        plan = plan_from_dict(plan_or_path)
    elif isinstance(plan_or_path, (str, _os.PathLike)):
        plan = load_plan(_os.fspath(plan_or_path))
    elif isinstance(plan_or_path, Plan):
        plan = plan_or_path
    else:
        raise TypeError(f"expected a spatial Plan, a plan file path or a dict, got {type(plan_or_path).__name__}")
    return Result(_sp._run(plan, mode))
