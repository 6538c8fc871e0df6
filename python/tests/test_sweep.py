"""Sweeps from Python: the CLI's rows, deterministic for any jobs, interruptible."""
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import rnsim
from conftest import CASES, CLI, MODELS

SMALL = str(CASES / "small_sweep.yaml")


def test_jobs_1_and_2_identical_and_equal_to_the_cli(tmp_path):
    a = rnsim.sweep(SMALL, jobs=1)
    b = rnsim.sweep(SMALL, jobs=2)
    assert a.csv_text() == b.csv_text() and len(a) == 40
    subprocess.run([CLI, "sweep", SMALL, "-q", "-j", "2", "-o", str(tmp_path / "s.csv"),
                    "--summary", str(tmp_path / "s.txt")], check=True)
    assert a.csv_text() == (tmp_path / "s.csv").read_text()
    assert a.summary == (tmp_path / "s.txt").read_text()
    assert set(a["outcome"]) <= {"reached", "stalled", "timeout", "failed"}
    assert a["case"].tolist() == list(range(40)) and a["final_error_m"].dtype == float


def test_shards_partition_the_sweep():
    full = rnsim.sweep(SMALL, jobs=2)
    parts = [rnsim.sweep(SMALL, jobs=2, shard=(k, 3)) for k in (1, 2, 3)]
    ids = sorted(np.concatenate([p["case"] for p in parts]).tolist())
    assert ids == full["case"].tolist()
    assert set(parts[1]["shard"]) == {"2/3"}
    with pytest.raises(ValueError, match="shard"):
        rnsim.sweep(SMALL, shard=(4, 3))


def test_sweep_from_dict_and_errors():
    spec = {"model": {"urdf": str(MODELS / "paper_3r.urdf")}, "time_limit": 0.2, "sample_dt": 0.1,
            "laws": [{"controller": "split_ptp"}], "starts": {"random": {"count": 2}},
            "targets": {"random": {"count": 2}}}
    assert len(rnsim.sweep(spec, jobs=1)) == 4
    with pytest.raises(rnsim.PlanError, match="must be between 1 and 100000000, got '1e300'") as e:
        rnsim.load_sweep(str(CASES / "sweep_count_huge.yaml"))
    assert e.value.line == 3


def test_keyboard_interrupt_during_a_long_sweep():
    spec = {"model": {"urdf": str(MODELS / "paper_3r.urdf")}, "laws": [{"controller": "split_ptp"}],
            "starts": {"random": {"count": 1000}}, "targets": {"random": {"count": 1000}}}
    threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        rnsim.sweep(spec, jobs=2)
    assert time.monotonic() - t0 < 10


def test_the_gil_is_released_during_a_sweep():
    """Another Python thread runs while C++ simulates (with the GIL held it would not)."""
    done = threading.Event()
    result = []
    # 400 cases: long enough (~0.2 s) for the loop below to tick many times
    spec = {"model": {"urdf": str(MODELS / "paper_3r.urdf")}, "time_limit": 30,
            "laws": [{"controller": "split_ptp"}, {"controller": "far_transpose", "kv": 10}],
            "starts": {"random": {"count": 40, "seed": 7}, "exclude": {"joint": 3, "min_abs_deg": 10, "max_abs_deg": 170}},
            "targets": [{"random": {"count": 3, "seed": 2, "region": "inside"}},
                        {"random": {"count": 2, "seed": 3, "region": "between"}}]}
    t = threading.Thread(target=lambda: (result.append(rnsim.sweep(spec, jobs=1)), done.set()))
    t0 = time.monotonic()
    t.start()
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    elapsed_ms = 1000 * (time.monotonic() - t0)
    t.join()
    # with the GIL held for the whole sweep this loop would barely tick at all
    assert len(result[0]) == 400 and ticks >= 0.25 * elapsed_ms and ticks >= 20, (ticks, elapsed_ms)


def test_a_spatial_sweep_through_the_same_api(tmp_path):
    path = str(CASES / "small_sweep3d.yaml")
    plan = rnsim.load_sweep(path)
    assert plan.backend == "spatial" and plan.case_count == 40
    assert isinstance(plan.model, rnsim.spatial.Model) and plan.model.nj == 7
    a = rnsim.sweep(path, jobs=2)
    assert len(a) == 40 and a["target_A_z_m"].dtype == float
    assert "r_ex_m" not in a.columns and set(a["region"]) <= {"inside", "outside"}
    assert (a["max_attitude_deg"] < 1e-6).all()  # reactionless: the base does not turn
    subprocess.run([CLI, "sweep", path, "-q", "-j", "1", "-o", str(tmp_path / "s.csv")], check=True)
    assert a.csv_text() == (tmp_path / "s.csv").read_text()
