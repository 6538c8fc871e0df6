"""`rnsim run -o RUN.npy`: the trajectory as a NumPy structured array, the CSV's columns
unformatted: every field equals the CSV's text once printed with %.10g (NaN where the CSV
field is empty), the phase field holds the phase names, and a run that fails writes
nothing."""
import csv
import subprocess

import numpy as np
import pytest

from conftest import CLI, MODELS


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def same_as_csv(npy_path, csv_path):
    a = np.load(npy_path)
    with open(csv_path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    assert list(a.dtype.names) == header
    assert a.shape == (len(rows),)
    for name, kind in a.dtype.fields.items():
        assert kind[0] == (np.dtype(f"<U{kind[0].itemsize // 4}") if name == "phase" else np.dtype("<f8")), name
    for r, row in enumerate(rows):
        rec = a[r]
        for i, text in enumerate(row):
            v = rec[i]
            if i == 1:
                assert v == text, (r, text)
            elif text == "":
                assert np.isnan(v), (r, header[i])
            else:
                assert "%.10g" % v == text, (r, header[i], v, text)
    return a


@pytest.mark.parametrize("plan", ["capture.yaml", "capture3d.yaml"])
def test_npy_holds_the_csv_values(plan, tmp_path):
    path = str(MODELS / "plans" / plan)
    p = cli(path, "-q", "-o", str(tmp_path / "run.csv"))
    assert p.returncode == 0, p.stderr
    p = cli(path, "-o", str(tmp_path / "run.npy"))
    assert p.returncode == 0, p.stderr
    a = same_as_csv(tmp_path / "run.npy", tmp_path / "run.csv")
    assert f"npy: {tmp_path / 'run.npy'} ({len(a)} rows)" in p.stdout
    assert len(set(a["phase"])) == 4
    assert np.all(np.diff(a["t_s"]) >= 0)  # a phase's last sample and the next one's first share t
    # full precision: the values are not their 10-digit text
    phi = a["joint1_rate_deg_s"]
    assert np.any(phi != np.array([float("%.10g" % v) for v in phi]))


def test_npy_phase_names_keep_utf8(tmp_path):
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        f"model: {{urdf: {MODELS / 'paper_3r.urdf'}}}\n"
        "initial: {joints_deg: [0, 30, 30]}\n"
        "simulation: {mode: kinematic, output_dt: 0.25}\n"
        "phases:\n"
        "  - {name: étape_1, duration: 0.5, controller: hold}\n"
        "  - {name: 第二, duration: 0.5, controller: hold}\n",
        encoding="utf-8",
    )
    p = cli(str(plan), "-q", "-o", str(tmp_path / "run.npy"))
    assert p.returncode == 0, p.stderr
    a = np.load(tmp_path / "run.npy")
    assert a.dtype["phase"] == np.dtype("<U7")
    assert list(a["phase"]) == ["étape_1"] * 3 + ["第二"] * 3


def test_failed_run_leaves_no_npy(tmp_path):
    bad = tmp_path / "plan.yaml"
    bad.write_text(
        f"model: {{urdf: {MODELS / 'paper_3r.urdf'}}}\n"
        "initial: {joints_deg: [0, 30, 30]}\n"
        "simulation: {mode: kinematic, output_dt: 0.5}\n"
        "integrator: {max_num_steps: 1, max_step: 1.0e-6}\n"
        "phases:\n"
        "  - {name: move, duration: 1, controller: joint_pd_quintic, joints: [1, 2, 3], goal: {joints_deg: [10, 40, 40]}}\n",
        encoding="utf-8",
    )
    out = tmp_path / "run.npy"
    p = cli(str(bad), "-q", "-o", str(out))
    assert p.returncode == 4, p.stderr
    assert not out.exists()
    assert list(tmp_path.iterdir()) == [bad]  # no temporary left either
