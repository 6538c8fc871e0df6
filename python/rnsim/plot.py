"""rnsim.plot: figures and animations of rnsim runs and sweeps, for papers and talks.

Pure Python on NumPy and matplotlib (Debian's python3-matplotlib; GIFs through Pillow,
python3-pil; MP4 through ffmpeg when installed). Every figure function takes a run (a
trajectory CSV or ``.npy`` path, an ``rnsim.Result`` or a dict of columns) or a sweep (a
sweep CSV path or an ``rnsim.SweepResult``), returns the matplotlib Figure and, given
``out``, saves it: the format follows the file name (``.pdf``, ``.svg``, ``.png``).

    >>> import rnsim, rnsim.plot
    >>> run = rnsim.run("models/plans/capture.yaml")
    >>> rnsim.plot.timeline(run, "capture-timeline.pdf", width="double")
    >>> rnsim.plot.strobe(run, "capture-strobe.pdf", urdf="models/paper_3r.urdf")
    >>> rnsim.plot.animate(run, "capture.gif", urdf="models/paper_3r.urdf", speedup=3)

The timeline is built from one function per panel (``attitude``, ``wheel_torque``,
``joint_angles``, ``joint_rates``, ``ee_error``, ``momentum_drift``, ``sigma_min``), each
drawing on a matplotlib Axes, so that a user can compose their own figures. Sizes follow a
journal column (``width="single"``: 3.5 in, ``"double"``: 7.16 in), and the style (colours
of distinct lightness, a line style per joint) prints in grey scale.

Command line: ``python3 -m rnsim.plot --help`` (``tools/plot`` in a clone runs it).
"""
import argparse
import contextlib
import csv
import math
import os
import shutil
import sys
import xml.etree.ElementTree as ET

import numpy as np

import matplotlib

if "matplotlib.pyplot" not in sys.modules and not os.environ.get("MPLBACKEND"):
    matplotlib.use("Agg")  # files only; an interactive session keeps its own backend
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import animation  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

__all__ = [
    "Run", "Sweep", "load_run", "load_sweep", "figure_style", "WIDTHS",
    "attitude", "wheel_torque", "joint_angles", "joint_rates", "ee_error", "momentum_drift", "sigma_min",
    "phase_bands", "PANELS", "DEFAULT_PANELS", "timeline", "strobe", "sweep_map", "animate", "robot_geometry", "accessible_radius", "main",
]

