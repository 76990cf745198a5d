#!/usr/bin/env python3
"""The cylinder case's costs: collisions on/off at the same step, 1 vs 2 ranks.

Runs the particle tutorial on the cached coarse gas field and prints
(1) the wall time of the shielding case (alpha_p 1e-3, 10 um spheres) with and
without DSMC collisions at the same time step (goal: with <= 1.5x without),
(2) the particle solver's wall time on 1 and 2 ranks (speed-up).

Usage: benchmarks/cylinder/run.py [--parcels N] [--quick]
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
from pathlib import Path

from dustyfoam import studies as S
from dustyfoam.gascase import ensure_gas_case


def clock_time(log: Path) -> float:
    m = re.findall(r"ClockTime = ([0-9.eE+-]+) s", log.read_text())
    return float(m[-1])


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--parcels", type=int, default=4000)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--out", type=Path, default=Path("/tmp/dustyfoam-bench-cylinder"))
    a = p.parse_args()
    parcels = 1000 if a.quick else a.parcels
    gas = ensure_gas_case("coarse")
    if a.out.exists():
        shutil.rmtree(a.out)
    a.out.mkdir(parents=True)

    rows = []
    for coll in ("none", "dsmc"):
        s = S.Scenario(f"shield_{coll}", {"volumeFraction": "1e-3", "collisionModel": coll,
                                          "wallInteraction": "sphereRebound"}, delta_t=S.COLLISION_DT)
        case = S.run_scenario(s, gas, a.out, parcels)
        rows.append((coll, clock_time(case / "log.dustyParcelFoam")))
    print(f"shielding case, {parcels} parcels, deltaT {S.COLLISION_DT} s, cores {os.cpu_count()}")
    print("| collisions | solver wall time [s] |\n|---|---|")
    for coll, t in rows:
        print(f"| {coll} | {t:.2f} |")
    print(f"ratio with/without: {rows[1][1] / rows[0][1]:.2f} (goal <= 1.5)\n")

    # 1 vs 2 ranks, no collisions, prisms (the heaviest rebound)
    serial = S.run_scenario(S.Scenario("ranks1", {"shapeFractions": S.SHAPES["prism"]}), gas, a.out, 5 * parcels)
    par = a.out / "ranks2"
    shutil.copytree(serial, par, ignore=shutil.ignore_patterns("[0-9]*", "log.*", "postProcessing", "processor*"))
    subprocess.run(["./Allrun-parallel", "-no-pictures"], cwd=par, check=True, capture_output=True)
    t1 = clock_time(serial / "log.dustyParcelFoam")
    t2 = clock_time(par / "log.dustyParcelFoam")
    print(f"prisms, {5 * parcels} parcels: 1 rank {t1:.2f} s, 2 ranks {t2:.2f} s, speed-up {t1 / t2:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
