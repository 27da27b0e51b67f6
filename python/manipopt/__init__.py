"""manipopt: manipulability-maximising trajectory optimisation for robot arms.

Plans joint trajectories that keep an arm dexterous (high manipulability, far from
singularities), smooth and collision-free: a continuous-time Gaussian-process trajectory
optimised as a sparse factor graph with Ceres' Levenberg-Marquardt.

The package is the C++ library's Python face, with the CLI's conventions::

    import manipopt
    problem = manipopt.Problem.from_yaml("configs/scenarios/fig3_goal_config.yaml")
    result = manipopt.plan(problem)
    q, qd, qdd = result.trajectory.sample([0.0, 5.0, 10.0])
    result.write("out/fig3")          # ... and viewer.html, a 3-D viewer of the plan
    manipopt.view(result, open_browser=True)

Names:
    Robot      a URDF chain: fk, jacobian, manipulability(+gradient), singular values
    Problem    a YAML scenario (from_yaml / from_dict, the same schema as the CLI)
    plan       plan one problem (optionally warm-started) -> Result
    plan_many  plan several on threads, results in input order
    Result     report (report.json as a dict), trajectory, samples, ok/status, write()
    view       write a result's outputs and return (or open) its viewer.html
    Trajectory support states and sample(times)
    Error      bad input: a ValueError with the CLI's one-line "file:line: key: message"
    baselines  the Table I controllers (zhang_qp, chiaverini_dls)
    bench      the Table I harness (table1, random_starts)
"""

from ._version import __version__
from ._manipopt import Error, Robot, Result, Trajectory
from .problem import Problem, plan, plan_many
from .viewer import view
from . import baselines, bench

__all__ = [
    "Error",
    "Problem",
    "Result",
    "Robot",
    "Trajectory",
    "__version__",
    "baselines",
    "bench",
    "plan",
    "plan_many",
    "view",
]