WIDTHS = {"single": 3.5, "double": 7.16}  # [in]: one and two columns of a journal page
# Okabe-Ito colours (colour-blind safe), in an order of alternating lightness, with a
# line style each: lines stay apart in grey scale.
_COLOURS = ["#000000", "#E69F00", "#0072B2", "#009E73", "#CC79A7", "#56B4E9", "#D55E00", "#999999"]
_STYLES = ["-", "--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1, 1, 1)), (0, (1, 1)), (0, (8, 2))]
_RC = {
    "font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "legend.fontsize": 7, "xtick.labelsize": 7,
    "ytick.labelsize": 7, "lines.linewidth": 1.0, "axes.linewidth": 0.6, "grid.linewidth": 0.4,
    "grid.alpha": 0.4, "legend.frameon": False, "savefig.bbox": "tight", "savefig.pad_inches": 0.02,
    "pdf.fonttype": 42, "svg.fonttype": "none", "mathtext.fontset": "dejavusans",
}
BUDGET_COLOUR = "#D55E00"
BAND_GREY = "0.92"


@contextlib.contextmanager
def figure_style():
    """The house style (fonts, line widths, the grey-scale-safe colour and line-style cycle)."""
    from cycler import cycler

    rc = dict(_RC)
    rc["axes.prop_cycle"] = cycler(color=_COLOURS) + cycler(linestyle=_STYLES)
    with plt.rc_context(rc):
        yield


def _width_in(width):
    if isinstance(width, str):
        if width not in WIDTHS:
            raise ValueError(f"width must be 'single', 'double' or inches, got {width!r}")
        return WIDTHS[width]
    w = float(width)
    if not (w > 0 and math.isfinite(w)):
        raise ValueError(f"width must be positive, got {width!r}")
    return w


def _save(fig, out, dpi):
    if out is None:
        return
    out = os.fspath(out)
    ext = os.path.splitext(out)[1].lower()
    if ext not in (".pdf", ".svg", ".png"):
        raise ValueError(f"{out}: the figure format follows the file name: .pdf, .svg or .png")
    tmp = os.path.join(os.path.dirname(os.path.abspath(out)), "." + os.path.basename(out) + ".tmp" + ext)
    try:
        fig.savefig(tmp, dpi=dpi)
        os.replace(tmp, out)  # never a half-written figure under the final name
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


# ---------------------------------------------------------------- data
class Run:
    """A trajectory: ``run[column]`` is a NumPy array (``phase`` an array of str), ``run.t``
    the time [s]; ``spans`` the phases as (name, t_start, t_end); ``joints`` the joint names;
    ``spatial`` True for a 3-D robot's run."""

    def __init__(self, columns, source="<run>"):
        if "t_s" not in columns or "phase" not in columns:
            raise ValueError(f"{source}: not an rnsim trajectory (it needs the columns t_s and phase)")
        self.columns = columns
        self.header = list(columns)
        self.source = source
        self.t = np.asarray(columns["t_s"], dtype=float)
        self.phase = np.asarray(columns["phase"]).astype(str)
        if len(self.t) < 2:
            raise ValueError(f"{source}: a trajectory needs at least two samples, it has {len(self.t)}")
        self.spatial = "base_qw" in columns
        self.joints = [h[: -len("_rate_deg_s")] for h in self.header
                       if h.endswith("_rate_deg_s") and not h.startswith("base")]
        self.spans, self.span_rows = [], []  # (name, t_start, t_end); the rows [i0, i1) of each
        start = 0
        for i in range(1, len(self.t) + 1):
            if i == len(self.t) or self.phase[i] != self.phase[start]:
                self.spans.append((self.phase[start], float(self.t[start]), float(self.t[i - 1])))
                self.span_rows.append((start, i))
                start = i

    def __getitem__(self, column):
        return self.columns[column]

    def __contains__(self, column):
        return column in self.columns

    def __len__(self):
        return len(self.t)

    def joint_key(self, j):
        """The position column of joint @p j (``_deg`` for revolute, ``_m`` for prismatic)."""
        return j + "_deg" if j + "_deg" in self.columns else j + "_m"

    def attitude_deg(self):
        """|base attitude| [deg]: |phi_b| (planar) or the rotation angle from t = 0 (spatial)."""
        if not self.spatial:
            return np.abs(self["base_phi_deg"])
        q = np.stack([self["base_q" + a] for a in "xyzw"], axis=1)
        q = q / np.linalg.norm(q, axis=1, keepdims=True)
        q0 = q[0] * np.array([-1.0, -1.0, -1.0, 1.0])  # conjugate of the first
        w = q0[3] * q[:, 3] - q[:, :3] @ q0[:3]
        v = q0[3] * q[:, :3] + q[:, 3:4] * q0[:3] + np.cross(q0[:3], q[:, :3])
        return np.degrees(2 * np.arctan2(np.linalg.norm(v, axis=1), np.abs(w)))

    def wheel_columns(self):
        """The wheel-torque columns of the wheels this run uses (empty when none is used)."""
        cols = ["tau_rw_Nm"] if "tau_rw_Nm" in self.columns else [
            h for h in self.header if h.startswith("tau_rw") and h.endswith("_Nm")]
        return [c for c in cols if np.nanmax(np.abs(self[c])) > 0]

    def end_effector(self):
        """The end-effector position columns: (x, y[, z]) names."""
        if "ee_x_m" in self.columns:
            return ["ee_x_m", "ee_y_m"]
        ee = [h[:-4] for h in self.header if h.endswith("_x_m") and not h.startswith(("base", "com", "target"))]
        return [ee[-1] + "_" + a + "_m" for a in "xyz"]


def _csv_columns(path, text, check_header):
    """The columns of the CSV at @p path, as arrays: str for the names in @p text, float
    else (NaN for an empty cell); @p check_header(header) raises when the file is not the
    kind expected. Errors name the file, line and column."""
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header, rows = rows[0], rows[1:]
    check_header(header)
    cols = {}
    for k, h in enumerate(header):
        vals = [r[k] if k < len(r) else "" for r in rows]
        if h in text:
            cols[h] = np.array(vals)
            continue
        try:
            cols[h] = np.array([float(v) if v != "" else math.nan for v in vals])
        except ValueError:
            line = next(n for n, v in enumerate(vals, start=2) if not _is_number(v))
            raise ValueError(f"{path}:{line}: column {h}: {vals[line - 2]!r} is not a number") from None
    return cols


def _is_number(v):
    try:
        float(v or "nan")
        return True
    except ValueError:
        return False


def load_run(source):
    """A Run from a trajectory CSV or ``.npy`` path, an ``rnsim.Result`` or a dict of columns."""
    if isinstance(source, Run):
        return source
    if isinstance(source, (str, os.PathLike)):
        path = os.fspath(source)
        if path.endswith(".npy") and os.path.exists(path):
            a = np.load(path, allow_pickle=False)
            return Run({n: (a[n].astype(str) if n == "phase" else a[n].astype(float)) for n in a.dtype.names}, path)

        def check(header):
            if header[:2] != ["t_s", "phase"]:
                raise ValueError(f"{path}: not an rnsim trajectory CSV (its first columns must be t_s, phase)")
        return Run(_csv_columns(path, ("phase",), check), path)
    if hasattr(source, "to_dict"):
        return Run(source.to_dict(), repr(source)[:40])
    if isinstance(source, dict):
        return Run(source)
    raise TypeError(f"a run is a CSV or .npy path, an rnsim.Result or a dict of columns, not {type(source).__name__}")


class Sweep:
    """A sweep's cases: ``sweep[column]`` (outcome, law, region: arrays of str; the rest
    float), ``laws`` in file order, ``r_ex`` and ``reach`` [m] of the robot swept
    (``r_ex`` None for spatial sweeps), ``spatial`` True for a 3-D target set."""

    def __init__(self, columns, source="<sweep>"):
        if "outcome" not in columns or "target_A_x_m" not in columns:
            raise ValueError(f"{source}: not an rnsim sweep (it needs the columns outcome and target_A_x_m)")
        self.columns, self.source = columns, source
        self.laws = list(dict.fromkeys(columns["law"].tolist()))
        self.spatial = "target_A_z_m" in columns
        if "reach_m" not in columns:
            raise ValueError(f"{source}: no reach_m column (a sweep CSV from an older rnsim; run the sweep again)")
        self.reach = float(columns["reach_m"][0])
        self.r_ex = float(columns["r_ex_m"][0]) if "r_ex_m" in columns else None

    def __getitem__(self, column):
        return self.columns[column]

    def __len__(self):
        return len(self.columns["outcome"])


_TEXT_COLUMNS = ("law", "region", "outcome", "sweep", "shard", "message")


def load_sweep(source):
    """A Sweep from a sweep CSV path or an ``rnsim.SweepResult``."""
    if isinstance(source, Sweep):
        return source
    if isinstance(source, (str, os.PathLike)):
        path = os.fspath(source)
        cols = _csv_columns(path, _TEXT_COLUMNS, lambda header: None)
        if "outcome" in cols and len(cols["outcome"]) == 0:
            raise ValueError(f"{path}: a sweep CSV without cases")
        return Sweep(cols, path)
    if hasattr(source, "to_dict"):
        d = source.to_dict()
        return Sweep({k: (np.asarray(v).astype(str) if k in _TEXT_COLUMNS else np.asarray(v, dtype=float))
                      for k, v in d.items()}, repr(source)[:40])
    raise TypeError(f"a sweep is a sweep CSV path or an rnsim.SweepResult, not {type(source).__name__}")


# ---------------------------------------------------------------- timeline panels
def phase_bands(ax, run, labels=False):
    """Shades every other phase of @p run on @p ax and, with @p labels, writes the phase
    names above the axes."""
    for k, (name, t0, t1) in enumerate(run.spans):
        if k % 2 == 1:
            ax.axvspan(t0, t1, color=BAND_GREY, lw=0, zorder=0)
        if labels:
            ax.text(0.5 * (t0 + t1), 1.02, name, transform=ax.get_xaxis_transform(), ha="center", va="bottom",
                    fontsize=7)
    ax.set_xlim(run.t[0], run.t[-1])


def _floor_log(y, floor):
    y = np.asarray(y, dtype=float)
    return np.where(np.isfinite(y), np.maximum(y, floor), np.nan)


def attitude(ax, run, budget_deg=0.05, floor_deg=1e-13):
    """|base attitude| [deg] on a log scale with the attitude budget: |phi_b| for a planar
    robot, the rotation angle from the start for a spatial one. The reactionless phases
    sit at 1e-9-1e-11 deg, which a linear axis cannot show. Values below @p floor_deg are
    drawn at it."""
    a = run.attitude_deg()
    ax.semilogy(run.t, _floor_log(a, floor_deg), color=_COLOURS[0], ls="-")
    if budget_deg:
        ax.axhline(budget_deg, color=BUDGET_COLOUR, ls="--", lw=0.8)
        ax.text(run.t[-1], budget_deg, f" {budget_deg:g} deg budget", color=BUDGET_COLOUR, va="center", ha="left",
                fontsize=6, clip_on=False)
    ax.set_ylabel(r"$\Delta\phi_b$ [deg]" if run.spatial else r"$|\phi_b|$ [deg]")
    top = max(np.nanmax(a), budget_deg or 0)
    ax.set_ylim(floor_deg, 10 ** math.ceil(math.log10(top * 3)) if top > 0 else 1.0)
    for (name, t0, t1), (i0, i1) in zip(run.spans, run.span_rows):  # each phase's peak (the paper's table)
        peak = np.nanmax(a[i0:i1])
        if math.isfinite(peak) and peak > 0:
            ax.text(0.5 * (t0 + t1), max(peak, floor_deg) * 2.5, f"{peak:.1e}", ha="center", va="bottom", fontsize=6)


def wheel_torque(ax, run, limit=None):
    """The reaction-wheel torque(s) [N m], with +-@p limit and the saturated intervals
    shaded. Returns False (and draws nothing) when the run uses no wheel."""
    cols = run.wheel_columns()
    if not cols:
        return False
    for k, c in enumerate(cols):
        lab = r"$\tau_{RW}$" if c == "tau_rw_Nm" else r"$\tau_{" + c[4:-3].replace("_", "") + "}$"
        ax.plot(run.t, run[c], color=_COLOURS[(k + 1) % 8], ls=_STYLES[k % 8], label=lab)
    if limit:
        for s in (-limit, limit):
            ax.axhline(s, color=BUDGET_COLOUR, ls="--", lw=0.8)
    if "rw_saturated" in run:
        sat = run["rw_saturated"] > 0.5
        edges = np.flatnonzero(np.diff(np.concatenate([[0], sat.astype(int), [0]])))
        for i0, i1 in zip(edges[::2], edges[1::2]):
            ax.axvspan(run.t[i0], run.t[i1 - 1], color=BUDGET_COLOUR, alpha=0.25, lw=0, label="saturated")
    ax.set_ylabel(r"$\tau_{RW}$ [N m]")
    if len(cols) > 1:
        ax.legend(loc="upper right", ncol=len(cols))
    return True


def _joint_label(j):
    digits = "".join(ch for ch in j if ch.isdigit())
    return r"$\theta_{" + digits + "}$" if j.startswith("joint") and digits else j


def joint_angles(ax, run):
    """Joint positions [deg] (or [m] for prismatic joints), one colour and style per joint."""
    for k, j in enumerate(run.joints):
        ax.plot(run.t, run[run.joint_key(j)], color=_COLOURS[k % 8], ls=_STYLES[k % 8], label=_joint_label(j))
    ax.set_ylabel(r"$\theta$ [deg]")
    ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), ncol=1 + len(run.joints) // 8)


