"""Particle cases on a frozen gas field: import of the gas, wall statistics.

Commands (``python -m dustyfoam.particles <command> ...``):

``import-gas <gasCase> <case> [--time T]``
    Copy the gas case's mesh, thermophysical dictionaries and the fields
    U, p, T, rho of time T (default: the latest) into ``<case>/0``; the gas
    case is only read. Stops with a message naming the time when it does
    not exist.
``summary <case>``
    Read ``postProcessing/wallStatistics/<latest>/<patch>.csv`` and the
    cloud's counters and write ``postProcessing/particleSummary.json``.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import re
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

GAS_FIELDS = ("U", "p", "T", "rho")
GAS_CONSTANT_FILES = ("caseParameters", "derivedParameters", "thermophysicalProperties")


class ParticleCaseError(RuntimeError):
    """A particle case or its gas case is not what it should be."""


def time_dirs(case: Path) -> list[str]:
    """Numeric time directories of a case, sorted by value."""
    names = []
    for p in case.iterdir():
        if p.is_dir():
            try:
                float(p.name)
            except ValueError:
                continue
            names.append(p.name)
    return sorted(names, key=float)


def import_gas(gas_case: Path, case: Path, time: str = "latest") -> str:
    """Copy mesh, thermo and the gas fields of ``time`` into ``case/0``."""
    gas_case = gas_case.resolve()
    if not (gas_case / "constant" / "polyMesh" / "owner").is_file():
        raise ParticleCaseError(f"gas case {gas_case}: no mesh in constant/polyMesh")
    times = [t for t in time_dirs(gas_case) if float(t) > 0]
    if time == "latest":
        if not times:
            raise ParticleCaseError(f"gas case {gas_case}: no solution time (run its Allrun first)")
        time = times[-1]
    elif time not in times:
        raise ParticleCaseError(
            f"gasTime {time}: no such time in gas case {gas_case} (times: {', '.join(times) or 'none'})"
        )
    src = gas_case / time
    for f in GAS_FIELDS[:3]:
        if not (src / f).is_file():
            raise ParticleCaseError(f"gas field {f} missing in {src}")

    mesh_dst = case / "constant" / "polyMesh"
    if mesh_dst.exists():
        shutil.rmtree(mesh_dst)
    shutil.copytree(gas_case / "constant" / "polyMesh", mesh_dst)
    for f in GAS_CONSTANT_FILES:
        if (gas_case / "constant" / f).is_file():
            shutil.copy2(gas_case / "constant" / f, case / "constant" / f)

    zero = case / "0"
    zero.mkdir(exist_ok=True)
    for f in GAS_FIELDS:
        if (src / f).is_file():
            shutil.copy2(src / f, zero / f)
    (case / "constant" / "gasSource").write_text(f"{gas_case}\n{time}\n")
    return time


@dataclass
class WallBins:
    """The wall statistics of one patch (columns of the solver's CSV)."""

    theta_deg: NDArray[np.float64]
    parcels: NDArray[np.float64]
    particles: NDArray[np.float64]
    mean_dE_over_E: NDArray[np.float64]
    stderr_dE_over_E: NDArray[np.float64]
    mean_impact_angle_deg: NDArray[np.float64]
    mean_impact_speed_m_s: NDArray[np.float64]
    mean_contacts: NDArray[np.float64]
    energy_lost_J: NDArray[np.float64]


def read_wall_statistics(case: Path, patch: str = "cylinder", time: str | None = None) -> WallBins:
    """The wall statistics of ``patch`` at ``time`` (default: the latest written)."""
    root = case / "postProcessing" / "wallStatistics"
    if not root.is_dir():
        raise ParticleCaseError(f"{case}: no postProcessing/wallStatistics")
    if time is None:
        time = time_dirs(root)[-1]
    cols: dict[str, list[float]] = {}
    with open(root / time / f"{patch}.csv", newline="") as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    return WallBins(**{k: np.array(cols[k]) for k in WallBins.__dataclass_fields__})


_COUNTER = re.compile(
    r"injected (\d+), in flight (\d+), escaped (\d+), deposited (\d+), lost (\d+), impacts (\d+)"
)


def read_counters(log: Path) -> dict[str, int]:
    """The last progress line of a dustyParcelFoam log."""
    last = None
    for line in log.read_text().splitlines():
        m = _COUNTER.search(line)
        if m:
            last = m
    if last is None:
        raise ParticleCaseError(f"{log}: no progress line")
    keys = ("injected", "in_flight", "escaped", "deposited", "lost", "impacts")
    return dict(zip(keys, map(int, last.groups())))


def summary(case: Path, patch: str = "cylinder") -> dict[str, object]:
    """Counters and wall statistics of a finished particle run."""
    bins = read_wall_statistics(case, patch)
    counters = read_counters(case / "log.dustyParcelFoam")
    w = bins.particles
    total = float(w.sum())
    mean_de = float((w * bins.mean_dE_over_E).sum() / total) if total > 0 else 0.0
    result: dict[str, object] = dict(counters)
    result.update(
        impact_parcels=int(bins.parcels.sum()),
        mean_dE_over_E=mean_de,
        mean_contacts=float((w * bins.mean_contacts).sum() / total) if total > 0 else 0.0,
        mean_impact_angle_deg=float((w * bins.mean_impact_angle_deg).sum() / total) if total > 0 else 0.0,
        theta_deg=bins.theta_deg.tolist(),
        dE_over_E=bins.mean_dE_over_E.tolist(),
        dE_over_E_stderr=bins.stderr_dE_over_E.tolist(),
    )
    theta, flux = energy_loss_per_incoming(case, patch)
    result["dE_over_E_incoming"] = flux.tolist()
    out = case / "postProcessing" / "particleSummary.json"
    out.write_text(json.dumps(result, indent=2) + "\n")
    return result


def read_state(case: Path, time: str | None = None) -> dict[str, object]:
    """The cloud's counters of the state written at ``time`` (default: the latest)."""
    from foamlib import FoamFile

    times = [t for t in time_dirs(case) if (case / t / "uniform" / "lagrangian" / "cloud" / "cloudState").is_file()]
    if not times:
        raise ParticleCaseError(f"{case}: no written cloud state")
    t = time or times[-1]
    state = FoamFile(case / t / "uniform" / "lagrangian" / "cloud" / "cloudState")
    return dict(state["counters"])  # type: ignore[arg-type]


def energy_loss_per_incoming(case: Path, patch: str = "cylinder") -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Delta E/E(theta) normalised by the cloud's incoming energy flux.

    The energy lost at the wall in a theta bin, over all impacts (first and
    later ones), divided by the kinetic energy the undisturbed cloud carries
    through the projected strip of that bin, 2 R |sin theta_2 - sin theta_1|
    of the cloud's width B (both halves). Unlike the mean per impact, slow
    repeated impacts do not dilute it: it is the fraction of the incoming
    energy that the wall takes in that bin. Returns (theta_deg, ratio).
    """
    from foamlib import FoamFile

    root = case / "postProcessing" / "wallStatistics"
    t = time_dirs(root)[-1]
    cols: dict[str, list[float]] = {}
    with open(root / t / f"{patch}.csv", newline="") as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    theta0 = np.radians(np.array(cols["theta_min_deg"]))
    theta1 = np.radians(np.array(cols["theta_max_deg"]))
    lost = np.array(cols["energy_lost_J"])
    energy = float(read_state(case, t)["injectedEnergy"])  # type: ignore[arg-type]
    width = float(FoamFile(case / "constant" / "cloudParameters")["cloudWidth"])  # type: ignore[arg-type]
    radius = 0.5 * float(FoamFile(case / "constant" / "caseParameters")["D"])  # type: ignore[arg-type]
    strip = 2 * radius * np.abs(np.sin(np.minimum(theta1, np.pi / 2)) - np.sin(np.minimum(theta0, np.pi / 2)))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(strip > 0, lost / (energy * strip / width), 0.0)
    return np.degrees(0.5 * (theta0 + theta1)), ratio


def l2_difference(a: WallBins, b: WallBins, theta_max: float = 90.0) -> float:
    """Relative L2 distance of Delta E/E(theta) over the impacted bins up to theta_max."""
    mask = (a.theta_deg <= theta_max) & (a.parcels > 0) & (b.parcels > 0)
    if not mask.any():
        return math.inf
    da = a.mean_dE_over_E[mask]
    db = b.mean_dE_over_E[mask]
    return float(np.sqrt(np.sum((da - db) ** 2) / np.sum(db**2)))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.particles")
    sub = parser.add_subparsers(dest="command", required=True)
    p_imp = sub.add_parser("import-gas", help="copy the frozen gas into a particle case")
    p_imp.add_argument("gas_case", type=Path)
    p_imp.add_argument("case", type=Path)
    p_imp.add_argument("--time", default="latest")
    p_sum = sub.add_parser("summary", help="write postProcessing/particleSummary.json")
    p_sum.add_argument("case", type=Path)
    p_sum.add_argument("--patch", default="cylinder")
    args = parser.parse_args(argv)
    try:
        if args.command == "import-gas":
            t = import_gas(args.gas_case, args.case, args.time)
            print(f"gas of {args.gas_case} time {t} imported into {args.case}/0")
        else:
            print(json.dumps(summary(args.case, args.patch), indent=2))
    except ParticleCaseError as err:
        print(f"dustyfoam.particles: ERROR: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
