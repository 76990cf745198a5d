#!/usr/bin/env python3
"""Gas-phase benchmark: run time against error, and local vs global time stepping.

Usage (after ``. etc/bashrc``, from the repository top)::

    python benchmarks/gas/bench_gas.py levels [-levels xcoarse coarse medium] [-np 1|2]
    python benchmarks/gas/bench_gas.py paper-cost [-iterations 30]
    python benchmarks/gas/bench_gas.py wall [-level coarse] [-first-cell 0.1 ...]
    python benchmarks/gas/bench_gas.py lts-vs-global [-level coarse] [-first-cell 0.05] [-max-minutes 15]
    python benchmarks/gas/bench_gas.py sequence [-levels coarse medium] [-np 2] [-reuse]
    python benchmarks/gas/bench_gas.py grid-study [-levels xcoarse coarse medium] [-o FILE]
    python benchmarks/gas/bench_gas.py schemes [-level medium] [-iterations 600]
    python benchmarks/gas/bench_gas.py implicit [-levels coarse medium] [-max-minutes 30] [-stock-levels coarse]
                                                [-stock-cached coarse] [-lusgs]
    python benchmarks/gas/bench_gas.py mach [-mach 1.5 3.18 4.0 4.5 6.4] [-level coarse] [-jobs 2]
    python benchmarks/gas/bench_gas.py table            # print the tables from the saved results

``levels`` runs ``tutorials/cylinderM3/gas`` to its automatic steady-state stop
on each level (serial, or 2 ranks with ``-np 2``) and tabulates cells,
iterations, wall time and the error of standoff, p_stag, q_stag and cd
against the finest level, with Richardson extrapolation from the three finest
levels (a factor-2 sequence) where three are there.

``wall`` reruns a level with other first-cell heights (wall resolution).

``paper-cost`` times a few LTS iterations on the paper mesh (~310 000 cells).

``lts-vs-global`` runs one mesh (by default ``coarse`` with the wall
resolution of the paper level, first cell 0.05 D/sqrt(Re_D)) twice: the
project's settings (LTS, local Courant number from controlDict, Billig start, automatic stop) and stock
rhoCentralFoam global time stepping (Euler, maxCo 0.5, same start). Both
write fields every ``-write`` steps; the wall time to the same answer is
the first written time after which the standoff and q_stag stay within 1% of
the LTS steady answer.

``sequence`` is the tutorial's own path to a level: ``Allrun(-parallel) -level
L`` with grid sequencing (coarse, then each finer level from the converged
coarser one), in a fresh, empty cache under build/bench/gas/cache (as on a fresh
clone), or with ``-reuse`` reading the converged entries of the project cache
(build/test-cache). Per level: cells, start, iterations, CPU and wall time of
the solver, and the answer.

``grid-study`` is ``python -m dustyfoam.gas grid-study`` on what the project
cache already holds, serial or parallel entries alike (it runs nothing):
gridStudy.json and the Markdown table of the gas README.

``schemes`` restarts the converged cache entry of a level (default medium)
with each pseudo-time integration for ``-iterations`` iterations: stock
rhoCentralFoam (forward Euler) at local Courant number 0.2 and 0.1, and
dustyCentralFoam with the third-order Runge-Kutta polynomial (1/3, 1/2, 1) and
with van Leer, Tai & Powell's upwind coefficients (0.1481, 0.4, 1) at 0.5. Per
run: the relative L2 change of rho per iteration over the last 100 iterations
(median), the same per unit of the Courant-0.2 pseudo time (divided by
maxCo/0.2), CPU per iteration, and where one further iteration changes rho
(share of the squared change in the boundary layer 40-65 deg from the
stagnation line within 0.5 mm of the wall, and beyond 1 mm).

``implicit`` runs each level cold from Billig's shock twice on the same mesh
with the same stopping rule (system/monitors: the change's orders and the
monitors): stock ``rhoCentralFoam`` with local time stepping at Courant
number 0.2 (the explicit reference, capped at ``-max-minutes``; only on
``-stock-levels``) and ``dustyCentralFoam`` with the level's update of
system/levelControls (the implicit LU-SGS step on medium and finer, or
``-lusgs`` on every level). Per run: iterations, CPU and wall time of the
solver, whether it stopped by itself, and the answer; the table gives the
differences of the implicit answers from stock's and the CPU ratio.
``-stock-cached L`` takes level L's stock run from the project cache's
cold forward-Euler entry instead (dustyCentralFoam with one stage gives
stock's fields to the last bit).

``mach`` runs the tutorial on one level from Billig's shock at other free-stream
Mach numbers (only ``Uinf`` of constant/caseParameters changed, the speed of
sound kept), ``-jobs`` runs at a time: per Mach number how the run ended (its
own stop, stalled, the iteration cap), iterations, CPU, the change per iteration
at the end, and the answer against Billig's standoff and the pitot pressure
(the gas README, "Other free streams").

Results go to build/bench/gas/*.json; runs in build/bench/gas/<name>/.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import datetime
import json
import math
import os
import resource
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
from foamlib import FoamFieldFile

from dustyfoam import gascase
from dustyfoam.foamrun import PROJECT_DIR, check_environment, copy_case
from dustyfoam.freestream import read_free_stream
from dustyfoam.gas import GasSummary, grid_study, grid_table, solver_log, summarize

TUTORIAL = PROJECT_DIR / "tutorials" / "cylinderM3" / "gas"
OUT = PROJECT_DIR / "build" / "bench" / "gas"
QUANTITIES = ("standoff_m", "p_stag_Pa", "q_stag_W_m2", "cd")


def sh(args: list[str], cwd: Path, timeout: float | None = None) -> subprocess.CompletedProcess:
    proc = subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        sys.exit(f"{' '.join(args)} failed in {cwd}:\n{proc.stdout[-3000:]}{proc.stderr[-3000:]}")
    return proc


def fresh_case(name: str) -> Path:
    case = OUT / name
    if case.exists():
        shutil.rmtree(case)
    return copy_case(TUTORIAL, case)


def set_entry(case: Path, file: str, entry: str, value: str) -> None:
    sh(["foamDictionary", file, "-entry", entry, "-set", value], cwd=case)


# ----------------------------------------------------------------------------
# levels
# ----------------------------------------------------------------------------


def run_level(level: str, nprocs: int, max_minutes: float) -> dict:
    """Allrun(-parallel) of one level; stopped after ``max_minutes`` (then the last written time counts)."""
    case = fresh_case(f"level-{level}-np{nprocs}")
    set_entry(case, "system/controlDict", "writeInterval", "1000")
    script = "./Allrun-parallel" if nprocs > 1 else "./Allrun"
    start = time.perf_counter()
    proc = subprocess.Popen([script, "-level", level], cwd=case, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        proc.wait(timeout=60 * max_minutes)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGTERM)  # the script and the solver it started
        proc.wait()
        if nprocs > 1:
            sh(["reconstructPar", "-latestTime"], cwd=case)
    total = time.perf_counter() - start
    s = asdict(summarize(case))
    s.update(level=level, nprocs=nprocs, total_wall_s=total)
    return s


def richardson(f1: float, f2: float, f3: float, r: float = 2.0) -> tuple[float, float] | None:
    """(extrapolated value, observed order) from coarse f1, medium f2, fine f3 (ratio r)."""
    d21, d32 = f2 - f1, f3 - f2
    if d21 == 0 or d32 == 0 or d32 / d21 <= 0:
        return None  # not monotone: no Richardson estimate
    p = math.log(d21 / d32) / math.log(r)
    return f3 + d32 / (r**p - 1), p


def levels_table(results: list[dict]) -> str:
    results = sorted(results, key=lambda s: s["cells"])
    finest = results[-1]
    extrap: dict[str, tuple[float, float] | None] = {q: None for q in QUANTITIES}
    if len(results) >= 3:
        for q in QUANTITIES:
            extrap[q] = richardson(*(r[q] for r in results[-3:]))
    lines = [
        "| level | ranks | cells | iterations | steady | wall time [s] | CPU time [s] | standoff [mm] | p_stag [Pa] | q_stag [W/m²] | cd |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        cells = [
            r["level"],
            str(r["nprocs"]),
            str(r["cells"]),
            str(r["iterations"]),
            "yes" if r["converged"] else "no (stopped)",
            f"{r['wall_time_s']:.0f}",
            f"{r.get('cpu_time_s', float('nan')):.0f}",
        ]
        for q, scale, fmt in (("standoff_m", 1e3, ".3f"), ("p_stag_Pa", 1, ".0f"), ("q_stag_W_m2", 1, ".0f"), ("cd", 1, ".4f")):
            err = (r[q] - finest[q]) / abs(finest[q]) * 100
            tail = "" if r is finest else f" ({err:+.2f}%)"
            cells.append(f"{r[q] * scale:{fmt}}{tail}")
        lines.append("| " + " | ".join(cells) + " |")
    if any(extrap.values()):
        row = ["Richardson (3 finest)", "", "", "", "", "", ""]
        for q, scale, fmt in (("standoff_m", 1e3, ".3f"), ("p_stag_Pa", 1, ".0f"), ("q_stag_W_m2", 1, ".0f"), ("cd", 1, ".4f")):
            e = extrap[q]
            if e is None:
                row.append("not monotone")
            else:
                err = (finest[q] - e[0]) / abs(e[0]) * 100
                row.append(f"{e[0] * scale:{fmt}} (order {e[1]:.1f}; finest {err:+.2f}%)")
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def run_wall(level: str, first_cell: float) -> dict:
    """One level with another wall resolution (first cell in D/sqrt(Re_D)), serial, to its stop."""
    case = fresh_case(f"wall-{level}-{first_cell:g}")
    sh(["./Allrun", "-level", level, "-first-cell", str(first_cell)], cwd=case)
    s = asdict(summarize(case))
    s.update(level=level, first_cell=first_cell)
    return s


def wall_table(results: list[dict]) -> str:
    lines = [
        "| level | first cell [D/√Re_D] | first cell [μm] | cells | iterations | CPU [s] | standoff [mm] | p_stag [Pa] | q_stag [W/m²] | cd |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in sorted(results, key=lambda r: (r["level"], -r["first_cell"])):
        h1 = r["first_cell"] * 0.02 / math.sqrt(r["reynolds"]) * 1e6
        lines.append(
            f"| {r['level']} | {r['first_cell']:g} | {h1:.1f} | {r['cells']} | {r['iterations']} | {r['cpu_time_s']:.0f} | "
            f"{r['standoff_m'] * 1e3:.3f} | {r['p_stag_Pa']:.0f} | {r['q_stag_W_m2']:.0f} | {r['cd']:.4f} |"
        )
    return "\n".join(lines)


# ----------------------------------------------------------------------------
# paper level cost
# ----------------------------------------------------------------------------


def paper_cost(iterations: int) -> dict:
    case = fresh_case("paper-cost")
    start = time.perf_counter()
    sh(["./Allrun.pre", "-level", "paper"], cwd=case)
    pre = time.perf_counter() - start
    set_entry(case, "system/controlDict", "endTime", str(iterations))
    set_entry(case, "system/controlDict", "writeInterval", str(10 * iterations))
    log = solver_log(case)
    log.write_text(sh([log.name.removeprefix("log.")], cwd=case).stdout)
    clocks = [float(line.split()[2]) for line in log.read_text().splitlines() if line.startswith("ExecutionTime")]
    skip = len(clocks) // 3  # leave out start-up
    per_it = (clocks[-1] - clocks[skip]) / (len(clocks) - 1 - skip)
    cells = summarize_cells(case)
    return {"cells": cells, "preprocess_s": pre, "s_per_iteration": per_it, "iterations_timed": len(clocks)}


def summarize_cells(case: Path) -> int:
    text = (case / "log.checkMesh").read_text()
    for line in text.splitlines():
        if line.strip().startswith("cells:"):
            return int(line.split()[1])
    return -1


# ----------------------------------------------------------------------------
# LTS against global time stepping
# ----------------------------------------------------------------------------


def prepare(name: str, level: str, first_cell: float | None) -> Path:
    case = fresh_case(name)
    args = ["./Allrun.pre", "-level", level]
    if first_cell is not None:
        args += ["-first-cell", str(first_cell)]
    sh(args, cwd=case)
    return case


def run_solver(case: Path, max_minutes: float) -> float:
    start = time.perf_counter()
    with open(case / "log.rhoCentralFoam", "w") as log:
        try:
            subprocess.run(["rhoCentralFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT, timeout=60 * max_minutes)
        except subprocess.TimeoutExpired:
            pass
    return time.perf_counter() - start


def history(case: Path) -> list[GasSummary]:
    times = sorted((p.name for p in case.iterdir() if p.is_dir() and _number(p.name) and float(p.name) > 0), key=float)
    out = []
    for t in times:
        if (case / t / "wallHeatFlux").is_file():
            out.append(summarize(case, t))
    return out


def _number(s: str) -> bool:
    try:
        float(s)
    except ValueError:
        return False
    return True


def time_to_answer(hist: list[GasSummary], ref: GasSummary, tol: float = 0.01) -> GasSummary | None:
    """First summary after which standoff and q_stag stay within ``tol`` of ``ref``."""
    ok = [
        abs(h.standoff_m / ref.standoff_m - 1) <= tol and abs(h.q_stag_W_m2 / ref.q_stag_W_m2 - 1) <= tol for h in hist
    ]
    for i in range(len(hist)):
        if all(ok[i:]):
            return hist[i]
    return None


def lts_vs_global(level: str, first_cell: float | None, max_minutes: float, write: int) -> dict:
    lts = prepare("lts", level, first_cell)
    set_entry(lts, "system/controlDict", "writeInterval", str(write))
    set_entry(lts, "system/controlDict", "purgeWrite", "0")
    wall_lts = run_solver(lts, max_minutes)
    hist_lts = history(lts)
    ref = hist_lts[-1]

    glob = OUT / "global"
    if glob.exists():
        shutil.rmtree(glob)
    shutil.copytree(lts, glob, ignore=lambda d, n: [x for x in n if (_number(x) and float(x) > 0) or x in ("postProcessing", "log.rhoCentralFoam")])
    set_entry(glob, "system/fvSchemes", "ddtSchemes/default", "Euler")
    cd = "system/controlDict"
    for entry, value in (
        ("adjustTimeStep", "yes"),
        ("maxCo", "0.5"),
        ("deltaT", "1e-10"),
        ("maxDeltaT", "1"),
        ("endTime", "1"),
        ("writeControl", "timeStep"),
        ("writeInterval", str(write)),
        ("purgeWrite", "0"),
        ("timePrecision", "10"),
    ):
        set_entry(glob, cd, entry, value)
    sh(["foamDictionary", cd, "-entry", "functions/steadyState", "-remove"], cwd=glob)
    wall_global = run_solver(glob, max_minutes)
    hist_global = history(glob)

    hit_lts = time_to_answer(hist_lts, ref)
    hit_global = time_to_answer(hist_global, ref)
    return {
        "level": level,
        "first_cell": first_cell,
        "cells": ref.cells,
        "lts_steady": asdict(ref),
        "lts_wall_to_stop_s": ref.wall_time_s,
        "lts_to_1pct": asdict(hit_lts) if hit_lts else None,
        "global_to_1pct": asdict(hit_global) if hit_global else None,
        "global_last": asdict(hist_global[-1]) if hist_global else None,
        "global_wall_s": wall_global,
        "max_minutes": max_minutes,
    }


def lts_table(r: dict) -> str:
    ref = r["lts_steady"]
    lines = [
        f"Mesh: level {r['level']}, first cell {r['first_cell']} D/sqrt(Re_D), {r['cells']} cells; "
        "to 1%: first written step after which standoff and q_stag stay within 1% of the LTS steady answer.",
        "",
        "| run | steps to 1% | CPU [s] to 1% | wall [s] to 1% | steps run | CPU [s] run | standoff [mm] | q_stag [W/m²] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    hit = r["lts_to_1pct"]

    def cols(h: dict | None) -> str:
        return f"{h['iterations']} | {h['cpu_time_s']:.0f} | {h['wall_time_s']:.0f}" if h else "not reached | - | -"

    lines.append(
        f"| LTS (localEuler, auto stop) | {cols(hit)} | {ref['iterations']} | {ref['cpu_time_s']:.0f} | "
        f"{ref['standoff_m'] * 1e3:.3f} | {ref['q_stag_W_m2']:.0f} |"
    )
    g, last = r["global_to_1pct"], r["global_last"]
    if last:
        lines.append(
            f"| global (Euler, maxCo 0.5) | {cols(g)} | {last['iterations']} | {last['cpu_time_s']:.0f} | "
            f"{last['standoff_m'] * 1e3:.3f} | {last['q_stag_W_m2']:.0f} |"
        )
    if hit and g:
        lines += ["", f"Speed-up of LTS to the same answer (CPU time): {g['cpu_time_s'] / hit['cpu_time_s']:.1f}x"]
    elif hit and last:
        lines += [
            "",
            f"Global time stepping had not reached the answer after {last['cpu_time_s']:.0f} CPU s: "
            f"speed-up > {last['cpu_time_s'] / hit['cpu_time_s']:.1f}x",
        ]
    return "\n".join(lines)


# ----------------------------------------------------------------------------
# grid sequencing, level by level
# ----------------------------------------------------------------------------


def sequence(levels: list[str], nprocs: int, reuse: bool) -> list[dict]:
    """Converged levels through the cache (sequenced); a fresh cache unless ``reuse``."""
    if not reuse:
        fresh = OUT / "cache"
        if fresh.exists():
            shutil.rmtree(fresh)
        gascase.CACHE_DIR = fresh
        os.environ["DUSTYFOAM_GAS_CACHE"] = str(fresh)  # Allrun.pre's own calls of gascase
    parallel = nprocs > 1
    start = time.perf_counter()
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    gascase.ensure_gas_case(levels[-1], parallel)
    total = time.perf_counter() - start
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    rows = []
    for level in levels:
        case = gascase.cached_case(level, parallel) or gascase.cached_case(level, not parallel)
        if case is None:
            sys.exit(f"level {level}: no converged cache entry")
        s = json.loads((case / "postProcessing" / "gasSummary.json").read_text())
        s.update(nprocs=2 if "parallel" in case.name else 1, entry=case.name)
        rows.append(s)
    rows[-1]["total_wall_s"] = None if reuse else total
    rows[-1]["total_cpu_s"] = None if reuse else (cpu1.ru_utime + cpu1.ru_stime - cpu0.ru_utime - cpu0.ru_stime)
    rows[-1]["load_average"] = os.getloadavg()
    return rows


def sequence_table(rows: list[dict]) -> str:
    lines = [
        "| level | cells | start | ranks | iterations | converged | CPU [s] | wall [s] | standoff [mm] | p_stag [Pa] | cd | q_stag [W/m²] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['level']} | {r['cells']} | {r['start']} | {r['nprocs']} | {r['iterations']} | "
            f"{'yes' if r['converged'] else 'no'} | {r['cpu_time_s']:.0f} | {r['wall_time_s']:.0f} | "
            f"{r['standoff_m'] * 1e3:.3f} | {r['p_stag_Pa']:.0f} | {r['cd']:.4f} | {r['q_stag_W_m2']:.0f} |"
        )
    last = rows[-1]
    if last.get("total_wall_s") is not None:
        lines += ["", f"From an empty cache to {last['level']}: {last['total_wall_s'] / 60:.1f} min wall, "
                  f"{(last.get('total_cpu_s') or 0) / 60:.1f} CPU min (every process), "
                  f"load average at the end {' '.join(f'{x:.1f}' for x in last.get('load_average', ()))}"]
    return "\n".join(lines)


def cached_grid_study(levels: list[str], out: Path) -> dict:
    """Grid study of converged cache entries of either flavour (nothing is run)."""
    summaries = []
    for level in levels:
        case = gascase.cached_case(level, False) or gascase.cached_case(level, True)
        if case is None:
            sys.exit(f"level {level}: no converged entry in {gascase.CACHE_DIR}")
        summaries.append(json.loads((case / "postProcessing" / "gasSummary.json").read_text()))
    study = grid_study(summaries)
    out.write_text(json.dumps(study, indent=2) + "\n")
    return study


# ----------------------------------------------------------------------------
# pseudo-time integrations from one converged state
# ----------------------------------------------------------------------------

SCHEMES: dict[str, tuple[str, float, str]] = {
    "stock FE 0.2": ("rhoCentralFoam", 0.2, "(1)"),
    "stock FE 0.1": ("rhoCentralFoam", 0.1, "(1)"),
    "RK3 (1/3 1/2 1) 0.5": ("dustyCentralFoam", 0.5, "(0.333333 0.5 1)"),
    "vLTP (0.1481 0.4 1) 0.5": ("dustyCentralFoam", 0.5, "(0.1481 0.4 1)"),
}
"""Run name -> (solver, maxCo, multiStage coeffs)."""


def _internal(path: Path) -> np.ndarray:
    return np.asarray(FoamFieldFile(path).internal_field, dtype=float)


def _change_shares(case: Path, t1: str, t2: str) -> dict[str, float]:
    C = _internal(case / "0" / "C")
    V = _internal(case / "0" / "V")
    w = (_internal(case / t2 / "rho") - _internal(case / t1 / "rho")) ** 2 * V
    d = np.hypot(C[:, 0], C[:, 1]) - 0.5 * read_free_stream(case / "constant" / "caseParameters").D
    theta = np.degrees(np.abs(np.arctan2(C[:, 1], -C[:, 0])))
    bl = (d < 0.5e-3) & (theta > 40) & (theta < 65)
    return {"share_bl_40_65": float(w[bl].sum() / w.sum()), "share_beyond_1mm": float(w[d > 1e-3].sum() / w.sum())}


def run_scheme(source: Path, name: str, iterations: int) -> dict:
    solver, co, coeffs = SCHEMES[name]
    case = OUT / ("scheme-" + "".join(c if c.isalnum() else "-" for c in name))
    if case.exists():
        shutil.rmtree(case)
    t0 = gascase_latest(source)
    keep = {"0", t0, "constant", "system"}
    shutil.copytree(source, case, ignore=lambda d, n: [x for x in n if Path(d) == source and
                                                        (x.startswith(("processor", "log.")) or x == "postProcessing"
                                                         or (_number(x) and x not in keep))])
    (case / "timeIntegration").unlink(missing_ok=True)
    sh(["postProcess", "-func", "writeCellVolumes", "-time", "0"], cwd=case)
    cd = "system/controlDict"
    end = int(float(t0)) + iterations
    for entry, value in (("maxCo", str(co)), ("endTime", str(end)), ("writeInterval", str(iterations)),
                         ("purgeWrite", "0"), ("functions/steadyState/orders", "99")):
        set_entry(case, cd, entry, value)
    set_entry(case, "system/fvSolution", "multiStage/coeffs", coeffs)
    with open(case / f"log.{solver}", "w") as log:
        subprocess.run([solver], cwd=case, stdout=log, stderr=subprocess.STDOUT, check=True)
    cpu = [float(line.split()[2]) for line in (case / f"log.{solver}").read_text().splitlines()
           if line.startswith("ExecutionTime")]
    set_entry(case, cd, "endTime", str(end + 1))
    set_entry(case, cd, "writeInterval", "1")
    with open(case / f"log.{solver}.probe", "w") as log:
        subprocess.run([solver], cwd=case, stdout=log, stderr=subprocess.STDOUT, check=True)
    rows = [line.split() for line in next((case / "postProcessing" / "steadyState").glob("*/solutionChange.dat"))
            .read_text().splitlines() if not line.startswith("#")]
    tail = [float(r[1]) for r in rows if int(float(r[0])) > end - 100 and int(float(r[0])) <= end]
    change = float(np.median(tail))
    out = {"run": name, "solver": solver, "maxCo": co, "coeffs": coeffs, "start": t0, "iterations": iterations,
           "change_per_iteration": change, "change_per_unit_time": change / (co / 0.2),
           "cpu_per_iteration_s": (cpu[-1] - cpu[0]) / max(1, len(cpu) - 1),
           "history": [(int(float(r[0])), float(r[1])) for r in rows]}
    out.update(_change_shares(case, str(end), str(end + 1)))
    return out


def gascase_latest(case: Path) -> str:
    return max((p.name for p in case.iterdir() if p.is_dir() and _number(p.name) and float(p.name) > 0), key=float)


def schemes_table(rows: list[dict]) -> str:
    lines = [
        f"From the converged state (iteration {rows[0]['start']}), {rows[0]['iterations']} iterations each:",
        "",
        "| integration | solver | maxCo | change of ρ per iteration | per unit of Co-0.2 pseudo time | CPU per iteration [s] | "
        "share in the boundary layer 40–65° | share beyond 1 mm (shock) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['run']} | {r['solver']} | {r['maxCo']} | {r['change_per_iteration']:.2e} | "
            f"{r['change_per_unit_time']:.2e} | {r['cpu_per_iteration_s']:.3f} | {r['share_bl_40_65'] * 100:.1f} % | "
            f"{r['share_beyond_1mm'] * 100:.1f} % |"
        )
    return "\n".join(lines)


# ----------------------------------------------------------------------------


# ----------------------------------------------------------------------------
# implicit against stock
# ----------------------------------------------------------------------------

LUSGS_ENTRY = "LUSGS { omega 1; nSweeps 2; }"
"""The implicit step as system/levelControls gives it to medium and finer."""


def _cpu_seconds(pid: int) -> float:
    """User + system CPU seconds of a running process (/proc/<pid>/stat)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _last_monitors(case: Path) -> dict[str, float]:
    """The last row of the stop criterion's solutionChange.dat: iteration, change per field, monitors."""
    dat = next((case / "postProcessing" / "steadyState").glob("*/solutionChange.dat"), None)
    if dat is None:
        return {}
    lines = [line for line in dat.read_text().splitlines() if line.strip()]
    header = [line for line in lines if line.startswith("#")][-1].lstrip("#").split()
    return dict(zip(header, (float(x) for x in lines[-1].split())))


