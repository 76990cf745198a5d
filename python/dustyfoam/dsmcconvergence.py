"""The claims' collisional runs against their time step and their collision cells.

``python -m dustyfoam.dsmcconvergence [--runs medium:1e-7 medium:2.5e-8:0 ...]
[--shape sphere] [--seeds K] [--parcels N] [--out DIR] [--jobs J]`` runs the
claims' cylinder configuration with DSMC collisions at alpha_p_inf = 1e-3
(``dustyfoam.claims.Config``, the default reading of the rebound model) on
the converged gas of each named level (from the cache) with each named
particle time step (``level:deltaT``) and, optionally, the collision steps'
Courant bound ``dsmcCoeffs/maxCourant`` (``level:deltaT:maxCourant``; 0
collides once per time step; without it the tutorial's 0.25), K independent
seeds each, and writes the claims'
measures of every run -- the wall-energy fraction over theta <= 30 deg, the
upstream reach p95 of the rebounded particles, the rebounded layer's
density and thickness on the stagnation line, wall impacts per injected
parcel -- as the mean over the seeds with its standard error, to
``dsmcConvergence.json`` and ``dsmcConvergence.md`` under ``--out`` (default
``tutorials/cylinderM3/studies/dsmcConvergence``).

Why: the collisions are computed at the parcels' positions after their
motion, in the cells of the gas mesh (``DSMCCollision``: Bird's
no-time-counter scheme). The layer of rebounded particles ahead of the
stagnation point is 0.03-0.1 mm thick and densest in the wall cells (10-20
um high), which the incoming parcels cross in less than a step of 0.1 us:
colliding once per time step (``:0``), the shielding depends on the step;
divided into collision steps of Courant number <= maxCourant it does not.
The parcels must be checked too (``--parcels``): at a few thousand, the
parcels in the wall cells are optically thick (each collides as one), the
shielding grows with their number and depends on the cells through the
parcels per cell (coarse and medium agree at 48 000).
"""

from __future__ import annotations

import argparse
import json
import re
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


Run = tuple[str, float, "float | None"]
"""(gas level, particle time step, dsmcCoeffs/maxCourant or None: the tutorial's)."""


DEFAULT_RUNS = ("coarse:1e-7:0", "coarse:1.25e-8:0", "coarse:1e-7", "coarse:5e-8",
                "medium:1e-7:0", "medium:6.25e-9:0", "medium:1e-7", "medium:5e-8", "fine:1e-7")
"""Once per time step (``:0``) down to the step where the result stops changing,
and with collision steps (the tutorial's maxCourant 0.25) at two time steps, on
coarse and medium; fine with collision steps (the cells)."""


def parse_run(text: str) -> Run:
    """``level:deltaT[:maxCourant]`` -> (level, deltaT, maxCourant or None); the
    level is checked against the cache's levels."""
    from dustyfoam.gascase import check_level

    level, _, rest = text.partition(":")
    check_level(level)
    dt, _, co = rest.partition(":")
    try:
        step = float(dt)
        courant = float(co) if co else None
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"run '{text}': expected level:deltaT[:maxCourant], e.g. medium:1e-7 or medium:2.5e-8:0") from None
    if not step > 0:
        raise argparse.ArgumentTypeError(f"run '{text}': deltaT = {dt} must be > 0")
    if courant is not None and not courant >= 0:
        raise argparse.ArgumentTypeError(f"run '{text}': maxCourant = {co} must be >= 0")
    return level, step, courant


def run_name(level: str, dt: float, courant: float | None) -> str:
    return f"{level}_dt{dt:g}" + ("" if courant is None else f"_co{courant:g}")


def run_one(shape: str, run: Run, seed: int, gas: Path, parcels: int, out: Path,
            alpha: str = "1e-3", collisions: bool = True) -> dict[str, float]:
    from dustyfoam import studies as S
    from dustyfoam.claims import READINGS, WRITE_INTERVAL, Config, cylinder_measures

    level, dt, courant = run
    config = Config(shape, collisions, alpha)
    properties = S.seed_properties(seed)
    if courant is not None:
        properties["dsmcCoeffs/maxCourant"] = f"{courant:g}"
    s = S.Scenario(f"{run_name(level, dt, courant)}_{config.name}_s{seed}", config.entries(READINGS["default"]),
                   write_interval=WRITE_INTERVAL, delta_t=dt, properties=properties,
                   functions_off=("phaseFields",))
    case = S.run_scenario(s, gas, out / "runs", parcels)
    m = cylinder_measures(case)
    summary = json.loads((case / "postProcessing" / "particleSummary.json").read_text())
    return {**{k: float(m[k]) for k in MEASURES if k in m},
            "impacts_per_parcel": summary["impacts"] / summary["injected"],
            "cpu_s": execution_time(case / "log.dustyParcelFoam")}


