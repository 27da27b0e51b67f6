"""Problem: the YAML schema from a file or a dict, keys read and set, errors as the CLI's."""

import json

import numpy as np
import pytest

import manipopt
from conftest import SCENARIOS, run_cli

FIG3 = SCENARIOS / "fig3_goal_config.yaml"


def fig3_dict():
    # The same tree the file holds, with the robot path made absolute.
    config = manipopt.Problem.from_yaml(FIG3).config
    config["robot"]["urdf"] = str((SCENARIOS / config["robot"]["urdf"]).resolve())
    return config


def test_from_yaml_and_from_dict_give_the_cli_plan(tmp_path):
    cli = json.loads(run_cli("solve", FIG3, "--out", tmp_path, "--json").stdout)
    for problem in (manipopt.Problem.from_yaml(FIG3), manipopt.Problem.from_dict(fig3_dict())):
        report = manipopt.plan(problem).report
        assert report["iterations"] == cli["iterations"]
        assert report["manipulability"] == cli["manipulability"]
        assert report["status"] == cli["status"] == "solved"


def test_from_dict_resolves_relative_paths_against_base_dir():
    config = manipopt.Problem.from_yaml(FIG3).config
    problem = manipopt.Problem.from_dict(config, base_dir=SCENARIOS)
    assert problem.robot.name == "ur10"
    with pytest.raises(manipopt.Error, match="robot.urdf"):
        manipopt.Problem.from_dict(config, base_dir="/nonexistent")


def test_overrides_are_the_cli_set():
    problem = manipopt.Problem.from_yaml(FIG3, overrides={"trajectory.support_states": 21,
                                                          "manipulability.covariance": 3e-4})
    assert problem.trajectory.support_states == 21
    assert problem["manipulability.covariance"] == 3e-4
    assert problem.overrides == {"trajectory.support_states": 21,
                                 "manipulability.covariance": 3e-4}
    # The CLI's own spelling works too.
    same = manipopt.Problem.from_yaml(FIG3, overrides=["trajectory.support_states=21",
                                                       "start.position=[0, -1.5, 0, 0, 0, 0]"])
    assert same.trajectory.support_states == 21
    assert same.get("start.position") == [0, -1.5, 0, 0, 0, 0]
    with pytest.raises(manipopt.Error, match="key.path=value"):
        manipopt.Problem.from_yaml(FIG3, overrides=["support_states"])
    with pytest.raises(manipopt.Error, match="overrides"):
        manipopt.Problem.from_yaml(FIG3, overrides=42)


def test_a_bad_override_raises_naming_the_key():
    with pytest.raises(manipopt.Error) as info:
        manipopt.Problem.from_yaml(FIG3, overrides={"manipulability.covariance": -1.0})
    assert info.value.key == "manipulability.covariance"
    assert "manipulability.covariance" in str(info.value)
    assert isinstance(info.value, ValueError)
    with pytest.raises(manipopt.Error, match="trajectory.no_such_key"):
        manipopt.Problem.from_yaml(FIG3, overrides={"trajectory.no_such_key": 1})
    with pytest.raises(manipopt.Error, match="start.position"):
        manipopt.Problem.from_yaml(FIG3, overrides={"start.position": [0.0, 1.0]})
    with pytest.raises(manipopt.Error, match="trajectory.duration"):
        manipopt.Problem.from_yaml(FIG3, overrides={"trajectory.duration": float("nan")})


def test_file_errors_name_the_file_and_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(FIG3.read_text().replace("support_states: 11", "support_states: -3"))
    bad.write_text(bad.read_text().replace("../robots/", str(SCENARIOS.parent / "robots") + "/"))
    with pytest.raises(manipopt.Error) as info:
        manipopt.Problem.from_yaml(bad)
    cli = run_cli("validate", bad, check=False)
    assert cli.returncode == 2
    assert str(info.value) == cli.stderr.strip().removeprefix("manipopt validate: ")
    assert info.value.file.endswith("bad.yaml") and info.value.line > 0
    with pytest.raises(manipopt.Error):
        manipopt.Problem.from_yaml(tmp_path / "missing.yaml")


