"""Gas-phase case steps: input checks, a shock-fitted initial field, and the summary.

Usage (from a case folder, after ``. etc/bashrc``)::

    python -m dustyfoam.gas check   [-case DIR]   # caseParameters and mesh patches
    python -m dustyfoam.gas init    [-case DIR]   # 0/ from Billig's bow shock
    python -m dustyfoam.gas map -source SRC [-case DIR]   # 0/ from a converged coarser case
    python -m dustyfoam.gas summary [-case DIR]   # postProcessing/gasSummary.json
    python -m dustyfoam.gas grid-study [-levels xcoarse coarse medium] [-parallel] [-o gridStudy.json]

``grid-study`` takes the converged levels from the cache (``dustyfoam.gascase``,
running what is missing, sequenced), and writes, for standoff, p_stag, cd,
q_stag and the stagnation-line temperature peak, each level's value, the
observed order, the Richardson extrapolation and Roache's grid convergence
index (safety factor 1.25) of the two finest levels, as JSON and as a
Markdown table. The levels must be three of one constant refinement ratio
(``xcoarse``, ``coarse``, ``medium``, ``fine``, ``xfine``: ratio 2).

``init`` replaces the impulsive uniform start (which crashes rhoCentralFoam on
this case) by the free stream upstream of Billig's predicted bow shock and the
local oblique-shock state behind it, with the velocity ramped linearly to zero
over one predicted standoff distance from the wall. It needs the cell centres
in ``0/C`` (``postProcess -func writeCellCentres -time 0``).

``map`` is the grid-sequencing start: U, p and T of the latest time of a
converged case ``SRC`` on another mesh of the same domain, interpolated
linearly (Delaunay triangulation of SRC's cell centres; nearest cell outside
its hull, i.e. between the outermost centres and the boundary) to this case's
cell centres. It refuses a source with another free stream or body (any
primary entry of caseParameters), another domain or span (``mesh.json``), or
one that did not converge, naming the difference.

Summary conventions:

- ``standoff_m``: distance from the stagnation point to where the pressure on
  the stagnation line crosses the mean of p_inf and the normal-shock p2;
- ``p_stag_Pa``: wall pressure at the stagnation point (mean of the two wall
  faces next to the axis);
- ``q_stag_W_m2``: heat flux **into the wall** at the stagnation point (negative
  when the wall heats the gas, as here: T_w = 300 K > T_0 = 267.9 K); OpenFOAM's
  ``wallHeatFlux`` field has the opposite sign (positive from wall to gas);
- ``cd``: drag coefficient per unit span of the forebody in the domain (the
  forward half, pressure relative to p_inf, plus friction), on D and q_inf;
- ``T_peak_K``: the highest temperature on the stagnation line (the wall
  cells included);
- ``Pr``: the Prandtl number the solver ran with (the transport of
  ``thermophysicalProperties``: ``constantPrSutherland`` runs at caseParameters'
  Pr, v1912's ``sutherland`` at Eucken's gamma/(1.32 + 1.77 (gamma - 1)));
- ``level``: the mesh level (``mesh.json``), ``start``: ``billig`` or the
  sequencing source's level.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import subprocess
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from foamlib import FoamFile, FoamFieldFile
from scipy.interpolate import LinearNDInterpolator, NearestNDInterpolator
from scipy.spatial import Delaunay

from dustyfoam.freestream import CaseParameterError, FreeStream, read_free_stream
from dustyfoam.mesh import MeshError, read_mesh_record

DEFAULT_WALL = "cylinder"
"""The wall patch's name where neither mesh.json nor caseParameters names another."""

REQUIRED_PATCHES: dict[str, str] = {
    "inlet": "patch",
    "outlet": "patch",
    DEFAULT_WALL: "wall",
    "frontAndBack": "empty",
}
"""Patches the gas case needs, with their types (the wall's name: ``wall_patch``)."""


class GasCaseError(RuntimeError):
    """The case is incomplete or its results are unusable."""


