"""The figure studies of the cylinder case (Figs. 9-12, a Stokes-number sweep).

Each scenario is a copy of ``tutorials/cylinderM3/particles`` with entries of
``constant/cloudParameters`` changed, run on the frozen gas of a gas case.

``python -m dustyfoam studies [--gas DIR] [--out DIR] [--parcels N] [STUDY ...]``

Studies: ``fig9`` (shapes without/with collisions, alpha 1e-3), ``fig10``
(Delta E/E(theta), spheres and prisms, without/with collisions),
``dilute`` (alpha 1e-4, collisions on/off), ``fig11`` (the lognormal laws),
``fig12`` (monosized vs polydisperse prisms), ``stokes`` (1-10 um spheres).
Each writes its PNGs and a ``<study>.json`` of numbers under ``--out``.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from dustyfoam.foamrun import PROJECT_DIR  # noqa: E402
from dustyfoam.particles import read_counters, read_wall_statistics, summary_complete, time_dirs  # noqa: E402

PARTICLES = PROJECT_DIR / "tutorials" / "cylinderM3" / "particles"

#: Time step with collisions: the collision time in the layer of rebounded
#: particles at alpha_p = 1e-3 is ~0.2 us; the model's collision steps
#: (dsmcCoeffs/maxCourant) divide it where parcels cross small cells
COLLISION_DT = 1e-7

SHAPES = {
    "sphere": "{ sphere 1; }",
    "ellipsoid": "{ ellipsoid 1; }",
    "cutPrism": "{ cutPrism 1; }",
    "prism": "{ prism 1; }",
}


@dataclass
class Scenario:
    """A particle run: a name and the cloudParameters entries it changes."""

    name: str
    entries: dict[str, str] = field(default_factory=dict)
    """Entries of ``constant/cloudParameters`` (``a/b``: entry b of sub-dictionary a)."""
    end_time: float | None = None
    write_interval: float | None = None
    delta_t: float | None = None
    properties: dict[str, str] = field(default_factory=dict)
    """Entries of ``constant/cloudProperties``, e.g. the random streams
    ``patchInflowCoeffs/seed`` and ``dsmcCoeffs/seed``."""
    functions_off: tuple[str, ...] = ()
    """Cloud functions of ``constant/cloudProperties`` (``cloudFunctions/<name>``)
    the run leaves out, e.g. ``phaseFields``, whose volume fields at every
    written time are ~70 MB on the paper mesh."""


def seed_properties(seed: int) -> dict[str, str]:
    """The cloudProperties entries of one independent run: the injection's and
    the collisions' random streams (every parcel's own stream derives from them)."""
    return {"patchInflowCoeffs/seed": str(seed), "dsmcCoeffs/seed": str(seed)}


SCENARIO_RECORD = "scenario.json"
"""File in a scenario case's postProcessing/: what it was run with (see run_scenario)."""

PENDING_RECORD = "scenario.pending.json"
"""File in a scenario case while it runs: the record it is run with (an
interrupted run of the same record continues from its written times)."""


def scenario_record(s: Scenario, gas: Path, parcels: int) -> dict[str, object]:
    """What a scenario's result depends on: its entries, the parcels, the gas
    solution (its summary: level, iterations, answer) and the particle tutorial's inputs."""
    import hashlib

    gas_summary = gas / "postProcessing" / "gasSummary.json"
    tutorial = hashlib.sha256()
    for f in sorted(p for d in ("constant", "system") for p in (PARTICLES / d).rglob("*") if p.is_file()):
        tutorial.update(str(f.relative_to(PARTICLES)).encode())
        tutorial.update(f.read_bytes())
    for f in sorted(PARTICLES.glob("All*")):
        tutorial.update(f.name.encode())
        tutorial.update(f.read_bytes())
    return {
        "entries": s.entries, "properties": s.properties, "functions_off": list(s.functions_off),
        "end_time": s.end_time,
        "write_interval": s.write_interval, "delta_t": s.delta_t, "parcels": parcels,
        "gas": str(gas.resolve()),
        "gas_summary": json.loads(gas_summary.read_text()) if gas_summary.is_file() else None,
        "tutorial": tutorial.hexdigest()[:16],
        "build": build_fingerprint(),
    }


