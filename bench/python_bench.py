#!/usr/bin/env python3
"""The Python package's costs against the C++ library's, in interleaved rounds (medians):

  gradient   Robot.manipulability_gradient on a (10000, 6) UR10 batch, per configuration,
             against manipopt_bench_kinematics' BM_ur10_FullGradient;
  plan       manipopt.plan of Fig. 3 against manipopt_bench_planner's BM_fig3_Plan/default;
  plan_many  manipopt.plan_many(threads=2) of 8 Table I problems against planning them one
             by one in the same process.

    PYTHONPATH=build/python python3 bench/python_bench.py --build build [--rounds 5]
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np

import manipopt

ROOT = pathlib.Path(__file__).resolve().parents[1]


def cpp_benchmark(binary: pathlib.Path, name: str) -> float:
    """One run of a Google Benchmark (its real time, in ns per iteration)."""
    done = subprocess.run([str(binary), f"--benchmark_filter=^{name}$",
                           "--benchmark_format=json", "--benchmark_min_time=0.5"],
                          capture_output=True, text=True, check=True)
    run = json.loads(done.stdout)["benchmarks"][0]
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[run["time_unit"]]
    return run["real_time"] * scale


def best_of(f, repeats: int) -> float:
    """Median wall time of f() [s]."""
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        f()
        times.append(time.perf_counter() - began)
    return statistics.median(times)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"), help="the build folder")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    bin_dir = pathlib.Path(args.build) / "bin"

    robot = manipopt.Robot.from_urdf(ROOT / "configs/robots/ur10.urdf")
    rng = np.random.default_rng(1)
    qs = rng.uniform(-np.pi, np.pi, size=(10000, robot.dof))
    fig3 = manipopt.Problem.from_yaml(ROOT / "configs/scenarios/fig3_goal_config.yaml")
    manipopt.plan(fig3)  # m_max memoised, as in the C++ benchmark
    table1 = ROOT / "configs/scenarios/table1_reach_ur10.yaml"
    starts = manipopt.bench.random_starts(robot, count=8, seed=1)
    problems = [manipopt.Problem.from_yaml(table1, overrides={"start.position": s.tolist()})
                for s in starts]

    rows = {"gradient": [], "plan": [], "plan_many": []}
    for r in range(args.rounds):
        py_ns = best_of(lambda: robot.manipulability_gradient(qs), 20) / len(qs) * 1e9
        cpp_ns = cpp_benchmark(bin_dir / "manipopt_bench_kinematics", "BM_ur10_FullGradient")
        rows["gradient"].append((py_ns, cpp_ns))
        py_ms = best_of(lambda: manipopt.plan(fig3), 30) * 1e3
        cpp_ms = cpp_benchmark(bin_dir / "manipopt_bench_planner", "BM_fig3_Plan/default") / 1e6
        rows["plan"].append((py_ms, cpp_ms))
        one_by_one = best_of(lambda: [manipopt.plan(p) for p in problems], 1)
        together = best_of(lambda: manipopt.plan_many(problems, threads=2), 1)
        rows["plan_many"].append((together * 1e3, one_by_one * 1e3))
        print(f"round {r + 1}: gradient {py_ns:.0f} / {cpp_ns:.0f} ns, plan {py_ms:.2f} / "
              f"{cpp_ms:.2f} ms, plan_many {together * 1e3:.0f} / {one_by_one * 1e3:.0f} ms",
              file=sys.stderr)

    def median(pairs, i):
        return statistics.median(p[i] for p in pairs)

    g, p, m = rows["gradient"], rows["plan"], rows["plan_many"]
    print(f"cores: {os.cpu_count()}, rounds: {args.rounds} (medians)")
    print(f"gradient per configuration: Python batch {median(g, 0):.0f} ns, C++ "
          f"{median(g, 1):.0f} ns, ratio {statistics.median(a / b for a, b in g):.2f}")
    print(f"Fig. 3 plan: Python {median(p, 0):.2f} ms, C++ {median(p, 1):.2f} ms, ratio "
          f"{statistics.median(a / b for a, b in p):.3f}")
    print(f"8 Table I problems: plan_many(threads=2) {median(m, 0):.0f} ms, one by one "
          f"{median(m, 1):.0f} ms, speed-up {statistics.median(b / a for a, b in m):.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
