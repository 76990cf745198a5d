"""Pictures of the particle cases (pyvista off-screen, matplotlib).

``python -m dustyfoam pictures <case> [--time T] [--label NAME]`` writes

- ``postProcessing/pictures/mach_particles_<T>.png``: the Mach number of the
  frozen gas with the parcels at time T (default: the written time with the
  most rebounded parcels), incoming parcels black, rebounded ones coloured
  by their number of wall impacts (as Fig. 9 of the paper);
- ``postProcessing/pictures/energy_loss.png``: Delta E/E(theta) of the wall
  statistics with the standard errors (as Fig. 10).

:func:`energy_loss_plot` overlays several cases (the figure studies).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from dustyfoam.particles import read_wall_statistics, time_dirs  # noqa: E402

os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")


def _reader(case: Path):  # type: ignore[no-untyped-def]
    import pyvista as pv

    foam = case / "case.foam"
    foam.touch()
    return pv.OpenFOAMReader(str(foam))


def mach_number(case: Path, gamma: float = 1.4, R: float = 287.0) -> tuple[object, np.ndarray]:
    """The gas mesh (pyvista) and its cell Mach number, from time 0."""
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


def mach_particles_plot(case: Path, time: float | None = None, out: Path | None = None) -> Path:
    """Mach field with the parcels overlaid (Fig. 9)."""
    import pyvista as pv

    t = busiest_time(case) if time is None else time
    mesh, mach = mach_number(case)
    mesh.cell_data["Mach"] = mach
    x, impacts = parcels_at(case, t)
    out = out or case / "postProcessing" / "pictures" / f"mach_particles_{t:g}.png"
    out.parent.mkdir(parents=True, exist_ok=True)

    plotter = pv.Plotter(off_screen=True, window_size=(900, 1100))
    plotter.add_mesh(mesh, scalars="Mach", cmap="viridis", show_scalar_bar=True,
                     scalar_bar_args={"title": "Mach"})
    if len(x):
        lift = np.array([0.0, 0.0, 1e-3])  # in front of the slice
        incoming = x[impacts == 0] + lift
        rebounded = x[impacts > 0] + lift
        if len(incoming):
            plotter.add_points(incoming, color="black", point_size=2, render_points_as_spheres=False)
        if len(rebounded):
            plotter.add_points(rebounded, color="red", point_size=3, render_points_as_spheres=False)
    plotter.view_xy()
    plotter.add_text(f"{case.name}: t = {t:g} s (black: incoming, red: rebounded)", font_size=10)
    plotter.screenshot(str(out))
    plotter.close()
    return out


def energy_loss_plot(cases: dict[str, Path], out: Path, theta_max: float = 90.0) -> Path:
    """Delta E/E(theta) with standard errors for several cases (Fig. 10)."""
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, case in cases.items():
        b = read_wall_statistics(case)
        ok = (b.parcels > 0) & (b.theta_deg <= theta_max)
        ax.errorbar(b.theta_deg[ok], b.mean_dE_over_E[ok], yerr=b.stderr_dE_over_E[ok],
                    marker="o", ms=3, capsize=2, label=label)
    ax.set_xlabel(r"$\theta$ [deg]")
    ax.set_ylabel(r"$\Delta E/E$")
    ax.set_xlim(0, theta_max)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The command line of ``python -m dustyfoam pictures``."""
    parser.add_argument("case", type=Path, nargs="?", default=Path("."),
                        help="a particle case after its run (default: .)")
    parser.add_argument("--time", type=float, default=None,
                        help="time of the parcels in the Mach picture"
                             " (default: the written time with the most rebounded parcels)")
    parser.add_argument("--label", default=None,
                        help="legend label of the energy-loss curve (default: the case's name)")


def run(args: argparse.Namespace) -> int:
    """Write the case's pictures and print their paths."""
    case = args.case.resolve()
    a = mach_particles_plot(case, args.time)
    b = energy_loss_plot({args.label or case.name: case},
                         case / "postProcessing" / "pictures" / "energy_loss.png")
    print(a)
    print(b)
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam pictures", description=__doc__.splitlines()[0])
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