def execution_time(log: Path) -> float:
    """The solver's last ``ExecutionTime`` (its CPU seconds) in ``log``."""
    found = re.findall(r"^ExecutionTime = (\S+) s", log.read_text(), re.M)
    if not found:
        raise RuntimeError(f"{log}: no ExecutionTime line (did the run finish?)")
    return float(found[-1])


def markdown(result: dict[str, object]) -> str:
    rows = result["rows"]
    assert isinstance(rows, list)
    head = "| gas level (cells) | Δt [μs] | maxCourant | " + " | ".join(MEASURES.values()) + " | CPU per run [s] |"
    collisions = "DSMC" if result.get("collisions", True) else "No collisions"
    lines = [f"{collisions} at α_p∞ = {result.get('alpha', '1e-3')}, {result['shape']}s of 10 μm, "
             f"{result['parcels']} parcels × "
             f"{result['seeds']} seeds per row (mean ± s.e. over the seeds); maxCourant 0: one collision "
             "per time step, 'tutorial': the particle tutorial's dsmcCoeffs/maxCourant.", "", head,
             "|" + "---|" * (len(MEASURES) + 4)]
    for r in rows:
        cells = " | ".join(f"{r[k][0]:.4g} ± {r[k][1]:.2g}" for k in MEASURES)
        co = r.get("maxCourant")
        cpu = r.get("cpu_s")
        cpu_range = f"{min(cpu):.0f}–{max(cpu):.0f}" if isinstance(cpu, list) and cpu else ""
        lines.append(f"| {r['level']} ({r['cells']}) | {r['deltaT'] * 1e6:g} | "
                     f"{'tutorial' if co is None else f'{co:g}'} | {cells} | {cpu_range} |")
    return "\n".join(lines) + "\n"


def run(runs: list[Run], shape: str, seeds: int, parcels: int, out: Path, jobs: int,
        alpha: str = "1e-3", collisions: bool = True) -> dict[str, object]:
    from dustyfoam.claims import gas_level
    from dustyfoam.gascase import converged_case

    out.mkdir(parents=True, exist_ok=True)
    gases = {level: converged_case(level) for level in {r[0] for r in runs}}
    tasks = [(r, k) for r in runs for k in range(1, seeds + 1)]
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(
            lambda t: run_one(shape, t[0], t[1], gases[t[0][0]], parcels, out, alpha, collisions), tasks))
    rows = []
    for r in runs:
        samples = [res for (r2, _), res in zip(tasks, results) if r2 == r]
        lv, dt, courant = r
        row: dict[str, object] = {"level": lv, "deltaT": dt, "maxCourant": courant,
                                  "cells": gas_level(gases[lv]).get("cells", "?")}
        for k in MEASURES:
            row[k] = pooled([s[k] for s in samples])
        row["cpu_s"] = [s["cpu_s"] for s in samples]
        rows.append(row)
    result = {"shape": shape, "alpha": alpha, "collisions": collisions, "seeds": seeds, "parcels": parcels,
              "rows": rows,
              "gas_cases": {lv: str(g) for lv, g in gases.items()}}
    (out / "dsmcConvergence.json").write_text(json.dumps(result, indent=1) + "\n")
    (out / "dsmcConvergence.md").write_text(markdown(result))
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.dsmcconvergence", description=__doc__.splitlines()[0])
    parser.add_argument("--runs", nargs="+", type=parse_run,
                        default=[parse_run(r) for r in DEFAULT_RUNS],
                        help="level:deltaT[:maxCourant] (default: " + " ".join(DEFAULT_RUNS) + ")")
    parser.add_argument("--shape", default="sphere", choices=("sphere", "ellipsoid", "cutPrism", "prism"))
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--parcels", type=int, default=3000, help="default: the claims' collisional runs' 3000")
    parser.add_argument("--alpha", default="1e-3", help="free-stream volume fraction (default the claims' 1e-3)")
    parser.add_argument("--no-collisions", dest="collisions", action="store_false",
                        help="the same runs without collisions (the reference of the shielding)")
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args(argv)
    if args.seeds < 2:
        parser.error("--seeds: at least 2 (the standard errors come from the scatter over the seeds)")
    result = run(args.runs, args.shape, args.seeds, args.parcels, args.out.resolve(), args.jobs,
                 args.alpha, args.collisions)
    print(markdown(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
