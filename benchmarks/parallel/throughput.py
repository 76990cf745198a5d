#!/usr/bin/env python3
"""Throughput and memory of the particle solver at 10^4, 10^5 and 10^6 parcels,
serial and on 2 ranks, so users can plan larger runs.

The cylinder particle tutorial (spheres of 10 um, patchInflow, no collisions,
the full force set) on the cached coarse gas, ``--steps`` steps of the
tutorial's deltaT. Parcel-steps are counted from the solver's progress line of
every step (parcels in flight, all ranks); memory is the largest resident set
of a solver process (wait4; on 2 ranks the larger rank), also per parcel in
flight at the end. The counters of the 2-rank run must equal the serial run's.

Usage: benchmarks/parallel/throughput.py [--parcels 10000 100000 1000000]
                                         [--steps 100] [--ranks 1 2]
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

from dustyfoam import particles as P
from dustyfoam.dictedit import get_entry, set_values
from dustyfoam.foamrun import PROJECT_DIR, copy_case, run
from dustyfoam.gascase import ensure_gas_case

HERE = Path(__file__).resolve().parent
WORK = PROJECT_DIR / "build" / "bench-throughput"


def solve(case: Path, ranks: int) -> tuple[float, float, int]:
    """(wall s, CPU s of the solver processes, max RSS kB)."""
    cmd = ["dustyParcelFoam"]
    if ranks > 1:
        (case / "system" / "decomposeParDict").write_text(
            "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
            f"numberOfSubdomains {ranks};\nmethod hierarchical;\n"
            f"coeffs {{ n (1 {ranks} 1); order xyz; }}\n")
        run(["decomposePar", "-force"], cwd=case, log="decomposePar")
        cmd = ["mpirun", "--oversubscribe", "-np", str(ranks), "dustyParcelFoam", "-parallel"]
    # GNU time: the largest resident set of its child's process tree as waited
    # for (a child of this Python process would count the forked interpreter)
    rss_file = case / "maxrss.txt"
    start = time.perf_counter()
    with open(case / "log.dustyParcelFoam", "w") as out:
        proc = subprocess.Popen(["/usr/bin/time", "-f", "%M %U %S", "-o", str(rss_file), *cmd],
                                cwd=case, stdout=out, stderr=subprocess.STDOUT,
                                env=dict(os.environ, PWD=str(case)))
        status = proc.wait()
    wall = time.perf_counter() - start
    if status != 0:
        raise RuntimeError(f"dustyParcelFoam failed in {case}")
    rss, user, system = rss_file.read_text().split()[-3:]
    return wall, float(user) + float(system), int(rss)


def parcel_steps(log: Path) -> tuple[int, int]:
    """(sum over steps of the parcels in flight, the parcels in flight at the end)."""
    flying = [int(m) for m in re.findall(r"in flight (\d+)", log.read_text())]
    return sum(flying), flying[-1] if flying else 0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--parcels", type=int, nargs="+", default=[10000, 100000, 1000000])
    p.add_argument("--steps", type=int, default=100)
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    a = p.parse_args()
    gas = ensure_gas_case("coarse")
    rows = []
    if WORK.exists():
        shutil.rmtree(WORK)
    for n in a.parcels:
        base = copy_case(PROJECT_DIR / "tutorials" / "cylinderM3" / "particles", WORK / f"n{n}" / "base")
        set_values(base, "constant/cloudParameters", gasCase=f'"{gas}"', nParcels=str(n))
        dt = float(get_entry((base / "system" / "controlDict").read_text(), "deltaT"))
        set_values(base, "system/controlDict", endTime=f"{a.steps * dt:.6g}",
                   writeInterval=f"{a.steps * dt:.6g}", infoInterval="1")
        run(["python", "-m", "dustyfoam.particles", "import-gas", str(gas), "."], cwd=base)
        ref = None
        for ranks in a.ranks:
            case = WORK / f"n{n}" / f"ranks{ranks}"
            if case.exists():
                shutil.rmtree(case)
            shutil.copytree(base, case)
            wall, cpu, rss = solve(case, ranks)
            steps, flying = parcel_steps(case / "log.dustyParcelFoam")
            counters = P.read_counters(case / "log.dustyParcelFoam")
            ref = ref or counters
            assert counters == ref, (n, ranks, counters, ref)
            rows.append({"parcels": n, "ranks": ranks, "parcel_steps": steps, "wall_s": wall,
                         "cpu_s": cpu, "rss_MB": rss / 1024, "in_flight_end": flying})
            print(rows[-1], flush=True)

    print(f"\n{a.steps} steps, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}\n")
    print("| parcels | ranks | parcel-steps | wall [s] | CPU [s] | parcel-steps/s (wall) |"
          " per core | max RSS [MB] | RSS per parcel in flight [B] |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        rate = r["parcel_steps"] / r["wall_s"]
        per_parcel = r["rss_MB"] * 1024 * 1024 / max(r["in_flight_end"] / r["ranks"], 1)
        print(f"| {r['parcels']} | {r['ranks']} | {r['parcel_steps']:.3g} | {r['wall_s']:.1f} |"
              f" {r['cpu_s']:.1f} | {rate:.3g} | {rate / r['ranks']:.3g} | {r['rss_MB']:.0f} |"
              f" {per_parcel:.0f} |")
    (HERE / "throughput.json").write_text(json.dumps(rows, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
