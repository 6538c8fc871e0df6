"""rnsim.plot (issue 16): every figure kind rendered from the shipped plans' runs and from
sweep outputs into a temporary directory, the files checked (valid PDF/SVG/PNG/GIF, the
expected panels and frames), the sweep map's circles against the sweep's own R_ex and reach
for a robot other than the paper's, and the command line's errors."""
import math
import subprocess
import sys

import matplotlib
import numpy as np
import pytest

import rnsim
import rnsim.plot as rp
from conftest import CASES, CLI, MODELS

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PLANS = sorted((MODELS / "plans").glob("*.yaml"))
MAGIC = {".pdf": b"%PDF-", ".png": b"\x89PNG\r\n\x1a\n", ".gif": b"GIF89a"}


def run_cli(*args, cwd=None):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, cwd=cwd)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Every shipped plan's trajectory CSV (the CLI's), by plan name."""
    d = tmp_path_factory.mktemp("runs")
    out = {}
    for plan in PLANS:
        csv = d / (plan.stem + ".csv")
        r = run_cli(plan, "-q", "-o", csv)
        assert r.returncode in (0, 5), r.stderr  # 5: a constraint violated (stall.yaml shows one)
        out[plan.stem] = csv
    return out


def check_file(path):
    data = path.read_bytes()
    assert len(data) > 1000, path
    if path.suffix == ".svg":
        assert b"<svg" in data[:2000], path
    else:
        assert data.startswith(MAGIC[path.suffix]), path


def visible_axes(fig, kind="2d"):
    axes = [a for a in fig.axes if a.get_visible() and a.get_label() != "<colorbar>"]
    return [a for a in axes if (a.name == "3d") == (kind == "3d")]


@pytest.mark.parametrize("plan", [p.stem for p in PLANS])
def test_every_shipped_plan_gives_a_timeline_and_a_strobe_view(runs, tmp_path, plan):
    run = rp.load_run(runs[plan])
    urdf = rp._sibling_urdf(str(MODELS / "plans" / (plan + ".csv")))  # the plan's own model
    assert urdf is not None and (MODELS / "plans" / urdf).exists()
    fig = rp.timeline(run, tmp_path / "t.png")
    expected = [p for p in rp.DEFAULT_PANELS if rp._has_panel(run, p)]
    assert len(visible_axes(fig)) == len(expected)
    assert "wheel" not in expected or run.wheel_columns()
    plt.close(fig)
    fig = rp.strobe(run, tmp_path / "s.png", urdf=urdf)
    assert len(visible_axes(fig, "3d" if run.spatial else "2d")) == len(run.spans)
    plt.close(fig)
    check_file(tmp_path / "t.png")
    check_file(tmp_path / "s.png")


def test_the_wheel_panel_appears_only_when_a_wheel_is_used(runs):
    with_wheel = rp.load_run(runs["capture"])  # phase II holds the attitude with the wheel
    without = rp.load_run(runs["compare_split"])
    assert with_wheel.wheel_columns() == ["tau_rw_Nm"]
    assert without.wheel_columns() == []
    labels = [a.get_ylabel() for a in rp.timeline(without).axes]
    assert not any("tau_{RW}" in lab for lab in labels)
    labels = [a.get_ylabel() for a in rp.timeline(with_wheel).axes]
    assert sum("tau_{RW}" in lab for lab in labels) == 1
    plt.close("all")


def test_the_attitude_panel_is_logarithmic_and_shows_the_reactionless_phases(runs):
    run = rp.load_run(runs["capture"])
    fig, ax = plt.subplots()
    rp.attitude(ax, run, budget_deg=0.05)
    assert ax.get_yscale() == "log"
    y = ax.lines[0].get_ydata()
    assert np.nanmax(y[: run.span_rows[0][1]]) < 1e-9  # phase I, reactionless: far below a linear axis's reach
    assert any(abs(line.get_ydata()[0] - 0.05) < 1e-15 for line in ax.lines[1:])  # the budget
    plt.close(fig)


@pytest.mark.parametrize("ext", [".pdf", ".svg", ".png"])
@pytest.mark.parametrize("width", ["single", "double"])
def test_formats_and_column_widths(runs, tmp_path, ext, width):
    out = tmp_path / ("capture" + ext)
    fig = rp.timeline(runs["capture"], out, width=width)
    assert fig.get_figwidth() == pytest.approx(rp.WIDTHS[width])
    plt.close(fig)
    check_file(out)


def test_a_result_from_python_plots_like_its_csv(runs, tmp_path):
    res = rnsim.run(str(MODELS / "plans" / "compare_split.yaml"))
    a, b = rp.load_run(res), rp.load_run(runs["compare_split"])
    assert a.spans == b.spans and a.joints == b.joints
    np.testing.assert_allclose(a["ee_error_m"], b["ee_error_m"], rtol=1e-9, atol=1e-15)
    plt.close(rp.strobe(res, tmp_path / "s.svg", urdf=MODELS / "paper_3r.urdf"))
    check_file(tmp_path / "s.svg")


def test_the_strobe_view_draws_the_base_and_the_disc_of_its_own_robot(runs):
    geo = rp.robot_geometry(MODELS / "paper_3r.urdf")
    b = geo["base"]  # no <visual>: the inertia-equivalent box of the 0.6 m, 1000 kg plate
    assert b["source"] == "inertia-equivalent box"
    np.testing.assert_allclose(sorted(b["size"]), [0.0, 0.6, 0.6], atol=1e-12)
    run = rp.load_run(runs["capture"])
    r_ex = rp.accessible_radius(rp._link_lengths(run))
    assert r_ex == pytest.approx(1.0, abs=1e-9)  # eq. (10): -1 + 1 + 1 m
    # the same as the library's accessible area, from the model instead of the run's joints
    assert r_ex == pytest.approx(rnsim.accessible_area(rnsim.load_urdf(str(MODELS / "paper_3r.urdf")))["radius"])
    fig = rp.strobe(run)  # the URDF from capture.yaml next to the CSV
    circles = [p for a in visible_axes(fig) for p in a.patches if isinstance(p, matplotlib.patches.Circle)]
    assert len(circles) == len(run.spans) and all(c.get_radius() == pytest.approx(r_ex) for c in circles)
    plt.close(fig)


def test_a_urdf_visual_box_is_the_base_drawn(tmp_path):
    urdf = tmp_path / "r.urdf"
    urdf.write_text((MODELS / "paper_3r.urdf").read_text().replace(
        '<link name="base">', '<link name="base"><visual><origin xyz="0.1 0 0"/><geometry><box size="0.8 0.4 0.2"/>'
        '</geometry></visual>', 1))
    b = rp.robot_geometry(urdf)["base"]
    assert b["source"] == "URDF <visual> box"
    outline = rp._base_outline(rp.robot_geometry(urdf), 1.0, 2.0, math.pi / 2)
    np.testing.assert_allclose(outline.min(axis=1), [1.0 - 0.2, 2.0 + 0.1 - 0.4], atol=1e-12)
    np.testing.assert_allclose(outline.max(axis=1), [1.0 + 0.2, 2.0 + 0.1 + 0.4], atol=1e-12)


def sweep_csv(tmp_path, case):
    out = tmp_path / (case + ".csv")
    r = run_cli("sweep", CASES / (case + ".yaml"), "-q", "-j", "1", "-o", out)
    assert r.returncode == 0, r.stderr
    return out


def test_the_sweep_map_draws_the_swept_robots_r_ex_and_reach(tmp_path):
    csv = sweep_csv(tmp_path, "other_robot_sweep")  # not the paper's robot: R_ex 0.5099 m, reach 2.5099 m
    sw = rp.load_sweep(csv)
    assert sw.r_ex == pytest.approx(0.509902, rel=1e-5) and sw.reach == pytest.approx(2.5099, rel=1e-4)
    fig = rp.sweep_map(sw, tmp_path / "m.pdf")
    ax = visible_axes(fig)[0]
    radius = {ln.get_label().split(" ")[0]: np.hypot(ln.get_xdata(), ln.get_ydata()).max() for ln in ax.lines}
    assert radius["accessible"] == pytest.approx(sw.r_ex, rel=1e-12)
    assert radius["full"] == pytest.approx(sw.reach, rel=1e-12)
    legend = fig.legends[0]  # outside the data: below the panels
    assert legend.get_bbox_to_anchor().y0 <= fig.bbox.y0 + 1e-9
    plt.close(fig)
    check_file(tmp_path / "m.pdf")


def test_a_grid_sweep_is_binned_on_its_own_grid(tmp_path):
    yaml = tmp_path / "grid.yaml"
    yaml.write_text((CASES / "small_sweep.yaml").read_text().split("targets:")[0].replace(
        "../../../models/", str(MODELS) + "/") + "targets:\n  grid: {x: [-2, 2, 5], y: [-1.5, 1.5, 4]}\n")
    out = tmp_path / "grid.csv"
    assert run_cli("sweep", yaml, "-q", "-j", "1", "-o", out).returncode == 0
    fig = rp.sweep_map(out)
    ax = visible_axes(fig)[0]
    mesh = [c for c in ax.collections if isinstance(c, matplotlib.collections.QuadMesh)][0]
    xy = mesh.get_coordinates()
    np.testing.assert_allclose(np.diff(xy[0, :, 0]), 1.0, atol=1e-12)  # cells of the grid's 1 m x 1 m
    np.testing.assert_allclose(np.diff(xy[:, 0, 1]), 1.0, atol=1e-12)
    assert mesh.get_array().size == 4 * 5  # one cell per grid target
    assert "cells: the target grid's 1 x 1 m" in fig._suptitle.get_text()
    plt.close(fig)


def test_random_targets_are_one_marker_each_and_a_spatial_sweep_maps_per_z_level(tmp_path):
    csv = sweep_csv(tmp_path, "small_sweep")
    fig = rp.sweep_map(csv)
    offsets = [c for c in visible_axes(fig)[0].collections if hasattr(c, "get_offsets")][0].get_offsets()
    sw = rp.load_sweep(csv)
    sel = sw["law"] == sw.laws[0]
    assert len(offsets) == len(np.unique(np.column_stack([sw["target_A_x_m"][sel], sw["target_A_y_m"][sel]]), axis=0))
    assert "one marker per target" in fig._suptitle.get_text()
    plt.close(fig)
    fig = rp.sweep_map(sweep_csv(tmp_path, "small_sweep3d"), tmp_path / "m3.png")
    assert all("z = " in a.get_title() for a in visible_axes(fig))
    plt.close(fig)
    check_file(tmp_path / "m3.png")


def test_the_shipped_spatial_sweep_output_maps(tmp_path):
    fig = rp.sweep_map(rp.load_sweep(MODELS.parent / "docs" / "results" / "sat7-reach.csv"), tmp_path / "sat7.png")
    assert len(visible_axes(fig)) == 2 * 4  # 2 laws x 4 z levels of its grid
    plt.close(fig)
    check_file(tmp_path / "sat7.png")


def short_run(tmp_path):
    plan = tmp_path / "short.yaml"
    plan.write_text(f"""name: short
