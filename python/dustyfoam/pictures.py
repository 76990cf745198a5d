"""Pictures of the particle cases (pyvista reads the case, matplotlib draws).

``python -m dustyfoam pictures <case> [--time T] [--label NAME]`` writes

- ``postProcessing/pictures/mach_particles_<T>.png``: the Mach number of the
  frozen gas (a slice of the 2D mesh) with the parcels at time T (default:
  the written time with the most rebounded parcels), axes in mm, a 5 mm
  scale bar, the cylinder's contour, incoming parcels black and rebounded
  ones coloured by their number of wall impacts (1, 2, 3 or more), as the
  paper's Fig. 9; the title names the case and the time, the caption line
  the scenario (shapes, sizes, alpha_p_inf, collisions, wall model, gas
  mesh) and the parcel counts;
- ``postProcessing/pictures/energy_loss.png``: Delta E/E(theta), as Fig. 10:
  left, the fraction of the cloud's incoming energy the wall takes in each
  theta bin (``dustyfoam.particles.energy_loss_per_incoming``), with a band
  of +-1 standard error; right, the mean Delta E/E per impact with its
  standard error (diluted by slow repeated impacts, so lower).

Standard error of the fraction of the incoming energy: the energy lost in a
bin is a sum over its n parcel impacts, so its relative error is
``sqrt(1/n + (s/m)^2)`` with ``m`` the mean Delta E/E per impact and ``s``
its standard error (Poisson count and spread of the impacts).

:func:`energy_loss_plot` overlays several cases (the figure studies).
"""

from __future__ import annotations

import argparse
import json
import os
import re
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from numpy.typing import NDArray  # noqa: E402

from dustyfoam import dictedit  # noqa: E402
from dustyfoam.particles import (  # noqa: E402
    energy_loss_per_incoming,
    read_wall_statistics,
    time_dirs,
)

os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")

IMPACT_COLOURS = ("tab:red", "tab:orange", "gold")
"""Rebounded parcels after 1, 2, 3 or more wall impacts."""


# --------------------------------------------------------------------------- #
# Reading the case
# --------------------------------------------------------------------------- #


def _reader(case: Path):  # type: ignore[no-untyped-def]
    import pyvista as pv

    foam = case / "case.foam"
    foam.touch()
    return pv.OpenFOAMReader(str(foam))


def _number(case: Path, name: str, entry: str, default: float) -> float:
    """A plain number of a case dictionary (the default where absent)."""
    path = case / "constant" / name
    try:
        return float(dictedit.get_entry(path.read_text(), entry))
    except (OSError, ValueError):
        return default


def mach_number(case: Path, gamma: float | None = None, R: float | None = None) -> tuple[object, np.ndarray]:
    """The gas mesh (pyvista) and its cell Mach number, from time 0.

    gamma and R default to the case's constant/caseParameters (1.4, 287).
    """
    gamma = _number(case, "caseParameters", "gamma", 1.4) if gamma is None else gamma
    R = _number(case, "caseParameters", "R", 287.0) if R is None else R
    reader = _reader(case)
    reader.set_active_time_value(reader.time_values[0])
    reader.enable_all_cell_arrays()
    mesh = reader.read()["internalMesh"]
    U = np.asarray(mesh.cell_data["U"])
    T = np.asarray(mesh.cell_data["T"])
    return mesh, np.linalg.norm(U, axis=1) / np.sqrt(gamma * R * T)


def parcels_at(case: Path, time: float) -> tuple[np.ndarray, np.ndarray]:
    """Positions and wall-impact counts of the parcels at ``time``."""
    reader = _reader(case)
    reader.set_active_time_value(time)
    data = reader.read()
    if "lagrangian" not in data.keys() or data["lagrangian"].n_blocks == 0:
        return np.zeros((0, 3)), np.zeros(0)
    cloud = data["lagrangian"][0]
    if cloud is None or cloud.n_points == 0:
        return np.zeros((0, 3)), np.zeros(0)
    impacts = np.asarray(cloud.point_data.get("nImpacts", np.zeros(cloud.n_points)))
    return np.asarray(cloud.points), impacts


def busiest_time(case: Path) -> float:
    """The written time with the most rebounded parcels in flight."""
    best, best_n = None, -1
    for t in time_dirs(case):
        if float(t) == 0:
            continue
        f = case / t / "lagrangian" / "cloud" / "nImpacts"
        if not f.exists():
            continue
        _, impacts = parcels_at(case, float(t))
        n = int((impacts > 0).sum())
        if n > best_n:
            best, best_n = float(t), n
    if best is None:
        raise RuntimeError(f"{case}: no written parcels")
    return best


