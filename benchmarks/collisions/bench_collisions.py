#!/usr/bin/env python3
"""Cost added by the DSMC collisions per parcel-step.

The homogeneous-cooling box (tutorials/validation/homogeneousCooling) with
``parcelsPerCell`` K parcels in each of n x n cells of 1 mm (2D, 1 mm
thick), K in 10-200 and K n^2 from 10^4 to 10^6 parcels, the same number
density and temperature, time step 7 us: about 0.05 accepted collisions
(0.1 collisions per particle) per parcel-step, the usual DSMC regime.  The
collisions are elastic (a_pn = a_pt = 1, the same kernel arithmetic as any
other pair) so that the state, hence the collision rate and the cost of the
motion, is the same at every step and in both runs.  Each configuration is run twice, with ``collisionModel
dsmc`` and ``none``:

- ``dsmc ns``: the model's own timer over its whole collide() (counting
  sort, NTC, write-back), printed by the model at the end, per parcel-step;
- ``diff ns``: the difference of the two runs' CPU times (ExecutionTime)
  over the parcel-steps (includes injection noise; the machine is shared).

With ``--subcells S`` the partners come from subcells of about S parcels
(``dsmcCoeffs/subcellParcels``), which adds the parcels' positions.

One collision step per time step (``dsmcCoeffs/maxCourant 0``): the cost of
the collisions themselves. ``--max-courant C`` divides the steps as a case with
that entry does (the particle tutorial's 0.25, the default of the entry): each
collision step also moves the whole cloud, which ``diff ns`` then includes.

Usage::

    benchmarks/collisions/bench_collisions.py [--quick] [--subcells 2]

Prints a Markdown table (benchmarks/README.md, section "Collisions").
"""

from __future__ import annotations

import argparse
import datetime
import math
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CASE = ROOT / "tutorials" / "validation" / "homogeneousCooling"


def foam(args: list[str], cwd: Path) -> str:
    proc = subprocess.run(
        args, cwd=cwd, env={**os.environ, "PWD": str(cwd)}, capture_output=True, text=True
    )
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(args)} failed in {cwd}:\n{proc.stdout[-3000:]}{proc.stderr}")
    return proc.stdout + proc.stderr


def make_case(
    work: Path, n: int, ppc: int, steps: int, collisions: str, subcells: float = 0,
    max_courant: float = 0,
) -> Path:
    case = work / f"n{n}_k{ppc}_{collisions}"
    shutil.copytree(CASE, case, ignore=shutil.ignore_patterns("log.*", "postProcessing"))
    foam(["./Allclean"], case)
    dt = 7e-6
    params = {
        "nCells": str(n),
        "L": f"{n * 1e-3}",
        "deltaT": f"{dt}",
        "endTime": f"{steps * dt}",
        "nWrites": "0.5",  # no write time in the run
        "a_pn": "1",
        "a_pt": "1",
    }
    for k, v in params.items():
        foam(["foamDictionary", "constant/caseParameters", "-entry", k, "-set", v], case)
    cp = "constant/cloudProperties"
    foam(["foamDictionary", cp, "-entry", "maxwellianBoxCoeffs/nParcels", "-remove"], case)
    foam(["foamDictionary", cp, "-entry", "maxwellianBoxCoeffs/parcelsPerCell", "-add", str(ppc)], case)
    foam(["foamDictionary", cp, "-entry", "dsmcCoeffs/writeGranularTemperature", "-set", "false"], case)
    foam(["foamDictionary", cp, "-entry", "dsmcCoeffs/subcellParcels", "-set", f"{subcells}"], case)
    foam(["foamDictionary", cp, "-entry", "dsmcCoeffs/maxCourant", "-add", f"{max_courant:g}"], case)
    foam(["foamDictionary", cp, "-entry", "collisionModel", "-set", collisions], case)
    foam(["blockMesh"], case)
    (case / "0").mkdir(exist_ok=True)
    for f in (case / "0.orig").iterdir():
        shutil.copy(f, case / "0" / f.name)
    return case


def run(case: Path) -> tuple[float, float | None, float | None]:
    """(CPU seconds, dsmc ns per parcel-step, collisions per parcel-step)."""
    log = foam(["dustyParcelFoam"], case)
    (case / "log.dustyParcelFoam").write_text(log)
    cpu = float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", log)[-1])
    m = re.search(r"\(([0-9.eE+-]+) per parcel-step\).*?([0-9.eE+-]+) ns per parcel-step", log)
    if m:
        return cpu, float(m.group(2)), float(m.group(1))
    return cpu, None, None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer, smaller configurations")
    ap.add_argument("--subcells", type=float, default=0, help="parcels per subcell (0: none)")
    ap.add_argument("--max-courant", type=float, default=0,
                    help="dsmcCoeffs/maxCourant (0, the default here: one collision step per time step)")
    args = ap.parse_args()

    ppcs = [10, 50, 200]
    totals = [10_000, 100_000] if args.quick else [10_000, 100_000, 1_000_000]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for total in totals:
            for ppc in ppcs:
                n = max(2, round(math.sqrt(total / ppc)))
                nparcels = n * n * ppc
                steps = max(10, min(200, round(2e6 / nparcels)))
                cpu_on, ns, coll = run(make_case(work, n, ppc, steps, "dsmc", args.subcells, args.max_courant))
                cpu_off, _, _ = run(make_case(work, n, ppc, steps, "none"))
                diff = 1e9 * (cpu_on - cpu_off) / (nparcels * steps)
                rows.append((nparcels, ppc, n * n, steps, coll, ns, diff, cpu_off, cpu_on))
                print(f"{nparcels:>8} parcels, {ppc:>3}/cell: dsmc {ns:6.1f} ns/parcel-step,"
                      f" diff {diff:6.1f} ns, {coll:.3f} coll/parcel-step", flush=True)
                shutil.rmtree(work / f"n{n}_k{ppc}_dsmc")
                shutil.rmtree(work / f"n{n}_k{ppc}_none")

    print()
    print(f"{datetime.date.today().isoformat()}, 2 cores (shared), one rank, "
          f"OpenFOAM v1912 Debian, Opt build, subcellParcels {args.subcells:g}, maxCourant {args.max_courant:g}")
    print()
    print("| parcels | per cell | cells | steps | collisions per parcel-step "
          "| dsmc ns per parcel-step | CPU difference ns per parcel-step "
          "| CPU s without | CPU s with |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]:.3f} | {r[5]:.1f} | {r[6]:.1f} "
              f"| {r[7]:.2f} | {r[8]:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
