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
import math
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


# --------------------------------------------------------------------------- #
# The claims table's pictures (dustyfoam.claims): several seeds, error bands
# --------------------------------------------------------------------------- #


def _caption(fig: plt.Figure, text: str, bottom: float = 0.06) -> None:
    fig.text(0.5, 0.01, text, ha="center", va="bottom", fontsize=8, wrap=True)
    fig.tight_layout(rect=(0, bottom, 1, 0.97))


def mach_particles_panels(panels: dict[str, Path], out: Path, caption: str, time: float | None = None,
                          ncols: int = 4, x_max_mm: float = 2.0) -> Path:
    """The Mach field with the parcels of several cases side by side (Fig. 9's
    eight panels): one colour scale, axes in mm, a 5 mm scale bar, a legend per
    panel; all at the same time (default: the first case's busiest time)."""
    cases = [Path(c) for c in panels.values()]
    t = busiest_time(cases[0]) if time is None else time
    points, tri, mach = _mach_slice(cases[0])
    nrows = int(math.ceil(len(panels) / ncols))
    width_mm = min(np.ptp(points[:, 0]) * 1e3, x_max_mm - points[:, 0].min() * 1e3)
    height_mm = np.ptp(points[:, 1]) * 1e3
    w = 3.0
    fig, axes = plt.subplots(nrows, ncols, figsize=(w * ncols + 1.2, 0.8 * w * height_mm / width_mm * nrows + 0.9),
                             squeeze=False, layout="constrained")
    radius_mm = 0.5e3 * _number(cases[0], "caseParameters", "D", 0.02)
    shade = None
    for k, (label, case) in enumerate(panels.items()):
        ax = axes[k // ncols][k % ncols]
        shade = ax.tripcolor(points[:, 0] * 1e3, points[:, 1] * 1e3, tri, facecolors=mach, cmap="viridis",
                             shading="flat", rasterized=True, vmin=0, vmax=float(mach.max()))
        ax.add_patch(plt.Circle((0, 0), radius_mm, fill=True, fc="0.85", ec="black", lw=0.8))
        x, impacts = parcels_at(Path(case), t)
        _draw_parcels(ax, x, impacts)
        _scale_bar(ax)
        ax.set_aspect("equal")
        ax.set_xlim(points[:, 0].min() * 1e3, x_max_mm)
        ax.set_ylim(points[:, 1].min() * 1e3, points[:, 1].max() * 1e3)
        ax.set_title(label, fontsize=8.5)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("x [mm]", fontsize=7.5)
        ax.set_ylabel("y [mm]", fontsize=7.5)
        if len(x):
            ax.legend(loc="upper left", fontsize=5.5, markerscale=3, framealpha=0.8)
    for k in range(len(panels), nrows * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    if shade is not None:
        fig.colorbar(shade, ax=axes[:, -1].tolist(), label="Mach number of the gas", shrink=0.6)
    fig.get_layout_engine().set(rect=(0, 0.06 / nrows, 1, 1 - 0.01))
    import textwrap

    fig.text(0.5, 0.002, textwrap.fill(f"t = {t * 1e3:g} ms. {caption}", 40 * ncols), ha="center", va="bottom",
             fontsize=8)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return out


def energy_loss_seeds_plot(groups: dict[str, list[Path]], out: Path, caption: str, theta_max: float = 90.0,
                           styles: dict[str, str] | None = None) -> Path:
    """Delta E/E(theta) as the fraction of the incoming energy (Fig. 10): the mean
    over the seeds of each group with a band of +-1 standard error over the seeds."""
    fig, ax = plt.subplots(figsize=(7.2, 4.8))
    for label, cases in groups.items():
        curves = [energy_loss_per_incoming(Path(c)) for c in cases]
        theta = curves[0][0]
        a = np.array([c[1] for c in curves])
        mean = a.mean(axis=0)
        se = a.std(axis=0, ddof=1) / math.sqrt(len(a)) if len(a) > 1 else np.zeros_like(mean)
        ok = theta <= theta_max
        (line,) = ax.plot(theta[ok], mean[ok], (styles or {}).get(label, "o-"), ms=3, label=f"{label} ({len(a)} seeds)")
        ax.fill_between(theta[ok], (mean - se)[ok], (mean + se)[ok], color=line.get_color(), alpha=0.25, lw=0)
    ax.set_xlabel(r"$\theta$ from the stagnation point [deg]")
    ax.set_ylabel(r"$\Delta E/E$: energy taken by the wall / incoming energy")
    ax.set_xlim(0, theta_max)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("wall energy loss per theta bin, mean over the seeds, band ±1 s.e.", fontsize=9)
    _caption(fig, caption)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def lognormal_plot(out: Path, caption: str, sigmas: tuple[float, ...] = (1.2, 1.728), d_pm_um: float = 10.0) -> Path:
    """Fig. 11: the lognormal laws of eq. (20) (natural logarithms, d_g = d_pm exp(ln^2 sigma))."""
    d = np.linspace(0.05, 40, 800)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for sigma in sigmas:
        s = math.log(sigma)
        dg = d_pm_um * math.exp(s * s)
        g = np.exp(-((np.log(d) - math.log(dg)) / (math.sqrt(2) * s)) ** 2) / (math.sqrt(2 * math.pi) * d * s)
        ax.plot(d, g, label=rf"$\sigma$ = {sigma:g}, $d_{{pm}}$ = {d_pm_um:g} $\mu$m, $d_g$ = {dg:.3g} $\mu$m")
    ax.axvline(d_pm_um, color="0.5", ls=":", lw=1, label="most probable size")
    ax.set_xlabel(r"particle size $d_p$ [$\mu$m]")
    ax.set_ylabel(r"$g_\infty(d_p)$ [1/$\mu$m]")
    ax.set_xlim(0, 40)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_title("Lognormal size laws of the initial cloud (eq. 20)", fontsize=9)
    _caption(fig, caption)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def rebound_ratios_plot(directories: list[Path], kind: str, out: Path, caption: str) -> Path:
    """Figs. 4 (``kind`` 'mean') and 5 ('mode'): V+/V-, v+/V-, u+/V- against alpha1
    per shape, the mean over the seeds' runs with ±1 standard-error bars."""
    from dustyfoam import rebound as R

    runs = [R.read_summary(d) for d in directories]
    fig, axes = plt.subplots(1, 3, figsize=(12.5, 4.3))
    labels = {"V": r"$|V_p^+|/|V_p^-|$", "v": r"$v_p^+/|V_p^-|$ (normal)", "u": r"$u_p^+/|V_p^-|$ (tangential)"}
    alphas = R.angles(runs[0])
    for ax, q in zip(axes, "Vvu"):
        for k, shape in enumerate(R.SHAPES):
            a = np.array([[getattr(R.row(rows, x, shape), f"{kind}_{q}") for x in alphas] for rows in runs])
            if kind == "mode" and shape == "sphere":  # deterministic: the exact value, not a bin centre
                a = np.array([[getattr(R.row(rows, x, shape), f"mean_{q}") for x in alphas] for rows in runs])
            se = a.std(axis=0, ddof=1) / math.sqrt(len(a)) if len(a) > 1 else np.zeros(len(alphas))
            ax.errorbar(alphas, a.mean(axis=0), yerr=se, marker="os^v"[k], ms=4, capsize=2, lw=1, label=shape)
        ax.set_xlabel(r"impact angle $\alpha_1$ [deg] (90 = normal)")
        ax.set_ylabel(labels[q])
        ax.set_xlim(0, 92)
        if ax.get_ylim()[0] >= -0.05:
            ax.set_ylim(bottom=0)
        ax.axhline(0, color="0.4", lw=0.6)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, title="shape", title_fontsize=8)
    what = "Mean" if kind == "mean" else "Most probable"
    fig.suptitle(f"{what} rebound velocity ratios (Fig. {4 if kind == 'mean' else 5}), "
                 f"{len(runs)} seeds, bars ±1 s.e.", fontsize=10)
    _caption(fig, caption, bottom=0.07)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def indicatrices_plot(directories: list[Path], out: Path, caption: str) -> Path:
    """Fig. 7: F(alpha2) of the non-spherical mixture per alpha1 as half-polar
    plots, mean over the seeds with a ±1 s.e. band; the incident direction and
    the sphere's rebound direction marked; radial labels on every panel."""
    from dustyfoam import rebound as R

    rows = R.read_summary(directories[0])
    alphas = R.angles(rows)
    ncols = min(3, len(alphas))
    nrows = int(math.ceil(len(alphas) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.4 * ncols, 2.9 * nrows + 0.8),
                             subplot_kw={"projection": "polar"}, squeeze=False)
    for k, a in enumerate(alphas):
        ax = axes[k // ncols][k % ncols]
        curves = []
        for d in directories:
            ind = R.read_indicatrix2d(d, a)
            curves.append(R.combine(ind, tuple(s for s in R.SHAPES[1:] if s in ind)))
        a2 = curves[0][0]
        F = np.array([c[1] for c in curves])
        mean = F.mean(axis=0)
        se = F.std(axis=0, ddof=1) / math.sqrt(len(F)) if len(F) > 1 else np.zeros_like(mean)
        top = 1.15 * float((mean + se).max()) if mean.max() > 0 else 1.0
        ax.plot(np.radians(a2), mean, "b-", lw=1, label=r"F($\alpha_2$), non-spherical")
        ax.fill_between(np.radians(a2), mean - se, mean + se, color="b", alpha=0.3, lw=0)
        ax.plot([math.radians(180 - a)] * 2, [0, top], "k-", lw=1.5, label="incident direction")
        sphere = R.sphere_rebound_angle_deg(rows, a)
        if sphere is not None:
            ax.plot([math.radians(sphere)] * 2, [0, top], "r:", lw=1.5, label="sphere's rebound")
        ax.set_rlim(0, top)
        ticks = np.linspace(0, top, 4)[1:]
        ax.set_rticks(ticks)
        ax.set_yticklabels([f"{v:.2g}" for v in ticks], fontsize=7)
        ax.set_rlabel_position(90)
        ax.set_thetamin(0)
        ax.set_thetamax(180)
        ax.set_xticks(np.radians([0, 45, 90, 135, 180]))
        ax.tick_params(axis="x", labelsize=7)
        ax.set_title(rf"$\alpha_1$ = {a:g}$^\circ$ (F in 1/rad)", fontsize=9)
    for k in range(len(alphas), nrows * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.suptitle(f"2D scattering indicatrices (Fig. 7), {len(directories)} seeds, band ±1 s.e.", fontsize=10)
    _caption(fig, caption, bottom=0.08)
    fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 0.03), ncol=3, fontsize=8)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def claims_pictures(cases: dict[str, list[str]], out: Path, gas: str) -> dict[str, str]:
    """The claims table's pictures from its runs (``dustyfoam.claims.run_all``'s
    cases: ``cylinder:<reading>:<configuration>`` and ``rebound:<speed>:<tag>``
    to the runs of each seed). Returns {file name: caption}."""
    made: dict[str, str] = {}

    def cyl(reading: str, config: str) -> list[Path]:
        return [Path(c) for c in cases.get(f"cylinder:{reading}:{config}", [])]

    for reading in sorted({k.split(":")[1] for k in cases if k.startswith("cylinder:")}):
        tag = "" if reading == "default" else f"_{reading}"
        first = {f"({'abcdefgh'[k]}) {s}s, {'no collisions' if c == 'none' else 'DSMC collisions'}":
                 cyl(reading, f"{s}_{c}_1e-3")[0]
                 for k, (c, s) in enumerate((c, s) for c in ("none", "dsmc")
                                            for s in ("sphere", "ellipsoid", "cutPrism", "prism"))
                 if cyl(reading, f"{s}_{c}_1e-3")}
        if len(first) == 8:
            name = f"fig9{tag}.png"
            cap = (f"Fig. 9 ({reading} reading): 10 μm particles, b/a = c/a = 0.8, α_p∞ = 1e-3, top row without, "
                   f"bottom row with DSMC collisions; incoming parcels black, rebounded ones by their wall impacts; "
                   f"seed 1; {gas}")
            mach_particles_panels(first, out / name, cap, time=2.2e-4)
            made[name] = cap
        groups = {f"{s}s, {'with' if c == 'dsmc' else 'without'} collisions, α {a}": cyl(reading, f"{s}_{c}_{a}")
                  for s in ("sphere", "prism") for c, a in (("none", "1e-3"), ("dsmc", "1e-3"), ("dsmc", "1e-4"))}
        groups = {k: v for k, v in groups.items() if v}
        if groups:
            name = f"fig10{tag}.png"
            cap = f"Fig. 10 ({reading} reading): 10 μm spheres and prisms, α_p∞ = 1e-3 (and 1e-4 with collisions); {gas}"
            styles = {k: ("s--" if "1e-4" in k else "o-") for k in groups}
            energy_loss_seeds_plot(groups, out / name, cap, styles=styles)
            made[name] = cap
        mono, poly = cyl(reading, "prism_none_1e-3"), cyl(reading, "prism_sigma1.728_none_1e-3")
        if mono and poly:
            name = f"fig12{tag}.png"
            cap = (f"Fig. 12 ({reading} reading): monosized (10 μm) against polydisperse (lognormal, d_pm = 10 μm, "
                   f"σ = 1.728) prisms, no collisions, seed 1; {gas}")
            mach_particles_panels({"(a) monosized prisms": mono[0], "(b) polydisperse prisms, σ = 1.728": poly[0]},
                                  out / name, cap, time=2.2e-4, ncols=2)
            made[name] = cap
            name = f"fig12_energy{tag}.png"
            energy_loss_seeds_plot({"monosized prisms": mono, "polydisperse prisms, σ = 1.728": poly},
                                   out / name, cap.replace(", seed 1", ""))
            made[name] = cap.replace(", seed 1", "") + ": wall energy loss"
    cap = "Fig. 11: the lognormal laws of the polydisperse clouds (eq. 20), most probable size 10 μm"
    made["fig11.png"] = cap
    lognormal_plot(out / "fig11.png", cap)
    for key, dirs in sorted(cases.items()):
        if not key.startswith("rebound:"):
            continue
        _, speed, tag = key.split(":")
        suffix = f"_{speed}" + ("" if tag == "default" else f"_{tag}")
        paths = [Path(d) for d in dirs]
        base = (f"the paper's validation mixture (four shapes in equal parts, b/a, c/b ~ N(0.8, 0.04²)), "
                f"|V_p⁻| = {speed.removesuffix('ms')} m/s, Ω⁻ = 0, a_n {'A = 0.1, n = 0.61' if tag == 'default' else tag}, "
                f"{len(paths)} seeds")
        for kind, fig_no in (("mean", 4), ("mode", 5)):
            name = f"fig{fig_no}{suffix}.png"
            rebound_ratios_plot(paths, kind, out / name, f"Fig. {fig_no}: {base}")
            made[name] = f"Fig. {fig_no}: {base}"
        name = f"fig7{suffix}.png"
        indicatrices_plot(paths, out / name, f"Fig. 7: {base}")
        made[name] = f"Fig. 7: {base}"
    return made
