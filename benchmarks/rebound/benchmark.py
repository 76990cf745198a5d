#!/usr/bin/env python3
"""Rebound throughput and statistical error of reboundStatistics.

1. Throughput: the paper's validation mixture (four shapes in equal parts, b/a
   and c/b ~ N(0.8, 0.04) in [0.5, 1]) at |V_p^-| = 100 m/s and the impact
   angles of ``--angles``, on 1 and 2 worker threads: rebounds per second of
   wall time and CPU time per rebound (user time of the run over its rebounds;
   on a shared machine the wall rate is the lower bound, the CPU time the cost).
   From these, the time for 10^8 rebounds per angle on two cores.  With
   ``--before DIR`` (a build of an earlier commit: ``DIR/bin/reboundStatistics``
   and ``DIR/lib/librigidParticle.so``) the same runs of that build alternate
   with this one's, so both see the same load, and the table gives the speed-up.
   ``--instructions N``: the instructions per rebound counted by valgrind's
   callgrind (independent of the machine's load; the difference of runs of N
   and 3N trials per shape, so start-up and output cancel), for this build and
   the ``--before`` one.  ``--shapes``: each shape of the mixture alone (its
   fraction 1, the others 0), one thread: CPU time per rebound (the
   difference of runs of N and 3N trials), mean contacts, and its share of
   the mixture's time, for this build and the ``--before`` one.
2. Statistical error against N (trials per shape, so the mixture has 4N): the
   L1 distance sum_i |F_N - F_4N| dalpha2 between the mixture's F(alpha2) at N
   and at 4N (independent seeds), and the standard errors of the mixture's mean
   V, v, u at N, at alpha1 = ``--error-angle``.

Usage::

    benchmarks/rebound/benchmark.py [--trials 2500000] [--angles 45 90]
                                    [--error-angle 90] [--quick] [--before DIR]
                                    [--no-errors] [--instructions N] [--shapes]

Prints Markdown tables (for benchmarks/README.md, section "Rebound").
"""

from __future__ import annotations

import argparse
import datetime
import os
import re
import resource
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from dustyfoam import rebound

ROOT = Path(__file__).resolve().parents[2]
CASE = ROOT / "tutorials" / "reboundStatistics"


def make_case(work: Path, entries: dict[str, str]) -> Path:
    case = work / "case"
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(CASE / "system", case / "system")
    for entry, value in {"indicatrix3D": "false", **entries}.items():
        subprocess.run(
            ["foamDictionary", "-entry", entry, "-set", value, "system/reboundStatisticsDict"],
            cwd=case, env={**os.environ, "PWD": str(case)}, check=True, capture_output=True,
        )
    return case