def free_stream(case: Path) -> FreeStream:
    return read_free_stream(case / "constant" / "caseParameters")


# ----------------------------------------------------------------------------
# check
# ----------------------------------------------------------------------------


def wall_patch(case: Path) -> str:
    """Name of the body's wall patch: caseParameters' ``wallPatch``, else mesh.json's, else ``cylinder``.

    ``dustyfoam.bodymesh`` records its ``--wall`` name in mesh.json
    (``body/wall``); the cylinder mesh records none. Where both name one,
    they must agree.
    """
    params = case / "constant" / "caseParameters"
    given = FoamFile(params).get("wallPatch") if params.is_file() else None
    try:
        recorded = read_mesh_record(case).get("body", {}).get("wall")
    except MeshError:
        recorded = None
    if given is not None:
        given = str(given)
        if not re.fullmatch(r"[A-Za-z_]\w*", given):
            raise GasCaseError(f"{params}: entry 'wallPatch' = {given!r} is not a patch name")
        if recorded is not None and recorded != given:
            raise GasCaseError(
                f"{params}: entry 'wallPatch' = {given!r}, but the mesh's record "
                f"{case / 'mesh.json'} names the wall {recorded!r}"
            )
        return given
    return str(recorded) if recorded is not None else DEFAULT_WALL


def required_patches(case: Path) -> dict[str, str]:
    """``REQUIRED_PATCHES`` with this case's wall name."""
    wall = wall_patch(case)
    return {(wall if name == DEFAULT_WALL else name): kind for name, kind in REQUIRED_PATCHES.items()}


def check_case(case: Path) -> FreeStream:
    """Check caseParameters and, if the mesh exists, its patches and their types."""
    fs = free_stream(case)
    boundary = case / "constant" / "polyMesh" / "boundary"
    if boundary.is_file():
        patches = read_boundary(boundary)
        for name, kind in required_patches(case).items():
            if name not in patches:
                raise GasCaseError(f"mesh {boundary}: patch '{name}' is missing (have: {', '.join(patches)})")
            if patches[name]["type"] != kind:
                raise GasCaseError(f"mesh {boundary}: patch '{name}' has type {patches[name]['type']}, needs {kind}")
    return fs


def read_boundary(boundary: Path) -> dict[str, dict[str, object]]:
    """Patches of a polyMesh/boundary file: name -> {type, nFaces, startFace}."""
    text = re.sub(r"FoamFile\s*\{[^}]*\}", "", boundary.read_text())
    body = text[text.index("(") + 1 :]
    patches: dict[str, dict[str, object]] = {}
    for name, content in re.findall(r"(\w+)\s*\{([^}]*)\}", body):
        entries = dict(re.findall(r"(\w+)\s+([^;]+);", content))
        patches[name] = {
            "type": entries.get("type", "").strip(),
            "nFaces": int(entries.get("nFaces", 0)),
            "startFace": int(entries.get("startFace", 0)),
        }
    return patches


# ----------------------------------------------------------------------------
# init
# ----------------------------------------------------------------------------