def build_fingerprint() -> str:
    """Hash of the particle solver and the project's libraries it loads (a
    rebuilt model gives other results: the runs made before are not reused)."""
    import hashlib
    import os

    h = hashlib.sha256()
    files = [Path(os.environ.get("FOAM_USER_APPBIN", "")) / "dustyParcelFoam"]
    files += sorted(Path(os.environ.get("FOAM_USER_LIBBIN", "")).glob("*.so"))
    for f in files:
        if f.is_file():
            h.update(f.name.encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def run_scenario(s: Scenario, gas: Path, out: Path, parcels: int) -> Path:
    """Copy the particle tutorial to ``out/<name>``, set the entries, run it.

    A finished case is reused only if it was run with the same record
    (``postProcessing/scenario.json``: entries, parcels, gas solution,
    tutorial inputs and build); otherwise it is run again, saying so. An
    interrupted run (killed, or the machine stopped) whose record
    (``scenario.pending.json``) is this one continues from its last written
    time (``Allrun -resume``: the solver itself refuses changed inputs; if
    it fails, the case is run anew); its ``wallTime.txt`` then adds the
    interrupted attempts' time (each from its start to the last change of
    its solver log, see ``WALL_TIME_PENDING``) to the continuation's.
    """
    case = out / s.name
    record = json.loads(json.dumps(scenario_record(s, gas, parcels)))
    if summary_complete(case):
        found = case / "postProcessing" / SCENARIO_RECORD
        if found.is_file() and json.loads(found.read_text()) == record:
            return case  # done before, with these inputs
        print(f"{case}: run again: its inputs (entries, parcels, gas, tutorial or build) differ from the earlier run's")
    pending = case / PENDING_RECORD
    if not summary_complete(case) and pending.is_file():
        if json.loads(pending.read_text()) == record:
            print(f"{case}: interrupted before: continued from its last written time")
            try:
                return _run(case, record, ["./Allrun", "-resume", "-no-pictures"])
            except RuntimeError as e:
                print(f"{case}: the continuation failed, run anew ({str(e).splitlines()[0]})")
        else:
            print(f"{case}: interrupted before, with other inputs: run anew")
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(
        PARTICLES, case,
        ignore=shutil.ignore_patterns("log.*", "processor*", "postProcessing", "[0-9]*"),
    )
    # what an earlier run of the tutorial itself left (the imported gas
    # parameters): the copy starts as a clean clone's
    _foam(["./Allclean"], case)
    from dustyfoam import dictedit

    entries = {"gasCase": f'"{gas}"', "nParcels": str(parcels), **s.entries}
    dictedit.set_entries(case, "constant/cloudParameters", list(entries.items()))
    if s.properties:
        dictedit.set_entries(case, "constant/cloudProperties", list(s.properties.items()))
    if s.functions_off:
        dictedit.remove_entries(case, "constant/cloudProperties",
                                [f"cloudFunctions/{name}" for name in s.functions_off])
    if s.end_time is not None:
        _foam(["foamDictionary", "system/controlDict", "-entry", "endTime", "-set", f"{s.end_time}"], case)
    if s.delta_t is not None:
        _foam(["foamDictionary", "system/controlDict", "-entry", "deltaT", "-set", f"{s.delta_t}"], case)
    if s.write_interval is not None:
        _foam(["foamDictionary", "system/controlDict", "-entry", "writeInterval", "-set",
               f"{s.write_interval}"], case)
    pending.write_text(json.dumps(record, indent=2) + "\n")
    return _run(case, record, ["./Allrun", "-no-pictures"])


WALL_TIME_PENDING = "wallTime.pending.json"
"""File in a case while it runs: the wall time of its earlier, interrupted
attempts (``before_s``) and when this attempt started (``started``, seconds
since the epoch)."""


def _time_before(case: Path) -> float:
    """The wall time of the case's interrupted attempts: the recorded ones, and
    the last from its start to the last change of its solver log."""
    pending = case / WALL_TIME_PENDING
    if not pending.is_file():
        return 0.0
    data = json.loads(pending.read_text())
    log = case / "log.dustyParcelFoam"
    last = log.stat().st_mtime if log.is_file() else data["started"]
    return float(data["before_s"]) + max(0.0, last - float(data["started"]))


def _run(case: Path, record: dict[str, object], allrun: list[str]) -> Path:
    """Run the prepared case; on success its record replaces the pending one.
    A continuation's wall time adds that of the interrupted attempts."""
    before = _time_before(case) if "-resume" in allrun else 0.0
    (case / WALL_TIME_PENDING).write_text(json.dumps({"before_s": before, "started": time.time()}) + "\n")
    start = time.perf_counter()
    _foam(allrun, case)
    (case / "postProcessing" / "wallTime.txt").write_text(f"{before + time.perf_counter() - start:.2f}\n")
    (case / WALL_TIME_PENDING).unlink(missing_ok=True)
    (case / "postProcessing" / SCENARIO_RECORD).write_text(json.dumps(record, indent=2) + "\n")
    (case / PENDING_RECORD).unlink(missing_ok=True)
    return case


def _foam(args: list[str], cwd: Path) -> None:
    proc = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(args)} failed in {cwd}:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")


