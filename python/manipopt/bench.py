"""The paper's Table I comparison, as ``manipopt-bench table1`` runs it (docs/benchmarks.md):
seeded random feasible starts, the same tip goal, and the four methods on each."""

from __future__ import annotations

import os
from typing import Any, Dict, Optional, Sequence, Union

import numpy as np

from . import _manipopt
from ._manipopt import Robot

__all__ = ["METHODS", "random_starts", "table1"]

#: Table I's rows, in its order (the harness's names).
METHODS = tuple(_manipopt._bench.methods())

_DEFAULTS = _manipopt._bench.defaults()  # manipopt-bench's, so that both run the same table


def random_starts(robot: Robot, goal: Sequence[float] = _DEFAULTS["goal"],
                  count: int = _DEFAULTS["problems"], seed: int = _DEFAULTS["seed"]) -> np.ndarray:
    """The harness's start configurations (count, n): uniform within the limits from a seeded
    64-bit Mersenne Twister, kept when above the base plane, 0.2 m from ``goal`` and away from
    singularities. The same seed gives the same starts everywhere."""
    return _manipopt._bench.random_starts(robot, goal, int(count), int(seed))


def table1(robot: Union[str, os.PathLike, None] = None, problems: int = _DEFAULTS["problems"],
           seed: int = _DEFAULTS["seed"], goal: Sequence[float] = _DEFAULTS["goal"],
           methods: Optional[Sequence[str]] = None, inits: int = _DEFAULTS["inits"],
           interpolated_per_interval: int = _DEFAULTS["interpolated_per_interval"],
           overrides: Optional[Dict[str, Any]] = None,
           jobs: int = _DEFAULTS["jobs"]) -> Dict[str, Any]:
    """Runs Table I: every method of ``methods`` (default: all four) on ``problems`` seeded
    starts with the robot (a URDF path; default the bundled UR10), ``jobs`` problems at once
    on as many threads (the same outcomes as one by one; only the times share the machine).

    Returns a dict: ``summary`` (one dict per method: solved, problems, m_avg, m_min, m_max,
    vel_max, vel_avg and median times; None where nothing was solved), ``outcomes`` (one dict
    per method and problem), ``markdown`` (the table) and ``csv`` (table1.csv's text)."""
    from .problem import _yaml_value

    texts = [f"{k}={_yaml_value(v)}" for k, v in (overrides or {}).items()]
    return _manipopt._bench.table1(os.fspath(robot) if robot is not None else "", goal,
                                   int(problems), int(seed), int(inits),
                                   int(interpolated_per_interval), texts, list(methods or []),
                                   int(jobs))
