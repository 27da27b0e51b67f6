#!/usr/bin/env python3
"""Plans a scenario and plots m(t), sigma_min(t) and the joint speeds against their limits.

    PYTHONPATH=build/python python3 docs/examples/python/plot_manipulability.py \
        configs/scenarios/fig3_goal_config.yaml --out out/fig3_python.png
"""

import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import manipopt


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config", help="scenario YAML")
    parser.add_argument("--out", default="manipulability.png", help="image to write")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override a key, as manipopt solve --set (value in YAML)")
    args = parser.parse_args()
    overrides = {}
    for item in args.set:
        key, _, text = item.partition("=")
        try:
            overrides[key] = json.loads(text)  # numbers, lists, true/false
        except json.JSONDecodeError:
            overrides[key] = text  # a word such as auto
    try:
        problem = manipopt.Problem.from_yaml(args.config, overrides=overrides)
        result = manipopt.plan(problem)
    except manipopt.Error as e:
        print(f"plot_manipulability: {e}", file=sys.stderr)
        return 2

    before, after = result.initial_samples, result.samples
    limits = problem.robot.velocity_limits
    fig, (ax_m, ax_s, ax_v) = plt.subplots(3, 1, sharex=True, figsize=(8, 8))
    ax_m.plot(before["t"], before["manipulability"], "--", label="initial")
    ax_m.plot(after["t"], after["manipulability"], label="optimised")
    ax_m.axhline(result.report["m_max"], color="grey", lw=0.8, label="m_max")
    ax_m.set_ylabel("manipulability m")
    ax_m.legend()
    ax_s.plot(before["t"], before["sigma_min"], "--", label="initial")
    ax_s.plot(after["t"], after["sigma_min"], label="optimised")
    ax_s.set_ylabel("σ_min(J)")
    for j, name in enumerate(problem.robot.joint_names):
        line, = ax_v.plot(after["t"], np.abs(after["qd"][:, j]), label=name)
        if np.isfinite(limits[j]):
            ax_v.axhline(limits[j], color=line.get_color(), lw=0.6, ls=":")
    ax_v.set_ylabel("|joint speed| [rad/s]")
    ax_v.set_xlabel("t [s]")
    ax_v.legend(fontsize="small", ncol=3)
    fig.suptitle(f"{args.config}: {result.status}, m avg "
                 f"{result.report['manipulability']['optimized']['avg']:.4f}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
