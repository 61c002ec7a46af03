#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Value iteration against Q-learning on the robot (docs/exercises.md, exercise 6).

Runs the real 5x5 firmware in the virtual crawler (crawlerlab-vcrawler, simavr) once per algorithm and seed,
each learning on board from cleared tables with the robot's default exploration, and records when the
robot's own greedy cycle (from its R and V, or its Q) first pays at least 90 % of the surface's best gait and
when it is that gait, both for good (to the end of the run). Writes onboard.csv (one row per run) and
onboard.svg (every run as a dot, the medians as bars; a run that never got there is drawn at the end of
the run, above the line "not within the run").

  python3 experiments/onboard_algorithms.py --vcrawler build/bin/crawlerlab-vcrawler --out results/onboard
      [--seeds 10] [--seconds 60] [--surface carpet] [--exploration counter|epsilon-greedy]
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys

ALGORITHMS = ("value-iteration", "qlearning")
NEAR = re.compile(r"pays >= 90 % of the best from step (\d+) \(([\d.]+) s\)")
BEST = re.compile(r"is the best from step (\d+) \(([\d.]+) s\)")
STEPS = re.compile(r"\(step (\d+)\)")


def run(vcrawler, algorithm, seed, args):
    """One run; returns (near step, best step, steps of the run), None for "not by the end"."""
    command = [vcrawler, "--autostart", "--reset-learning", "--speed", "max", "--seconds", str(args.seconds),
               "--seed", str(seed), "--surface", args.surface, "--algorithm", algorithm, "--report"]
    if args.exploration:
        command += ["--exploration", args.exploration]
    try:
        out = subprocess.run(command, capture_output=True, text=True, timeout=600)
    except (OSError, subprocess.TimeoutExpired) as e:
        sys.exit(f"{vcrawler}: cannot run it: {e}")
    if out.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({out.returncode}): {out.stderr.strip()}")
    near, best, steps = NEAR.search(out.stdout), BEST.search(out.stdout), STEPS.search(out.stdout)
    if steps is None:
        sys.exit(f"{' '.join(command)}: no gait report in its output:\n{out.stdout}")
    return (int(near.group(1)) if near else None, int(best.group(1)) if best else None, int(steps.group(1)))


def median_or_none(values, runs):
    """The median over all runs, counting a run that never got there as later than any; None if that is it."""
    if len([v for v in values if v is not None]) * 2 <= runs:
        return None
    ordered = sorted(v if v is not None else float("inf") for v in values)
    return statistics.median(ordered)


def svg_chart(rows, runs_end, title):
    width, height, left, bottom, top = 640, 360, 70, 50, 40
    scale = (height - bottom - top) / (runs_end * 1.1)
    y = lambda steps: height - bottom - steps * scale
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif"'
             ' font-size="12">', f'<text x="{width / 2}" y="20" text-anchor="middle">{title}</text>',
             f'<line x1="{left}" y1="{y(0)}" x2="{width - 20}" y2="{y(0)}" stroke="black"/>',
             f'<line x1="{left}" y1="{y(0)}" x2="{left}" y2="{top}" stroke="black"/>',
             f'<line x1="{left}" y1="{y(runs_end)}" x2="{width - 20}" y2="{y(runs_end)}" stroke="grey"'
             ' stroke-dasharray="4"/>',
             f'<text x="{left + 4}" y="{y(runs_end) + 14}" fill="grey">end of the run: not within it</text>']
    for tick in range(0, int(runs_end * 1.1) + 1, 100):
        parts.append(f'<text x="{left - 6}" y="{y(tick) + 4}" text-anchor="end">{tick}</text>')
    parts.append(f'<text x="16" y="{height / 2}" transform="rotate(-90 16 {height / 2})" text-anchor="middle">'
                 'steps</text>')
    groups = [(a, kind) for a in ALGORITHMS for kind in ("near", "best")]
    slot = (width - left - 40) / len(groups)
    for i, (algorithm, kind) in enumerate(groups):
        x = left + 20 + i * slot + slot / 2
        values = [r[kind] for r in rows if r["algorithm"] == algorithm]
        med = median_or_none(values, len(values))
        colour = "#1f77b4" if algorithm == "value-iteration" else "#d62728"
        bar = runs_end if med is None else med
        parts.append(f'<rect x="{x - slot / 3}" y="{y(bar)}" width="{2 * slot / 3}" height="{y(0) - y(bar)}"'
                     f' fill="{colour}" fill-opacity="0.3"/>')
        for v in values:
            parts.append(f'<circle cx="{x}" cy="{y(runs_end if v is None else v)}" r="3" fill="{colour}"/>')
        label = "median > run" if med is None else f"median {med:g}"
        parts.append(f'<text x="{x}" y="{y(bar) - 6}" text-anchor="middle">{label}</text>')
        parts.append(f'<text x="{x}" y="{height - 30}" text-anchor="middle">{algorithm}</text>')
        parts.append(f'<text x="{x}" y="{height - 14}" text-anchor="middle">'
                     f'{">= 90 % of best" if kind == "near" else "the best gait"}</text>')
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vcrawler", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--seconds", type=float, default=60)
    parser.add_argument("--surface", default="carpet", choices=("carpet", "table", "snow"))
    parser.add_argument("--exploration", choices=("counter", "epsilon-greedy"))
    args = parser.parse_args()
    if args.seeds < 1 or not (0 < args.seconds <= 3600):
        sys.exit("--seeds wants a positive number, --seconds a time from 0 to 3600 s")
    os.makedirs(args.out, exist_ok=True)
    rows, runs_end = [], 0
    for algorithm in ALGORITHMS:
        for seed in range(1, args.seeds + 1):
            near, best, steps = run(args.vcrawler, algorithm, seed, args)
            rows.append({"algorithm": algorithm, "seed": seed, "near": near, "best": best, "steps": steps})
            runs_end = max(runs_end, steps)
    if runs_end == 0:
        sys.exit(f"no run made a move within {args.seconds:g} s: give the robot more time (--seconds)")
    with open(os.path.join(args.out, "onboard.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["algorithm", "seed", "steps_to_90_percent", "steps_to_best", "run_steps"])
        for r in rows:
            w.writerow([r["algorithm"], r["seed"], "" if r["near"] is None else r["near"],
                        "" if r["best"] is None else r["best"], r["steps"]])
    title = f"Time to the gait on the virtual robot ({args.surface}, {args.seeds} seeds, {args.seconds:g} s)"
    with open(os.path.join(args.out, "onboard.svg"), "w") as f:
        f.write(svg_chart(rows, runs_end, title))
    for algorithm in ALGORITHMS:
        mine = [r for r in rows if r["algorithm"] == algorithm]
        for kind, what in (("near", ">= 90 % of the best gait"), ("best", "the best gait")):
            values = [r[kind] for r in mine]
            med = median_or_none(values, len(values))
            got = len([v for v in values if v is not None])
            print(f"{algorithm}: {what}: median {'> run' if med is None else f'{med:g} steps'}, "
                  f"{got} of {len(values)} runs")


if __name__ == "__main__":
    main()
