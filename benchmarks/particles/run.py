#!/usr/bin/env python3
"""Particle benchmark: stock uncoupledKinematicParcelFoam against dustyParcelFoam.

One run, the same frozen coarse cylinder gas field (``ensure_gas_case("coarse")``),
the same block of spheres (1 and 10 um) in the free stream ahead of the bow shock:

(a) run time against error: CPU and wall time of runs with N parcels at step
    dt against the L2 distance (over theta <= 90 deg) of their Delta E/E(theta)
    from each solver's own reference run with 16x the largest N and dt/4, the
    bins weighted by the reference's impacts (``--weighting bins``: alike);
(b) cost per parcel-step at the same deltaT and maxCo with the full force set;
(c) time to locate the injected parcels, 1e4-1e6 parcels;
(d) maximum resident memory per parcel at 1e6 parcels (minus an empty cloud).

Part (a) can also run each solver with stratified (Latin hypercube) start
positions (``--solvers ...,dusty-full-stratified,stock-stratified``): dusty
with its cloud block's ``positionSampling stratified``, stock with the same
kind of positions written into its ``manualInjection`` file by this script.

Stock has no Delta E/E output: its ``patchPostProcessing`` cloud function
records every parcel reaching the cylinder with its velocity before the
rebound; with the constant restitution (U_n+ = -e U_n-, U_t+ = (1 - mu) U_t-
in stock's convention) the energy after the impact follows, and this script
bins it by theta exactly as dustyParcelFoam's wallStatistics does.

Usage::

    . etc/bashrc && python benchmarks/particles/run.py --quick   # ~2 min
    . etc/bashrc && python benchmarks/particles/run.py --full    # ~15 min

Runs go to ``build/bench-particles/``; tables are printed and written to
``benchmarks/particles/results.json``, plots to ``benchmarks/particles/*.png`` (``*-quick.png`` for --quick).
Every run is serial (one core).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from dustyfoam import particles as P
from dustyfoam.foamrun import PROJECT_DIR, check_environment, copy_case
from dustyfoam.gascase import ensure_gas_case

HERE = Path(__file__).resolve().parent
WORK = PROJECT_DIR / "build" / "bench-particles"
STOCK_CASE = HERE / "stockCase"
DUSTY_CASE = PROJECT_DIR / "tutorials" / "cylinderM3" / "particles"
STOCK_APP = "/usr/bin/uncoupledKinematicParcelFoam"

# The block: in the uniform free stream between the inlet (x = -0.04) and
# the bow shock (x ~ -0.0167), centred on the axis; the cylinder (R = 0.01)
# is centred at the origin, the stagnation point at (-0.01, 0).
BLOCK_X0 = -0.0385
BLOCK_LENGTH = 0.02
BLOCK_WIDTH = {1e-6: 0.001, 10e-6: 0.02}  # 1 um: only the axis' stream tube hits
U_INF = 600.0
RHO_P = 2650.0
E_REST, MU_REST = 0.5, 0.9  # dustyParcelFoam's restitution (U_t+ = mu U_t-)
BIN_WIDTH = 5.0
MAX_CO = 0.3
SINGLE_CORE: list[str] = []  # serial runs; CPU time is measured, not pinned

PHYSICS = {
    "comparable": dict(drag="schillerNaumann", lift="none", torque="none", wall="restitution"),
    "full": dict(drag="henderson", lift="magnus", torque="dennis", wall="sphereRebound"),
}


@dataclass
class Run:
    """One solver run and what it cost."""

    solver: str  # stock | dusty-comparable | dusty-full, each may end in -stratified
    d: float
    n: int
    dt: float
    end: float
    write: bool = True  # write the results at the end (wall statistics)
    cpu_s: float = 0.0
    wall_s: float = 0.0
    max_rss_kB: int = 0
    parcel_steps: int = 0
    steps: int = 0
    impacts: int = 0
    lost: int = 0
    locate_s: float = math.nan
    step_cpu_s: list[float] = field(default_factory=list)
    path: str = ""


def sh(args: list[str], cwd: Path) -> None:
    subprocess.run(args, cwd=cwd, check=True, capture_output=True, text=True,
                   env=dict(os.environ, PWD=str(cwd)))


def foam_set(case: Path, dict_path: str, entry: str, value: str) -> None:
    sh(["foamDictionary", dict_path, "-entry", entry, "-set", value], case)


def timed(args: list[str], cwd: Path, log: Path, lib: Path | None = None) -> tuple[float, float, int]:
    """Run, return (CPU s, wall s, max RSS kB) of the process from wait4 (lib: libraries first)."""
    env = dict(os.environ, PWD=str(cwd))
    if lib is not None:
        env["LD_LIBRARY_PATH"] = f"{lib}:{env.get('LD_LIBRARY_PATH', '')}"
    start = time.perf_counter()
    with open(log, "w") as out:
        proc = subprocess.Popen(SINGLE_CORE + args, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, env=env)
        _, status, ru = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        tail = "\n".join(log.read_text().splitlines()[-30:])
        raise RuntimeError(f"{args[0]} failed in {cwd}:\n{tail}")
    return ru.ru_utime + ru.ru_stime, wall, int(ru.ru_maxrss)


def block_positions(n: int, d: float, seed: int, stratified: bool = False) -> np.ndarray:
    """Uniform positions in the block; ``stratified``: a Latin hypercube (each
    of the n slices along x and along y holds one position)."""
    rng = np.random.default_rng(seed)
    w = BLOCK_WIDTH[d]
    u = rng.uniform(0.0, 1.0, (2, n))
    if stratified:
        u = (np.stack([rng.permutation(n), rng.permutation(n)]) + u) / n
    x = BLOCK_X0 + BLOCK_LENGTH * u[0]
    y = -0.5 * w + w * u[1]
    return np.column_stack([x, y, np.zeros(n)])


def write_positions(path: Path, pos: np.ndarray) -> None:
    """vectorGlobalIOField in binary (cheap to read even at 1e6 parcels)."""
    header = (
        "FoamFile\n{\n    version 2.0;\n    format binary;\n    class vectorField;\n"
        "    arch \"LSB;label=32;scalar=64\";\n    object kinematicCloudPositions;\n}\n\n"
    )
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(f"{len(pos)}\n(".encode())
        f.write(np.ascontiguousarray(pos, dtype="<f8").tobytes())
        f.write(b")\n")


# --------------------------------------------------------------------------- stock


def make_stock(case: Path, gas: Path, gas_time: str, r: Run, seed: int) -> None:
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(STOCK_CASE, case)
    shutil.copytree(gas / "constant" / "polyMesh", case / "constant" / "polyMesh")
    for f in ("caseParameters", "derivedParameters", "thermophysicalProperties"):
        shutil.copy2(gas / "constant" / f, case / "constant" / f)
    (case / "0").mkdir()
    for f in ("U", "p", "T"):
        shutil.copy2(gas / gas_time / f, case / "0" / f)
    # the frozen p is only read: a plain outlet condition (waveTransmissive
    # needs the gas solver's fields)
    foam_set(case, "0/p", "boundaryField.outlet", "{ type zeroGradient; }")
    steps = round(r.end / r.dt)
    cd = "system/controlDict"
    # the gas case's transport (constantPrSutherland: Sutherland's mu) is in
    # the project's library, which stock then loads as the gas solver does
    foam_set(case, cd, "libs", '("libconstantPrSutherlandThermo.so")')
    foam_set(case, cd, "deltaT", f"{r.dt:g}")
    foam_set(case, cd, "endTime", f"{steps * r.dt:.10g}")
    foam_set(case, cd, "writeInterval", str(steps if r.write else 10 * steps))
    kp = "constant/kinematicCloudProperties"
    foam_set(case, kp, "solution.maxCo", f"{MAX_CO:g}")
    inj = "subModels.injectionModels.block"
    foam_set(case, kp, f"{inj}.sizeDistribution.fixedValueDistribution.value", f"{r.d:g}")
    foam_set(case, kp, f"{inj}.U0", f"({U_INF:g} 0 0)")
    foam_set(case, kp, "subModels.standardWallInteractionCoeffs.e", f"{E_REST:g}")
    foam_set(case, kp, "subModels.standardWallInteractionCoeffs.mu", f"{1 - MU_REST:g}")
    write_positions(case / "constant" / "kinematicCloudPositions",
                    block_positions(r.n, r.d, seed, r.solver.endswith("-stratified")))


_STOCK_STEP = re.compile(r"^Time = (\S+)$")
_STOCK_N = re.compile(r"Current number of parcels\s+= (\d+)")
_STOCK_ET = re.compile(r"^ExecutionTime = (\S+) s")


def parse_stock_log(log: Path, r: Run) -> None:
    counts: list[int] = []
    ets: list[float] = []
    for line in log.read_text().splitlines():
        m = _STOCK_N.search(line)
        if m:
            counts.append(int(m.group(1)))
            continue
        m = _STOCK_ET.match(line)
        if m:
            ets.append(float(m.group(1)))
    r.steps = len(counts)
    # parcels moved in step k: those present after step k-1 (all n in step 1)
    r.parcel_steps = r.n + sum(counts[:-1])
    r.step_cpu_s = [b - a for a, b in zip(ets[:-1], ets[1:])]
    r.step_cpu_s.insert(0, ets[0] if ets else math.nan)
    r.lost = r.n - counts[0] if counts else 0  # not located at injection


def stock_wall_bins(case: Path, d: float) -> P.WallBins:
    """Delta E/E(theta) of the stock run from its patchPostProcessing records."""
    posts = sorted((case / "postProcessing" / "lagrangian").rglob("cylinder.post"))
    rows = []
    for post in posts:
        for line in post.read_text().splitlines():
            if line.startswith("#") or not line.strip():
                continue
            nums = [float(v) for v in re.findall(r"[-+0-9.eE]+", line)]
            # time proc (x y z) nParticle d (Ux Uy Uz)
            rows.append(nums)
    nbins = int(round(180 / BIN_WIDTH))
    a = np.array(rows) if rows else np.zeros((0, 10))
    x, y = a[:, 2], a[:, 3]
    U = a[:, 7:10]
    w = a[:, 5]
    r_ = np.hypot(x, y)
    theta = np.degrees(np.arccos(np.clip(-x / np.maximum(r_, 1e-300), -1, 1)))
    # outward wall normal (out of the fluid, into the body): -r/|r|
    nw = -np.column_stack([x, y, np.zeros_like(x)]) / r_[:, None]
    un = np.sum(U * nw, axis=1)
    ut = U - un[:, None] * nw
    e_in = np.sum(U * U, axis=1)
    e_out = (E_REST * un) ** 2 + (MU_REST**2) * np.sum(ut * ut, axis=1)
    de = (e_in - e_out) / U_INF**2  # (E_in - E_out)/(m V_inf^2/2)
    k = np.minimum((theta / BIN_WIDTH).astype(int), nbins - 1)
    parcels = np.bincount(k, minlength=nbins).astype(float)
    sw = np.bincount(k, weights=w, minlength=nbins)
    swde = np.bincount(k, weights=w * de, minlength=nbins)
    swde2 = np.bincount(k, weights=w * de * de, minlength=nbins)
    mean = np.where(sw > 0, swde / np.maximum(sw, 1e-300), 0.0)
    var = np.where(sw > 0, swde2 / np.maximum(sw, 1e-300) - mean**2, 0.0)
    se = np.sqrt(np.maximum(var, 0) / np.maximum(parcels, 1))
    z = np.zeros(nbins)
    return P.WallBins(
        theta_deg=(np.arange(nbins) + 0.5) * BIN_WIDTH, parcels=parcels, particles=sw,
        mean_dE_over_E=mean, stderr_dE_over_E=se, mean_impact_angle_deg=z,
        mean_impact_speed_m_s=z, mean_contacts=z, energy_lost_J=z,
    )


# --------------------------------------------------------------------------- dusty


def make_dusty(case: Path, gas: Path, r: Run, physics: str, seed: int, stratified: bool = False) -> None:
    if case.exists():
        shutil.rmtree(case)
    copy_case(DUSTY_CASE, case)
    cp = "constant/cloudParameters"
    foam_set(case, cp, "gasCase", f'"{gas}"')
    sh([sys.executable, "-m", "dustyfoam.particles", "import-gas", str(gas), "."], case)
    ph = PHYSICS[physics]
    foam_set(case, cp, "wallInteraction", ph["wall"])
    foam_set(case, cp, "restitution", f"{{ e {E_REST:g}; mu {MU_REST:g}; }}")
    foam_set(case, cp, "binWidth", f"{BIN_WIDTH:g}")
    cl = "constant/cloudProperties"
    foam_set(case, cl, "maxCo", f"{MAX_CO:g}")
    foam_set(case, cl, "drag", f"{{ type {ph['drag']}; }}")
    foam_set(case, cl, "lift", f"{{ type {ph['lift']}; }}")
    foam_set(case, cl, "torque", f"{{ type {ph['torque']}; }}")
    # stock computes no phase fields: switch their averaging off
    foam_set(case, cl, "cloudFunctions/phaseFields", "{ type particlePhaseFields; averagingStart 1e30; }")
    foam_set(case, cl, "injectionModel", "cloudBlock")
    w = BLOCK_WIDTH[r.d]
    coeffs = (
        f"{{ SOI 0; origin ({BLOCK_X0:g} {-0.5 * w:g} 0); length {BLOCK_LENGTH:g}; width {w:g}; "
        f"volumeFraction 1e-4; nParcels {r.n}; density {RHO_P:g}; velocity ({U_INF:g} 0 0); "
        f"omega (0 0 0); seed {seed}; positionSampling {'stratified' if stratified else 'random'}; "
        f"sizeDistribution {{ type fixed; d {r.d:g}; }} "
        "shapes { fractions { sphere 1; } ratioDistribution fixed; bByA 0.8; cByB 1; } }"
    )
    foam_set(case, cl, "cloudBlockCoeffs", coeffs)
    steps = round(r.end / r.dt)
    cd = "system/controlDict"
    foam_set(case, cd, "deltaT", f"{r.dt:g}")
    foam_set(case, cd, "endTime", f"{steps * r.dt:.10g}")
    foam_set(case, cd, "writeControl", "timeStep")
    foam_set(case, cd, "writeInterval", str(steps if r.write else 10 * steps))
    foam_set(case, cd, "infoInterval", "1")
    foam_set(case, cd, "stopWhenFinished", "false")


_DUSTY_LINE = re.compile(r"in flight (\d+), escaped \d+, deposited \d+, lost (\d+), impacts (\d+), wall time/step (\S+) s")
_LOCATED = re.compile(r"located in (\S+) s")


def parse_dusty_log(log: Path, r: Run) -> None:
    counts: list[int] = []
    walls: list[float] = []
    text = log.read_text()
    for line in text.splitlines():
        m = _DUSTY_LINE.search(line)
        if m:
            counts.append(int(m.group(1)))
            r.lost = int(m.group(2))
            r.impacts = int(m.group(3))
            walls.append(float(m.group(4)))
    r.steps = len(counts)
    r.parcel_steps = r.n + sum(counts[:-1])
    r.step_cpu_s = walls  # wall per step (the solver prints no per-step CPU)
    m = _LOCATED.search(text)
    if m:
        r.locate_s = float(m.group(1))


# --------------------------------------------------------------------------- runs


class Bench:
    def __init__(self, gas: Path, baseline: Path | None = None) -> None:
        self.gas = gas
        self.baseline = baseline  # bin/ and lib/ of an earlier build: the solver "dusty-full-baseline"
        self.gas_time = P.time_dirs(gas)[-1]
        self.runs: list[Run] = []

    def run(
        self, solver: str, d: float, n: int, dt: float, end: float, seed: int = 1, tag: str = "",
        write: bool = True,
    ) -> Run:
        r = Run(solver, d, n, dt, end, write)
        name = f"{tag}{solver}-d{d * 1e6:g}um-n{n}-dt{dt:g}-s{seed}"
        case = WORK / name
        r.path = str(case)
        if solver.startswith("stock"):
            make_stock(case, self.gas, self.gas_time, r, seed)
            r.cpu_s, r.wall_s, r.max_rss_kB = timed([STOCK_APP], case, case / "log.stock")
            parse_stock_log(case / "log.stock", r)
        else:
            make_dusty(case, self.gas, r, solver.split("-")[1], seed, solver.endswith("-stratified"))
            app, lib = "dustyParcelFoam", None
            if solver.endswith("-baseline"):
                assert self.baseline is not None
                app, lib = str(self.baseline / "bin" / "dustyParcelFoam"), self.baseline / "lib"
            r.cpu_s, r.wall_s, r.max_rss_kB = timed([app], case, case / "log.dustyParcelFoam", lib)
            parse_dusty_log(case / "log.dustyParcelFoam", r)
        print(
            f"  {name}: cpu {r.cpu_s:.2f} s wall {r.wall_s:.2f} s, {r.steps} steps, "
            f"{r.parcel_steps:.3g} parcel-steps, rss {r.max_rss_kB / 1024:.0f} MB",
            flush=True,
        )
        self.runs.append(r)
        return r

    def bins(self, r: Run) -> P.WallBins:
        case = Path(r.path)
        if r.solver.startswith("stock"):
            return stock_wall_bins(case, r.d)
        return P.read_wall_statistics(case)


def l2(a: P.WallBins, ref: P.WallBins, weighting: str = "impacts") -> float:
    """The project's relative L2 of Delta E/E over theta <= 90 deg (bins hit in
    both), the bins weighted by the reference's impacts (``impacts``) or alike
    (``bins``: a grazing bin near 90 deg with one or two parcels of the run
    then counts as much as a bin of hundreds, and its scatter dominates)."""
    return P.l2_difference(a, ref, theta_max=90.0, weighting=weighting)


SOLVERS = ("stock", "dusty-comparable", "dusty-full")
SAMPLED_SOLVERS = SOLVERS + tuple(f"{s}-stratified" for s in SOLVERS)


def startup_cpu(b: Bench, s: str, d: float, dt: float) -> float:
    """CPU of a 1-parcel, 1-step run: reading the mesh, the gas and the models."""
    return b.run(s, d, 1, dt, dt, tag="startup-", write=False).cpu_s


def part_a(
    b: Bench, ladder: list[int], dts: list[float], end: float, seeds: int,
    sizes: tuple[float, ...] = (10e-6, 1e-6), weighting: str = "impacts",
    solvers: tuple[str, ...] = SOLVERS,
) -> dict[str, object]:
    """Each solver against its own reference (16 x max N, min dt / 4); a row's
    ``l2`` is weighted by ``weighting``, ``l2_bins`` and ``l2_impacts`` are both."""
    out: dict[str, object] = {}
    for d in sizes:
        for s in solvers:
            print(f"(a) {s} d = {d * 1e6:g} um", flush=True)
            t0 = startup_cpu(b, s, d, max(dts))
            ref = b.run(s, d, 16 * max(ladder), min(dts) / 4, end, seed=1000, tag="a-ref-")
            ref_bins = b.bins(ref)
            rows = []
            for dt in dts:
                for n in ladder:
                    for seed in range(1, seeds + 1):
                        r = b.run(s, d, n, dt, end, seed=seed, tag="a-")
                        rb = b.bins(r)
                        rows.append(dict(n=n, dt=dt, seed=seed, cpu_s=r.cpu_s, loop_cpu_s=r.cpu_s - t0,
                                         wall_s=r.wall_s, impacts=int(rb.parcels.sum()),
                                         l2=l2(rb, ref_bins, weighting),
                                         l2_bins=l2(rb, ref_bins, "bins"),
                                         l2_impacts=l2(rb, ref_bins, "impacts")))
            out[f"{s}/{d * 1e6:g}"] = dict(
                startup_cpu_s=t0, weighting=weighting,
                ref=dict(n=ref.n, dt=ref.dt, cpu_s=ref.cpu_s, impacts=int(ref_bins.parcels.sum())),
                ref_theta=ref_bins.theta_deg.tolist(), ref_dE=ref_bins.mean_dE_over_E.tolist(),
                ref_se=ref_bins.stderr_dE_over_E.tolist(), ref_parcels=ref_bins.parcels.tolist(),
                rows=rows,
            )
    return out


def part_b(b: Bench, n: int, dt: float, end: float, repeat: int = 1) -> dict[str, object]:
    """CPU per parcel-step: (CPU of the run - CPU of a 1-step run) / parcel-steps after step 1.

    With repeat > 1 the solvers take turns, each measured that many times; the
    least CPU of the runs counts (the others are load of the shared machine).
    """
    out: dict[str, object] = {}
    solvers = ["stock", "dusty-full", "dusty-comparable"]
    if b.baseline is not None:
        solvers.insert(2, "dusty-full-baseline")
    for d in (1e-6, 10e-6):
        costs: dict[str, list[float]] = {s: [] for s in solvers}
        for _ in range(repeat):
            for s in solvers:
                print(f"(b) {s} d = {d * 1e6:g} um", flush=True)
                one = b.run(s, d, n, dt, dt, tag="b1-", write=False)
                full = b.run(s, d, n, dt, end, tag="b-", write=False)
                ps = full.parcel_steps - n
                costs[s].append((full.cpu_s - one.cpu_s) / ps)
                cost = min(costs[s])
                out[f"{s}/{d * 1e6:g}"] = dict(n=n, dt=dt, steps=full.steps, parcel_steps=ps,
                                              cpu_s=cost * ps, us_per_ps=cost * 1e6,
                                              ps_per_s=1 / cost, wall_s=full.wall_s,
                                              us_per_ps_runs=[c * 1e6 for c in costs[s]])
    return out


def part_cd(b: Bench, sizes: list[int], dt: float) -> dict[str, object]:
    """Locating N injected parcels, and max RSS per parcel (no writes).

    For each N a 1-step and a 2-step run: the second step's CPU is
    cpu(2) - cpu(1); the injection's CPU is cpu(1) - cpu(1, one parcel) - that.
    dustyParcelFoam also prints its own locate time (a clock, so wall time).
    """
    out: dict[str, object] = {}
    d = 10e-6
    for s in ("stock", "dusty-full"):
        print(f"(c, d) {s}", flush=True)
        empty = b.run(s, d, 1, dt, dt, tag="c1-", write=False)
        for n in sizes:
            one = b.run(s, d, n, dt, dt, tag="c1-", write=False)
            two = b.run(s, d, n, dt, 2 * dt, tag="c2-", write=False)
            step2 = two.cpu_s - one.cpu_s
            inject = one.cpu_s - empty.cpu_s - step2
            out[f"{s}/{n}"] = dict(
                n=n, inject_cpu_s=inject, us_per_parcel=inject / n * 1e6,
                printed_locate_s=one.locate_s,
                printed_us_per_parcel=one.locate_s / n * 1e6,
                step2_cpu_s=step2, rss_kB=two.max_rss_kB, empty_rss_kB=empty.max_rss_kB,
                bytes_per_parcel=(two.max_rss_kB - empty.max_rss_kB) * 1024 / n,
                lost=one.lost,
            )
    return out


def part_conv(b: Bench, n: int, dts: list[float], end: float) -> dict[str, object]:
    """1 um spheres: parcels reaching the wall by t = end against the step."""
    out: dict[str, object] = {}
    for s in SOLVERS:
        print(f"(conv) {s} d = 1 um", flush=True)
        rows = []
        for dt in dts:
            r = b.run(s, 1e-6, n, dt, end, tag="conv-")
            bins = b.bins(r)
            w = bins.particles
            mean = float((w * bins.mean_dE_over_E).sum() / w.sum()) if w.sum() > 0 else math.nan
            rows.append(dict(dt=dt, impacts=int(bins.parcels.sum()), mean_dE_over_E=mean, cpu_s=r.cpu_s))
        out[s] = rows
    return out


# --------------------------------------------------------------------------- report


def print_tables(res: dict[str, dict[str, object]]) -> None:
    if "conv" in res:
        print("\n(conv) 1 um spheres, parcels on the wall by the end time against dt")
        print("| solver | " + " | ".join(f"dt {r['dt']:g}" for r in next(iter(res["conv"].values()))) + " |")  # type: ignore[union-attr, attr-defined]
        print("|---|" + "---|" * len(next(iter(res["conv"].values()))))  # type: ignore[arg-type]
        for s, rows in res["conv"].items():
            print(f"| {s} | " + " | ".join(f"{r['impacts']} ({r['mean_dE_over_E']:.2e})" for r in rows) + " |")  # type: ignore[attr-defined, index]
    if "a" in res:
        weighting = next(iter(res["a"].values())).get("weighting", "bins")  # type: ignore[union-attr]
        print(f"\n(a) run time against error (L2 of dE/E(theta) vs own reference, bins weighted: {weighting})")
        print("| solver | d [um] | N | dt [s] | seeds | CPU [s] | loop CPU [s] | impacts | L2 mean | L2 max |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for key, v in res["a"].items():
            s, d = key.split("/")
            for g in group_rows(v["rows"]):  # type: ignore[index]
                print(f"| {s} | {d} | {g['n']} | {g['dt']:g} | {g['seeds']} | {g['cpu_s']:.2f} | "
                      f"{g['loop_cpu_s']:.2f} | {g['impacts']:.0f} | {g['l2']:.4f} | {g['l2_max']:.4f} |")
            ref = v["ref"]  # type: ignore[index]
            print(f"| {s} ref | {d} | {ref['n']} | {ref['dt']:g} | 1 | {ref['cpu_s']:.1f} | | {ref['impacts']} | 0 | |")
    if "b" in res:
        print("\n(b) cost per parcel-step (CPU, start-up and injection subtracted)")
        print("| solver | d [um] | N | steps | parcel-steps | CPU [s] | us/parcel-step | parcel-steps/s |")
        print("|---|---|---|---|---|---|---|---|")
        for key, v in res["b"].items():
            s, d = key.split("/")
            print(f"| {s} | {d} | {v['n']} | {v['steps']} | {v['parcel_steps']:.3g} | {v['cpu_s']:.2f} | {v['us_per_ps']:.3f} | {v['ps_per_s']:.3g} |")
    if "cd" in res:
        print("\n(c, d) locating injected parcels, memory")
        print("| solver | N | injection CPU [s] | CPU us/parcel | printed locate [s] | printed us/parcel | max RSS [MB] | bytes/parcel |")
        print("|---|---|---|---|---|---|---|---|")
        for key, v in res["cd"].items():
            s, _ = key.split("/")
            print(f"| {s} | {v['n']:.0e} | {v['inject_cpu_s']:.3f} | {v['us_per_parcel']:.2f} | "
                  f"{v['printed_locate_s']:.3f} | {v['printed_us_per_parcel']:.2f} | {v['rss_kB'] / 1024:.0f} | {v['bytes_per_parcel']:.0f} |")


def group_rows(rows: list[dict[str, float]]) -> list[dict[str, float]]:
    """Mean over seeds of each (N, dt) of part (a)."""
    groups: dict[tuple[int, float], list[dict[str, float]]] = {}
    for row in rows:
        groups.setdefault((int(row["n"]), float(row["dt"])), []).append(row)
    out = []
    for (n, dt), rs in groups.items():
        out.append(dict(
            n=n, dt=dt, seeds=len(rs),
            cpu_s=float(np.mean([r["cpu_s"] for r in rs])),
            loop_cpu_s=float(np.mean([r["loop_cpu_s"] for r in rs])),
            impacts=float(np.mean([r["impacts"] for r in rs])),
            l2=float(np.mean([r["l2"] for r in rs])), l2_max=float(np.max([r["l2"] for r in rs])),
        ))
    return out


def time_to_error(rows: list[dict[str, float]], target: float = 0.02) -> dict[str, float]:
    """The cheapest (N, dt) whose mean L2 over seeds is <= target (nan if none)."""
    ok = [g for g in group_rows(rows) if g["l2"] <= target]
    if not ok:
        return dict(n=math.nan, dt=math.nan, cpu_s=math.nan, loop_cpu_s=math.nan)
    g = min(ok, key=lambda g: g["cpu_s"])
    return dict(n=g["n"], dt=g["dt"], cpu_s=g["cpu_s"], loop_cpu_s=g["loop_cpu_s"])


def plots(res: dict[str, dict[str, object]], suffix: str = "") -> None:
    """The PNGs beside this script (suffix '-quick' for --quick runs)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    if "a" in res:
        target = float(next(iter(res["a"].values())).get("target", 0.02))  # type: ignore[union-attr]
        sizes = [d for d in ("10", "1") if any(k.endswith(f"/{d}") for k in res["a"])]
        colour = dict(zip(SOLVERS, ("tab:gray", "tab:green", "tab:blue")))

        def style(s: str) -> dict[str, str]:
            """A colour per physics, dashed for stratified positions."""
            return dict(color=colour[s.removesuffix("-stratified")], ls="--" if s.endswith("-stratified") else "-")

        fig, axes = plt.subplots(1, len(sizes), figsize=(5.8 * len(sizes), 4.4), squeeze=False)
        for ax, d in zip(axes[0], sizes):
            for s in SAMPLED_SOLVERS:
                v = res["a"].get(f"{s}/{d}")
                if not v:
                    continue
                for dt, mk in zip(sorted({r["dt"] for r in v["rows"]}, reverse=True), "os^"):  # type: ignore[index]
                    g = [x for x in group_rows(v["rows"]) if x["dt"] == dt]  # type: ignore[index]
                    ax.loglog([x["cpu_s"] for x in g], [max(x["l2"], 1e-4) for x in g], marker=mk, ms=4,
                              label=f"{s}, dt {dt:g}", **style(s))
            ax.axhline(target, color="k", ls=":", lw=0.8)
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            ax.set_xlabel("CPU time of the run [s] (mean over seeds)")
            ax.set_ylabel("L2 of ΔE/E(θ) vs own reference")
            ax.set_title(f"{d} μm spheres (dashed: stratified positions)")
            ax.legend(fontsize=6, ncol=2)
        fig.tight_layout()
        fig.savefig(HERE / f"time_vs_error{suffix}.png", dpi=110)
        plt.close(fig)

        fig, axes = plt.subplots(1, len(sizes), figsize=(5.8 * len(sizes), 4.4), squeeze=False)
        for ax, d in zip(axes[0], sizes):
            for s in SAMPLED_SOLVERS:
                v = res["a"].get(f"{s}/{d}")
                if not v:
                    continue
                th = np.array(v["ref_theta"])  # type: ignore[index]
                de = np.array(v["ref_dE"])  # type: ignore[index]
                n = np.array(v["ref_parcels"])  # type: ignore[index]
                ok = (n > 0) & (th <= 90)
                ax.plot(th[ok], de[ok], marker="o", ms=3, label=f"{s} (reference)", **style(s))
            if d == "1":
                ax.set_yscale("log")
            ax.set_xlabel("θ [deg]")
            ax.set_ylabel("ΔE/E")
            ax.set_title(f"{d} μm spheres")
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(HERE / f"reference_dE{suffix}.png", dpi=110)
        plt.close(fig)

    if "b" in res:
        fig, ax = plt.subplots(figsize=(7, 4.4))
        labels, vals = [], []
        for key, v in res["b"].items():
            labels.append(key.replace("dusty-", "").replace("-", "\n").replace("/", "\n") + " μm")
            vals.append(v["us_per_ps"])  # type: ignore[index]
        colours = ["tab:gray" if "stock" in k else "tab:orange" if "baseline" in k else "tab:blue"
                   for k in res["b"]]
        ax.bar(range(len(vals)), vals, color=colours)
        for i, val in enumerate(vals):
            ax.text(i, val, f"{val:.2f}", ha="center", va="bottom", fontsize=7)
        ax.set_xticks(range(len(vals)), labels, fontsize=7)
        ax.set_title("stock uncoupledKinematicParcelFoam (grey), dustyParcelFoam (blue; orange: --baseline build)",
                     fontsize=7)
        ax.axhline(1.0, color="k", ls="--", lw=0.8, label="1e6 parcel-steps/s")
        ax.set_ylabel("CPU μs per parcel-step")
        ax.legend()
        fig.tight_layout()
        fig.savefig(HERE / f"cost_per_parcel_step{suffix}.png", dpi=110)
        plt.close(fig)

    if "cd" in res:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        for s in ("stock", "dusty-full"):
            items = [v for k, v in res["cd"].items() if k.startswith(s + "/")]
            ns = [v["n"] for v in items]  # type: ignore[index]
            axes[0].loglog(ns, [max(v["us_per_parcel"], 1e-2) for v in items], "o-", label=f"{s} (CPU)")  # type: ignore[index]
            if s != "stock":
                axes[0].loglog(ns, [v["printed_us_per_parcel"] for v in items], "s--", label=f"{s} (printed)")  # type: ignore[index]
            axes[1].semilogx(ns, [v["bytes_per_parcel"] for v in items], "o-", label=s)  # type: ignore[index]
        axes[0].set_xlabel("injected parcels")
        axes[0].set_ylabel("μs per parcel to locate")
        axes[1].set_xlabel("injected parcels")
        axes[1].set_ylabel("max RSS over empty cloud, bytes/parcel")
        for ax in axes:
            ax.legend()
        fig.tight_layout()
        fig.savefig(HERE / f"locate_memory{suffix}.png", dpi=110)
        plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--quick", action="store_true", help="small sizes, minutes")
    g.add_argument("--full", action="store_true", help="the README's figures")
    ap.add_argument("--replot", type=Path, help="only redraw the plots from a results JSON")
    ap.add_argument("--parts", default="b,cd,conv,a", help="comma list of b, cd, conv, a")
    ap.add_argument("--baseline", type=Path,
                    help="(b) also time this earlier build (a folder with bin/ and lib/) as dusty-full-baseline")
    ap.add_argument("--repeat", type=int, default=1, help="(b) runs per solver, taking turns; the least CPU counts")
    ap.add_argument("--parcels", type=int, help="(b) parcels (default 20000 --full, 2000 --quick)")
    ap.add_argument("--gas", type=Path, help="a converged gas case to use (default: ensure_gas_case('coarse'))")
    ap.add_argument("--target", type=float, default=0.02,
                    help="(a) the L2 error whose CPU time is compared (default 0.02)")
    ap.add_argument("--weighting", choices=("impacts", "bins"), default="impacts",
                    help="(a) the L2's bins weighted by the reference's impacts (default) or alike")
    ap.add_argument("--sizes", default="10,1", help="(a) particle diameters in um, comma list (default 10,1)")
    ap.add_argument("--ladder", help="(a) parcel numbers N, comma list (default 25,...,800 --full; 100,400 --quick)")
    ap.add_argument("--solvers", default=",".join(SOLVERS),
                    help=f"(a) comma list of {', '.join(SAMPLED_SOLVERS)} (default: the first three; "
                    "-stratified: Latin hypercube start positions)")
    args = ap.parse_args(argv)
    solvers = tuple(args.solvers.split(","))
    bad = [s for s in solvers if s not in SAMPLED_SOLVERS]
    if bad:
        ap.error(f"--solvers: unknown {', '.join(bad)} (known: {', '.join(SAMPLED_SOLVERS)})")
    if not 0 < args.target < 1:
        ap.error(f"--target {args.target}: an L2 error in (0, 1)")
    if args.replot:
        plots(json.loads(args.replot.read_text()))
        return 0
    check_environment()
    full = args.full
    gas = args.gas.resolve() if args.gas else ensure_gas_case("coarse")
    WORK.mkdir(parents=True, exist_ok=True)
    b = Bench(gas, args.baseline.resolve() if args.baseline else None)
    dt, end = 1e-6, 1.5e-4
    parts = set(args.parts.split(","))
    res: dict[str, dict[str, object]] = {}
    t0 = time.time()
    if "b" in parts:
        res["b"] = part_b(b, args.parcels or (20000 if full else 2000), dt, end, args.repeat)
    if "cd" in parts:
        res["cd"] = part_cd(b, [10**4, 10**5, 10**6] if full else [10**4, 10**5], dt)
    if "conv" in parts:
        res["conv"] = part_conv(b, 1000 if full else 200, [1e-6, 5e-7, 2.5e-7, 1.25e-7, 6.25e-8]
                                if full else [1e-6, 2.5e-7], end)
    if "a" in parts:
        ladder = ([int(n) for n in args.ladder.split(",")] if args.ladder else
                  [25, 50, 100, 200, 400, 800] if full else [100, 400])
        res["a"] = part_a(
            b, ladder, [1e-6, 2.5e-7] if full else [1e-6], end, 3 if full else 1,
            tuple(float(x) / 1e6 for x in args.sizes.split(",")), args.weighting, solvers,
        )
        for key, v in res["a"].items():
            v["target"] = args.target  # type: ignore[index]
            v["cpu_to_target"] = time_to_error(v["rows"], args.target)  # type: ignore[index]
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=PROJECT_DIR,
                            capture_output=True, text=True).stdout.strip()
    meta = dict(date=time.strftime("%Y-%m-%d %H:%M"), commit=commit, cores=os.cpu_count(),
                load=os.getloadavg(), mode="full" if full else "quick", elapsed_s=time.time() - t0,
                baseline=str(args.baseline) if args.baseline else None, repeat=args.repeat, gas=str(gas))
    print_tables(res)
    if "a" in res:
        print(f"\nCPU to reach L2 <= {args.target:g}:")
        for key, v in res["a"].items():
            t = v["cpu_to_target"]  # type: ignore[index]
            print(f"  {key} um: N {t['n']}, dt {t['dt']:g}: CPU {t['cpu_s']:.2f} s, loop CPU {t['loop_cpu_s']:.2f} s")
    out = HERE / ("results.json" if full else "results-quick.json")
    # a run of some parts keeps the other parts of the file, each with its own meta
    prev = json.loads(out.read_text()) if out.exists() else {}
    kept = {k: v for k, v in prev.items() if k in ("a", "b", "cd", "conv") and k not in res}
    part_meta = {k: prev.get("meta_parts", {}).get(k, prev.get("meta")) for k in kept}
    part_meta.update({k: meta for k in res})
    out.write_text(json.dumps(dict(meta=meta, meta_parts=part_meta, **kept, **res), indent=1) + "\n")
    plots(res, "" if full else "-quick")
    print(f"\n{meta}\nresults: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