def test_from_dict_errors_name_the_key():
    config = fig3_dict()
    config["trajectory"]["support_states"] = "many"
    with pytest.raises(manipopt.Error, match="trajectory.support_states") as info:
        manipopt.Problem.from_dict(config)
    # The dict has no lines: "<dict>: key: message".
    assert str(info.value).startswith("<dict>: trajectory.support_states: ")
    assert info.value.line == 0
    config = fig3_dict()
    config["surprise"] = 1
    with pytest.raises(manipopt.Error, match="surprise"):
        manipopt.Problem.from_dict(config)
    with pytest.raises(manipopt.Error):
        manipopt.Problem.from_dict([1, 2, 3])
    config = fig3_dict()
    config["start"]["position"] = np.zeros(6)  # NumPy arrays are lists
    assert manipopt.Problem.from_dict(config).get("start.position") == [0.0] * 6


def test_keys_are_attributes_that_validate_when_set():
    problem = manipopt.Problem.from_yaml(FIG3)
    assert problem.trajectory.duration == 10
    assert problem.robot.dof == problem.dof == 6
    problem.trajectory.support_states = 41
    assert problem.trajectory.support_states == 41
    assert repr(problem).endswith("41 support states>")
    problem["manipulability.covariance"] = 2e-4
    assert problem.get("manipulability.covariance") == 2e-4
    with pytest.raises(manipopt.Error, match="trajectory.support_states"):
        problem.trajectory.support_states = 1
    assert problem.trajectory.support_states == 41  # unchanged after a refused value
    # Keys not in the file read as the schema's defaults.
    assert problem.get("solver.max_iterations") == 200
    with pytest.raises(manipopt.Error, match="unknown"):
        problem.get("solver.warp_drive")
    with pytest.raises(AttributeError):
        problem.solver.warp_drive
    assert "trajectory" in dir(problem)


def test_copies_are_independent():
    problem = manipopt.Problem.from_yaml(FIG3)
    twin = problem.with_overrides({"trajectory.support_states": 21})
    assert twin.trajectory.support_states == 21
    assert problem.trajectory.support_states == 11


def test_defaults_are_typed_values_of_the_cpp_spec():
    problem = manipopt.Problem.from_yaml(FIG3)
    assert problem.get("initialization.candidates") == 3
    assert isinstance(problem.get("initialization.candidates"), int)
    assert problem.get("collision.epsilon") == 0.05
    assert problem.get("limits.retime") is True
    assert problem.get("manipulability.m_max") == "auto"
    assert problem.get("collision.self_collision") == "auto"
    assert problem.get("limits.max_acceleration") is None  # none by default


def test_overrides_follow_the_cli_rules_for_list_items():
    problem = manipopt.Problem.from_yaml(FIG3)
    # One past the end appends an item, as --set does; further out is refused the same way.
    problem.set("state_priors.0.index", 5)
    assert problem.config["state_priors"] == [{"index": 5}]
    with pytest.raises(manipopt.Error, match="list index out of range"):
        problem.set("state_priors.3.index", 5)


def test_setting_keys_one_by_one_loads_the_robot_once():
    problem = manipopt.Problem.from_yaml(FIG3)
    loads = manipopt._manipopt._robot_load_count()
    for k in range(100):
        problem.trajectory.support_states = 11 + k % 5
    assert manipopt._manipopt._robot_load_count() == loads
    assert problem.trajectory.support_states == 15


def test_a_geometry_key_refits_the_meshes_and_keeps_the_model():
    problem = manipopt.Problem.from_yaml(SCENARIOS / "example_arm_around_box.yaml")
    models = manipopt._manipopt._robot_load_count()
    geometries = manipopt._manipopt._geometry_load_count()
    problem.collision.fit.padding = 0.004
    assert manipopt._manipopt._robot_load_count() == models
    assert manipopt._manipopt._geometry_load_count() == geometries + 1
    problem.trajectory.support_states = 13  # the same geometry again: nothing read
    assert manipopt._manipopt._geometry_load_count() == geometries + 1
