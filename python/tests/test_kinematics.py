"""Robot: kinematics equal the CLI's `inspect --json`, shapes and dtypes, batches, errors."""

import json

import numpy as np
import pytest

import manipopt
from conftest import ROBOTS, run_cli


def configurations(robot, count, seed):
    rng = np.random.default_rng(seed)
    lower = np.maximum(robot.lower, -np.pi)
    upper = np.minimum(robot.upper, np.pi)
    return rng.uniform(lower, upper, size=(count, robot.dof))


@pytest.mark.parametrize("name", ["ur10", "panda", "iiwa14"])
def test_kinematics_equal_the_cli_inspect_json(name, tmp_path):
    robot = manipopt.Robot.from_urdf(ROBOTS / f"{name}.urdf")
    qs = configurations(robot, 5, seed=7)
    # A near-singular one too (UR10: wrist 2 at 0 aligns wrists 1 and 3).
    qs[0, :] = 0.0
    qs[0, 1] = -np.pi / 2
    q_file = tmp_path / "q.txt"
    q_file.write_text("\n".join(" ".join(repr(v) for v in q) for q in qs) + "\n")
    lines = run_cli("inspect", "--robot", ROBOTS / f"{name}.urdf", "--q-file", q_file,
                    "--json").stdout.splitlines()
    assert len(lines) == len(qs)
    for q, line in zip(qs, lines):
        cli = json.loads(line)
        np.testing.assert_allclose(cli["q"], q, rtol=0, atol=0)
        assert abs(robot.manipulability(q) - cli["manipulability"]["all"]) <= 1e-12
        assert abs(robot.manipulability(q, rows="translational")
                   - cli["manipulability"]["translational"]) <= 1e-12
        assert abs(robot.manipulability(q, rows="rotational")
                   - cli["manipulability"]["rotational"]) <= 1e-12
        np.testing.assert_allclose(robot.manipulability_gradient(q),
                                   cli["manipulability_gradient"], rtol=0, atol=1e-9)
        np.testing.assert_allclose(robot.jacobian(q), cli["jacobian"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(robot.singular_values(q), cli["singular_values"], rtol=0,
                                   atol=1e-12)
        np.testing.assert_allclose(robot.fk(q)[:3, 3], cli["tip_position"], rtol=0, atol=1e-12)
        assert robot.within_limits(q) == cli["within_limits"]
        assert robot.inspect(q) == cli


def test_every_function_takes_one_configuration_or_a_batch():
    robot = manipopt.Robot.from_urdf(ROBOTS / "panda.urdf")
    n = robot.dof
    qs = configurations(robot, 4, seed=3)
    cases = {
        "fk": ((4, 4), (4, 4, 4)),
        "jacobian": ((6, n), (4, 6, n)),
        "manipulability_gradient": ((n,), (4, n)),
        "singular_values": ((6,), (4, 6)),
    }
    for name, (one, many) in cases.items():
        f = getattr(robot, name)
        single = f(qs[0])
        batch = f(qs)
        assert single.shape == one and single.dtype == np.float64, name
        assert batch.shape == many and batch.dtype == np.float64, name
        for i in range(len(qs)):
            np.testing.assert_array_equal(batch[i], f(qs[i]))
    assert isinstance(robot.manipulability(qs[0]), float)
    m = robot.manipulability(qs)
    assert m.shape == (4,) and m.dtype == np.float64
    assert robot.singular_values(qs[0], rows="translational").shape == (3,)
    limits = robot.within_limits(qs)
    assert limits.shape == (4,) and limits.dtype == bool
    # Python lists are read as numbers; an empty batch gives empty results.
    np.testing.assert_array_equal(robot.fk(list(qs[0])), robot.fk(qs[0]))
    assert robot.jacobian(np.zeros((0, n))).shape == (0, 6, n)


def test_the_gradient_matches_finite_differences():
    robot = manipopt.Robot.from_urdf(ROBOTS / "ur10.urdf")
    q = configurations(robot, 1, seed=11)[0]
    h = 1e-6
    numeric = np.array([(robot.manipulability(q + h * e) - robot.manipulability(q - h * e))
                        / (2 * h) for e in np.eye(robot.dof)])
    np.testing.assert_allclose(robot.manipulability_gradient(q), numeric, atol=1e-7)


def test_robot_attributes():
    robot = manipopt.Robot.from_urdf(ROBOTS / "ur10.urdf")
    assert robot.dof == 6 and len(robot.joint_names) == 6
    assert robot.joint_names[0] == "shoulder_pan_joint"
    assert robot.tip_link == "tool0"
    assert robot.lower.shape == robot.upper.shape == robot.velocity_limits.shape == (6,)
    assert np.all(robot.lower < robot.upper)
    lower, upper = robot.limits
    np.testing.assert_array_equal(lower, robot.lower)
    bodies = robot.collision_bodies
    assert bodies and {"link", "name", "shape", "radius", "length", "position",
                       "quaternion_xyzw"} <= set(bodies[0])
    assert all(b["shape"] in ("sphere", "capsule") for b in bodies)
    # base/tip choose a sub-chain.
    short = manipopt.Robot.from_urdf(ROBOTS / "ur10.urdf", tip="wrist_1_link")
    assert short.dof == 4


BAD_INPUTS = [
    np.zeros(5),                                  # wrong length
    np.zeros((2, 7)),                             # wrong batch width
    np.zeros((2, 3, 6)),                          # too many dimensions
    np.zeros(6, dtype=np.float32),                # wrong dtype
    np.zeros(6, dtype=np.int64),                  # wrong dtype
    np.zeros((6, 2))[:, 0],                       # not contiguous
    np.array([0, 0, 0, 0, 0, np.nan]),            # NaN
    np.array([0, 0, 0, 0, 0, np.inf]),            # infinity
    "0 0 0 0 0 0",                                # a string
    None,
    [[1, 2], [3]],                                # ragged
    ["a"] * 6,
]


@pytest.mark.parametrize("bad", BAD_INPUTS, ids=range(len(BAD_INPUTS)))
@pytest.mark.parametrize("function", ["fk", "jacobian", "manipulability",
                                      "manipulability_gradient", "singular_values",
                                      "within_limits", "inspect"])
def test_bad_arrays_raise_manipopt_error(bad, function):
    robot = manipopt.Robot.from_urdf(ROBOTS / "ur10.urdf")
    with pytest.raises(manipopt.Error) as info:
        getattr(robot, function)(bad)
    assert isinstance(info.value, ValueError)
    assert info.value.key == "q" and str(info.value).startswith("q: ")


def test_bad_urdf_and_rows_raise(tmp_path):
    with pytest.raises(manipopt.Error, match="cannot read|no such|not found|open"):
        manipopt.Robot.from_urdf(tmp_path / "missing.urdf")
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>"
                   "<parent link='a'/><child link='b'/></joint></robot>\n")
    with pytest.raises(manipopt.Error) as info:
        manipopt.Robot.from_urdf(bad)
    assert "bad.urdf" in str(info.value) and "\n" not in str(info.value)
    with pytest.raises(manipopt.Error, match="tip"):
        manipopt.Robot.from_urdf(ROBOTS / "ur10.urdf", tip="no_such_link")
    with pytest.raises(manipopt.Error, match="base"):
        manipopt.Robot.from_urdf(ROBOTS / "ur10.urdf", base=3)
    with pytest.raises(manipopt.Error, match="path"):
        manipopt.Robot.from_urdf(None)
    robot = manipopt.Robot.from_urdf(ROBOTS / "ur10.urdf")
    with pytest.raises(manipopt.Error, match="rows"):
        robot.manipulability(np.zeros(6), rows="diagonal")
