"""Particle cases on a frozen gas field: import of the gas, wall statistics.

Commands (``python -m dustyfoam.particles <command> ...``):

``import-gas <gasCase> <case> [--time T] [--allow-unconverged]``
    Copy the gas case's mesh, thermophysical dictionaries and the fields
    U, p, T, rho of time T (default: the latest) into ``<case>/0``; the gas
    case is only read. Everything is checked before anything is written:
    the time exists, the gas summary says the run converged (unless
    ``--allow-unconverged``), every field is complete (one value per cell)
    and finite, and the particle case holds no results yet. The fields of
    one gas state replace those of any earlier import as a whole (a
    ``0/rho`` of an earlier import is removed when the new time has none).
``check <case>``
    Refuse unknown entries of ``constant/cloudParameters`` by name, with the
    nearest valid one.
``summary <case>``
    Read ``postProcessing/wallStatistics/<latest>/<patch>.csv`` and the
    cloud's counters (``postProcessing/particleSummary/<time>.json``, written by the
    solver) and write ``postProcessing/particleSummary.json``; link the
    frozen gas fields of ``0/`` into every written time (for ParaView).
"""

from __future__ import annotations

import argparse
import csv
import difflib
import json
import math
import re
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

GAS_FIELDS = ("U", "p", "T", "rho", "Ma")
"""The gas fields imported into ``0/`` (U, p, T required; rho, Ma when the gas has them)."""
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


CLOUD_PARAMETER_KEYS = (
    "gasCase", "gasTime", "cloudLength", "cloudWidth", "volumeFraction", "nParcels",
    "positionSampling", "density", "sizeDistribution", "shapeFractions", "ratioDistribution", "bByA", "cByB",
    "wallInteraction", "restitution", "rebound", "collisionModel", "apn", "apt",
    "interpolation", "binWidth", "erosionModel", "wallMaterial",
)
"""The entries of a particle case's ``constant/cloudParameters`` (its scenario)."""


def check_cloud_parameters(case: Path) -> None:
    """Refuse entries of ``constant/cloudParameters`` that are not scenario entries."""
    from foamlib import FoamFile

    path = case / "constant" / "cloudParameters"
    if not path.is_file():
        raise ParticleCaseError(f"{path}: missing")
    keys = [k for k in FoamFile(path).keys() if k is not None and k != "FoamFile"]
    unknown = [k for k in keys if k not in CLOUD_PARAMETER_KEYS]
    if unknown:
        hints = []
        for k in unknown:
            near = difflib.get_close_matches(k, CLOUD_PARAMETER_KEYS, n=1)
            hints.append(f"{k!r}" + (f" (did you mean {near[0]!r}?)" if near else ""))
        raise ParticleCaseError(
            f"{path}: unknown entr{'y' if len(unknown) == 1 else 'ies'} " + ", ".join(hints)
            + "; the entries are: " + ", ".join(CLOUD_PARAMETER_KEYS)
        )


def _n_cells(mesh: Path) -> int:
    """Number of cells of a polyMesh (from the header note of ``owner``)."""
    head = (mesh / "owner").read_bytes()[:2000].decode("latin-1")
    for token in head.split():
        if token.startswith("nCells:"):
            return int(token.split(":")[1])
    from foamlib import FoamFile

    owner = np.asarray(FoamFile(mesh / "owner")[None])
    return int(owner.max()) + 1


def read_internal_field(path: Path) -> NDArray[np.float64] | None:
    """The internalField of a volScalarField/volVectorField file (None if uniform).

    A small strict reader (ASCII or binary, double precision): a field cut off
    or malformed raises ``ParticleCaseError`` at once instead of being parsed
    at length by a general parser.
    """
    raw = path.read_bytes()
    head = raw[:4000].decode("latin-1")
    binary = re.search(r"format\s+binary\s*;", head) is not None
    m = re.search(rb"internalField\s+(uniform|nonuniform)", raw)
    if m is None:
        raise ParticleCaseError(f"gas field {path}: no internalField")
    if m.group(1) == b"uniform":
        return None
    m2 = re.compile(rb"\s+List<(scalar|vector)>\s+(\d+)\s*\(").match(raw, m.end())
    if m2 is None:
        raise ParticleCaseError(f"gas field {path}: internalField is not a List<scalar|vector>")
    ncomp = 1 if m2.group(1) == b"scalar" else 3
    n = int(m2.group(2))
    start = m2.end()
    if binary:
        end = start + 8 * ncomp * n
        if len(raw) < end + 1 or raw[end:end + 1] != b")":
            raise ParticleCaseError(f"gas field {path}: internalField cut off (truncated file?)")
        values = np.frombuffer(raw, dtype="<f8", count=ncomp * n, offset=start)
    else:
        end = raw.find(b";", start)
        if end < 0:
            raise ParticleCaseError(f"gas field {path}: internalField cut off (truncated file?)")
        body = raw[start:end].replace(b"(", b" ").replace(b")", b" ").split()
        try:
            values = np.array([float(v) for v in body], dtype=float)
        except ValueError as err:
            raise ParticleCaseError(f"gas field {path}: unreadable value ({err})") from err
        if values.size != ncomp * n:
            raise ParticleCaseError(f"gas field {path}: {values.size // ncomp} values of {n} (truncated?)")
    return values.reshape(n, ncomp) if ncomp > 1 else values