def run_cold(level: str, solver: str, max_minutes: float, lusgs: bool, max_cpu_s: float | None = None) -> dict:
    """One cold run (Billig start) of ``level`` with ``solver``, stopped by the monitors, after
    ``max_minutes`` of wall time or after ``max_cpu_s`` CPU seconds of the solver."""
    name = f"implicit-{level}-{solver}{'-lusgs' if lusgs else ''}"
    case = fresh_case(name)
    sh(["./Allrun.pre", "-level", level, "-cold"], cwd=case)
    ti = case / "timeIntegration"
    if solver == "rhoCentralFoam":
        ti.write_text("maxCo 0.2;\n")  # stock: forward Euler at the coarse levels' Courant number
    elif lusgs and "LUSGS" not in ti.read_text():
        ti.write_text(f"maxCo 100;\nmultiStage {{ coeffs (1); }}\n{LUSGS_ENTRY}\n")
    log = case / f"log.{solver}"
    start = time.perf_counter()
    with open(log, "w") as out:
        proc = subprocess.Popen([solver], cwd=case, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        deadline = start + 60 * max_minutes
        while proc.poll() is None:
            if time.perf_counter() > deadline or (max_cpu_s is not None and _cpu_seconds(proc.pid) > max_cpu_s):
                os.killpg(proc.pid, signal.SIGINT)  # v1912 writes no time on SIGINT: the last write counts
                proc.wait()
                break
            time.sleep(5)
    wall = time.perf_counter() - start
    times = [p.name for p in case.iterdir() if p.is_dir() and _number(p.name) and float(p.name) > 0]
    row = {"level": level, "solver": solver, "update": ti.read_text().strip(), "wall_s": wall, "case": str(case),
           "at_stop": _last_monitors(case)}
    if times:
        row.update(asdict(summarize(case, log=log)))
    else:
        text = log.read_text()
        cpu = [float(x.split()[2]) for x in text.splitlines() if x.startswith("ExecutionTime")]
        row.update(converged=False, iterations=text.count("\nTime = "), cpu_time_s=cpu[-1] if cpu else None)
    return row


def cached_stock(level: str) -> dict | None:
    """The project cache's cold entry of ``level`` if it ran forward Euler (stock rhoCentralFoam to the bit)."""
    case = gascase.cached_case(level, False, True) or gascase.cached_case(level, False, False)
    if case is None or "LUSGS" in (case / "timeIntegration").read_text():
        return None
    s = json.loads((case / "postProcessing" / "gasSummary.json").read_text())
    if s["start"] != "billig" or "coeffs          ( 1 )" not in (case / "timeIntegration").read_text():
        return None
    s.update(level=level, solver="rhoCentralFoam", update=(case / "timeIntegration").read_text().strip(),
             wall_s=s["wall_time_s"], case=str(case), from_cache=True)
    return s


def implicit_table(rows: list[dict]) -> str:
    stock = {r["level"]: r for r in rows if r["solver"] == "rhoCentralFoam" and r.get("cd") is not None}
    lines = [
        "| level | cells | solver | iterations | stopped by itself | CPU [s] | wall [s] | standoff [mm] | p_stag [Pa] "
        "| cd | q_stag [W/m²] | vs stock: standoff, p_stag, cd, q_stag | CPU ratio |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        name = r["solver"] + (" (LU-SGS)" if "LUSGS" in r.get("update", "") else "")
        if r.get("from_cache"):
            name = "dustyCentralFoam forward Euler (stock to the bit; cache entry)"
        if r.get("cd") is None:
            lines.append(f"| {r['level']} | – | {name} | {r['iterations']} | no | {r['cpu_time_s'] or 0:.0f} | "
                         f"{r['wall_s']:.0f} | – | – | – | – | – | – |")
            continue
        ref = stock.get(r["level"])
        diff, ratio = "–", "–"
        if ref is not None and ref is not r:
            diff = ", ".join(f"{100 * (r[k] / ref[k] - 1):+.3f} %" for k in ("standoff_m", "p_stag_Pa", "cd", "q_stag_W_m2"))
            ratio = f"{ref['cpu_time_s'] / r['cpu_time_s']:.1f}" + ("" if ref["converged"] else " (stock capped)")
        lines.append(
            f"| {r['level']} | {r['cells']} | {name} | {r['iterations']} | {'yes' if r['converged'] else 'no'} | "
            f"{r['cpu_time_s']:.0f} | {r['wall_s']:.0f} | {r['standoff_m'] * 1e3:.4f} | {r['p_stag_Pa']:.1f} | "
            f"{r['cd']:.5f} | {r['q_stag_W_m2']:.0f} | {diff} | {ratio} |"
        )
    return "\n".join(lines)


# ----------------------------------------------------------------------------
# mach
# ----------------------------------------------------------------------------


def run_mach(mach: float, level: str) -> dict:
    """The tutorial at free-stream Mach number ``mach`` (Uinf scaled, the rest as shipped), from Billig's shock."""
    fs = read_free_stream(TUTORIAL / "constant" / "caseParameters")
    uinf = mach * fs.Uinf / fs.mach
    case = fresh_case(f"mach-{mach:g}-{level}")
    set_entry(case, "constant/caseParameters", "Uinf", f"{uinf:.6g}")
    proc = subprocess.run(["./Allrun", "-level", level], cwd=case, capture_output=True, text=True)
    log = solver_log(case).read_text() if solver_log(case).is_file() else ""
    ended = (
        "own stop" if "steady state reached" in log
        else "stalled" if "NOT steady: stalled" in log
        else "iteration cap" if proc.returncode != 0 and "End" in log
        else f"failed ({proc.returncode})"
    )
    s = asdict(summarize(case))
    change = None
    f = case / "postProcessing" / "steadyState" / "0" / "solutionChange.dat"
    if f.is_file():
        rows = [line.split() for line in f.read_text().splitlines() if line and not line.startswith("#")]
        if rows:
            change = max(float(x) for x in rows[-1][1:4])
    s.update(requested_mach=mach, Uinf=uinf, ended=ended, exit=proc.returncode, final_change=change)
    return s


def mach_table(rows: list[dict]) -> str:
    lines = [
        "| M | Uinf [m/s] | level | ended | iterations | CPU [s] | change at the end | standoff vs Billig "
        "| p_stag vs pitot | Allrun exit |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in sorted(rows, key=lambda r: (r["level"], r["mach"])):
        change = f"{r['final_change']:.1e}" if r.get("final_change") is not None else ""
        lines.append(
            f"| {r['mach']:.2f} | {r['Uinf']:.0f} | {r['level']} | {r['ended']} | {r['iterations']} "
            f"| {r['cpu_time_s']:.0f} | {change} | {100 * (r['standoff_m'] / r['standoff_billig_m'] - 1):+.1f} % "
            f"| {100 * (r['p_stag_Pa'] / r['p_pitot_Pa'] - 1):+.2f} % | {r['exit']} |"
        )
    return "\n".join(lines)


def save(name: str, data: object) -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    meta = {"date": datetime.date.today().isoformat(), "cores": os.cpu_count()}
    (OUT / f"{name}.json").write_text(json.dumps({"meta": meta, "data": data}, indent=2) + "\n")


def load(name: str) -> object | None:
    f = OUT / f"{name}.json"
    return json.loads(f.read_text())["data"] if f.is_file() else None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("levels")
    p.add_argument("-levels", nargs="+", default=["xcoarse", "coarse", "medium"])
    p.add_argument("-np", type=int, default=1)
    p.add_argument("-max-minutes", type=float, default=60)
    p = sub.add_parser("paper-cost")
    p.add_argument("-iterations", type=int, default=30)
    p = sub.add_parser("lts-vs-global")
    p.add_argument("-level", default="coarse")
    p.add_argument("-first-cell", type=float, default=0.05)
    p.add_argument("-max-minutes", type=float, default=15)
    p.add_argument("-write", type=int, default=500)
    p = sub.add_parser("wall")
    p.add_argument("-level", default="coarse")
    p.add_argument("-first-cell", type=float, nargs="+", default=[0.1])
    p = sub.add_parser("sequence")
    p.add_argument("-levels", nargs="+", default=["coarse", "medium"])
    p.add_argument("-np", type=int, default=2)
    p.add_argument("-reuse", action="store_true", help="read the project cache instead of a fresh one")
    p = sub.add_parser("grid-study")
    p.add_argument("-levels", nargs=3, default=["xcoarse", "coarse", "medium"])
    p.add_argument("-o", dest="output", default=str(TUTORIAL / "gridStudy.json"))
    p = sub.add_parser("schemes")
    p.add_argument("-level", default="medium")
    p.add_argument("-iterations", type=int, default=600)
    p.add_argument("-runs", nargs="+", default=list(SCHEMES), help="names of SCHEMES")
    p = sub.add_parser("implicit")
    p.add_argument("-levels", nargs="+", default=["coarse", "medium"])
    p.add_argument("-stock-levels", nargs="*", default=["coarse"], help="levels to run stock rhoCentralFoam on")
    p.add_argument("-lusgs", action="store_true", help="LU-SGS on every level, not only where levelControls has it")
    p.add_argument("-stock-cached", nargs="*", default=[],
                   help="levels whose stock run is the project cache's forward-Euler entry (bit-identical to stock)")
    p.add_argument("-max-minutes", type=float, default=30)
    p.add_argument("-max-cpu-seconds", type=float, default=None,
                   help="stop a run after this many CPU seconds of its solver (a budget, e.g. 5x the implicit chain's)")
    p.add_argument("-stock-only", action="store_true",
                   help="run only stock on -stock-levels (the implicit answer is the cache's sequenced entry)")
    p = sub.add_parser("mach")
    p.add_argument("-mach", type=float, nargs="+", default=[1.5, 3.18, 4.0, 4.5, 6.4])
    p.add_argument("-level", default="coarse")
    p.add_argument("-jobs", type=int, default=2, help="runs at a time")
    sub.add_parser("table")
    args = parser.parse_args()
    check_environment()

    if args.cmd == "levels":
        old = {(r["level"], r["nprocs"]): r for r in (load("levels") or [])}
        for level in args.levels:
            old[(level, args.np)] = run_level(level, args.np, args.max_minutes)
            save("levels", list(old.values()))
    elif args.cmd == "wall":
        old = {(r["level"], r["first_cell"]): r for r in (load("wall") or [])}
        for fc in args.first_cell:
            old[(args.level, fc)] = run_wall(args.level, fc)
            save("wall", list(old.values()))
    elif args.cmd == "paper-cost":
        save("paper-cost", paper_cost(args.iterations))
    elif args.cmd == "lts-vs-global":
        save("lts-vs-global", lts_vs_global(args.level, args.first_cell, args.max_minutes, args.write))
    elif args.cmd == "sequence":
        save("sequence", sequence(args.levels, args.np, args.reuse))
    elif args.cmd == "schemes":
        source = gascase.cached_case(args.level, False) or gascase.cached_case(args.level, True)
        if source is None:
            sys.exit(f"level {args.level}: no converged entry in {gascase.CACHE_DIR}")
        old = {r["run"]: r for r in (load("schemes") or [])}
        for name in args.runs:
            old[name] = run_scheme(source, name, args.iterations)
            save("schemes", list(old.values()))
    elif args.cmd == "implicit":
        old = {(r["level"], r["solver"], "LUSGS" in r.get("update", "")): r for r in (load("implicit") or [])}
        for level in args.levels:
            stock = cached_stock(level) if level in args.stock_cached else None
            if stock is not None:
                old[(level, "rhoCentralFoam", False)] = stock
            runs = (["rhoCentralFoam"] if level in args.stock_levels and stock is None else []) + \
                ([] if args.stock_only else ["dustyCentralFoam"])
            for solver in runs:
                r = run_cold(level, solver, args.max_minutes, args.lusgs, args.max_cpu_seconds)
                old[(level, solver, "LUSGS" in r["update"])] = r
                save("implicit", list(old.values()))
    elif args.cmd == "grid-study":
        print(grid_table(cached_grid_study(args.levels, Path(args.output))))
        return
    elif args.cmd == "mach":
        old = {(r["requested_mach"], r["level"]): r for r in (load("mach") or [])}
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for r in pool.map(lambda m: run_mach(m, args.level), args.mach):
                old[(r["requested_mach"], r["level"])] = r
        save("mach", list(old.values()))

    levels, paper, lts, wall = load("levels"), load("paper-cost"), load("lts-vs-global"), load("wall")
    seq, schemes, implicit, mach = load("sequence"), load("schemes"), load("implicit"), load("mach")
    if mach:
        print(mach_table(mach))
        print()
    if implicit:
        print(implicit_table(implicit))
        print()
    if schemes:
        print(schemes_table(schemes))
        print()
    if seq:
        print(sequence_table(seq))
        print()
    if levels:
        print(levels_table(levels))
    if wall:
        print()
        print(wall_table(wall))
    if paper:
        print(
            f"\npaper level: {paper['cells']} cells, {paper['s_per_iteration']:.3f} s per LTS iteration (serial); "
            f"mesh + initial field {paper['preprocess_s']:.0f} s"
        )
    if lts:
        print()
        print(lts_table(lts))


if __name__ == "__main__":
    main()