def billig_initial_state(fs: FreeStream, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """U, p, T at points ``xy`` (n, 2): free stream ahead of Billig's shock, oblique-shock state behind."""
    x, y = xy[:, 0], xy[:, 1]
    M, g = fs.mach, fs.gamma
    tan_mu = math.tan(math.asin(1 / M))
    Rc = fs.billig_shock_radius
    xs = np.array([fs.billig_shock_x(float(v)) for v in y])
    behind = x > xs

    # Shock tangent (dx_s/dy, 1) and the local normal Mach number
    s = y * tan_mu / Rc
    dxdy = Rc / tan_mu**2 * s * tan_mu / Rc / np.sqrt(1 + s**2)
    t = np.column_stack([dxdy, np.ones_like(dxdy)])
    t /= np.linalg.norm(t, axis=1)[:, None]
    sin_beta = 1 / np.sqrt(1 + dxdy**2)
    Mn = np.maximum(M * sin_beta, 1.0)
    p_ratio = 1 + 2 * g / (g + 1) * (Mn**2 - 1)
    rho_ratio = (g + 1) * Mn**2 / ((g - 1) * Mn**2 + 2)

    u_inf = np.array([fs.Uinf, 0.0])
    ut = (t @ u_inf)[:, None] * t
    un = u_inf[None, :] - ut
    U2 = ut + un / rho_ratio[:, None]
    ramp = np.clip((np.hypot(x, y) - 0.5 * fs.D) / fs.billig_standoff, 0.0, 1.0)
    U2 *= ramp[:, None]

    n = len(x)
    U = np.zeros((n, 3))
    U[:, :2] = np.where(behind[:, None], U2, u_inf[None, :])
    p = np.where(behind, fs.pInf * p_ratio, fs.pInf)
    T = np.where(behind, fs.TInf * p_ratio / rho_ratio, fs.TInf)
    return U, p, T


def write_initial_fields(case: Path, time: str = "0") -> int:
    """Overwrite the internal fields of ``time``/U, p, T with ``billig_initial_state``."""
    fs = free_stream(case)
    cfile = case / time / "C"
    if not cfile.is_file():
        raise GasCaseError(f"no cell centres {cfile}: run 'postProcess -func writeCellCentres -time {time}'")
    C = np.asarray(FoamFieldFile(cfile).internal_field, dtype=float)
    U, p, T = billig_initial_state(fs, C[:, :2])
    for name, values in (("U", U), ("p", p), ("T", T)):
        _replace_internal_field(case / time / name, values)
    write_change_reference(case)
    return len(C)


STEADY_MONITOR = "steadyState"
"""Name of the solutionChange function object in system/monitors (the stop criterion)."""

STEADY_REFERENCE = "steadyReference"
"""File in the case folder with the stop criterion's ``reference`` entry (included by system/monitors)."""


def change_reference(case: Path) -> float | None:
    """The level's ``steadyReference`` of ``system/levelControls`` (None: the run's own largest change)."""
    controls = case / "system" / "levelControls"
    if not controls.is_file():
        return None
    level = _mesh_level(case)
    proc = subprocess.run(
        ["foamDictionary", str(controls), "-entry", f"{level}/steadyReference", "-value"],
        capture_output=True, text=True, check=False,
    )
    if proc.returncode != 0:
        return None  # the level counts from its own largest change
    lines = proc.stdout.strip().splitlines()
    try:
        value = float(lines[-1])
    except (ValueError, IndexError):
        value = math.nan
    if not value > 0:
        raise GasCaseError(
            f"{controls}: entry '{level}/steadyReference' = {proc.stdout.strip()!r} must be a positive number "
            "(range (0, inf))"
        )
    return value


def write_change_reference(case: Path) -> float | None:
    """Write the level's ``steadyReference`` as the stop criterion's ``reference`` (if it has one).

    The solutionChange function object counts the orders its fields' change
    per iteration has fallen from its entry ``reference``, or, without it,
    from the largest change it has seen (which depends on the start).
    ``system/monitors`` includes ``<case>/steadyReference`` in the
    function object's dictionary if it is there: written here from
    ``system/levelControls``, the reference is the same for a cold and a
    sequenced start. A level without one gets no file (an old one is removed).
    """
    reference = change_reference(case)
    out = case / STEADY_REFERENCE
    if reference is None:
        out.unlink(missing_ok=True)
        return None
    out.write_text(
        f"// The stop criterion's reference: system/levelControls {_mesh_level(case)}/steadyReference\n"
        f"// (written by python -m dustyfoam.gas init/map, included by system/monitors)\n"
        f"reference       {reference:.6g};\n"
    )
    return reference


def check_source(case: Path, source: Path) -> None:
    """Refuse a sequencing source of another free stream, body, domain, or an unconverged one."""
    if not (source / "constant" / "caseParameters").is_file():
        raise GasCaseError(f"sequencing source {source}: not a gas case (no constant/caseParameters)")
    mine, theirs = free_stream(case), free_stream(source)
    for name, value in asdict(mine).items():
        other = asdict(theirs)[name]
        if not math.isclose(value, other, rel_tol=1e-12):
            raise GasCaseError(
                f"sequencing source {source}: caseParameters entry '{name}' = {other:g}, "
                f"this case has {value:g} (another free stream or body)"
            )
    my_mesh, their_mesh = read_mesh_record(case), read_mesh_record(source)
    for name, value in my_mesh["domain"].items():
        other = their_mesh["domain"].get(name)
        if other is None or not math.isclose(value, other, rel_tol=1e-12):
            raise GasCaseError(
                f"sequencing source {source}: domain entry '{name}' = {other}, this case has {value} "
                "(another geometry)"
            )
    summary = source / "postProcessing" / "gasSummary.json"
    if not summary.is_file() or not json.loads(summary.read_text()).get("converged"):
        raise GasCaseError(f"sequencing source {source}: not a converged run (no converged gasSummary.json)")


def map_fields(case: Path, source: Path, time: str = "0") -> int:
    """Overwrite the internal fields ``time``/U, p, T with the latest solution of ``source``."""
    check_source(case, source)
    cfile = case / time / "C"
    if not cfile.is_file():
        raise GasCaseError(f"no cell centres {cfile}: run 'postProcess -func writeCellCentres -time {time}'")
    xy = np.asarray(FoamFieldFile(cfile).internal_field, dtype=float)[:, :2]
    src_time = latest_time(source)
    src_xy = np.asarray(FoamFieldFile(source / "0" / "C").internal_field, dtype=float)[:, :2]
    triangulation = Delaunay(src_xy)
    for name in ("U", "p", "T"):
        values = np.asarray(FoamFieldFile(source / src_time / name).internal_field, dtype=float)
        if values.ndim == 0:
            values = np.full(len(src_xy), float(values))
        mapped = np.asarray(LinearNDInterpolator(triangulation, values)(xy))
        outside = np.isnan(mapped.reshape(len(xy), -1)).any(axis=1)
        if outside.any():
            mapped[outside] = NearestNDInterpolator(src_xy, values)(xy[outside])
        _replace_internal_field(case / time / name, mapped)
    (case / time / "sequencingSource").write_text(f"{source.resolve()} {src_time}\n")
    write_change_reference(case)
    return len(xy)


def _replace_internal_field(field: Path, values: np.ndarray) -> None:
    """Write ``values`` as the nonuniform internalField of an (expanded) field file."""
    expanded = subprocess.run(
        ["foamDictionary", "-expand", str(field)], capture_output=True, text=True, check=True
    ).stdout
    if values.ndim == 1:
        kind, body = "scalar", "\n".join(f"{v:.10g}" for v in values)
    else:
        kind, body = "vector", "\n".join(f"({a:.10g} {b:.10g} {c:.10g})" for a, b, c in values)
    entry = f"internalField   nonuniform List<{kind}>\n{len(values)}\n(\n{body}\n)\n;"
    new, count = re.subn(r"^internalField\s[^;]*;", lambda _: entry, expanded, count=1, flags=re.M)
    if count != 1:
        raise GasCaseError(f"{field}: no internalField entry")
    field.write_text(new)


# ----------------------------------------------------------------------------
# summary
# ----------------------------------------------------------------------------


@dataclass
class GasSummary:
    """What the steady gas solution gives at the stagnation point and on the body."""

    standoff_m: float
    p_stag_Pa: float
    q_stag_W_m2: float
    cd: float
    T_peak_K: float
    cells: int
    iterations: int
    wall_time_s: float
    cpu_time_s: float
    converged: bool
    time: str
    mach: float
    reynolds: float
    standoff_billig_m: float
    p_pitot_Pa: float
    T0_K: float
    Pr: float
    level: str
    start: str


def latest_time(case: Path) -> str:
    times = [p.name for p in case.iterdir() if p.is_dir() and _is_number(p.name) and float(p.name) > 0]
    if not times:
        raise GasCaseError(f"{case}: no solution time folder (has the solver run?)")
    return max(times, key=float)


def _is_number(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True


def summarize(case: Path, time: str | None = None, log: Path | None = None) -> GasSummary:
    """Stagnation-point values, standoff and drag at ``time`` (default the latest) of ``case``."""
    fs = free_stream(case)
    time = time or latest_time(case)
    C = np.asarray(FoamFieldFile(case / "0" / "C").internal_field, dtype=float)
    p = np.asarray(FoamFieldFile(case / time / "p").internal_field, dtype=float)
    if p.ndim == 0:
        p = np.full(len(C), float(p))

    boundary = read_boundary(case / "constant" / "polyMesh" / "boundary")
    name = wall_patch(case)
    if name not in boundary:
        raise GasCaseError(f"{case}: no wall patch '{name}' in constant/polyMesh/boundary (have: {', '.join(boundary)})")
    wall = boundary[name]
    start, nf = int(wall["startFace"]), int(wall["nFaces"])
    owner = _read_label_list(case / "constant" / "polyMesh" / "owner")[start : start + nf]
    Cf = np.asarray(FoamFieldFile(case / "0" / "C").boundary_field[name]["value"], dtype=float)
    stag = np.argsort(np.abs(Cf[:, 1]))[:2]
    p_stag = float(np.mean(p[owner[stag]]))

    qfile = FoamFieldFile(case / time / "wallHeatFlux")
    q_wall = np.asarray(qfile.boundary_field[name]["value"], dtype=float)
    q_stag = -float(np.mean(q_wall[stag]))  # into the wall

    standoff = stagnation_line_standoff(fs, C, p)
    T = np.asarray(FoamFieldFile(case / time / "T").internal_field, dtype=float)
    T_peak = float(T[stagnation_line(C)].max()) if T.ndim else float(T)
    cd = _cd_at(case, float(time))
    iterations, wall_time, cpu_time, converged = _log_facts(log or solver_log(case), float(time))
    return GasSummary(
        standoff_m=standoff,
        p_stag_Pa=p_stag,
        q_stag_W_m2=q_stag,
        cd=cd,
        T_peak_K=T_peak,
        cells=len(C),
        iterations=iterations,
        wall_time_s=wall_time,
        cpu_time_s=cpu_time,
        converged=converged,
        time=time,
        mach=fs.mach,
        reynolds=fs.reynolds,
        standoff_billig_m=fs.billig_standoff,
        p_pitot_Pa=fs.pPitot,
        T0_K=fs.T0,
        Pr=prandtl_number(case, fs),
        level=_mesh_level(case),
        start=_start_of(case),
    )


def solver_log(case: Path) -> Path:
    """``log.<application>`` of the case (controlDict's application)."""
    application = str(FoamFile(case / "system" / "controlDict").get("application", "rhoCentralFoam"))
    return case / f"log.{application}"


def prandtl_number(case: Path, fs: FreeStream) -> float:
    """The Prandtl number of the transport model in ``thermophysicalProperties``."""
    props = case / "constant" / "thermophysicalProperties"
    transport = str(FoamFile(props)["thermoType"]["transport"])
    if transport == "constantPrSutherland":
        return fs.Pr
    if transport == "sutherland":  # v1912's modified Eucken conductivity
        return fs.gamma / (1.32 + 1.77 * (fs.gamma - 1))
    raise GasCaseError(f"{props}: thermoType/transport '{transport}': Prandtl number unknown to the summary")


def _mesh_level(case: Path) -> str:
    try:
        return str(read_mesh_record(case)["level"])
    except MeshError:
        return "unknown"


def _start_of(case: Path) -> str:
    marker = case / "0" / "sequencingSource"
    if not marker.is_file():
        return "billig"
    source = Path(marker.read_text().split()[0])
    try:
        return str(read_mesh_record(source)["level"])
    except MeshError:
        return str(source)


def stagnation_line(C: np.ndarray) -> np.ndarray:
    """Indices of the row of cells next to the axis upstream of the body, ordered upstream to wall."""
    x, y = C[:, 0], C[:, 1]
    ahead = x < 0
    angle = np.abs(np.arctan2(y, -x))
    row = ahead & (angle <= 1.5 * angle[ahead].min())
    row &= y > 0
    idx = np.nonzero(row)[0]
    return idx[np.argsort(x[idx])]


def stagnation_line_standoff(fs: FreeStream, C: np.ndarray, p: np.ndarray) -> float:
    """Standoff: wall to where p on the stagnation line first exceeds (p_inf + p2)/2."""
    idx = stagnation_line(C)
    r = np.hypot(C[idx, 0], C[idx, 1])
    pl = p[idx]
    level = 0.5 * (fs.pInf + fs.p2)
    above = np.nonzero(pl > level)[0]
    if len(above) == 0 or above[0] == 0:
        raise GasCaseError("no bow shock found on the stagnation line")
    i = above[0]
    r_shock = r[i - 1] + (level - pl[i - 1]) * (r[i] - r[i - 1]) / (pl[i] - pl[i - 1])
    return float(r_shock - 0.5 * fs.D)


def _read_label_list(path: Path) -> np.ndarray:
    data = FoamFile(path)[None]
    return np.asarray(data, dtype=int)


def _cd_at(case: Path, time: float) -> float:
    """Cd of the last forceCoeffs sample at or before ``time``."""
    files = sorted(
        (case / "postProcessing" / "forceCoeffs").glob("*/coefficient*.dat"), key=lambda f: float(f.parent.name)
    )
    if not files:
        raise GasCaseError(f"{case}: no forceCoeffs output")
    header, value = None, None
    for f in files:
        for line in f.read_text().splitlines():
            if line.startswith("#"):
                header = line.lstrip("#").split()
            elif line.strip() and header is not None:
                row = line.split()
                if float(row[0]) <= time * (1 + 1e-9):
                    value = float(row[header.index("Cd")])
    if value is None:
        raise GasCaseError(f"{case}: no forceCoeffs sample before time {time}")
    return value


def _log_facts(log: Path, time: float) -> tuple[int, float, float, bool]:
    """Steps, wall-clock and CPU seconds (master) to ``time``; whether runTimeControl stopped the run."""
    if not log.is_file():
        raise GasCaseError(f"no solver log {log}")
    text = log.read_text()
    steps, clock, cpu, current = 0, None, 0.0, None
    for line in text.splitlines():
        if line.startswith("Time = "):
            current = float(line.split()[2])
            if current > time * (1 + 1e-9):
                break
            steps += 1
        elif "ClockTime =" in line and current is not None:
            clock = float(re.search(r"ClockTime = (\S+)", line).group(1))
            cpu = float(re.search(r"ExecutionTime = (\S+)", line).group(1))
    if clock is None:
        raise GasCaseError(f"{log}: no time steps")
    return steps, clock, cpu, "steady state reached" in text


def _last_change(case: Path) -> tuple[float, float] | None:
    """(largest change of rho, rhoU, rhoE per iteration, orders still missing) of the
    stop criterion's last line (postProcessing/steadyState/<start>/solutionChange.dat)."""
    files = sorted((case / "postProcessing" / STEADY_MONITOR).glob("*/solutionChange.dat"),
                   key=lambda f: float(f.parent.name))
    for f in reversed(files):
        lines = f.read_text().splitlines()
        rows = [line.split() for line in lines if line.strip() and not line.startswith("#")]
        header = [line[1:].split() for line in lines if line.startswith("#") and "missingOrders" in line]
        if rows and header:
            # columns: Iteration, the watched fields, missingOrders, the monitors
            k = header[-1].index("missingOrders")
            try:
                return max(float(v) for v in rows[-1][1:k]), float(rows[-1][k])
            except (ValueError, IndexError):
                return None
    return None


def not_converged_message(case: Path, summary: GasSummary) -> str:
    """What a run that ended without the steady state (stalled, or at the iteration cap) tells its user."""
    change = _last_change(case)
    where = (
        f" with the change per iteration at {change[0]:.2g}, {change[1]:.2f} orders short of the stop"
        if change is not None else ""
    )
    log = solver_log(case)
    stalled = log.is_file() and "NOT steady: stalled" in log.read_text()
    how = (
        "ended as stalled (no 0.1 orders gained over the last steadyStall iterations)" if stalled
        else "stopped by the iteration cap"
    )
    return (
        f"{case.name}: NOT converged: {how} after {summary.iterations} iterations"
        f"{where} (postProcessing/{STEADY_MONITOR}); the field at time {summary.time} is not a steady state, "
        "and particle cases refuse it (import-gas --allow-unconverged takes it anyway)"
    )


def write_summary(case: Path, time: str | None = None) -> GasSummary:
    summary = summarize(case, time)
    out = case / "postProcessing" / "gasSummary.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(asdict(summary), indent=2) + "\n")
    return summary


# ----------------------------------------------------------------------------
# grid study
# ----------------------------------------------------------------------------

GRID_QUANTITIES: dict[str, tuple[str, float, str]] = {
    "standoff_m": ("standoff [mm]", 1e3, ".4f"),
    "p_stag_Pa": ("p_stag [Pa]", 1.0, ".1f"),
    "cd": ("cd", 1.0, ".5f"),
    "q_stag_W_m2": ("q_stag [W/m²]", 1.0, ".0f"),
    "T_peak_K": ("T peak, stagnation line [K]", 1.0, ".2f"),
}
"""Quantities of the grid study: label, display scale, format."""

RATIO_FAMILY = ("xcoarse", "coarse", "medium", "fine", "xfine")
"""Levels of one refinement ratio (2 in every direction)."""

SAFETY_FACTOR = 1.25


def richardson(f1: float, f2: float, f3: float, r: float = 2.0) -> dict:
    """Observed order, extrapolated value and GCI of the finest of coarse f1, medium f2, fine f3.

    Roache: p = ln((f1 - f2)/(f2 - f3))/ln r, f_ext = f3 + (f3 - f2)/(r^p - 1),
    GCI_fine = Fs |(f3 - f2)/f3|/(r^p - 1). Where the changes differ in sign
    (oscillatory) or one is zero there is no order and no extrapolation.
    """
    d21, d32 = f2 - f1, f3 - f2
    out: dict = {"values": [f1, f2, f3], "change_21": d21, "change_32": d32}
    if d21 == 0 or d32 == 0 or d21 * d32 < 0:
        out.update(order=None, extrapolated=None, gci_fine=None,
                   behaviour="oscillatory" if d21 * d32 < 0 else "unchanged")
        return out
    ratio = d21 / d32
    p = math.log(abs(ratio)) / math.log(r)
    behaviour = "monotone convergence" if abs(d32) < abs(d21) else "monotone divergence"
    if p <= 0:
        out.update(order=p, extrapolated=None, gci_fine=None, behaviour=behaviour)
        return out
    f_ext = f3 + d32 / (r**p - 1)
    gci = SAFETY_FACTOR * abs(d32 / f3) / (r**p - 1)
    out.update(order=p, extrapolated=f_ext, gci_fine=gci, behaviour=behaviour)
    return out


def grid_study(summaries: list[dict], r: float = 2.0) -> dict:
    """Grid-study record of three summaries (coarse to fine) of one refinement ratio."""
    if len(summaries) != 3:
        raise GasCaseError(f"a grid study needs three levels, got {len(summaries)}")
    levels = [s["level"] for s in summaries]
    idx = [RATIO_FAMILY.index(lv) if lv in RATIO_FAMILY else -1 for lv in levels]
    if min(idx) < 0 or idx != list(range(idx[0], idx[0] + 3)):
        raise GasCaseError(
            f"levels {', '.join(levels)} are not three consecutive levels of ratio 2 ({', '.join(RATIO_FAMILY)})"
        )
    return {
        "levels": levels,
        "ratio": r,
        "safety_factor": SAFETY_FACTOR,
        "cells": [s["cells"] for s in summaries],
        "iterations": [s["iterations"] for s in summaries],
        "converged": [s["converged"] for s in summaries],
        "Pr": [s.get("Pr") for s in summaries],
        "quantities": {q: richardson(*(float(s[q]) for s in summaries), r=r) for q in GRID_QUANTITIES},
        "references": {"p_pitot_Pa": summaries[-1]["p_pitot_Pa"], "standoff_billig_m": summaries[-1]["standoff_billig_m"]},
    }


def grid_table(study: dict) -> str:
    """Markdown table of a grid study."""
    lv = study["levels"]
    head = ["quantity"] + [f"{name} ({cells} cells)" for name, cells in zip(lv, study["cells"])]
    head += ["observed order", "Richardson", f"GCI {lv[-1]} (Fs {study['safety_factor']})"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for q, (label, scale, fmt) in GRID_QUANTITIES.items():
        g = study["quantities"][q]
        row = [label] + [f"{v * scale:{fmt}}" for v in g["values"]]
        if g["order"] is None:
            row += [g["behaviour"], "–", "–"]
        elif g["extrapolated"] is None:
            row += [f"{g['order']:.2f} ({g['behaviour']})", "–", "–"]
        else:
            row += [f"{g['order']:.2f}", f"{g['extrapolated'] * scale:{fmt}}", f"{100 * g['gci_fine']:.3f} %"]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def run_grid_study(levels: list[str], parallel: bool, out: Path) -> dict:
    from dustyfoam.gascase import ensure_gas_case  # the cache runs this module's steps

    summaries = []
    for level in levels:
        case = ensure_gas_case(level, parallel)
        summaries.append(json.loads((case / "postProcessing" / "gasSummary.json").read_text()))
    study = grid_study(summaries)
    out.write_text(json.dumps(study, indent=2) + "\n")
    return study


# ----------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.gas", description=__doc__.split("\n")[0])
    parser.add_argument("step", choices=("check", "init", "map", "summary", "grid-study"))
    parser.add_argument("-case", default=".")
    parser.add_argument("-source", default=None, help="map: the converged coarser case")
    parser.add_argument("-levels", nargs=3, default=["xcoarse", "coarse", "medium"], help="grid-study: three levels")
    parser.add_argument("-parallel", action="store_true", help="grid-study: run missing levels on 2 ranks")
    parser.add_argument("-o", dest="output", default="gridStudy.json", help="grid-study: output JSON")
    parser.add_argument("-time", default=None, help="summary: time to evaluate (default latest)")
    args = parser.parse_args(argv)
    case = Path(args.case).resolve()
    try:
        if args.step == "check":
            fs = check_case(case)
            print(f"case {case.name}: M = {fs.mach:.4f}, Re_D = {fs.reynolds:.4g}, p0' = {fs.pPitot:.1f} Pa: ok")
        elif args.step == "init":
            n = write_initial_fields(case)
            print(f"initial field from Billig's bow shock written to {n} cells")
        elif args.step == "map":
            if args.source is None:
                raise GasCaseError("map needs -source DIR (a converged case on a coarser mesh)")
            n = map_fields(case, Path(args.source).resolve())
            print(f"initial field mapped from {args.source} to {n} cells")
        elif args.step == "grid-study":
            study = run_grid_study(args.levels, args.parallel, Path(args.output))
            print(grid_table(study))
        else:
            s = write_summary(case, args.time)
            print(json.dumps(asdict(s), indent=2))
            if not s.converged:
                sys.exit(f"dustyfoam.gas summary: error: {not_converged_message(case, s)}")
    except (CaseParameterError, GasCaseError, MeshError, KeyError) as err:
        sys.exit(f"dustyfoam.gas {args.step}: error: {err}")


if __name__ == "__main__":
    main()