def _check_gas_field(path: Path, n_cells: int) -> None:
    """A gas field is readable, has one value per cell and is finite."""
    values = read_internal_field(path)
    if values is None:
        return  # uniform
    if values.shape[0] != n_cells:
        raise ParticleCaseError(f"gas field {path}: {values.shape[0]} values for {n_cells} cells (truncated?)")
    if not np.all(np.isfinite(values)):
        raise ParticleCaseError(f"gas field {path}: {int(np.sum(~np.isfinite(values)))} values are not finite")


def _check_gas_summary(gas_case: Path, allow_unconverged: bool) -> None:
    summary_file = gas_case / "postProcessing" / "gasSummary.json"
    if not summary_file.is_file():
        raise ParticleCaseError(
            f"gas case {gas_case}: no postProcessing/gasSummary.json (run the gas case's Allrun first;"
            " the particle step never runs or writes the gas case)"
        )
    converged = json.loads(summary_file.read_text()).get("converged", False)
    if not converged and not allow_unconverged:
        raise ParticleCaseError(
            f"gas case {gas_case}: its summary says converged: false; refusing an unsteady gas field"
            " (--allow-unconverged takes it anyway)"
        )


def import_gas(
    gas_case: Path, case: Path, time: str = "latest", allow_unconverged: bool = False, dry_run: bool = False
) -> str:
    """Copy mesh, thermo and the gas fields of ``time`` into ``case/0``: check all first, then write.

    With ``dry_run`` only the checks of the gas are made (the particle case may have results).
    """
    gas_case = gas_case.resolve()
    case = case.resolve()
    if gas_case == case or case in gas_case.parents:
        raise ParticleCaseError(f"gasCase {gas_case}: is the particle case itself (or inside it)")
    _check_gas_summary(gas_case, allow_unconverged)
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
    n_cells = _n_cells(gas_case / "constant" / "polyMesh")
    for f in GAS_FIELDS:
        if (src / f).is_file():
            _check_gas_field(src / f, n_cells)
    if dry_run:
        return time
    results = [t for t in time_dirs(case) if float(t) > 0]
    if results:
        raise ParticleCaseError(
            f"particle case {case} has results (times {', '.join(results[:3])}{' ...' if len(results) > 3 else ''}):"
            " run its Allclean before importing another gas"
        )

    # Everything checked: stage the new state beside the case, then swap it in
    stage = case / ".importGas"
    if stage.exists():
        shutil.rmtree(stage)
    (stage / "0").mkdir(parents=True)
    shutil.copytree(gas_case / "constant" / "polyMesh", stage / "polyMesh")
    for f in GAS_FIELDS:
        if (src / f).is_file():
            shutil.copy2(src / f, stage / "0" / f)

    mesh_dst = case / "constant" / "polyMesh"
    if mesh_dst.exists():
        shutil.rmtree(mesh_dst)
    (stage / "polyMesh").rename(mesh_dst)
    for f in GAS_CONSTANT_FILES:
        if (gas_case / "constant" / f).is_file():
            shutil.copy2(gas_case / "constant" / f, case / "constant" / f)
    zero = case / "0"
    zero.mkdir(exist_ok=True)
    for f in GAS_FIELDS:
        if (stage / "0" / f).is_file():
            (stage / "0" / f).replace(zero / f)
        elif (zero / f).exists():
            (zero / f).unlink()  # never mix two gas states
    shutil.rmtree(stage)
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


