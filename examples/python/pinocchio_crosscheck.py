#!/usr/bin/env python3
"""rnsim's dynamics against Pinocchio's (an independent library) on the paper's robot and a
6-link chain, when `pin` is importable (pip install pin); skipped otherwise (exit 77).

Pinocchio models the free-floating planar base as a JointModelPlanar: q = [x, y, cos phi,
sin phi], v = [v_x, v_y, w] in the base frame (and URDF continuous joints as (cos, sin)). At phi_b = 0 and w_b = 0 those are
rnsim's world-frame coordinates, so the mass matrix and the articulated-body
accelerations must agree to rounding at any joint state.

    PYTHONPATH=build/python python3 examples/python/pinocchio_crosscheck.py
"""
import pathlib
import sys
import tempfile

import numpy as np

try:
    import pinocchio as pin
except ImportError:
    print("pinocchio is not importable (pip install pin): skipped")
    sys.exit(77)

import rnsim  # noqa: E402

root = pathlib.Path(__file__).resolve().parents[2]


def chain_urdf(n):
    links = ['<link name="base"><inertial><origin xyz="0 0 0"/><mass value="1000"/>'
             '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="60"/></inertial></link>']
    for i in range(1, n + 1):
        parent = "base" if i == 1 else f"l{i - 1}"
        links.append(f'<joint name="j{i}" type="revolute"><parent link="{parent}"/><child link="l{i}"/>'
                     f'<origin xyz="{0.3 if i == 1 else 1.0} 0 0"/><axis xyz="0 0 1"/>'
                     '<limit lower="-3" upper="3" effort="10" velocity="1"/></joint>')
        links.append(f'<link name="l{i}"><inertial><origin xyz="0.5 0 0"/><mass value="{20 + i}"/>'
                     f'<inertia ixx="0.1" ixy="0" ixz="0" iyy="1.7" iyz="0" izz="{1.6 + 0.1 * i}"/></inertial></link>')
    return '<robot name="chain">' + "".join(links) + "</robot>"


def pin_configuration(pm, xy, theta):
    """Pinocchio's q: the planar base at phi = 0, then per joint theta (revolute) or
    (cos, sin) (continuous joints are RevoluteUnbounded, nq = 2)."""
    q = [xy[0], xy[1], 1.0, 0.0]
    for joint, th in zip(list(pm.joints)[2:], theta):
        q += [np.cos(th), np.sin(th)] if joint.nq == 2 else [th]
    return np.array(q)


def check(urdf_path, rng):
    model = rnsim.load_urdf(urdf_path)
    data = model.create_data()
    pm = pin.buildModelFromUrdf(urdf_path, pin.JointModelPlanar())
    pm.gravity.linear[:] = 0.0  # in orbit
    pd = pm.createData()
    worst = 0.0
    for _ in range(20):
        theta = rng.uniform(-2, 2, model.nj)
        dtheta = rng.uniform(-1, 1, model.nj)
        vb = rng.uniform(-0.5, 0.5, 2)
        q = np.concatenate([[0.3, -0.2, 0.0], theta])           # phi_b = 0
        v = np.concatenate([vb, [0.0], dtheta])                  # w_b = 0
        qp = pin_configuration(pm, [0.3, -0.2], theta)
        tau = rng.uniform(-5, 5, model.nj)
        H = rnsim.mass_matrix(model, data, q)
        Hp = pin.crba(pm, pd, qp)
        Hp = np.triu(Hp) + np.triu(Hp, 1).T
        qdd = rnsim.forward_dynamics_aba(model, data, q, v, tau, tau_rw=0.7)
        qddp = pin.aba(pm, pd, qp, v, np.concatenate([[0.0, 0.0, 0.7], tau]))
        worst = max(worst, np.abs(H - Hp).max() / np.abs(H).max(), np.abs(qdd - qddp).max() / np.abs(qdd).max())
    print(f"{model.name}: {model.nj} joints, worst relative difference (H, qdd) {worst:.1e}")
    assert worst < 1e-10, "rnsim and Pinocchio disagree"


rng = np.random.default_rng(3)
check(str(root / "models" / "paper_3r.urdf"), rng)
with tempfile.NamedTemporaryFile("w", suffix=".urdf") as f:
    f.write(chain_urdf(6))
    f.flush()
    check(f.name, rng)
print(f"agrees with Pinocchio {pin.__version__}")
