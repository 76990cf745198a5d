"""The wall-face maps of the blunted wedge's particle case along its wall: postProcessing/pictures/wall_maps.png.

The cloud functions write per wall face, at every written time, the impact
rate, the incoming and lost energy flux, the mean impact angle and speed (each
mean with its standard error, ``...StdErr``) and the erosion rate. The theta
bins of postProcessing/wallStatistics are angles about the nose centre, which
say little on a flank; this picture shows the face fields of the last written
time against the distance behind the stagnation point, (x - x_stag)/R_n, on
the upper wall (the symmetry plane's side; R_n = caseParameters D/2).

Usage (from the particle case, after ./Allrun; Allrun runs it)::

    python wallMaps.py [CASE] [--time T] [--wall NAME]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

FIELDS = (
    ("wallFaces_impactRate", "impact rate [1/(m$^2$ s)]", 1.0),
    ("wallFaces_incomingEnergyFlux", "energy flux [kW/m$^2$]", 1e-3),
    ("wallFaces_meanImpactAngle", "mean impact angle [deg]\n(90 = normal)", 1.0),
    ("erosion_rate", "erosion rate [g/(m$^2$ s)]", 1e3),
)
"""Panel by panel: field, axis label, scale to the label's unit."""


def _number(path: Path, entry: str) -> float:
    for line in path.read_text().splitlines():
        words = line.split("//", 1)[0].replace(";", " ").split()
        if len(words) >= 2 and words[0] == entry:
            return float(words[1])
    raise SystemExit(f"wallMaps: no entry {entry} in {path}")


def wall_fields(case: Path, time: float | None, wall: str) -> tuple[float, dict[str, NDArray[np.float64]]]:
    """The written time and the wall faces' x, y and fields (those present) there."""
    import pyvista as pv

    foam = case / "case.foam"
    foam.touch()
    reader = pv.OpenFOAMReader(str(foam))
    times = [t for t in reader.time_values if t > 0]
    if not times:
        raise SystemExit(f"wallMaps: {case} has no written time after 0 (run ./Allrun first)")
    at = times[-1] if time is None else min(times, key=lambda t: abs(t - time))
    reader.set_active_time_value(at)
    reader.enable_all_patch_arrays()
    reader.enable_all_cell_arrays()
    data = reader.read()
    try:
        patch = data["boundary"][wall]
    except KeyError:
        raise SystemExit(f"wallMaps: {case} has no wall patch '{wall}'") from None
    centres = np.asarray(patch.cell_centers().points, dtype=float)
    out = {"x": centres[:, 0], "y": centres[:, 1]}
    for name in [f for f, _, _ in FIELDS] + [f"{f}StdErr" for f, _, _ in FIELDS] + ["wallFaces_lostEnergyFlux"]:
        if name in patch.cell_data:
            out[name] = np.asarray(patch.cell_data[name], dtype=float)
    missing = [f for f, _, _ in FIELDS[:3] if f not in out]
    if missing:
        raise SystemExit(f"wallMaps: time {at:g} of {case} has no {', '.join(missing)} (wallFaceStatistics off?)")
    return at, out


def wall_maps_plot(case: Path, out: Path, time: float | None = None, wall: str = "cylinder") -> Path:
    """The panels of FIELDS against (x - x_stag)/R_n on the upper wall, with +-1 standard error."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    radius = 0.5 * _number(case / "constant" / "caseParameters", "D")
    at, f = wall_fields(case, time, wall)
    upper = f["y"] >= 0.0
    order = np.argsort(f["x"][upper])
    xs = (f["x"][upper][order] + radius) / radius
    hit = f["wallFaces_impactRate"][upper][order] > 0
    x_max = float(xs[hit].max()) + 1.0 if hit.any() else float(xs.max())
    panels = [p for p in FIELDS if p[0] in f]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8.0, 2.0 * len(panels) + 0.6), sharex=True)
    for ax, (name, label, scale) in zip(np.atleast_1d(axes), panels):
        value = f[name][upper][order] * scale
        ax.plot(xs, value, "-", color="C0", lw=1.2)
        err = f.get(f"{name}StdErr")
        if err is not None:
            e = err[upper][order] * scale
            ax.fill_between(xs, value - e, value + e, color="C0", alpha=0.25, lw=0, label="$\\pm$1 s.e.")
        if name == "wallFaces_incomingEnergyFlux" and "wallFaces_lostEnergyFlux" in f:
            ax.plot(xs, f["wallFaces_lostEnergyFlux"][upper][order] * scale, "-", color="C3", lw=1.0,
                    label="lost in the rebound")
            ax.plot([], [], "-", color="C0", label="incoming")
        if name == "wallFaces_meanImpactAngle":
            ax.set_ylim(0, 90)
        else:
            ax.set_ylim(bottom=0)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="upper right")
    last = np.atleast_1d(axes)[-1]
    last.set_xlabel("$(x - x_{stag})/R_n$ along the upper wall (nose: < 0.74, flank beyond)")
    last.set_xlim(0.0, x_max)
    fig.suptitle(f"{case.name}: wall-face maps at t = {at:g} s (averaged over the run)", fontsize=10)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python wallMaps.py", description=__doc__.splitlines()[0])
    parser.add_argument("case", type=Path, nargs="?", default=Path("."), help="the particle case (default: .)")
    parser.add_argument("--time", type=float, default=None, help="written time (default: the last)")
    parser.add_argument("--wall", default="cylinder", help="the wall patch (default: cylinder)")
    args = parser.parse_args(argv)
    case = args.case.resolve()
    print(wall_maps_plot(case, case / "postProcessing" / "pictures" / "wall_maps.png", args.time, args.wall))
    return 0


if __name__ == "__main__":
    sys.exit(main())