def read_erosion(case: Path, patch: str = "cylinder", time: str | None = None) -> dict[str, NDArray[np.float64]]:
    """``postProcessing/erosion/<time>/<patch>.csv`` (default: the latest time) as columns."""
    root = case / "postProcessing" / "erosion"
    if not root.is_dir():
        raise ParticleCaseError(f"{case}: no postProcessing/erosion (cloud function erosion)")
    if time is None:
        time = time_dirs(root)[-1]
    cols: dict[str, list[float]] = {}
    with open(root / time / f"{patch}.csv", newline="") as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    return {k: np.array(v) for k, v in cols.items()}


def read_counters(where: Path, time: str | None = None) -> dict[str, int]:
    """The cloud's counters over all ranks at ``time`` (default: the latest written).

    ``where`` is the case, or a file in it (e.g. its ``log.dustyParcelFoam``).
    The solver's ``particleSummary`` cloud function writes them as
    ``postProcessing/particleSummary/<time>.json``.
    """
    case = where if where.is_dir() else where.parent
    data = read_counters_json(case, time)
    keys = ("injected", "in_flight", "escaped", "deposited", "lost", "impacts")
    return {k: int(data[k]) for k in keys}


def read_counters_json(case: Path, time: str | None = None) -> dict[str, object]:
    """Everything of ``postProcessing/particleSummary/<time>.json`` (default: the latest time)."""
    root = case / "postProcessing" / "particleSummary"
    files = sorted(root.glob("*.json"), key=lambda p: float(p.stem)) if root.is_dir() else []
    if not files:
        raise ParticleCaseError(
            f"{case}: no counters written (postProcessing/particleSummary/<time>.json; "
            "the cloud's properties need cloudFunctions {{ particleSummary {{ type particleSummary; }} }})")
    f = root / f"{time}.json" if time is not None else files[-1]
    if not f.is_file():
        raise ParticleCaseError(f"{case}: no counters at time {time}")
    data: dict[str, object] = json.loads(f.read_text())
    return data


def summary_complete(case: Path) -> bool:
    """True if the summary step has run on the case (the wall curves are in its particleSummary.json)."""
    f = case / "postProcessing" / "particleSummary.json"
    return f.is_file() and "dE_over_E_incoming" in json.loads(f.read_text())


def link_gas_fields(case: Path) -> int:
    """Symbolic links ``<time>/{U,p,T,rho,Ma} -> ../0/...`` in every written time.

    ParaView's OpenFOAM reader skips the 0 directory by default, where the
    frozen gas is; the links show it with the parcels at every time without
    a copy (a few bytes per time). Returns the number of links made.
    """
    made = 0
    for t in time_dirs(case):
        if float(t) <= 0:
            continue
        for f in GAS_FIELDS:
            src = case / "0" / f
            dst = case / t / f
            if src.is_file() and not dst.exists() and not dst.is_symlink():
                dst.symlink_to(Path("..") / "0" / f)
                made += 1
    return made


def summary(case: Path, patch: str = "cylinder") -> dict[str, object]:
    """Counters and wall statistics of a finished particle run (and the gas links for ParaView)."""
    link_gas_fields(case)
    bins = read_wall_statistics(case, patch)
    result = read_counters_json(case, time_dirs(case / "postProcessing" / "wallStatistics")[-1])
    w = bins.particles
    total = float(w.sum())
    mean_de = float((w * bins.mean_dE_over_E).sum() / total) if total > 0 else 0.0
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
    result["dE_over_E_incoming_theta_le_30"] = incoming_fraction_up_to(bins, flux, 30.0)
    if (case / "postProcessing" / "erosion").is_dir():
        ero = read_erosion(case, patch)
        area = float(ero["wall_area_m2"].sum())
        result["erosion"] = {
            "eroded_mass_kg": float(ero["eroded_mass_kg"].sum()),
            "stderr_eroded_mass_kg": float(np.sqrt((ero["stderr_eroded_mass_kg"] ** 2).sum())),
            "peak_rate_kg_m2_s": float(ero["rate_kg_m2_s"].max()),
            "peak_theta_deg": float(ero["theta_deg"][int(np.argmax(ero["rate_kg_m2_s"]))]),
            "peak_recession_um_h": float(ero["recession_um_h"].max()),
            "wall_area_m2": area,
        }
    result["warnings"] = _count_warnings(case)
    from dustyfoam import __version__

    result["version"] = __version__
    try:
        from dataclasses import asdict

        from dustyfoam.pictures import scenario

        result["scenario"] = asdict(scenario(case))
    except Exception as err:  # noqa: BLE001 - the summary is written without it
        result["scenario"] = f"unavailable ({err.__class__.__name__}: {err})"
    out = case / "postProcessing" / "particleSummary.json"
    out.write_text(json.dumps(result, indent=2) + "\n")
    return result