def joint_rates(ax, run):
    """Joint rates [deg/s], one colour and style per joint (the same as joint_angles)."""
    for k, j in enumerate(run.joints):
        ax.plot(run.t, run[j + "_rate_deg_s"], color=_COLOURS[k % 8], ls=_STYLES[k % 8], label=_joint_label(j))
    ax.set_ylabel(r"$\dot\theta$ [deg/s]")


def ee_error(ax, run, tolerance=1e-3, floor_m=1e-9):
    """End-effector distance to its target [m] on a log scale, with the goal @p tolerance.
    Returns False when the run has no end-effector target."""
    if "ee_error_m" not in run or not np.isfinite(run["ee_error_m"]).any():
        return False
    ax.semilogy(run.t, _floor_log(run["ee_error_m"], floor_m), color=_COLOURS[2], ls="-")
    if tolerance:
        ax.axhline(tolerance, color=BUDGET_COLOUR, ls="--", lw=0.8)
        ax.text(run.t[-1], tolerance, f" {tolerance * 1e3:g} mm", color=BUDGET_COLOUR, va="center", fontsize=6,
                clip_on=False)
    ax.set_ylabel(r"$\|\Delta x_e\|$ [m]")
    return True


def momentum_drift(ax, run, floor=1e-16):
    """|L(t) - L(0)| [N m s], the drift of the conserved angular momentum (bodies and
    wheels), on a log scale: what the integration's accuracy costs."""
    if "L_drift_Nms" not in run or not np.isfinite(run["L_drift_Nms"]).any():
        return False
    ax.semilogy(run.t, _floor_log(np.abs(run["L_drift_Nms"]), floor), color=_COLOURS[3], ls="-")
    ax.set_ylabel(r"$|L - L_0|$ [N m s]")
    return True


def sigma_min(ax, run):
    """The smallest singular value of the phase law's task Jacobian [m] (singularity margin)."""
    if "sigma_min_m" not in run or not np.isfinite(run["sigma_min_m"]).any():
        return False
    ax.plot(run.t, run["sigma_min_m"], color=_COLOURS[4], ls="-")
    ax.set_ylim(bottom=0)
    ax.set_ylabel(r"$\sigma_{min}(J)$ [m]")
    return True


PANELS = {"attitude": attitude, "wheel": wheel_torque, "joints": joint_angles, "rates": joint_rates,
          "error": ee_error, "momentum": momentum_drift, "sigma": sigma_min}
DEFAULT_PANELS = ("attitude", "wheel", "joints", "error")


def _has_panel(run, name):
    if name == "wheel":
        return bool(run.wheel_columns())
    col = {"error": "ee_error_m", "momentum": "L_drift_Nms", "sigma": "sigma_min_m"}.get(name)
    return col is None or (col in run and np.isfinite(run[col]).any())


def timeline(run, out=None, panels=DEFAULT_PANELS, width="double", budget_deg=0.05, wheel_limit=None,
             tolerance=1e-3, dpi=300):
    """Fig. 6 of the paper for any run: stacked panels over time with the phases shaded
    and named. @p panels: names of PANELS (attitude, wheel, joints, rates, error,
    momentum, sigma); a panel without data (no wheel used, no end-effector target) is
    left out. @p wheel_limit: the limit to draw [N m] (default: the largest |torque| if
    the wheel saturated, else none). Returns the Figure; saves it to @p out if given."""
    run = load_run(run)
    unknown = [p for p in panels if p not in PANELS]
    if unknown:
        raise ValueError(f"unknown panel(s) {unknown}; choose from {sorted(PANELS)}")
    names = [p for p in panels if _has_panel(run, p)]
    if wheel_limit is None and "rw_saturated" in run and (run["rw_saturated"] > 0.5).any():
        wheel_limit = float(np.nanmax(np.abs(run["tau_rw_Nm"])))
    w = _width_in(width)
    with figure_style():
        fig, axes = plt.subplots(len(names), 1, figsize=(w, 0.35 + w * 0.21 * len(names)), sharex=True,
                                 squeeze=False)
        axes = axes[:, 0]
        for ax, name in zip(axes, names):
            phase_bands(ax, run, labels=ax is axes[0])
            if name == "attitude":
                attitude(ax, run, budget_deg)
            elif name == "wheel":
                wheel_torque(ax, run, wheel_limit)
            elif name == "error":
                ee_error(ax, run, tolerance)
            else:
                PANELS[name](ax, run)
            ax.grid(True, which="major")
        axes[-1].set_xlabel(r"$t$ [s]")
        fig.align_ylabels(axes)
        _save(fig, out, dpi)
    return fig


# ---------------------------------------------------------------- robot geometry
def _rpy_matrix(rpy):
    r, p, y = rpy
    cr, sr, cp, sp_, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp_ * sr - sy * cr, cy * sp_ * cr + sy * sr],
                     [sy * cp, sy * sp_ * sr + cy * cr, sy * sp_ * cr - cy * sr],
                     [-sp_, cp * sr, cp * cr]])


def _origin(el):
    o = el.find("origin") if el is not None else None
    xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
    rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
    return np.array(xyz), _rpy_matrix(rpy)