def written_clouds(case: Path) -> Iterator[tuple[float, Any]]:
    """The written times after 0 with parcels, and the cloud at each (pyvista
    PolyData with the parcels' fields as point data); no gas fields are read."""
    import pyvista as pv

    foam = case / "case.foam"
    foam.touch()
    reader = pv.OpenFOAMReader(str(foam))
    reader.disable_all_cell_arrays()
    for t in reader.time_values:
        if t <= 0:
            continue
        reader.set_active_time_value(t)
        data = reader.read()
        if "lagrangian" not in data.keys() or data["lagrangian"].n_blocks == 0:
            continue
        cloud = data["lagrangian"][0]
        if cloud is None or cloud.n_points == 0:
            continue
        yield float(t), cloud


def upstream_reach(case: Path, radius: float = 0.01) -> np.ndarray:
    """Per rebounded parcel, its largest distance upstream of the cylinder's
    front (x = -R) over the written times [m]."""
    reach: dict[tuple[int, int], float] = {}
    for _, cloud in written_clouds(case):
        imp = np.asarray(cloud.point_data["nImpacts"])
        ids = np.asarray(cloud.point_data["origId"])
        procs = np.asarray(cloud.point_data["origProcId"])
        d = -radius - np.asarray(cloud.points)[:, 0]
        for k in np.nonzero(imp > 0)[0]:
            key = (int(procs[k]), int(ids[k]))
            reach[key] = max(reach.get(key, 0.0), float(d[k]))
    return np.array(sorted(reach.values()))


def reach_numbers(case: Path) -> dict[str, float]:
    r = upstream_reach(case)
    if len(r) == 0:
        return {"rebounded": 0, "max_mm": 0.0, "p95_mm": 0.0, "mean_mm": 0.0}
    return {
        "rebounded": int(len(r)),
        "max_mm": 1e3 * float(r.max()),
        "p95_mm": 1e3 * float(np.percentile(r, 95)),
        "mean_mm": 1e3 * float(r.mean()),
    }


def energy_loss(case: Path, theta_max: float = 30.0) -> tuple[float, float]:
    """Impact-weighted mean Delta E/E over theta <= theta_max, and its standard error."""
    b = read_wall_statistics(case)
    ok = (b.theta_deg <= theta_max) & (b.parcels > 0)
    w = b.parcels[ok]
    mean = float((w * b.mean_dE_over_E[ok]).sum() / w.sum())
    se = float(np.sqrt(((w * b.stderr_dE_over_E[ok]) ** 2).sum()) / w.sum())
    return mean, se


def energy_loss_incoming(case: Path, theta_max: float = 30.0) -> float:
    """Energy the wall takes over theta <= theta_max, as a fraction of what the
    undisturbed cloud carries through the same projected strip."""
    from dustyfoam.particles import energy_loss_per_incoming, incoming_fraction_up_to

    _, ratio = energy_loss_per_incoming(case)
    return incoming_fraction_up_to(read_wall_statistics(case), ratio, theta_max)


def plot_energy_loss(cases: dict[str, Path], out: Path, title: str) -> None:
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, case in cases.items():
        b = read_wall_statistics(case)
        ok = (b.parcels > 0) & (b.theta_deg <= 90)
        ax.errorbar(b.theta_deg[ok], b.mean_dE_over_E[ok], yerr=b.stderr_dE_over_E[ok],
                    marker="o", ms=3, capsize=2, label=label)
    ax.set_xlabel(r"$\theta$ [deg]")
    ax.set_ylabel(r"$\Delta E/E$")
    ax.set_title(title)
    ax.set_xlim(0, 90)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def study_fig9(gas: Path, out: Path, parcels: int, collisions: bool = True) -> dict[str, object]:
    from dustyfoam.pictures import mach_particles_plot

    result: dict[str, object] = {}
    models = ["none", "dsmc"] if collisions else ["none"]
    for coll in models:
        for shape, fractions in SHAPES.items():
            s = Scenario(f"fig9_{shape}_{coll}", {
                "shapeFractions": fractions, "volumeFraction": "1e-3",
                "collisionModel": coll
            }, write_interval=2e-5, delta_t=COLLISION_DT if coll == "dsmc" else None)
            case = run_scenario(s, gas, out, parcels)
            png = mach_particles_plot(case, out=out / f"fig9_{shape}_{coll}.png")
            result[s.name] = {"picture": str(png), **reach_numbers(case),
                              "contacts": float(json.loads((case / "postProcessing" / "particleSummary.json")
                                                           .read_text())["mean_contacts"])}
    return result


