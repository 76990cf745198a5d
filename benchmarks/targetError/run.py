#!/usr/bin/env python3
"""Time to a requested statistical error: the targetError cloud function against
fixed-N runs.

The cylinder particle case (coarse gas, spheres and prisms, 10 um) with the
targetError function (realisations of ``--per`` parcels until the largest relative
standard error of the per-bin mean Delta E_p/E_p up to theta = 60 deg is at most
``--target``), against fixed-N runs of one pass: N equal to the parcels the
targeted run needed (what a user who knew N would run) and the tutorial's default
N = 4000 (a guess). For each run: parcels, time steps, CPU and wall time, and the
error it reached, recomputed here from the wall statistics' CSV (the per-parcel
standard error).

``--stratified-per M`` adds a targeted run with stratified start positions
(``positionSampling stratified``) of M parcels per realisation, judged by the
scatter of its realisations (``errorEstimate realisations``, ``minRealisations
4``): its error is the one the function reports (the per-parcel one of the CSV
overstates it). ``--shapes`` sets the population (default: spheres and prisms).
``--check-seeds K`` repeats that stratified run with K other seeds and reports
the spread of its per-bin means over the seeds (the error it really has, an
independent check of the one it reported).

Usage::

    . etc/bashrc && python benchmarks/targetError/run.py [--target 0.02] [--per 500] \\
        [--stratified-per 100] [--shapes "{ sphere 1; }"]

Runs go to ``build/bench-targetError/``; the table is printed and written to
``benchmarks/targetError/results.json``. Serial runs.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np

from dustyfoam.dictedit import set_values
from dustyfoam.foamrun import PROJECT_DIR, check_environment, copy_case, run
from dustyfoam.gascase import ensure_gas_case
from dustyfoam.studies import seed_properties

HERE = Path(__file__).resolve().parent
WORK = PROJECT_DIR / "build" / "bench-targetError"
CASE = PROJECT_DIR / "tutorials" / "cylinderM3" / "particles"
THETA_MAX = 60.0

BLOCK = """
    targetError
    {{
        type            targetError;
        statistics      wallStatistics;
        quantity        mean_dE_over_E;
        thetaMax        {theta};
        relative        {target};
        maxRealisations 200;{extra}
    }}
"""


def prepare(name: str, gas: Path, n: int, target: float | None, shapes: str,
            stratified: bool = False, seed: int = 1) -> Path:
    if (WORK / name).exists():
        shutil.rmtree(WORK / name)
    case = copy_case(CASE, WORK / name)
    set_values(case, "constant/cloudParameters", gasCase=f'"{gas}"', nParcels=str(n),
               shapeFractions=shapes, positionSampling="stratified" if stratified else "random")
    set_values(case, "constant/cloudProperties", **seed_properties(seed))
    set_values(case, "system/controlDict", endTime="0.5", writeInterval="0.5")
    if target is not None:
        path = case / "constant" / "cloudProperties"
        text = path.read_text()
        i = text.index("cloudFunctions\n{") + len("cloudFunctions\n{")
        extra = ("\n        errorEstimate   realisations;\n        minRealisations 4;"
                 if stratified else "")
        path.write_text(text[:i] + BLOCK.format(theta=THETA_MAX, target=target, extra=extra) + text[i:])
    run(["python", "-m", "dustyfoam.particles", "import-gas", str(gas), "."], cwd=case)
    return case


def solve(case: Path) -> dict[str, float]:
    start = time.perf_counter()
    before = os.times()
    proc = subprocess.run(["dustyParcelFoam"], cwd=case, env=dict(os.environ, PWD=str(case)),
                          capture_output=True, text=True, check=True)
    after = os.times()
    wall = time.perf_counter() - start
    steps = int(re.search(r"Time steps run: (\d+)", proc.stdout).group(1))  # type: ignore[union-attr]
    summary = json.loads((case / "postProcessing" / "particleSummary.json").read_text())
    report = case / "postProcessing" / "targetError.json"
    reported = json.loads(report.read_text())["relative_error"] if report.exists() else float("nan")
    return {"parcels": summary["injected"], "steps": steps, "wall_s": wall,
            "cpu_s": after.children_user + after.children_system
            - before.children_user - before.children_system,
            "error": reached_error(case), "reported": reported}


def last_bins(case: Path) -> np.ndarray:
    """The wall statistics' CSV of the last time, the bins up to THETA_MAX."""
    times = [p for p in case.iterdir() if p.is_dir() and p.name.replace(".", "").isdigit()]
    last = max(times, key=lambda p: float(p.name)).name
    data = np.genfromtxt(case / "postProcessing" / "wallStatistics" / last / "cylinder.csv",
                         delimiter=",", names=True)
    return data[data["theta_max_deg"] <= THETA_MAX + 1e-9]