# --------------------------------------------------------------------------- #
# The scenario, in words
# --------------------------------------------------------------------------- #


@dataclass
class Scenario:
    """What a particle case is, as the caption of its pictures says it."""

    shapes: str
    sizes: str
    alpha: str
    collisions: str
    wall: str
    gas: str

    def caption(self) -> str:
        return (f"{self.shapes}, {self.sizes}, α_p∞ = {self.alpha}, {self.collisions},"
                f" wall {self.wall}; gas: {self.gas}")


def _subdict(text: str) -> dict[str, str]:
    """``{ a 1; b 2; }`` (comments allowed) as {a: '1', b: '2'}."""
    inner = text.strip()
    inner = inner[1:-1] if inner.startswith("{") and inner.endswith("}") else inner
    try:
        entries = dictedit.parse(inner)
    except dictedit.DictEditError:
        return {}
    return {e.keyword: inner[e.value_start:e.value_end].strip() for e in entries}


def _micrometres(value: str) -> str:
    try:
        return f"{float(value) * 1e6:g} μm"
    except ValueError:
        return value


def describe_shapes(fractions: str) -> str:
    """``{ sphere 1; prism 1; }`` -> 'sphere + prism (1:1)'; one shape -> 'prisms'."""
    parts = {k: v for k, v in _subdict(fractions).items() if float(v) > 0}
    if len(parts) == 1:
        return next(iter(parts)) + "s"
    return " + ".join(parts) + f" ({':'.join(f'{float(v):g}' for v in parts.values())})"


def describe_sizes(size: str) -> str:
    """The size distribution's sub-dictionary in words."""
    d = _subdict(size)
    if d.get("type") == "lognormal":
        return f"lognormal sizes, d_pm = {_micrometres(d.get('mostProbable', '?'))}, σ = {d.get('sigma', '?')}"
    return f"d = {_micrometres(d.get('d', '?'))}"


def describe_gas(gas_case: Path, cells: int | None) -> str:
    """The gas mesh level and cell count (gasSummary.json, the mesh log)."""
    level = "unknown"
    summary = gas_case / "postProcessing" / "gasSummary.json"
    if summary.is_file():
        level = str(json.loads(summary.read_text()).get("level", "unknown"))
    log = gas_case / "log.dustyfoam-mesh"
    if level == "unknown" and log.is_file():
        m = re.search(r"level (\w+)", log.read_text())
        level = m.group(1) if m else level
    size = f"{cells:,} cells".replace(",", " ") if cells else "cells unknown"
    return f"{level} mesh ({size})" if level != "unknown" else f"mesh of {size}"


def _cells(case: Path) -> int | None:
    owner = case / "constant" / "polyMesh" / "owner"
    if not owner.is_file():
        return None
    with open(owner, "rb") as f:
        head = f.read(2000).decode("latin-1")
    m = re.search(r"nCells:\s*(\d+)", head)
    return int(m.group(1)) if m else None


def scenario(case: Path) -> Scenario:
    """The scenario of a particle case from its constant/cloudParameters."""
    text = (case / "constant" / "cloudParameters").read_text()

    def entry(name: str, default: str = "?") -> str:
        try:
            return dictedit.get_entry(text, name)
        except dictedit.DictEditError:
            return default

    model = entry("collisionModel", "none")
    collisions = ("no collisions" if model == "none"
                  else f"{model} collisions (a_pn {entry('apn')}, a_pt {entry('apt')})")
    gas_case = Path(entry("gasCase", '"../gas"').strip('"'))
    if not gas_case.is_absolute():
        gas_case = case / gas_case
    return Scenario(
        shapes=describe_shapes(entry("shapeFractions", "{ sphere 1; }")),
        sizes=describe_sizes(entry("sizeDistribution", "{ type fixed; }")),
        alpha=entry("volumeFraction"),
        collisions=collisions,
        wall=entry("wallInteraction"),
        gas=describe_gas(gas_case, _cells(case)),
    )


# --------------------------------------------------------------------------- #
# The Mach field with the parcels (Fig. 9)
# --------------------------------------------------------------------------- #


def _mach_slice(case: Path) -> tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.float64]]:
    """Points (x, y) [m], triangles and their Mach number on the mesh's mid-plane."""
    mesh, mach = mach_number(case)
    mesh.cell_data["Mach"] = mach
    z = 0.5 * (mesh.bounds[4] + mesh.bounds[5])
    cut = mesh.slice(normal="z", origin=(0.0, 0.0, z)).triangulate()
    tri = np.asarray(cut.regular_faces)
    return np.asarray(cut.points)[:, :2], tri, np.asarray(cut.cell_data["Mach"])


