"""The Table I baselines and harness from Python equal the CLI's."""

import json
import subprocess

import numpy as np
import pytest

import manipopt
from conftest import BENCH, ROBOTS, SCENARIOS, run_cli

TABLE1 = SCENARIOS / "table1_reach_ur10.yaml"


@pytest.mark.parametrize("name", ["zhang_qp", "chiaverini_dls"])
def test_baselines_equal_solve_with_planner_set(name, tmp_path):
    result = getattr(manipopt.baselines, name)(manipopt.Problem.from_yaml(TABLE1))
    cli = json.loads(run_cli("solve", TABLE1, "--set", f"planner={name}", "--out", tmp_path,
                             "--json").stdout)
    assert result.report["method"] == name == cli["method"]
    assert result.report["iterations"] == cli["iterations"]
    assert result.report["manipulability"] == cli["manipulability"]


def test_random_starts_are_the_harness_starts():
    robot = manipopt.Robot.from_urdf(ROBOTS / "ur10.urdf")
    starts = manipopt.bench.random_starts(robot, count=3, seed=1)
    assert starts.shape == (3, 6)
    np.testing.assert_array_equal(starts, manipopt.bench.random_starts(robot, count=3, seed=1))
    # The bundled Table I scenario starts from the first of seed 1's starts.
    np.testing.assert_allclose(starts[0], manipopt.Problem.from_yaml(TABLE1).get("start.position"),
                               rtol=0, atol=1e-15)


def test_table1_equals_manipopt_bench(tmp_path):
    table = manipopt.bench.table1(problems=2, methods=["gp_interp", "zhang_qp"])
    assert [row["method"] for row in table["summary"]] == ["gp_interp", "zhang_qp"]
    assert len(table["outcomes"]) == 4
    assert table["markdown"].count("\n") >= 3
    out = tmp_path / "bench"
    # The CLI on two threads: the same rows.
    subprocess.run([BENCH, "table1", "--problems", "2", "--methods", "gp_interp,zhang_qp",
                    "--out", str(out), "--jobs", "2"], check=True, capture_output=True)
    columns = ["method", "m_avg", "m_min", "m_max", "vel_max", "vel_avg", "solved", "problems"]
    cli_rows = [dict(zip(table["csv"].splitlines()[0].split(","), line.split(",")))
                for line in (out / "table1.csv").read_text().splitlines()[1:]]
    py_rows = [dict(zip(table["csv"].splitlines()[0].split(","), line.split(",")))
               for line in table["csv"].splitlines()[1:]]
    assert [{k: r[k] for k in columns} for r in py_rows] == \
        [{k: r[k] for k in columns} for r in cli_rows]
    parallel = manipopt.bench.table1(problems=2, methods=["gp_interp", "zhang_qp"], jobs=2)
    strip = [{k: v for k, v in o.items() if not k.startswith("time")} for o in table["outcomes"]]
    assert [{k: v for k, v in o.items() if not k.startswith("time")}
            for o in parallel["outcomes"]] == strip
    with pytest.raises(manipopt.Error, match="methods"):
        manipopt.bench.table1(problems=1, methods=["teleport"])
    with pytest.raises(manipopt.Error, match="jobs"):
        manipopt.bench.table1(problems=1, jobs=0)