def incoming_fraction_up_to(bins: WallBins, ratio: NDArray[np.float64], theta_max: float) -> float:
    """The fraction of the incoming energy the wall takes over theta <= theta_max
    (the bins' fractions weighted by their projected strips)."""
    half = 0.5 * (bins.theta_deg[1] - bins.theta_deg[0]) if bins.theta_deg.size > 1 else 0.0
    ok = bins.theta_deg <= theta_max
    t0 = np.radians(np.minimum(bins.theta_deg[ok] - half, 90.0))
    t1 = np.radians(np.minimum(bins.theta_deg[ok] + half, 90.0))
    strip = np.abs(np.sin(t1) - np.sin(t0))
    return float((ratio[ok] * strip).sum() / strip.sum()) if strip.sum() > 0 else 0.0


def _count_warnings(case: Path) -> int:
    """Warnings of the solver's logs (serial or parallel run)."""
    n = 0
    for log in case.glob("log.dustyParcelFoam*"):
        n += log.read_text(errors="replace").count("FOAM Warning")
    return n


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
    energy = float(read_counters_json(case, t)["injected_energy_J"])  # type: ignore[arg-type]
    width = float(FoamFile(case / "constant" / "cloudParameters")["cloudWidth"])  # type: ignore[arg-type]
    radius = 0.5 * float(FoamFile(case / "constant" / "caseParameters")["D"])  # type: ignore[arg-type]
    strip = 2 * radius * np.abs(np.sin(np.minimum(theta1, np.pi / 2)) - np.sin(np.minimum(theta0, np.pi / 2)))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(strip > 0, lost / (energy * strip / width), 0.0)
    return np.degrees(0.5 * (theta0 + theta1)), ratio


def l2_difference(a: WallBins, b: WallBins, theta_max: float = 90.0, weighting: str = "bins") -> float:
    """Relative L2 distance of Delta E/E(theta) of ``a`` from ``b`` over the bins
    up to theta_max impacted in both.

    ``weighting``: ``bins``, every bin alike; ``impacts``, each bin by the
    impacts of ``b`` (the reference) in it, i.e. the L2 over the impacts'
    distribution in theta -- a grazing bin holding one parcel of ``a`` then
    counts by its share of the impacts, not as much as a bin of hundreds.
    """
    if weighting not in ("bins", "impacts"):
        raise ValueError(f"weighting '{weighting}': expected bins or impacts")
    mask = (a.theta_deg <= theta_max) & (a.parcels > 0) & (b.parcels > 0)
    if not mask.any():
        return math.inf
    da = a.mean_dE_over_E[mask]
    db = b.mean_dE_over_E[mask]
    w = b.parcels[mask] if weighting == "impacts" else np.ones_like(db)
    return float(np.sqrt(np.sum(w * (da - db) ** 2) / np.sum(w * db**2)))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.particles")
    sub = parser.add_subparsers(dest="command", required=True)
    p_imp = sub.add_parser("import-gas", help="copy the frozen gas into a particle case")
    p_imp.add_argument("gas_case", type=Path)
    p_imp.add_argument("case", type=Path)
    p_imp.add_argument("--time", default="latest", help="gas time to freeze (default: latest)")
    p_imp.add_argument("--allow-unconverged", action="store_true",
                       help="accept a gas case whose summary says converged: false")
    p_imp.add_argument("--dry-run", action="store_true", help="check the gas case only, write nothing")
    p_chk = sub.add_parser("check", help="refuse unknown entries of constant/cloudParameters")
    p_chk.add_argument("case", type=Path)
    p_sum = sub.add_parser("summary", help="write postProcessing/particleSummary.json")
    p_sum.add_argument("case", type=Path)
    p_sum.add_argument("--patch", default="cylinder")
    args = parser.parse_args(argv)
    try:
        if args.command == "import-gas":
            t = import_gas(args.gas_case, args.case, args.time, args.allow_unconverged, args.dry_run)
            if args.dry_run:
                print(f"gas of {args.gas_case} time {t}: can be imported")
            else:
                print(f"gas of {args.gas_case} time {t} imported into {args.case}/0")
        elif args.command == "check":
            check_cloud_parameters(args.case)
            print(f"{args.case}/constant/cloudParameters: entries valid")
        else:
            print(json.dumps(summary(args.case, args.patch), indent=2))
    except ParticleCaseError as err:
        print(f"dustyfoam.particles: ERROR: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