def _draw_parcels(ax: plt.Axes, x: NDArray[np.float64], impacts: NDArray[np.float64]) -> dict[str, int]:
    """Incoming parcels black, rebounded ones by impact count; the counts."""
    counts = {"incoming": int((impacts == 0).sum()), "rebounded": int((impacts > 0).sum())}
    if len(x) == 0:
        return counts
    mm = x[:, :2] * 1e3
    if counts["incoming"]:
        ax.scatter(*mm[impacts == 0].T, s=0.6, c="black", lw=0, label=f"incoming ({counts['incoming']})")
    for k, colour in enumerate(IMPACT_COLOURS, start=1):
        sel = impacts == k if k < len(IMPACT_COLOURS) else impacts >= k
        if sel.any():
            label = f"{k}{'+' if k == len(IMPACT_COLOURS) else ''} wall impact{'s' if k > 1 else ''}"
            ax.scatter(*mm[sel].T, s=2.5, c=colour, lw=0, label=f"{label} ({int(sel.sum())})")
    return counts


def _scale_bar(ax: plt.Axes, length_mm: float = 5.0) -> None:
    from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

    ax.add_artist(AnchoredSizeBar(ax.transData, length_mm, f"{length_mm:g} mm", "lower left",
                                  pad=0.6, color="black", frameon=True, size_vertical=0.3))


def mach_particles_plot(case: Path, time: float | None = None, out: Path | None = None) -> Path:
    """Mach field with the parcels overlaid (Fig. 9): axes in mm, scale bar, caption."""
    case = Path(case)
    t = busiest_time(case) if time is None else time
    points, tri, mach = _mach_slice(case)
    x, impacts = parcels_at(case, t)
    out = out or case / "postProcessing" / "pictures" / f"mach_particles_{t:g}.png"
    out.parent.mkdir(parents=True, exist_ok=True)

    width_mm = np.ptp(points[:, 0]) * 1e3
    height_mm = np.ptp(points[:, 1]) * 1e3
    fig, ax = plt.subplots(figsize=(min(12.0, max(5.6, 6.8 * width_mm / height_mm + 2.6)), 8.6))
    shade = ax.tripcolor(points[:, 0] * 1e3, points[:, 1] * 1e3, tri, facecolors=mach,
                         cmap="viridis", shading="flat", rasterized=True)
    fig.colorbar(shade, ax=ax, label="Mach number of the gas", shrink=0.8, pad=0.02)
    radius_mm = 0.5e3 * _number(case, "caseParameters", "D", 0.02)
    ax.add_patch(plt.Circle((0, 0), radius_mm, fill=True, fc="0.85", ec="black", lw=0.8))
    counts = _draw_parcels(ax, x, impacts)
    _scale_bar(ax)
    ax.set_aspect("equal")
    ax.set_xlim(points[:, 0].min() * 1e3, points[:, 0].max() * 1e3)
    ax.set_ylim(points[:, 1].min() * 1e3, points[:, 1].max() * 1e3)
    ax.set_xlabel("x [mm] (free stream along +x)")
    ax.set_ylabel("y [mm]")
    fig.suptitle(f"{case.name}: Mach number of the frozen gas and the parcels at t = {t * 1e3:g} ms",
                 fontsize=10)
    if len(x):
        ax.legend(loc="upper left", fontsize=7, markerscale=4, framealpha=0.8)
    caption = (f"{scenario(case).caption()}\n{len(x)} parcels in flight: {counts['incoming']} incoming"
               f" (black), {counts['rebounded']} rebounded (coloured by their wall impacts)")
    fig.text(0.5, 0.01, caption, ha="center", va="bottom", fontsize=7.5, wrap=True)
    fig.tight_layout(rect=(0, 0.05, 1, 0.98))
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


# --------------------------------------------------------------------------- #
# Delta E/E(theta) (Fig. 10)
# --------------------------------------------------------------------------- #


@dataclass
class EnergyLoss:
    """Delta E/E(theta) of one case: both measures with their standard errors."""

    theta_deg: NDArray[np.float64]
    incoming: NDArray[np.float64]
    incoming_stderr: NDArray[np.float64]
    per_impact: NDArray[np.float64]
    per_impact_stderr: NDArray[np.float64]
    parcels: NDArray[np.float64]