def _base_shape(link, urdf):
    """The base's box (size [m], centre, rotation in the base frame): its first <visual>
    box or cylinder, else the box with the base's mass and principal inertias."""
    vis = link.find("visual")
    geom = vis.find("geometry") if vis is not None else None
    if geom is not None:
        xyz, R = _origin(vis)
        box, cyl = geom.find("box"), geom.find("cylinder")
        if box is not None:
            return {"kind": "box", "size": np.array([float(v) for v in box.get("size").split()]), "centre": xyz,
                    "R": R, "source": "URDF <visual> box"}
        if cyl is not None:
            r, h = float(cyl.get("radius")), float(cyl.get("length"))
            return {"kind": "cylinder", "size": np.array([2 * r, 2 * r, h]), "centre": xyz, "R": R,
                    "source": "URDF <visual> cylinder"}
    inertial = link.find("inertial")
    if inertial is None or inertial.find("mass") is None:
        raise ValueError(f"{urdf}: base link '{link.get('name')}' has neither a <visual> box or cylinder nor an <inertial>")
    m = float(inertial.find("mass").get("value"))
    i = inertial.find("inertia")
    I = np.array([[float(i.get("ixx", 0)), float(i.get("ixy", 0)), float(i.get("ixz", 0))],
                  [float(i.get("ixy", 0)), float(i.get("iyy", 0)), float(i.get("iyz", 0))],
                  [float(i.get("ixz", 0)), float(i.get("iyz", 0)), float(i.get("izz", 0))]])
    xyz, R = _origin(inertial)
    evals, evecs = np.linalg.eigh(R @ I @ R.T)
    # a uniform box a x b x c: I_x = m (b^2 + c^2) / 12, ...  =>  a^2 = 6 (I_y + I_z - I_x) / m
    s = evals.sum()
    size = np.sqrt(np.maximum(6.0 * (s - 2 * evals) / m, 0.0))
    return {"kind": "box", "size": size, "centre": xyz, "R": evecs, "source": "inertia-equivalent box"}


def robot_geometry(urdf):
    """What the drawings need from a URDF: the root (base) link's shape (``base``: kind,
    size [m], centre and rotation in the base frame, and where it came from), and the tree
    (``parent``: link -> parent link, ``root``: the base link's name)."""
    urdf = os.fspath(urdf)
    try:
        root = ET.parse(urdf).getroot()
    except (ET.ParseError, OSError) as e:
        raise ValueError(f"{urdf}: cannot read the URDF: {e}") from None
    links = {link.get("name"): link for link in root.findall("link")}
    parent = {}
    for j in root.findall("joint"):
        c, p = j.find("child"), j.find("parent")
        if c is not None and p is not None:
            parent[c.get("link")] = p.get("link")
    roots = [n for n in links if n not in parent]
    if len(roots) != 1:
        raise ValueError(f"{urdf}: expected one root link, found {roots}")
    return {"root": roots[0], "parent": parent, "base": _base_shape(links[roots[0]], urdf)}


def _sibling_urdf(path):
    """The URDF of the plan next to a run's CSV (capture.csv -> capture.yaml's model.urdf)."""
    if not isinstance(path, str):
        return None
    plan = os.path.splitext(path)[0] + ".yaml"
    if not os.path.exists(plan):
        return None
    with open(plan) as f:
        text = f.read()
    in_model = False
    for line in text.splitlines():  # the plan's model: {urdf: ...} without a YAML parser
        s = line.split("#")[0].rstrip()
        if s.startswith("model:"):
            in_model = True
            if "urdf:" in s:
                u = s.split("urdf:")[1].strip(" {}").split(",")[0].strip().strip("'\"")
                return os.path.join(os.path.dirname(plan), u)
            continue
        if in_model and s.strip().startswith("urdf:"):
            return os.path.join(os.path.dirname(plan), s.split("urdf:")[1].strip().strip("'\""))
        if in_model and s and not s.startswith((" ", "\t")):
            in_model = False
    return None


def _geometry_for(run, urdf):
    u = urdf if urdf is not None else _sibling_urdf(run.source)
    return robot_geometry(u) if u is not None else None


def _base_outline(geo, x, y, phi):
    """The base's outline in the plane at pose (x, y, phi): a polygon (2 x k)."""
    if geo is None:
        return None
    b = geo["base"]
    R2 = np.array([[math.cos(phi), -math.sin(phi)], [math.sin(phi), math.cos(phi)]])
    if b["kind"] == "cylinder" and abs(b["R"][2, 2]) > 0.9:  # axis along z: a disc
        th = np.linspace(0, 2 * math.pi, 41)
        local = b["centre"][:2, None] + 0.5 * b["size"][0] * np.vstack([np.cos(th), np.sin(th)])
    else:
        a, c = 0.5 * b["size"][0], 0.5 * b["size"][1]
        if b["kind"] == "cylinder":  # lying in the plane: its side view
            a, c = 0.5 * b["size"][2], 0.5 * b["size"][0]
        corners = np.array([[-a, -c], [a, -c], [a, c], [-a, c], [-a, -c]]).T
        local = b["centre"][:2, None] + b["R"][:2, :2] @ corners
    return np.array([[x], [y]]) + R2 @ local


def accessible_radius(lengths):
    """R_ex of eq. (10): -l_1 + l_2 + ... + l_n [m] for link lengths l_1..l_n (<= 0: none)."""
    return float(sum(lengths[1:]) - lengths[0]) if len(lengths) else 0.0


def _planar_chain(run, i):
    """Joint positions and the end-effector of sample @p i: (2 x (n + 1)) array."""
    xs = [run[j + "_x_m"][i] for j in run.joints] + [run["ee_x_m"][i]]
    ys = [run[j + "_y_m"][i] for j in run.joints] + [run["ee_y_m"][i]]
    return np.array([xs, ys])


def _link_lengths(run, i=0):
    p = _planar_chain(run, i)
    return np.hypot(*np.diff(p, axis=1))


# ---------------------------------------------------------------- strobe views
def _strobe_indices(i0, i1, frames):
    return np.unique(np.linspace(i0, i1 - 1, max(2, frames)).round().astype(int))


def _draw_planar_robot(ax, run, geo, i, grey, lw=1.2):
    p = _planar_chain(run, i)
    outline = _base_outline(geo, run["base_x_m"][i], run["base_y_m"][i], math.radians(run["base_phi_deg"][i]))
    if outline is not None:
        ax.fill(outline[0], outline[1], color=str(0.55 + 0.4 * grey), lw=0, ls="-", zorder=1)
        ax.plot(outline[0], outline[1], color=str(grey), ls="-", lw=0.5, zorder=2)
    else:  # no URDF: the base as a line from its origin to joint 1
        ax.plot([run["base_x_m"][i], p[0, 0]], [run["base_y_m"][i], p[1, 0]], color=str(grey), ls="-", lw=2, zorder=2)
    ax.plot(p[0], p[1], "-", color=str(grey), lw=lw, zorder=3, solid_capstyle="round")
    ax.plot(p[0, :-1], p[1, :-1], "o", color=str(grey), ms=2.0, zorder=4)


