"""plan, plan_many, Result and Trajectory: equal to the CLI, deterministic, warm starts."""

import json

import numpy as np
import pytest

import manipopt
from conftest import SCENARIOS, run_cli

# Timings differ from run to run (timing_ms, and the *_ms of solve_breakdown); everything else
# in report.json must not.
TIMING = "timing_ms"


def without_timing(report):
    out = {k: v for k, v in report.items() if k != TIMING}
    if "solve_breakdown" in out:
        out["solve_breakdown"] = {k: v for k, v in out["solve_breakdown"].items()
                                  if not k.endswith("_ms")}
    return out


@pytest.mark.parametrize("scenario", ["fig3_goal_config", "fig4_table_obstacle",
                                      "ur10_reach_position", "panda_goal_config",
                                      "ur10_tip_line"])
def test_plan_equals_the_cli(scenario, tmp_path):
    path = SCENARIOS / f"{scenario}.yaml"
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    run_cli("solve", path, "--out", cli_dir, "--quiet")
    result = manipopt.plan(manipopt.Problem.from_yaml(path))
    result.write(py_dir)
    cli_report = json.loads((cli_dir / "report.json").read_text())
    assert without_timing(result.report) == without_timing(cli_report)
    assert set(result.report) == set(cli_report)
    assert result.ok == (cli_report["status"] == "solved")
    assert result.status == cli_report["status"]
    # (viewer.html holds report.json, whose timings differ.)
    for name in ("trajectory.csv", "trajectory.json", "manipulability.svg", "scene.json"):
        assert (py_dir / name).read_text() == (cli_dir / name).read_text(), name
    assert without_timing(json.loads((py_dir / "report.json").read_text())) == \
        without_timing(cli_report)


def test_a_tip_path_given_as_a_numpy_array():
    # The bundled line, as four timed points of an (N, 4) array.
    start = np.array([0.825303, 0.252023, 0.578485])
    times = np.linspace(0.0, 9.0, 4)
    points = np.column_stack([times, start + np.outer(times / 9.0, [0.0, -0.9, 0.0])])
    config = {
        "robot": {"urdf": "../robots/ur10.urdf"},
        "trajectory": {"support_states": 19, "qc": 1e-3},
        "start": {"position": [0.0, -1.3, 1.6, -1.9, 0.3, 0.0]},
        "end_effector_path": {"points": points},
        "output": {"dt": 0.01},
    }
    result = manipopt.plan(manipopt.Problem.from_dict(config, base_dir=SCENARIOS))
    tracking = result.report["path_tracking"]["optimized"]
    assert result.ok, result.report["requirements"]
    assert tracking["max_error"] <= 1e-3 and tracking["samples"] >= 900
    assert result.report["manipulability"]["optimized"]["avg"] > \
        1.5 * result.report["manipulability"]["initial"]["avg"]


def test_result_arrays_and_trajectory_sampling():
    problem = manipopt.Problem.from_yaml(SCENARIOS / "fig3_goal_config.yaml")
    result = manipopt.plan(problem)
    trajectory = result.trajectory
    assert trajectory.duration == pytest.approx(10.0)
    assert trajectory.dof == 6
    assert trajectory.positions.shape == trajectory.velocities.shape == (11, 6)
    assert trajectory.times.shape == (11,)
    assert trajectory.num_support_states == 11
    times_s, positions_s, velocities_s = trajectory.support_states
    np.testing.assert_array_equal(positions_s, trajectory.positions)
    times = np.linspace(0, 10, 7)
    q, qd, qdd = trajectory.sample(times)
    assert q.shape == qd.shape == qdd.shape == (7, 6)
    np.testing.assert_allclose(q[0], problem.get("start.position"), atol=1e-6)
    np.testing.assert_allclose(q[-1], problem.get("goal.position"), atol=1e-6)
    q1, qd1, qdd1 = trajectory.sample(5.0)
    assert q1.shape == (6,)
    np.testing.assert_array_equal(q1, q[3])
    # Support states are interpolated exactly.
    q_support, qd_support, _ = trajectory.sample(trajectory.times)
    np.testing.assert_allclose(q_support, trajectory.positions, atol=1e-12)
    np.testing.assert_allclose(qd_support, trajectory.velocities, atol=1e-12)
    # The dense samples are the CSV's rows; m(t) equals the robot's.
    samples = result.samples
    assert samples["q"].shape == (len(samples["t"]), 6)
    np.testing.assert_allclose(problem.robot.manipulability(samples["q"]),
                               samples["manipulability"], rtol=1e-12)
    assert samples["clearance"].shape == (0,)
    assert result.initial_trajectory.positions.shape == (11, 6)
    with pytest.raises(manipopt.Error):
        trajectory.sample([0.0, np.nan])
    with pytest.raises(manipopt.Error):
        trajectory.sample("soon")


