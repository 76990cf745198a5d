"""The claims' collisional runs against their time step and their collision cells.

``python -m dustyfoam.dsmcconvergence [--runs medium:1e-7 medium:5e-8 ...]
[--shape sphere] [--seeds K] [--parcels N] [--out DIR] [--jobs J]`` runs the
claims' cylinder configuration with DSMC collisions at alpha_p_inf = 1e-3
(``dustyfoam.claims.Config``, the default reading of the rebound model) on
the converged gas of each named level (from the cache) with each named
particle time step, K independent seeds each, and writes the claims'
measures of every run -- the wall-energy fraction over theta <= 30 deg, the
upstream reach p95 of the rebounded particles, the rebounded layer's
density and thickness on the stagnation line, wall impacts per injected
parcel -- as the mean over the seeds with its standard error, to
``dsmcConvergence.json`` and ``dsmcConvergence.md`` under ``--out`` (default
``tutorials/cylinderM3/studies/dsmcConvergence``).

Why: the collisions are computed once per time step in the cells of the gas
mesh (``DSMCCollision``: Bird's no-time-counter scheme). In the layer of
rebounded particles ahead of the stagnation point the collision time is
~0.2 us and the layer is 0.1-0.5 mm thick, so both the step (the claims
take ``dustyfoam.studies.COLLISION_DT``) and the cells (the studies' gas
level) must be checked, not assumed.
"""

from __future__ import annotations

import argparse
import json
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from dustyfoam.foamrun import PROJECT_DIR
from dustyfoam.gaslevels import pooled

OUT = PROJECT_DIR / "tutorials" / "cylinderM3" / "studies" / "dsmcConvergence"

MEASURES = {
    "wall_energy_fraction": "wall-energy fraction, θ ≤ 30°",
    "reach_p95_mm": "reach p95 [mm]",
    "layer_density": "layer density / free stream",
    "layer_thickness_mm": "layer thickness [mm]",
    "impacts_per_parcel": "impacts per parcel",
}


def parse_run(text: str) -> tuple[str, float]:
    """``level:deltaT`` -> (level, deltaT); the level is checked against the cache's levels."""
    from dustyfoam.gascase import check_level

    level, _, dt = text.partition(":")
    check_level(level)
    try:
        step = float(dt)
    except ValueError:
        raise argparse.ArgumentTypeError(f"run '{text}': expected level:deltaT, e.g. medium:1e-7") from None
    if not step > 0:
        raise argparse.ArgumentTypeError(f"run '{text}': deltaT = {dt} must be > 0")
    return level, step


def run_one(shape: str, level: str, dt: float, seed: int, gas: Path, parcels: int, out: Path) -> dict[str, float]:
    from dustyfoam import studies as S
    from dustyfoam.claims import READINGS, WRITE_INTERVAL, Config, cylinder_measures

    config = Config(shape, True)
    s = S.Scenario(f"{level}_dt{dt:g}_{config.name}_s{seed}", config.entries(READINGS["default"]),
                   write_interval=WRITE_INTERVAL, delta_t=dt, properties=S.seed_properties(seed),
                   functions_off=("phaseFields",))
    case = S.run_scenario(s, gas, out / "runs", parcels)
    m = cylinder_measures(case)
    summary = json.loads((case / "postProcessing" / "particleSummary.json").read_text())
    return {**{k: float(m[k]) for k in MEASURES if k in m},
            "impacts_per_parcel": summary["impacts"] / summary["injected"]}


def markdown(result: dict[str, object]) -> str:
    rows = result["rows"]
    assert isinstance(rows, list)
    head = "| gas level (cells) | Δt [μs] | " + " | ".join(MEASURES.values()) + " |"
    lines = [f"DSMC at α_p∞ = 10⁻³, {result['shape']}s of 10 μm, {result['parcels']} parcels × "
             f"{result['seeds']} seeds per row (mean ± s.e. over the seeds).", "", head,
             "|" + "---|" * (len(MEASURES) + 2)]
    for r in rows:
        cells = " | ".join(f"{r[k][0]:.4g} ± {r[k][1]:.2g}" for k in MEASURES)
        lines.append(f"| {r['level']} ({r['cells']}) | {r['deltaT'] * 1e6:g} | {cells} |")
    return "\n".join(lines) + "\n"


def run(runs: list[tuple[str, float]], shape: str, seeds: int, parcels: int, out: Path, jobs: int) -> dict[str, object]:
    from dustyfoam.claims import gas_level
    from dustyfoam.gascase import converged_case

    out.mkdir(parents=True, exist_ok=True)
    gases = {level: converged_case(level) for level in {lv for lv, _ in runs}}
    tasks = [(lv, dt, k) for lv, dt in runs for k in range(1, seeds + 1)]
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(lambda t: run_one(shape, t[0], t[1], t[2], gases[t[0]], parcels, out), tasks))
    rows = []
    for lv, dt in runs:
        samples = [r for (l2, d2, _), r in zip(tasks, results) if (l2, d2) == (lv, dt)]
        row: dict[str, object] = {"level": lv, "deltaT": dt, "cells": gas_level(gases[lv]).get("cells", "?")}
        for k in MEASURES:
            row[k] = pooled([s[k] for s in samples])
        rows.append(row)
    result = {"shape": shape, "seeds": seeds, "parcels": parcels, "rows": rows,
              "gas_cases": {lv: str(g) for lv, g in gases.items()}}
    (out / "dsmcConvergence.json").write_text(json.dumps(result, indent=1) + "\n")
    (out / "dsmcConvergence.md").write_text(markdown(result))
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.dsmcconvergence", description=__doc__.splitlines()[0])
    parser.add_argument("--runs", nargs="+", type=parse_run,
                        default=[parse_run(r) for r in ("medium:1e-7", "medium:5e-8", "medium:2.5e-8", "coarse:1e-7",
                                                        "coarse:5e-8")],
                        help="level:deltaT pairs (default: medium at 0.1, 0.05, 0.025 us; coarse at 0.1, 0.05 us)")
    parser.add_argument("--shape", default="sphere", choices=("sphere", "ellipsoid", "cutPrism", "prism"))
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--parcels", type=int, default=3000, help="default: the claims' collisional runs' 3000")
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args(argv)
    if args.seeds < 2:
        parser.error("--seeds: at least 2 (the standard errors come from the scatter over the seeds)")
    result = run(args.runs, args.shape, args.seeds, args.parcels, args.out.resolve(), args.jobs)
    print(markdown(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