model: {{urdf: {MODELS / 'paper_3r.urdf'}}}
initial: {{joints_deg: [0, 30, 60]}}
simulation: {{mode: kinematic, output_dt: 0.01}}
phases:
  - {{name: reach, duration: 2, controller: split_ptp, attitude_joints: 1, ramp_time: 0.5,
     goal: {{ee: [-0.5, 0.5], frame: A, tolerance: 0.001}}}}
""")
    csv = tmp_path / "short.csv"
    r = run_cli(plan, "-q", "-o", csv)
    assert r.returncode == 0, r.stderr
    return csv


def test_an_animation_of_a_two_second_run_has_the_expected_frames(tmp_path):
    from PIL import Image

    csv = short_run(tmp_path)
    n = rp.animate(csv, tmp_path / "a.gif", fps=10, speedup=1)
    assert n == 21  # t = 0, 0.1, ..., 2.0 s
    check_file(tmp_path / "a.gif")
    with Image.open(tmp_path / "a.gif") as im:
        assert im.n_frames == 21
    assert rp.animate(csv, tmp_path / "b.gif", fps=10, speedup=2) == 11
    if rp.shutil.which("ffmpeg") is None:
        with pytest.raises(RuntimeError, match="MP4 needs ffmpeg"):
            rp.animate(csv, tmp_path / "a.mp4")
        assert not (tmp_path / "a.mp4").exists()
    else:
        assert rp.animate(csv, tmp_path / "a.mp4", fps=10, speedup=1) == 21
        assert (tmp_path / "a.mp4").stat().st_size > 1000


def test_a_spatial_run_animates_with_its_robot(runs, tmp_path):
    run = rp.load_run(runs["capture3d"])
    n = rp.animate(run, tmp_path / "s.gif", urdf=MODELS / "sat7.urdf", fps=2, speedup=30)
    assert n == math.floor(run.t[-1] * 2 / 30 + 1e-9) + 1
    check_file(tmp_path / "s.gif")


def cli(*args):
    return subprocess.run([sys.executable, "-m", "rnsim.plot", *map(str, args)], capture_output=True, text=True)


def test_the_command_line_writes_what_it_says_and_fails_in_one_line(runs, tmp_path):
    r = cli(runs["capture"], "-o", tmp_path / "cap", "--format", "svg", "--width", "single")
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == [str(tmp_path / "cap-timeline.svg"), str(tmp_path / "cap-strobe.svg")]
    for f in r.stdout.split():
        check_file(tmp_path / f)
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,phase,theta_1_deg\n0,I,1\n0.1,I,1e\n")
    for args, msg in [((tmp_path / "nope.csv",), "nope.csv: no such file"),
                      ((bad,), "bad.csv:3: column theta_1_deg: '1e' is not a number"),
                      ((runs["capture"], "-o", tmp_path / "no" / "dir" / "x"), "the output directory does not exist"),
                      ((runs["capture"], "--width", "wide"), "--width: single, double or a width in inches, got 'wide'"),
                      ((runs["capture"], "--panels", "attitude,fun"), "unknown panel(s) ['fun']"),
                      ((runs["capture"], "--animate", "-o", tmp_path / "x.avi"), "x.avi: an animation is a .gif or an .mp4"),
                      ((MODELS / "paper_3r.urdf",), "not an rnsim trajectory CSV")]:
        r = cli(*args)
        assert r.returncode == 1, (args, r.stdout)
        assert msg in r.stderr and r.stderr.count("\n") == 1, (args, r.stderr)
    assert not list(tmp_path.glob(".*tmp*"))  # no half-written file left
