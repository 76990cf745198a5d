#!/usr/bin/env python3
"""Wall time of the cylinder particle case on 1, 2 and (oversubscribed) 4 ranks.

The particle tutorial (spheres, patchInflow, no collisions) with ``--parcels``
parcels to ``--end`` seconds on the frozen gas, serial and decomposed
(hierarchical: (1 2 1), (2 2 1) -- the latter cuts through the stagnation
region and the rebounded layer). Prints a table of the solver's wall time
(ClockTime), the speed-up against serial, the parallel efficiency, and the
load imbalance (max/mean parcels per rank, averaged over the written times),
which with the exchange of parcels at processor patches is what limits it.
The counters of every run must equal the serial run's (checked).

Usage: benchmarks/parallel/scaling.py [--parcels N] [--end T] [--ranks 1 2 4]
                                      [--gas CASE] [--out DIR]
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
from pathlib import Path

from dustyfoam import particles as P
from dustyfoam.foamrun import PROJECT_DIR, copy_case, run

SPLITS = {1: (1, 1, 1), 2: (1, 2, 1), 3: (1, 3, 1), 4: (2, 2, 1), 6: (3, 2, 1), 8: (4, 2, 1)}


def clock_time(log: Path) -> float:
    return float(re.findall(r"ClockTime = ([0-9.eE+-]+) s", log.read_text())[-1])


def cpu_time(log: Path) -> float:
    """The master rank's CPU time (ExecutionTime): below the wall time when it waited."""
    return float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", log.read_text())[-1])


def set_entries(case: Path, file: str, **entries: str) -> None:
    run(["python", "-m", "dustyfoam", "set", ".", file, *[w for kv in entries.items() for w in kv]], cwd=case)


def imbalance(case: Path, n: int) -> float:
    """max/mean parcels per rank, averaged over the written times with parcels."""
    ratios = []
    for t in P.time_dirs(case / "processor0"):
        if float(t) <= 0:
            continue
        counts = []
        for r in range(n):
            f = case / f"processor{r}" / t / "lagrangian" / "cloud" / "nParticle"
            counts.append(_count(f))
        mean = sum(counts) / n
        if mean > 0:
            ratios.append(max(counts) / mean)
    return sum(ratios) / len(ratios) if ratios else float("nan")


def _count(field: Path) -> int:
    if not field.is_file():
        return 0
    head = field.read_bytes()[:3000]
    m = re.search(rb"\n(\d+)\s*\n?\s*\(", head)
    if m is None:
        m = re.search(rb"\n(\d+)\{", head)
    return int(m.group(1)) if m else 0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--parcels", type=int, default=100000)
    p.add_argument("--end", default="4e-4", help="endTime [s] (default 4e-4: 400 steps)")
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    p.add_argument("--gas", type=Path, help="a finished gas case (default: the cached coarse one)")
    p.add_argument("--out", type=Path, default=Path("/tmp/dustyfoam-bench-parallel"))
    a = p.parse_args()
    if a.gas is None:
        from dustyfoam.gascase import ensure_gas_case

        a.gas = ensure_gas_case("coarse")
    level = __import__("json").loads((a.gas / "postProcessing" / "gasSummary.json").read_text()).get("level", "?")
    if a.out.exists():
        shutil.rmtree(a.out)
    base = copy_case(PROJECT_DIR / "tutorials" / "cylinderM3" / "particles", a.out / "base")
    set_entries(base, "constant/cloudParameters", gasCase=f'"{a.gas.resolve()}"', nParcels=str(a.parcels))
    set_entries(base, "system/controlDict", endTime=a.end, writeInterval="1e-4")
    run(["python", "-m", "dustyfoam.particles", "import-gas", str(a.gas), "."], cwd=base)

    load0 = os.getloadavg()[0]
    rows = []
    ref = None
    for n in a.ranks:
        case = a.out / f"ranks{n}"
        shutil.copytree(base, case)
        env = dict(os.environ, PWD=str(case))
        if n == 1:
            run(["dustyParcelFoam"], cwd=case, log="dustyParcelFoam")
            imb = 1.0
        else:
            s = SPLITS[n]
            (case / "system" / "decomposeParDict").write_text(
                "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                f"numberOfSubdomains {n};\nmethod hierarchical;\ncoeffs {{ n ({s[0]} {s[1]} {s[2]}); order xyz; }}\n"
            )
            run(["decomposePar", "-force"], cwd=case, log="decomposePar")
            with open(case / "log.dustyParcelFoam", "w") as f:
                subprocess.run(["mpirun", "--oversubscribe", "-np", str(n), "dustyParcelFoam", "-parallel"],
                               cwd=case, env=env, stdout=f, stderr=subprocess.STDOUT, check=True)
            imb = imbalance(case, n)
        counters = P.read_counters(case / "log.dustyParcelFoam")
        if ref is None:
            ref = counters
        assert counters == ref, (n, counters, ref)
        log = case / "log.dustyParcelFoam"
        rows.append((n, clock_time(log), cpu_time(log), imb))

    t1 = rows[0][1]
    print(f"cylinder particles: {a.parcels} parcels, endTime {a.end} s, gas level {level}, "
          f"{os.cpu_count()} cores (ranks above that oversubscribed); counters equal on every rank count")
    print(f"load average before the runs: {load0:.1f} (other work on the machine slows the ranks)")
    print("| ranks | solver wall time [s] | master CPU [s] | speed-up | efficiency | load imbalance (max/mean parcels) |")
    print("|---|---|---|---|---|---|")
    for n, t, cpu, imb in rows:
        print(f"| {n} | {t:.2f} | {cpu:.2f} | {t1 / t:.2f} | {t1 / t / n:.2f} | {imb:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
