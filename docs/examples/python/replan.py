#!/usr/bin/env python3
"""A replanning loop: the goal moves a little each cycle and each plan warm-starts from the
previous one, as an online caller would replan.

    PYTHONPATH=build/python python3 docs/examples/python/replan.py --cycles 5
"""

import argparse
import pathlib
import sys

import numpy as np

import manipopt

SCENARIO = (pathlib.Path(__file__).resolve().parents[3] / "configs" / "scenarios"
            / "fig3_goal_config.yaml")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=str(SCENARIO), help="scenario with goal.position")
    parser.add_argument("--cycles", type=int, default=5)
    parser.add_argument("--step", type=float, default=0.02, help="goal change per cycle [rad]")
    args = parser.parse_args()
    try:
        problem = manipopt.Problem.from_yaml(args.config)
        goal = np.array(problem.get("goal.position"), dtype=float)
        previous = manipopt.plan(problem)
        print(f"cycle 0 (cold): {previous.report['iterations']} iterations, "
              f"{previous.report['timing_ms']['total']:.1f} ms, m avg "
              f"{previous.report['manipulability']['optimized']['avg']:.4f}, {previous.status}")
        for cycle in range(1, args.cycles + 1):
            goal = goal + args.step  # the target moved
            problem.goal.position = goal
            result = manipopt.plan(problem, initial=previous)
            print(f"cycle {cycle} (warm): {result.report['iterations']} iterations, "
                  f"{result.report['timing_ms']['total']:.1f} ms, m avg "
                  f"{result.report['manipulability']['optimized']['avg']:.4f}, {result.status}")
            if not result.ok:
                print(f"cycle {cycle}: not safe to send ({result.status})", file=sys.stderr)
                return 1
            previous = result
    except manipopt.Error as e:
        print(f"replan: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
