#!/usr/bin/env python3
"""The Python package's costs against the C++ library's, in interleaved rounds (medians):

  gradient   Robot.manipulability_gradient on a (10000, 6) UR10 batch, per configuration,
             against manipopt_bench_kinematics' BM_ur10_FullGradient;
  plan       manipopt.plan of Fig. 3 against manipopt_bench_planner's BM_fig3_Plan/default;
  plan_many  manipopt.plan_many(threads=2) of 8 Table I problems on every core against
             planning them one by one on the pinned core (the conservative ratio when that core
             is the fastest).

The single-threaded pairs run pinned to one core (--cpu), each measurement in a fresh process.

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


def pinned(cpu):
    """A preexec_fn that runs the child on one core (None: anywhere). The single-threaded
    comparisons pin both sides to the same core: cores of a shared machine differ (on the one
    docs/results.md reports, by 25 %), and the scheduler would otherwise pick one per process."""
    if cpu is None:
        return None
    return lambda: os.sched_setaffinity(0, {cpu})


def cpp_benchmark(binary: pathlib.Path, name: str, cpu) -> float:
    """One run of a Google Benchmark (its real time, in ns per iteration)."""
    done = subprocess.run([str(binary), f"--benchmark_filter=^{name}$",
                           "--benchmark_format=json", "--benchmark_min_time=0.5"],
                          capture_output=True, text=True, check=True, preexec_fn=pinned(cpu))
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


def measure_python(kind: str) -> float:
    """One measurement in this (fresh) process: ns per configuration, or ms."""
    robot = manipopt.Robot.from_urdf(ROOT / "configs/robots/ur10.urdf")
    if kind == "gradient":
        qs = np.random.default_rng(1).uniform(-np.pi, np.pi, size=(10000, robot.dof))
        robot.manipulability_gradient(qs)
        return best_of(lambda: robot.manipulability_gradient(qs), 20) / len(qs) * 1e9
    if kind == "plan":
        fig3 = manipopt.Problem.from_yaml(ROOT / "configs/scenarios/fig3_goal_config.yaml")
        manipopt.plan(fig3)  # m_max memoised, as in the C++ benchmark
        return best_of(lambda: manipopt.plan(fig3), 40) * 1e3
    table1 = ROOT / "configs/scenarios/table1_reach_ur10.yaml"
    starts = manipopt.bench.random_starts(robot, count=8, seed=1)
    problems = [manipopt.Problem.from_yaml(table1, overrides={"start.position": s.tolist()})
                for s in starts]
    manipopt.plan(problems[0])
    if kind == "one_by_one":
        return best_of(lambda: [manipopt.plan(p) for p in problems], 3) * 1e3
    return best_of(lambda: manipopt.plan_many(problems, threads=2), 3) * 1e3


def python_process(kind: str, cpu=None) -> float:
    """measure_python(kind) in a fresh interpreter, so that rounds sample process-to-process
    variation as the C++ benchmark's runs do."""
    done = subprocess.run([sys.executable, __file__, "--measure", kind], capture_output=True,
                          text=True, check=True, preexec_fn=pinned(cpu))
    return float(done.stdout)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"), help="the build folder")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--cpu", type=int, default=0,
                        help="core for the single-threaded comparisons (-1: not pinned)")
    parser.add_argument("--measure", help=argparse.SUPPRESS)  # one measurement (internal)
    args = parser.parse_args()
    if args.measure:
        print(measure_python(args.measure))
        return 0
    bin_dir = pathlib.Path(args.build) / "bin"
    cpu = None if args.cpu < 0 else args.cpu

    rows = {"gradient": [], "plan": [], "plan_many": []}
    for r in range(args.rounds):
        # Each pair back to back, the order alternating between rounds.
        pairs = [
            ("gradient", lambda: python_process("gradient", cpu),
             lambda: cpp_benchmark(bin_dir / "manipopt_bench_kinematics", "BM_ur10_FullGradient",
                                   cpu)),
            ("plan", lambda: python_process("plan", cpu),
             lambda: cpp_benchmark(bin_dir / "manipopt_bench_planner", "BM_fig3_Plan/default",
                                   cpu) / 1e6),
            ("plan_many", lambda: python_process("plan_many"),
             lambda: python_process("one_by_one", cpu)),
        ]
        for name, first, second in pairs:
            if r % 2:
                b, a = second(), first()
            else:
                a, b = first(), second()
            rows[name].append((a, b))
        g, p, m = (rows[k][-1] for k in ("gradient", "plan", "plan_many"))
        print(f"round {r + 1}: gradient {g[0]:.0f} / {g[1]:.0f} ns, plan {p[0]:.2f} / "
              f"{p[1]:.2f} ms, plan_many {m[0]:.0f} / {m[1]:.0f} ms", file=sys.stderr)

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