def energy_loss(case: Path) -> EnergyLoss:
    """Both Delta E/E(theta) measures of a case, with the standard errors."""
    b = read_wall_statistics(case)
    _, incoming = energy_loss_per_incoming(case)
    n = np.maximum(b.parcels, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        spread = np.where(b.mean_dE_over_E > 0, b.stderr_dE_over_E / b.mean_dE_over_E, 0.0)
    rel = np.where(b.parcels > 0, np.sqrt(1.0 / n + spread**2), 0.0)
    return EnergyLoss(b.theta_deg, incoming, incoming * rel, b.mean_dE_over_E,
                      b.stderr_dE_over_E, b.parcels)


def energy_loss_plot(cases: dict[str, Path], out: Path, theta_max: float = 90.0) -> Path:
    """Delta E/E(theta) of several cases: fraction of the incoming energy, mean per impact."""
    fig, (ax_in, ax_mean) = plt.subplots(1, 2, figsize=(10.5, 4.4), sharex=True)
    for label, case in cases.items():
        e = energy_loss(Path(case))
        ok = (e.parcels > 0) & (e.theta_deg <= theta_max)
        (line,) = ax_in.plot(e.theta_deg[ok], e.incoming[ok], "o-", ms=3, label=label)
        ax_in.fill_between(e.theta_deg[ok], (e.incoming - e.incoming_stderr)[ok],
                           (e.incoming + e.incoming_stderr)[ok], color=line.get_color(), alpha=0.25, lw=0)
        ax_mean.errorbar(e.theta_deg[ok], e.per_impact[ok], yerr=e.per_impact_stderr[ok],
                         marker="o", ms=3, capsize=2, color=line.get_color(), label=label)
    ax_in.set_ylabel(r"$\Delta E/E$: energy lost / incoming energy (bin's strip)")
    ax_in.set_title("fraction of the incoming energy taken by the wall (±1 s.e.)", fontsize=9)
    ax_mean.set_ylabel(r"mean $\Delta E/E$ per impact")
    ax_mean.set_title("mean per impact (diluted by slow repeated impacts)", fontsize=9)
    for ax in (ax_in, ax_mean):
        ax.set_xlabel(r"$\theta$ from the stagnation point [deg]")
        ax.set_xlim(0, theta_max)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    if len(cases) == 1:
        case = Path(next(iter(cases.values())))
        fig.suptitle(f"{case.name}: wall energy loss ΔE/E(θ)", fontsize=10)
        fig.text(0.5, 0.01, scenario(case).caption(), ha="center", va="bottom", fontsize=7.5)
        fig.tight_layout(rect=(0, 0.04, 1, 1))
    else:
        fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def erosion_plot(case: Path, out: Path, theta_max: float = 90.0) -> Path:
    """The erosion per theta bin: rate [kg/(m^2 s)] with its standard error, and the recession [um/h]."""
    from dustyfoam.particles import read_erosion

    e = read_erosion(case)
    ok = e["theta_deg"] <= theta_max
    fig, ax = plt.subplots(figsize=(10.5, 4.4))
    t, rate, err = e["theta_deg"][ok], e["rate_kg_m2_s"][ok], e["stderr_rate_kg_m2_s"][ok]
    ax.errorbar(t, rate, yerr=err, marker="o", ms=3, capsize=2, color="C3")
    ax.set_xlabel(r"$\theta$ from the stagnation point [deg]")
    ax.set_ylabel(r"erosion rate [kg/(m$^2$ s)] (±1 s.e.)")
    ax.set_xlim(0, theta_max)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    rho = float(e["rate_kg_m2_s"].max()) / float(e["recession_um_h"].max()) if e["recession_um_h"].max() > 0 else 0.0
    if rho > 0:
        right = ax.secondary_yaxis("right", functions=(lambda r: r / rho, lambda h: h * rho))
        right.set_ylabel(r"wall recession [$\mu$m/h]")
    ax.set_title(f"{case.name}: erosion of the wall, averaged over the run", fontsize=10)
    fig.text(0.5, 0.01, scenario(case).caption(), ha="center", va="bottom", fontsize=7.5)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


# --------------------------------------------------------------------------- #
# Command line
# --------------------------------------------------------------------------- #


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The command line of ``python -m dustyfoam pictures``."""
    parser.add_argument("case", type=Path, nargs="?", default=Path("."),
                        help="a particle case after its run (default: .)")
    parser.add_argument("--time", type=float, default=None,
                        help="time of the parcels in the Mach picture"
                             " (default: the written time with the most rebounded parcels)")
    parser.add_argument("--label", default=None,
                        help="legend label of the energy-loss curves (default: the case's name)")


def run(args: argparse.Namespace) -> int:
    """Write the case's pictures and print their paths."""
    case = args.case.resolve()
    a = mach_particles_plot(case, args.time)
    b = energy_loss_plot({args.label or case.name: case},
                         case / "postProcessing" / "pictures" / "energy_loss.png")
    print(a)
    print(b)
    if (case / "postProcessing" / "erosion").is_dir():
        print(erosion_plot(case, case / "postProcessing" / "pictures" / "erosion.png"))
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam pictures", description=__doc__.splitlines()[0])
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
