#!/usr/bin/env python3
"""A Table-I-style sweep on a Dask cluster: every combination of seeded random start and
manipulability covariance Σ_S is one task that plans the Table I problem (UR10, tip goal
(0.4, 0.3, 0.4) m) and returns one CSV row. A LocalCluster by default; --scheduler ADDRESS
uses a running cluster (`dask scheduler` plus `dask worker ADDRESS` on each machine, each
with manipopt importable). --sequential runs the same tasks in this process, without Dask:
the rows are equal apart from time_ms.

    PYTHONPATH=build/python python3 docs/examples/python/dask_sweep.py \
        --workers 2 --problems 6 --out out/sweep.csv
"""

import argparse
import csv
import logging
import os
import pathlib
import sys
import time

import manipopt

SCENARIO = (pathlib.Path(__file__).resolve().parents[3] / "configs" / "scenarios"
            / "table1_reach_ur10.yaml")
COLUMNS = ["problem", "sigma_s", "status", "iterations", "m_avg", "m_min", "vel_max",
           "duration_s", "tip_error", "time_ms"]


def plan_one(scenario: str, problem: int, start: list, sigma_s: float) -> dict:
    """One task: runs on a worker, so it takes and returns plain values only."""
    config = manipopt.Problem.from_yaml(scenario, overrides={
        "start.position": start, "manipulability.covariance": sigma_s})
    report = manipopt.plan(config).report
    optimized = report["manipulability"]["optimized"]
    return {"problem": problem, "sigma_s": sigma_s, "status": report["status"],
            "iterations": report["iterations"], "m_avg": optimized["avg"],
            "m_min": optimized["min"], "vel_max": report["max_joint_speed"],
            "duration_s": report["duration"], "tip_error": report["tip_error"],
            "time_ms": report["timing_ms"]["total"]}


def tasks(args) -> list:
    robot = manipopt.Problem.from_yaml(args.scenario).robot
    starts = manipopt.bench.random_starts(robot, goal=(0.4, 0.3, 0.4), count=args.problems,
                                          seed=args.seed)
    return [(args.scenario, i, starts[i].tolist(), s) for i in range(args.problems)
            for s in args.sigma_s]


def run_on_dask(args, work: list) -> list:
    from distributed import Client, LocalCluster

    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        # One single-threaded process per worker: each plan uses one core.
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
    try:
        futures = [client.submit(plan_one, *task, pure=False) for task in work]
        return client.gather(futures)  # in submission order
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster worker processes (default: every core)")
    parser.add_argument("--problems", type=int, default=10, help="random starts")
    parser.add_argument("--seed", type=int, default=1, help="of the random starts")
    parser.add_argument("--sigma-s", type=float, nargs="+", default=[1.3e-3, 5e-4],
                        help="manipulability covariances to sweep")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    parser.add_argument("--sequential", action="store_true", help="run here, without Dask")
    parser.add_argument("--scenario", default=str(SCENARIO), help="the problem to vary")
    parser.add_argument("--out", default="sweep.csv", help="CSV to write")
    args = parser.parse_args()
    if args.workers < 1 or args.problems < 1:
        print("dask_sweep: --workers and --problems must be at least 1", file=sys.stderr)
        return 2
    try:
        work = tasks(args)
        began = time.perf_counter()
        rows = [plan_one(*t) for t in work] if args.sequential else run_on_dask(args, work)
        elapsed = time.perf_counter() - began
    except manipopt.Error as e:
        print(f"dask_sweep: {e}", file=sys.stderr)
        return 2
    # Written whole to a temporary file, then renamed: never a half-written CSV.
    partial = f"{args.out}.partial"
    with open(partial, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    os.replace(partial, args.out)
    solved = sum(r["status"] == "solved" for r in rows)
    print(f"{len(rows)} plans ({solved} solved) in {elapsed:.1f} s "
          f"{'sequentially' if args.sequential else 'on Dask'}; wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