def study_fig10(gas: Path, out: Path, parcels: int, alpha: str = "1e-3", tag: str = "fig10") -> dict[str, object]:
    cases = {}
    result: dict[str, object] = {}
    for shape in ("sphere", "prism"):
        for coll in ("none", "dsmc"):
            s = Scenario(f"{tag}_{shape}_{coll}", {
                "shapeFractions": SHAPES[shape], "volumeFraction": alpha, "collisionModel": coll,
            }, delta_t=COLLISION_DT if coll == "dsmc" else None)
            case = run_scenario(s, gas, out, parcels)
            label = f"{shape}, {'with' if coll == 'dsmc' else 'without'} p-p collisions"
            cases[label] = case
            m, se = energy_loss(case)
            result[s.name] = {"dE_over_E_theta_le_30": m, "stderr": se,
                              "dE_over_E_incoming_theta_le_30": energy_loss_incoming(case)}
    plot_energy_loss(cases, out / f"{tag}.png", rf"$\alpha_{{p\infty}}$ = {alpha}")
    return result


def study_fig11(out: Path) -> dict[str, object]:
    d = np.linspace(0.05, 40, 800)
    fig, ax = plt.subplots(figsize=(6, 4))
    for sigma in (1.2, 1.728):
        s = math.log(sigma)
        dg = 10.0 * math.exp(s * s)
        g = np.exp(-((np.log(d) - math.log(dg)) / (math.sqrt(2) * s)) ** 2) / (math.sqrt(2 * math.pi) * d * s)
        ax.plot(d, g, label=rf"$\sigma$ = {sigma}, $d_{{pm}}$ = 10 $\mu$m")
    ax.set_xlabel(r"$d_p$ [$\mu$m]")
    ax.set_ylabel(r"$g_\infty$ [1/$\mu$m]")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "fig11.png", dpi=120)
    plt.close(fig)
    return {"picture": str(out / "fig11.png")}


def study_fig12(gas: Path, out: Path, parcels: int) -> dict[str, object]:
    from dustyfoam.pictures import mach_particles_plot

    result: dict[str, object] = {}
    cases = {}
    for name, size in (
        ("mono", "{ type fixed; d 10e-6; }"),
        ("sigma1.2", "{ type lognormal; mostProbable 10e-6; sigma 1.2; minD 1e-7; maxD 1e-4; }"),
        ("sigma1.728", "{ type lognormal; mostProbable 10e-6; sigma 1.728; minD 1e-7; maxD 1e-4; }"),
    ):
        s = Scenario(f"fig12_prism_{name}", {"shapeFractions": SHAPES["prism"], "sizeDistribution": size},
                     write_interval=2e-5)
        case = run_scenario(s, gas, out, parcels)
        cases[name] = case
        png = mach_particles_plot(case, out=out / f"fig12_{name}.png")
        m, se = energy_loss(case)
        result[s.name] = {"picture": str(png), "dE_over_E_theta_le_30": m, "stderr": se, **reach_numbers(case)}
    plot_energy_loss(cases, out / "fig12_energy_loss.png", "prisms: monosized vs polydisperse")
    return result


def study_stokes(gas: Path, out: Path, parcels: int) -> dict[str, object]:
    result: dict[str, object] = {}
    rows = []
    mu_inf, rho_p, v_inf, D = 5.755e-6, 2650.0, 600.0, 0.02
    for d_um in (1, 2, 3, 5, 10):
        s = Scenario(f"stokes_{d_um}um", {"sizeDistribution": f"{{ type fixed; d {d_um}e-6; }}",
                                          "wallInteraction": "sphereRebound"})
        case = run_scenario(s, gas, out, parcels)
        c = read_counters(case / "log.dustyParcelFoam")
        b = read_wall_statistics(case)
        w = b.particles
        stk = rho_p * (d_um * 1e-6) ** 2 * v_inf / (18 * mu_inf * D)
        # impacts per parcel that could hit: those inside the cylinder's shadow
        frac = float(b.parcels.sum()) / max(c["injected"], 1)
        angle = float((w * b.mean_impact_angle_deg).sum() / w.sum()) if w.sum() > 0 else 0.0
        de = float((w * b.mean_dE_over_E).sum() / w.sum()) if w.sum() > 0 else 0.0
        rows.append((d_um, stk, frac, angle, de))
        result[s.name] = {"Stk": stk, "impacts_per_parcel": frac, "mean_impact_angle_deg": angle,
                          "mean_dE_over_E": de}
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4))
    arr = np.array(rows)
    for ax, k, label in zip(axes, (2, 3, 4), ("impacts per parcel", "mean impact angle [deg]", r"mean $\Delta E/E$")):
        ax.semilogx(arr[:, 1], arr[:, k], "o-")
        ax.set_xlabel("Stk")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "stokes.png", dpi=120)
    plt.close(fig)
    return result