def reached_error(case: Path) -> float:
    data = last_bins(case)
    return float(np.max(data["stderr_dE_over_E"] / np.abs(data["mean_dE_over_E"])))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--target", type=float, default=0.02)
    parser.add_argument("--per", type=int, default=500, help="parcels per realisation")
    parser.add_argument("--stratified-per", type=int, default=0,
                        help="parcels per realisation of a stratified run judged over realisations (0: none)")
    parser.add_argument("--shapes", default="{ sphere 0.5; prism 0.5; }", help="shapeFractions")
    parser.add_argument("--check-seeds", type=int, default=0,
                        help="repeat the stratified run with this many other seeds: its real error")
    args = parser.parse_args()
    check_environment()
    gas = ensure_gas_case("coarse")

    rows = {"targetError": solve(prepare("targeted", gas, args.per, args.target, args.shapes))}
    n = int(rows["targetError"]["parcels"])
    rows[f"fixed N = {n}"] = solve(prepare("fixed-same", gas, n, None, args.shapes))
    rows["fixed N = 4000"] = solve(prepare("fixed-default", gas, 4000, None, args.shapes))
    spread = float("nan")
    if args.stratified_per:
        name = f"targetError, stratified, {args.stratified_per} per realisation"
        rows[name] = solve(prepare("targeted-stratified", gas, args.stratified_per, args.target, args.shapes, True))
        means = []
        for seed in range(2, 2 + args.check_seeds):
            case = prepare(f"targeted-stratified-s{seed}", gas, args.stratified_per, args.target, args.shapes,
                           True, seed)
            solve(case)
            means.append(last_bins(case)["mean_dE_over_E"])
        if means:
            m = np.array(means)
            spread = float(np.max(m.std(axis=0, ddof=1) / np.abs(m.mean(axis=0))))

    print(f"\ntarget {args.target} (largest relative s.e. of mean dE/E, theta <= {THETA_MAX:g} deg),"
          f" shapes {args.shapes}, {args.per} parcels per realisation, {os.cpu_count()} cores,"
          f" load {os.getloadavg()[0]:.1f}\n")
    print("| run | parcels | time steps | CPU [s] | wall [s] | error reached (per parcel) | error reported |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, r in rows.items():
        print(f"| {name} | {r['parcels']:.0f} | {r['steps']:.0f} | {r['cpu_s']:.1f} |"
              f" {r['wall_s']:.1f} | {r['error']:.4f} | {r['reported']:.4f} |")
    if args.check_seeds:
        print(f"\nthe stratified run over {args.check_seeds} other seeds: largest relative standard"
              f" deviation of its per-bin means {spread:.4f} (the error of one such run; target {args.target})")
    (HERE / "results.json").write_text(json.dumps(
        {"target": args.target, "per": args.per, "stratified_per": args.stratified_per,
         "check_seeds": args.check_seeds, "seed_spread": spread,
         "shapes": args.shapes, "theta_max_deg": THETA_MAX, "runs": rows,
         "cores": os.cpu_count(), "load": os.getloadavg()[0]}, indent=2) + "\n")


if __name__ == "__main__":
    main()