def _time_path(ax, x, y, t, cmap="viridis", lw=1.2, norm=None):
    pts = np.column_stack([x, y]).reshape(-1, 1, 2)
    lc = LineCollection(np.concatenate([pts[:-1], pts[1:]], axis=1), cmap=cmap, norm=norm, lw=lw, zorder=5)
    lc.set_array(0.5 * (t[:-1] + t[1:]))
    ax.add_collection(lc)
    return lc


def _planar_strobe(run, geo, frames, width, ncols):
    spans = run.spans
    ncols = min(ncols, len(spans))
    nrows = math.ceil(len(spans) / ncols)
    w = _width_in(width)
    fig, axes = plt.subplots(nrows, ncols, figsize=(w, w / ncols * nrows * 1.02 + 0.5), squeeze=False,
                             sharex=True, sharey=True)
    norm = matplotlib.colors.Normalize(run.t[0], run.t[-1])
    lengths = _link_lengths(run)
    r_ex = accessible_radius(lengths)
    pts = [_planar_chain(run, i) for i in range(0, len(run), max(1, len(run) // 200))]
    allp = np.hstack(pts)
    lc = None
    for k, ((name, t0, t1), (i0, i1)) in enumerate(zip(spans, run.span_rows)):
        ax = axes[k // ncols][k % ncols]
        idx = _strobe_indices(i0, i1, frames)
        for m, i in enumerate(idx):  # light (early) to dark (late)
            _draw_planar_robot(ax, run, geo, i, 0.75 * (1 - m / max(1, len(idx) - 1)))
        sel = slice(i0, i1)
        lc = _time_path(ax, run["ee_x_m"][sel], run["ee_y_m"][sel], run.t[sel], norm=norm)
        j1 = _planar_chain(run, idx[0])[:, 0]
        if r_ex > 0:
            ax.add_patch(plt.Circle(j1, r_ex, fill=False, ls="--", lw=0.7, color=_COLOURS[2], zorder=1))
        if "target_x_m" in run and np.isfinite(run["target_x_m"][sel]).any():
            tx, ty = run["target_x_m"][sel], run["target_y_m"][sel]
            ok = np.isfinite(tx)
            ax.plot(tx[ok][-1], ty[ok][-1], "x", color=BUDGET_COLOUR, ms=5, mew=1.2, zorder=6)
        ax.set_title(f"{name}: {t0:g}-{t1:g} s", pad=2)
        ax.set_aspect("equal")
        ax.grid(True)
    for k in range(len(spans), nrows * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    pad = 0.25
    lo, hi = allp.min(axis=1) - pad, allp.max(axis=1) + pad
    axes[0][0].set_xlim(lo[0], hi[0])
    axes[0][0].set_ylim(lo[1], hi[1])
    for ax in axes[-1]:
        ax.set_xlabel(r"$x$ [m]")
    for row in axes:
        row[0].set_ylabel(r"$y$ [m]")
    cb = fig.colorbar(lc, ax=axes.ravel().tolist(), shrink=0.8, pad=0.02)
    cb.set_label(r"end-effector path, $t$ [s]")
    base = geo["base"]["source"] if geo else "no URDF given: base drawn as its origin-joint 1 line"
    disc = f"dashed: accessible disc of eq. (10), R_ex = {r_ex:.3g} m around joint 1" if r_ex > 0 else \
        "no accessible disc (R_ex <= 0 for these links)"
    fig.text(0.0, 0.0, f"robot at {frames} instants per phase, light to dark; {disc}; x: target; base: {base}",
             fontsize=6, va="top", wrap=True)
    return fig


def _spatial_bodies(urdf):
    from . import spatial as sp  # the compiled backend: only for drawing a 3-D robot

    return sp, sp.load_urdf(os.fspath(urdf))


def _spatial_skeleton(run, geo, urdf):
    """i -> the robot's segments at row i (3 x 2 arrays: parent to child origin, last body to
    the end effector), from rnsim.spatial's kinematics; None without a URDF."""
    if urdf is None:
        return None
    sp, model = _spatial_bodies(urdf)
    data = sp.Data(model)
    names = model.body_names
    pairs = [(names.index(geo["parent"][b]), k) for k, b in enumerate(names) if b in geo["parent"]]
    joints = [j + "_deg" for j in run.joints]
    ee = run.end_effector()

    def segments(i):
        q = np.concatenate([[run["base_" + a + "_m"][i] for a in "xyz"], [run["base_q" + a][i] for a in "xyzw"],
                            np.radians([run[c][i] for c in joints])])
        p = sp.forward_kinematics(model, data, q)
        return [p[:, [a, b]] for a, b in pairs] + [np.column_stack([p[:, -1], [run[c][i] for c in ee]])]
    return segments


def _base_box_edges(geo, run, i):
    """The 12 edges of the spatial base's box at sample @p i (each 3 x 2), none without a URDF."""
    if geo is None:
        return []
    b = geo["base"]
    q = np.array([run["base_q" + a][i] for a in "xyzw"])
    x, y, z, w = q / np.linalg.norm(q)
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    p = np.array([run["base_" + a + "_m"][i] for a in "xyz"])
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
    corners = p[:, None] + R @ (b["centre"][:, None] + b["R"] @ (0.5 * b["size"][:, None] * signs.T))
    return [corners[:, [u, v]] for u in range(8) for v in range(u + 1, 8) if (np.abs(signs[u] - signs[v]) > 0).sum() == 1]


def _equal_3d(ax, pts):
    """Equal scales on a 3-D axes holding @p pts (k x 3 x n)."""
    p = pts.transpose(1, 0, 2).reshape(3, -1)
    c, r = 0.5 * (p.min(axis=1) + p.max(axis=1)), 0.55 * np.ptp(p, axis=1).max() + 0.3
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)


def _spatial_strobe(run, geo, urdf, frames, width, ncols):
    spans = run.spans
    ncols = min(ncols, len(spans))
    nrows = math.ceil(len(spans) / ncols)
    w = _width_in(width)
    fig = plt.figure(figsize=(w, 0.88 * w / ncols * nrows + 0.3))
    norm = matplotlib.colors.Normalize(run.t[0], run.t[-1])
    ee = run.end_effector()
    chain = _spatial_skeleton(run, geo, urdf)
    sc = None
    for k, ((name, t0, t1), (i0, i1)) in enumerate(zip(spans, run.span_rows)):
        ax = fig.add_subplot(nrows, ncols, k + 1, projection="3d")
        sel = slice(i0, i1)
        for m, i in enumerate(_strobe_indices(i0, i1, frames) if chain else []):
            g = str(0.75 * (1 - m / max(1, frames - 1)))
            for seg in chain(i):
                ax.plot(*seg, color=g, ls="-", lw=1.0)
            for e in _base_box_edges(geo, run, i):
                ax.plot(*e, color=g, ls="-", lw=0.6)
        x, y, z = (run[c][sel] for c in ee)
        sc = ax.scatter(x, y, z, c=run.t[sel], cmap="viridis", norm=norm, s=1.5, lw=0)
        ax.plot(*(run["base_" + a + "_m"][sel] for a in "xyz"), color="0.4", ls="-", lw=0.8)
        if "target_x_m" in run and np.isfinite(run["target_x_m"][sel]).any():
            ok = np.isfinite(run["target_x_m"][sel])
            ax.scatter(*(run["target_" + a + "_m"][sel][ok][-1:] for a in "xyz"), marker="x", color=BUDGET_COLOUR)
        ax.set_title(f"{name}: {t0:g}-{t1:g} s", pad=0)
        _equal_3d(ax, np.stack([run[c] for c in ee] + [run["base_" + a + "_m"] for a in "xyz"]).reshape(2, 3, -1))
        ax.set_xlabel("x [m]", labelpad=-8)
        ax.set_ylabel("y [m]", labelpad=-8)
        ax.set_zlabel("z [m]", labelpad=-8)
        ax.tick_params(pad=-3, labelsize=5)
    # 3-D axes keep a margin of their own: pack them, with the colour bar in a column of its own
    fig.subplots_adjust(left=0.0, right=0.88, bottom=0.04, top=0.97, wspace=0.0, hspace=0.06)
    cb = fig.colorbar(sc, cax=fig.add_axes([0.9, 0.25, 0.015, 0.5]))
    cb.set_label(r"end-effector path, $t$ [s]")
    what = f"robot at {frames} instants per phase, light to dark" if chain else "no URDF given: path only"
    fig.text(0.01, 0.0, f"{what}; grey line: the base origin; x: target", fontsize=6, va="bottom")
    return fig


def strobe(run, out=None, urdf=None, frames=6, width="double", ncols=None, dpi=300):
    """Multi-exposure views, one small panel per phase like the paper's figure: the robot
    at @p frames instants per phase (light to dark), the end-effector path coloured by
    time, the target, and for a planar robot the accessible disc of eq. (10) of its own
    links. @p urdf: the robot's URDF (default: the model of the plan next to the CSV);
    the base is its <visual> box or cylinder, else its inertia-equivalent box. A spatial
    run gives 3-D panels (the links drawn with rnsim.spatial's kinematics)."""
    run = load_run(run)
    if frames < 2:
        raise ValueError(f"frames must be >= 2, got {frames}")
    u = urdf if urdf is not None else _sibling_urdf(run.source)
    geo = robot_geometry(u) if u is not None else None
    with figure_style():
        if run.spatial:
            fig = _spatial_strobe(run, geo, u, frames, width, ncols or 2)
        else:
            fig = _planar_strobe(run, geo, frames, width, ncols or 4)
        _save(fig, out, dpi)
    return fig


# ---------------------------------------------------------------- sweep maps
def _per_target(sweep, law, keys):
    """{target: (cases, reached, stalled)} of one law; targets as tuples of @p keys' values."""
    sel = sweep["law"] == law
    tg = np.column_stack([sweep[k][sel] for k in keys])
    out = sweep["outcome"][sel]
    uniq, inv = np.unique(tg, axis=0, return_inverse=True)
    inv = inv.ravel()
    n = np.bincount(inv, minlength=len(uniq))
    ok = np.bincount(inv, weights=(out == "reached"), minlength=len(uniq))
    st = np.bincount(inv, weights=(out == "stalled"), minlength=len(uniq))
    return uniq, n, ok, st


def _grid_step(v):
    """The spacing of @p v's distinct values if they form an even grid, else None."""
    u = np.unique(v)
    if len(u) < 3:
        return None
    d = np.diff(u)
    return float(d.mean()) if np.allclose(d, d.mean(), rtol=1e-6, atol=1e-12) else None


def _layout(uniq):
    """('grid', dx, dy) when the targets fill a rectangular grid, else ('random', None, None)."""
    dx, dy = _grid_step(uniq[:, 0]), _grid_step(uniq[:, 1])
    if dx and dy and len(np.unique(uniq[:, 0])) * len(np.unique(uniq[:, 1])) == len(uniq):
        return "grid", dx, dy
    return "random", None, None


def _circle(ax, r, **kw):
    th = np.linspace(0, 2 * math.pi, 361)
    return ax.plot(r * np.cos(th), r * np.sin(th), **kw)[0]


def _planar_sweep_panel(ax, sweep, law, cmap):
    uniq, n, ok, st = _per_target(sweep, law, ["target_A_x_m", "target_A_y_m"])
    rate = ok / n
    kind, dx, dy = _layout(uniq)
    if kind == "grid":
        xs, ys = np.unique(uniq[:, 0]), np.unique(uniq[:, 1])
        img = np.full((len(ys), len(xs)), np.nan)
        img[np.searchsorted(ys, uniq[:, 1]), np.searchsorted(xs, uniq[:, 0])] = rate
        ex = np.concatenate([xs - dx / 2, [xs[-1] + dx / 2]])
        ey = np.concatenate([ys - dy / 2, [ys[-1] + dy / 2]])
        im = ax.pcolormesh(ex, ey, img, cmap=cmap, vmin=0, vmax=1, shading="flat", rasterized=True)
    else:
        im = ax.scatter(uniq[:, 0], uniq[:, 1], c=rate, cmap=cmap, vmin=0, vmax=1, s=9, lw=0.2, edgecolors="0.3")
    stalled = st > 0
    ax.plot(uniq[stalled, 0], uniq[stalled, 1], ".", color="k", ms=1.2, label="has stalled cases")
    if sweep.r_ex and sweep.r_ex > 0:
        _circle(ax, sweep.r_ex, color=_COLOURS[2], lw=1.0, ls="-", label=f"accessible disc $R_{{ex}}$ = {sweep.r_ex:g} m")
    _circle(ax, sweep.reach, color="k", lw=0.8, ls=":", label=f"full reach {sweep.reach:g} m")
    ax.plot(0, 0, "s", color="k", ms=3, label="joint 1")
    sel = sweep["law"] == law
    inside = sel & (sweep["region"] == "inside")
    ok_in = int((inside & (sweep["outcome"] == "reached")).sum())
    ax.set_title(f"{law}: {int(sel.sum())} cases\ninside the disc {ok_in}/{int(inside.sum())} reached", pad=3)
    lim = 1.08 * sweep.reach
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel(r"target $x$ in {A} [m]")
    starts = int(np.median(n))
    if kind == "grid":
        return im, f"cells: the target grid's {dx:.3g} x {dy:.3g} m, {starts} starts each"
    return im, f"one marker per target (random targets, {starts} starts each)"


def _spatial_sweep_axes(fig, sweep, cmap):
    """Per law (rows) and z level of the target grid (columns): the success rate per target."""
    per = {law: _per_target(sweep, law, ["target_A_x_m", "target_A_y_m", "target_A_z_m"]) for law in sweep.laws}
    zs = np.unique(np.concatenate([u[:, 2] for u, *_ in per.values()]))
    levels = [z for z in zs if sum((u[:, 2] == z).sum() for u, *_ in per.values()) >= 2 * len(sweep.laws)]
    if not levels:
        raise ValueError(f"{sweep.source}: no grid of targets (a z level shared by two or more targets) to map")
    axes = fig.subplots(len(sweep.laws), len(levels), squeeze=False, sharex=True, sharey=True)
    lim, im = 1.08 * sweep.reach, None
    for i, law in enumerate(sweep.laws):
        uniq, n, ok, st = per[law]
        for j, z in enumerate(levels):
            ax = axes[i][j]
            s = uniq[:, 2] == z
            im = ax.scatter(uniq[s, 0], uniq[s, 1], c=ok[s] / n[s], cmap=cmap, vmin=0, vmax=1, s=22, lw=0.3,
                            edgecolors="0.3")
            stalled = s & (st > 0)
            ax.plot(uniq[stalled, 0], uniq[stalled, 1], ".", color="k", ms=2, label="has stalled cases")
            if abs(z) < sweep.reach:
                _circle(ax, math.sqrt(sweep.reach ** 2 - z * z), color="k", lw=0.8, ls=":",
                        label=f"reach sphere {sweep.reach:g} m")
            ax.plot(0, 0, "s", color="k", ms=3)
            ax.set_title(f"{law}\nz = {z:g} m: {int(ok[s].sum())}/{int(n[s].sum())} reached", pad=2)
            ax.set_aspect("equal")
            ax.set_xlim(-lim, lim)
            ax.set_ylim(-lim, lim)
        axes[i][0].set_ylabel(r"target $y$ in {A} [m]")
    for ax in axes[-1]:
        ax.set_xlabel(r"target $x$ in {A} [m]")
    return axes, im, f"one marker per grid target, z levels of the grid; {int(np.median(per[sweep.laws[0]][1]))} starts each"


def sweep_map(sweep, out=None, width="double", dpi=300):
    """The sweep's success rate over the target plane of frame {A}, one panel per law side
    by side: for a target grid, cells of the grid's own spacing; for random targets, one
    marker per target (no binning); targets with stalled cases dotted; the accessible disc
    R_ex of eq. (10) and the full reach of the robot actually swept (the CSV's r_ex_m and
    reach_m); the legend below the data. Spatial sweeps: a panel per law and z level."""
    sweep = load_sweep(sweep)
    cmap = "cividis"  # monotonic in lightness: the rate reads in grey scale
    w = _width_in(width)
    with figure_style():
        if sweep.spatial:
            levels = max(1, len(np.unique(sweep["target_A_z_m"])))
            fig = plt.figure(figsize=(w, min(9.0, w / min(levels, 5) * len(sweep.laws) + 0.8)),
                             constrained_layout=True)
            axes, im, caption = _spatial_sweep_axes(fig, sweep, cmap)
            axes = axes.ravel()
        else:
            fig, axes = plt.subplots(1, len(sweep.laws), figsize=(w, w / len(sweep.laws) * 1.05 + 0.6),
                                     squeeze=False, sharey=True, constrained_layout=True)
            axes = axes[0]
            for ax, law in zip(axes, sweep.laws):
                im, caption = _planar_sweep_panel(ax, sweep, law, cmap)
            axes[0].set_ylabel(r"target $y$ in {A} [m]")
        cb = fig.colorbar(im, ax=list(axes), shrink=0.85, pad=0.01)
        cb.set_label("success rate over the starts")
        handles, labels = axes[0].get_legend_handles_labels()
        # below the panels, off the data (savefig's tight box takes it in)
        fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=min(4, len(labels)), fontsize=6)
        fig.suptitle(f"{os.path.basename(sweep.source)}: {len(sweep)} cases; {caption}", fontsize=7)
        _save(fig, out, dpi)
    return fig


# ---------------------------------------------------------------- animation
def _frame_indices(run, fps, speedup):
    times = np.arange(run.t[0], run.t[-1] + 1e-9 * max(1.0, abs(run.t[-1])), speedup / fps)
    idx = np.clip(np.searchsorted(run.t, times - 1e-9), 0, len(run) - 1)
    return idx


def _writer(out, fps):
    ext = os.path.splitext(out)[1].lower()
    if ext == ".gif":
        return animation.PillowWriter(fps=fps)
    if ext == ".mp4":
        if not animation.writers.is_available("ffmpeg") or shutil.which("ffmpeg") is None:
            raise RuntimeError(f"{out}: MP4 needs ffmpeg, which is not installed (Debian: apt-get install ffmpeg); "
                               "write a .gif instead")
        return animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    raise ValueError(f"{out}: an animation is a .gif or an .mp4")


def _planar_scene(ax, run, geo):
    """Static parts and the artists animate() updates, for a planar run."""
    pts = np.hstack([_planar_chain(run, i) for i in range(0, len(run), max(1, len(run) // 200))])
    lo, hi = pts.min(axis=1) - 0.4, pts.max(axis=1) + 0.4
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.grid(True)
    ax.plot(run["ee_x_m"], run["ee_y_m"], color="0.85", ls="-", lw=0.8, zorder=1)
    base = ax.fill([0], [0], color="0.7", lw=0.5, ls="-", ec="0.2", zorder=2)[0]
    links, = ax.plot([], [], "-o", color="k", lw=2.0, ms=3.5, zorder=4, solid_capstyle="round")
    path, = ax.plot([], [], color=_COLOURS[2], ls="-", lw=1.2, zorder=3)
    target, = ax.plot([], [], "x", color=BUDGET_COLOUR, ms=6, mew=1.5, zorder=5)
    ax.set_xlabel(r"$x$ [m]")
    ax.set_ylabel(r"$y$ [m]")

    def update(i):
        p = _planar_chain(run, i)
        outline = _base_outline(geo, run["base_x_m"][i], run["base_y_m"][i], math.radians(run["base_phi_deg"][i]))
        if outline is None:
            outline = np.array([[run["base_x_m"][i], p[0, 0]], [run["base_y_m"][i], p[1, 0]]])
        base.set_xy(outline.T)
        links.set_data(p[0], p[1])
        path.set_data(run["ee_x_m"][: i + 1], run["ee_y_m"][: i + 1])
        if "target_x_m" in run and math.isfinite(run["target_x_m"][i]):
            target.set_data([run["target_x_m"][i]], [run["target_y_m"][i]])
        else:
            target.set_data([], [])
        return [base, links, path, target]

    return update


def _spatial_scene(ax, run, geo, urdf):
    ee = run.end_effector()
    xyz = np.stack([run[c] for c in ee])
    base = np.stack([run["base_" + a + "_m"] for a in "xyz"])
    _equal_3d(ax, np.stack([xyz, base]))
    ax.plot(*xyz, color="0.85", ls="-", lw=0.8)
    links = [ax.plot([], [], [], color="k", ls="-", lw=1.8)[0]]
    path = ax.plot([], [], [], color=_COLOURS[2], ls="-", lw=1.2)[0]
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    skeleton = _spatial_skeleton(run, geo, urdf)
    if skeleton:
        links = [ax.plot([], [], [], color="k", ls="-", lw=1.8)[0] for _ in skeleton(0)]

    def update(i):
        segs = skeleton(i) if skeleton else [np.column_stack([base[:, i], xyz[:, i]])]
        for ln, s in zip(links, segs):
            ln.set_data(s[0], s[1])
            ln.set_3d_properties(s[2])
        path.set_data(xyz[0, : i + 1], xyz[1, : i + 1])
        path.set_3d_properties(xyz[2, : i + 1])
        return links + [path]

    return update


def animate(run, out, urdf=None, fps=15, speedup=2.0, width=4.0, dpi=100):
    """Writes the robot moving over the run to @p out (``.gif`` through Pillow, ``.mp4``
    through ffmpeg), with the time, the phase and the base attitude readout. One frame per
    @p speedup / @p fps seconds of simulated time; returns the number of frames. @p urdf:
    as for strobe()."""
    run = load_run(run)
    out = os.fspath(out)
    if not (fps > 0 and speedup > 0):
        raise ValueError(f"fps and speedup must be positive, got {fps} and {speedup}")
    writer = _writer(out, fps)
    u = urdf if urdf is not None else _sibling_urdf(run.source)
    geo = robot_geometry(u) if u is not None else None
    idx = _frame_indices(run, fps, speedup)
    att = run.attitude_deg()
    with figure_style():
        w = _width_in(width)
        fig = plt.figure(figsize=(w, w * 0.85))
        if run.spatial:
            ax = fig.add_subplot(projection="3d")
            update = _spatial_scene(ax, run, geo, u)
        else:
            ax = fig.add_subplot()
            fig.subplots_adjust(left=0.13, right=0.98, bottom=0.11, top=0.98)
            update = _planar_scene(ax, run, geo)
        label = ax.text2D if run.spatial else ax.text
        info = label(0.02, 0.98, "", transform=ax.transAxes, va="top", ha="left", fontsize=7, family="monospace")
        what = "rotation" if run.spatial else "|phi_b|"

        def frame(k):
            i = idx[k]
            info.set_text(f"t = {run.t[i]:6.2f} s   phase {run.phase[i]}\nbase {what} = {att[i]:.2e} deg")
            return update(i) + [info]

        anim = animation.FuncAnimation(fig, frame, frames=len(idx), blit=False)
        tmp = os.path.join(os.path.dirname(os.path.abspath(out)), "." + os.path.basename(out) + ".tmp" +
                           os.path.splitext(out)[1])
        try:
            anim.save(tmp, writer=writer, dpi=dpi)
            os.replace(tmp, out)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
            plt.close(fig)
    return len(idx)


# ---------------------------------------------------------------- command line
_EPILOG = """outputs (PREFIX: -o, default the CSV path without .csv; EXT: --format):
  a run:      PREFIX-timeline.EXT  attitude (log scale, budget), wheel torque (when used),
                                   joint angles, end-effector error (log scale), phases shaded
              PREFIX-strobe.EXT    the robot at instants of every phase, end-effector path by time,
                                   target, accessible disc of eq. (10)
  --animate:  -o OUT.gif or OUT.mp4 (MP4 needs ffmpeg)
  a sweep:    PREFIX-map.EXT       success rate per target and law, R_ex and reach of the robot swept

examples:
  python3 -m rnsim.plot models/plans/capture.csv --format pdf --width single
  python3 -m rnsim.plot models/plans/capture.csv --animate -o capture.gif --speedup 3
  python3 -m rnsim.plot models/sweeps/paper-map.csv --format svg"""


def _parser(prog):
    p = argparse.ArgumentParser(prog=prog, description="Figures and animations of an rnsim "
                                "run (trajectory CSV or .npy) or sweep (sweep CSV), for papers and talks.",
                                epilog=_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data", help="trajectory CSV or .npy written by rnsim, or a sweep CSV")
    p.add_argument("-o", "--output", help="output prefix (with --animate: the .gif or .mp4 file)")
    p.add_argument("--format", choices=("pdf", "svg", "png"), default="png", help="figure format (png)")
    p.add_argument("--dpi", type=int, default=200, help="resolution of PNGs and of rasterised parts [dots/in] (200)")
    p.add_argument("--width", default="double", help="single (3.5 in) or double (7.16 in) column, or inches (double)")
    p.add_argument("--urdf", help="the robot's URDF for the drawings (default: the model of the plan next to the CSV)")
    p.add_argument("--frames", type=int, default=6, help="robot drawings per phase in the strobe view (6)")
    p.add_argument("--panels", default=",".join(DEFAULT_PANELS),
                   help=f"timeline panels, comma-separated, from {','.join(PANELS)} ({','.join(DEFAULT_PANELS)})")
    p.add_argument("--attitude-budget", type=float, default=0.05, help="attitude budget to draw [deg] (0.05)")
    p.add_argument("--wheel-limit", type=float, help="wheel torque limit to draw [N m] (default: the saturation level)")
    p.add_argument("--sweep", action="store_true", help="the data is a sweep CSV (detected from its header anyway)")
    p.add_argument("--animate", action="store_true", help="write an animation of the run to -o OUT.gif|OUT.mp4")
    p.add_argument("--fps", type=float, default=15, help="animation frames per second (15)")
    p.add_argument("--speedup", type=float, default=2.0, help="simulated seconds per second of animation (2)")
    return p


def _is_sweep(path):
    if path.endswith(".npy"):
        return False
    with open(path, newline="") as f:
        head = next(csv.reader(f), [])
    return "outcome" in head


def _run_cli(a):
    if not os.path.exists(a.data):
        raise FileNotFoundError(f"{a.data}: no such file")
    prefix = a.output or os.path.splitext(a.data)[0]
    outdir = os.path.dirname(os.path.abspath(prefix if not a.animate else a.output or "."))
    if not os.path.isdir(outdir):
        raise FileNotFoundError(f"{outdir}: the output directory does not exist")
    try:
        width = a.width if a.width in WIDTHS else _width_in(float(a.width))
    except ValueError:
        raise ValueError(f"--width: single, double or a width in inches, got {a.width!r}") from None
    if a.sweep or _is_sweep(a.data):
        out = f"{prefix}-map.{a.format}"
        s = load_sweep(a.data)
        plt.close(sweep_map(s, out, width=width, dpi=a.dpi))
        extra = f"R_ex = {s.r_ex:g} m, " if s.r_ex is not None else ""
        return [f"{out} ({extra}full reach = {s.reach:g} m)"]
    run = load_run(a.data)
    if a.animate:
        if not a.output:
            raise ValueError("--animate needs -o OUT.gif or -o OUT.mp4")
        n = animate(run, a.output, urdf=a.urdf, fps=a.fps, speedup=a.speedup)
        return [f"{a.output} ({n} frames at {a.fps:g} fps, {a.speedup:g}x real time)"]
    panels = [p.strip() for p in a.panels.split(",") if p.strip()]
    outs = [f"{prefix}-timeline.{a.format}", f"{prefix}-strobe.{a.format}"]
    plt.close(timeline(run, outs[0], panels=panels, width=width, budget_deg=a.attitude_budget,
                       wheel_limit=a.wheel_limit, dpi=a.dpi))
    plt.close(strobe(run, outs[1], urdf=a.urdf, frames=a.frames, width=width, dpi=a.dpi))
    return outs


def main(argv=None, prog="python3 -m rnsim.plot"):
    """``python3 -m rnsim.plot``: see --help. Returns the exit status (0 ok, 1 an error, with
    a one-line message on stderr)."""
    a = _parser(prog).parse_args(argv)
    try:
        for line in _run_cli(a):
            print(line)
    except (ValueError, OSError, RuntimeError, KeyError) as e:
        msg = e.args[0] if isinstance(e, KeyError) and e.args else str(e)
        print(f"{prog}: {msg}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