def test_warm_start_from_a_previous_result():
    problem = manipopt.Problem.from_yaml(SCENARIOS / "fig3_goal_config.yaml")
    first = manipopt.plan(problem)
    again = manipopt.plan(problem, initial=first)
    assert again.ok
    assert again.report["iterations"] < first.report["iterations"]
    assert again.report["manipulability"]["optimized"]["avg"] == pytest.approx(
        first.report["manipulability"]["optimized"]["avg"], rel=1e-3)
    # A user's own trajectory works too.
    own = manipopt.Trajectory(first.trajectory.times, first.trajectory.positions,
                              first.trajectory.velocities)
    assert manipopt.plan(problem, initial=own).ok
    with pytest.raises(manipopt.Error, match="initial"):
        manipopt.plan(problem, initial=manipopt.Trajectory([0.0, 1.0], np.zeros((2, 5)),
                                                           np.zeros((2, 5))))
    with pytest.raises(manipopt.Error, match="initial"):
        manipopt.plan(problem, initial="yesterday's plan")


def test_plan_many_equals_planning_one_by_one():
    problems = [manipopt.Problem.from_yaml(SCENARIOS / "fig3_goal_config.yaml",
                                           overrides={"manipulability.covariance": c})
                for c in (1e-4, 2e-4, 4e-4)]
    problems.append(manipopt.Problem.from_yaml(SCENARIOS / "fig4_table_obstacle.yaml"))
    one_by_one = [manipopt.plan(p) for p in problems]
    for threads in (1, 2, 3):
        together = manipopt.plan_many(problems, threads=threads)
        assert len(together) == len(problems)
        for a, b in zip(one_by_one, together):
            assert without_timing(a.report) == without_timing(b.report)
            np.testing.assert_array_equal(a.trajectory.positions, b.trajectory.positions)
            np.testing.assert_array_equal(a.samples["q"], b.samples["q"])
    # One problem planned by several threads at once shares its planner (and collision scene).
    same = manipopt.plan_many([problems[-1]] * 4, threads=2)
    for b in same:
        assert without_timing(b.report) == without_timing(one_by_one[-1].report)
    assert manipopt.plan_many([]) == []
    with pytest.raises(manipopt.Error, match="threads"):
        manipopt.plan_many(problems, threads=0)
    with pytest.raises(manipopt.Error, match="problems"):
        manipopt.plan_many([problems[0], "not a problem"])


def test_a_plan_time_error_names_the_config_line():
    # A tip position out of reach: found while planning (inverse kinematics), located like the
    # CLI locates it.
    path = SCENARIOS / "ur10_reach_position.yaml"
    problem = manipopt.Problem.from_yaml(path, overrides={"goal.end_effector": [5.0, 0.0, 0.0]})
    with pytest.raises(manipopt.Error) as info:
        manipopt.plan(problem)
    assert "goal.end_effector" in str(info.value)
    with pytest.raises(manipopt.Error) as many:
        manipopt.plan_many([manipopt.Problem.from_yaml(path), problem], threads=2)
    assert str(many.value) == str(info.value)


def test_view_writes_the_viewer_of_a_result(tmp_path):
    result = manipopt.plan(manipopt.Problem.from_yaml(SCENARIOS / "fig4_table_obstacle.yaml"))
    page = manipopt.view(result, tmp_path / "out")
    assert page == tmp_path / "out" / "viewer.html"
    text = page.read_text(encoding="utf-8")
    assert '<script type="importmap">' in text and 'id="manipopt-data"' in text
    scene = json.loads((tmp_path / "out" / "scene.json").read_text())
    assert scene["format"] == "manipopt.scene/1" and scene["obstacles"]
    # Each frame's joint angles are the samples'.
    q = result.samples["q"]
    for frame in scene["frames"]:
        assert frame["q"] == list(q[frame["row"]])
    # A temporary folder by default; output.viewer: false is an error here.
    assert manipopt.view(result).is_file()
    off = manipopt.plan(manipopt.Problem.from_yaml(SCENARIOS / "fig3_goal_config.yaml",
                                                   overrides={"output.viewer": False}))
    with pytest.raises(ValueError, match="output.viewer"):
        manipopt.view(off, tmp_path / "off")