STUDIES: dict[str, str] = {
    "fig9": "shapes (sphere, ellipsoid, cutPrism, prism) without/with collisions, alpha 1e-3 (Fig. 9)",
    "fig10": "Delta E/E(theta) of spheres and prisms without/with collisions, alpha 1e-3 (Fig. 10)",
    "dilute": "as fig10 at alpha 1e-4 (the paper: collisions play no role)",
    "fig11": "the lognormal size laws, sigma 1.2 and 1.728 (Fig. 11, no run)",
    "fig12": "monosized against polydisperse prisms (Fig. 12)",
    "stokes": "1-10 um spheres: impacts, impact angle, Delta E/E against the Stokes number",
}
"""The studies, in the order they run by default, with what each shows."""


def _run_study(name: str, gas: Path, out: Path, parcels: int, collisions: bool) -> dict[str, object]:
    """One study's numbers (its PNGs are written under ``out``)."""
    if name == "fig9":
        return study_fig9(gas, out, parcels, collisions)
    if name == "fig10":
        return study_fig10(gas, out, parcels)
    if name == "dilute":
        return study_fig10(gas, out, parcels, alpha="1e-4", tag="dilute")
    if name == "fig11":
        return study_fig11(out)
    if name == "fig12":
        return study_fig12(gas, out, parcels)
    if name == "stokes":
        return study_stokes(gas, out, parcels)
    raise SystemExit(f"unknown study {name}: choose from {', '.join(STUDIES)}")


def study_list() -> str:
    """The study names and what each shows, one a line (for --help)."""
    return "\n".join(f"  {name:8s} {text}" for name, text in STUDIES.items())


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The command line of ``python -m dustyfoam studies``."""
    parser.add_argument("studies", nargs="*", default=list(STUDIES), metavar="STUDY",
                        help=f"studies to run (default: all): {', '.join(STUDIES)}")
    parser.add_argument("--gas", type=Path, default=None,
                        help="the converged gas case to freeze (default: the cache's case of the "
                             "studies' level, dustyfoam.gascase.STUDIES_LEVEL)")
    parser.add_argument("--out", type=Path, default=PARTICLES.parent / "studies",
                        help="folder of the scenario cases, PNGs and <study>.json"
                             " (default: tutorials/cylinderM3/studies)")
    parser.add_argument("--parcels", type=int, default=4000,
                        help="computational parcels per scenario (default: 4000)")
    parser.add_argument("--no-collisions", action="store_true",
                        help="skip the dsmc scenarios of fig9")


def run(args: argparse.Namespace) -> int:
    """Run the chosen studies in turn; 2 for an unknown study name."""
    unknown = [n for n in args.studies if n not in STUDIES]
    if unknown:
        print(f"unknown study {', '.join(unknown)}; the studies are:\n{study_list()}")
        return 2
    if args.gas is None:
        from dustyfoam.gascase import STUDIES_LEVEL, converged_case

        args.gas = converged_case(STUDIES_LEVEL)
    gas = args.gas.resolve()
    if not time_dirs(gas)[1:]:
        raise SystemExit(f"no gas solution in {gas}: run its Allrun first")
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    for name in args.studies:
        start = time.perf_counter()
        res = _run_study(name, gas, out, args.parcels, not args.no_collisions)
        res["wall_time_s"] = round(time.perf_counter() - start, 1)
        (out / f"{name}.json").write_text(json.dumps(res, indent=2) + "\n")
        print(f"{name}: {res['wall_time_s']} s -> {out}/{name}.json")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m dustyfoam studies", description=__doc__.splitlines()[0],
        epilog="studies:\n" + study_list(), formatter_class=argparse.RawDescriptionHelpFormatter)
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
