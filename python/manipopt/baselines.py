"""The Table I baselines: greedy velocity controllers that drive the tip to the goal while
climbing the manipulability gradient (docs/baselines.md). Each plans a Problem as
``manipopt solve --set planner=NAME`` does and returns a Result with the same report."""

from __future__ import annotations

from .problem import Problem, plan
from ._manipopt import Result

__all__ = ["zhang_qp", "chiaverini_dls"]


def zhang_qp(problem: Problem) -> Result:
    """Zhang et al.'s QP controller (manipulability gradient in the objective, joint and speed
    limits as constraints) on ``problem``'s start and goal."""
    return plan(problem.with_overrides({"planner": "zhang_qp"}))


def chiaverini_dls(problem: Problem) -> Result:
    """Chiaverini's singularity-robust damped least squares with a manipulability-gradient
    null-space term on ``problem``'s start and goal."""
    return plan(problem.with_overrides({"planner": "chiaverini_dls"}))