def run(case: Path, *args: str, build: Path | None = None) -> tuple[float, float, float]:
    """(rebounds, wall seconds of the Monte Carlo loop, CPU seconds of the run)
    of this build's reboundStatistics, or of the one in ``build``."""
    env = {**os.environ, "PWD": str(case)}
    exe = "reboundStatistics"
    if build is not None:
        exe = str(build / "bin" / "reboundStatistics")
        env["LD_LIBRARY_PATH"] = f"{build / 'lib'}:{env.get('LD_LIBRARY_PATH', '')}"
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.run([exe, *args], cwd=case, env=env, check=True, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    m = re.search(r"Rebounds: (\S+) in (\S+) s", proc.stdout)
    assert m, proc.stdout
    return float(m.group(1)), float(m.group(2)), after.ru_utime - before.ru_utime


def throughput(work: Path, trials: int, angles: list[float], before: Path | None = None) -> list[str]:
    builds: list[tuple[str, Path | None]] = [("this", None)]
    if before is not None:
        builds.insert(0, ("before", before))
    lines = [
        "| alpha1 [deg] | build | threads | rebounds | wall [s] | rebounds/s (wall) | CPU us/rebound | 10^8 on 2 cores (CPU-bound) [s] | speed-up (CPU) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    print("\n".join(lines), flush=True)
    for a in angles:
        case = make_case(work, {"alpha1": f"({a:g})"})
        for threads in (1, 2):
            cost: dict[str, float] = {}
            for name, build in builds:
                n, wall, cpu = run(case, "-nTrials", str(trials), "-threads", str(threads), build=build)
                us = cpu / n * 1e6
                cost[name] = us
                gain = f"{cost['before'] / us:.2f}" if name == "this" and "before" in cost else ""
                lines.append(
                    f"| {a:g} | {name} | {threads} | {n:.3g} | {wall:.2f} | {n / wall:.3g} | {us:.2f} "
                    f"| {1e8 * us * 1e-6 / 2:.0f} | {gain} |"
                )
                print(lines[-1], flush=True)
    return lines


SHAPES = ("sphere", "ellipsoid", "prism", "cutPrism")


def shapes(work: Path, trials: int, angles: list[float], before: Path | None = None) -> list[str]:
    """CPU time per rebound of each shape alone (one thread) and its share of the mixture,
    for this build and ``before``."""
    builds: list[tuple[str, Path | None]] = [("this", None)]
    if before is not None:
        builds.insert(0, ("before", before))
    lines = [
        "| alpha1 [deg] | shape | build | rebounds | CPU us/rebound | mean contacts "
        "| share of the mixture's time | speed-up (CPU) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    print("\n".join(lines), flush=True)
    for a in angles:
        cost: dict[tuple[str, str], tuple[float, float, float]] = {}
        for shape in SHAPES:
            fractions = {f"population/fractions/{s}": "1" if s == shape else "0" for s in SHAPES}
            case = make_case(work, {"alpha1": f"({a:g})", **fractions})
            for name, build in builds:
                # runs of N and 3N trials: start-up and output cancel in the difference
                _, _, cpu1 = run(case, "-nTrials", str(trials), "-threads", "1", build=build)
                n3, _, cpu3 = run(case, "-nTrials", str(3 * trials), "-threads", "1", build=build)
                summary = rebound.row(rebound.read_summary(case / "postProcessing" / "reboundStatistics"), a, shape)
                cost[(shape, name)] = (n3, (cpu3 - cpu1) / (2 * trials) * 1e6, summary.mean_contacts)
        for shape in SHAPES:
            for name, _ in builds:
                n, us, contacts = cost[(shape, name)]
                total = sum(cost[(s, name)][1] for s in SHAPES)
                # (a sphere's closed form once per block costs nothing to compare)
                gain = (f"{cost[(shape, 'before')][1] / us:.2f}"
                        if name == "this" and before is not None and us > 0.05 else "")
                lines.append(
                    f"| {a:g} | {shape} | {name} | {n:.3g} | {us:.2f} | {contacts:.3f} | {us / total:.0%} | {gain} |"
                )
                print(lines[-1], flush=True)
    return lines


def instructions(work: Path, trials: int, angles: list[float], before: Path | None = None) -> list[str]:
    """Instructions per mixture rebound (callgrind), for this build and ``before``."""
    builds: list[tuple[str, Path | None]] = [("this", None)]
    if before is not None:
        builds.insert(0, ("before", before))
    lines = [
        "| alpha1 [deg] | build | instructions per rebound (callgrind) | ratio before/this |",
        "|---|---|---|---|",
    ]
    print("\n".join(lines), flush=True)
    for a in angles:
        case = make_case(work, {"alpha1": f"({a:g})"})
        counts: dict[str, float] = {}
        for name, build in builds:
            env = {**os.environ, "PWD": str(case)}
            exe = "reboundStatistics"
            if build is not None:
                exe = str(build / "bin" / "reboundStatistics")
                env["LD_LIBRARY_PATH"] = f"{build / 'lib'}:{env.get('LD_LIBRARY_PATH', '')}"
            total = []
            for n in (trials, 3 * trials):
                out = case / f"callgrind.{name}.{n}"
                subprocess.run(
                    ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", exe,
                     "-nTrials", str(n), "-threads", "1"],
                    cwd=case, env=env, check=True, capture_output=True, text=True,
                )
                m = re.search(r"^summary:\s+(\d+)", out.read_text(), re.M)
                assert m, out
                total.append(float(m.group(1)))
            counts[name] = (total[1] - total[0]) / (2 * trials * 4)
            ratio = f"{counts['before'] / counts[name]:.2f}" if name == "this" and "before" in counts else ""
            lines.append(f"| {a:g} | {name} | {counts[name]:.0f} | {ratio} |")
            print(lines[-1], flush=True)
    return lines


def errors(work: Path, alpha1: float, sizes: list[int]) -> list[str]:
    lines = [
        f"| N per shape (mixture 4N) | L1(F_N, F_4N) | se mean V | se mean v | se mean u | (alpha1 = {alpha1:g} deg) |",
        "|---|---|---|---|---|---|",
    ]
    print("\n".join(lines), flush=True)
    case = make_case(work, {"alpha1": f"({alpha1:g})"})
    results: dict[int, tuple[np.ndarray, rebound.SummaryRow]] = {}
    for k, n in enumerate(sorted(set(sizes) | {4 * s for s in sizes})):
        run(case, "-nTrials", str(n), "-seed", str(1000 + k), "-threads", "2")
        out = case / "postProcessing" / "reboundStatistics"
        a2, F = rebound.read_indicatrix2d(out, alpha1)["mixture"]
        results[n] = (F, rebound.row(rebound.read_summary(out), alpha1, "mixture"))
    d = np.radians(1.0)
    for n in sizes:
        F, r = results[n]
        F4, _ = results[4 * n]
        l1 = float(np.sum(np.abs(F - F4)) * d)
        lines.append(
            f"| {n:.3g} | {l1:.2e} | {r.extra['se_V']:.1e} | {r.extra['se_v']:.1e} | {r.extra['se_u']:.1e} | |"
        )
        print(lines[-1], flush=True)
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=2_500_000, help="trials per shape for the throughput")
    parser.add_argument("--angles", type=float, nargs="+", default=[45.0, 90.0])
    parser.add_argument("--error-angle", type=float, default=90.0)
    parser.add_argument("--quick", action="store_true", help="small sizes (a smoke test)")
    parser.add_argument("--before", type=Path, help="an earlier build (bin/, lib/) to measure side by side")
    parser.add_argument("--no-errors", action="store_true", help="the throughput only")
    parser.add_argument("--instructions", type=int, metavar="N",
                        help="also count instructions per rebound with callgrind (N trials per shape)")
    parser.add_argument("--shapes", action="store_true", help="also each shape alone (one thread)")
    args = parser.parse_args()

    trials = 20_000 if args.quick else args.trials
    sizes = [2_500, 10_000] if args.quick else [10_000, 40_000, 160_000, 640_000]
    print(f"# reboundStatistics benchmark, {datetime.date.today()}, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f}\n", flush=True)
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        throughput(Path(tmp), trials, args.angles, args.before)
        if args.instructions:
            print()
            instructions(Path(tmp), args.instructions, args.angles, args.before)
        if args.shapes:
            print()
            shapes(Path(tmp), trials, args.angles, args.before)
        if not args.no_errors:
            print()
            errors(Path(tmp), args.error_angle, sizes)
    print(f"\n(total {time.perf_counter() - start:.0f} s, load average now {os.getloadavg()[0]:.2f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
