"""The examples in docs/examples/python run, and the Dask sweep equals a sequential run."""

import csv
import os
import subprocess
import sys

from conftest import SOURCE

EXAMPLES = SOURCE / "docs" / "examples" / "python"


def run_example(name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                          capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    return done


def test_plot_example_writes_the_figure(tmp_path):
    out = tmp_path / "fig3.png"
    run_example("plot_manipulability.py", SOURCE / "configs/scenarios/fig3_goal_config.yaml",
                "--out", out, "--set", "trajectory.support_states=21")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_replanning_example_stays_solved():
    done = run_example("replan.py", "--cycles", "3")
    lines = done.stdout.splitlines()
    assert len(lines) == 4 and all(line.endswith("solved") for line in lines)


def read_rows(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in row.items() if k != "time_ms"} for row in csv.DictReader(f)]


def test_dask_sweep_equals_a_sequential_run(tmp_path):
    on_dask, here = tmp_path / "dask.csv", tmp_path / "sequential.csv"
    run_example("dask_sweep.py", "--workers", "2", "--problems", "6", "--out", on_dask)
    run_example("dask_sweep.py", "--sequential", "--problems", "6", "--out", here)
    rows = read_rows(on_dask)
    assert len(rows) == 12  # 6 starts × 2 covariances
    assert rows == read_rows(here)
    assert not list(tmp_path.glob("*.partial"))
