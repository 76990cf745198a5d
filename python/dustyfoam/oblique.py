"""Exact oblique-shock relations of a perfect gas (the sharp wedge in a supersonic stream).

A plane shock at angle beta to a stream of Mach number M turns it by theta:

    tan(theta) = 2 cot(beta) (M^2 sin^2(beta) - 1) / (M^2 (gamma + cos(2 beta)) + 2)

(the theta-beta-M relation of NACA Report 1135, eq. 139). For a wedge of
half-angle theta below the detachment angle the attached shock is the weak
solution, between the Mach angle asin(1/M) and the angle of largest
deflection, whose sine is given in closed form (NACA 1135, eq. 168). Behind
it the normal component Mn = M sin(beta) obeys the normal-shock relations,
so the pressure on the wedge is

    p2/p1 = 1 + 2 gamma/(gamma + 1) (Mn^2 - 1).

Angles are in radians unless a name says ``_deg``.

The blunted-wedge case (``tutorials/bluntedWedge/gas``) takes its references
from here: ``python -m dustyfoam.oblique verdict [--case DIR]`` reads the gas
summary (standoff, stagnation pressure) and the wall pressure along the flank,
writes ``postProcessing/wedgeSummary.json`` and prints the PASS/FAIL line:
the standoff against Billig's correlation for the nose radius, the
stagnation pressure against the pitot pressure, and the mean flank pressure
from 20 nose radii behind the stagnation point to 1 nose radius before the
outlet against the sharp wedge's oblique-shock pressure for the flank angle
(the wall's inclination at the widest section, from ``mesh.json``). The
summary has the wall pressure over the sharp wedge's at every nose radius
along the body (``flank_profile``): how the blunt nose's excess decays, the
station from which on it stays within the tolerance (``band_entry_R``), and
the picture ``postProcessing/pictures/flank_pressure.png``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from scipy.optimize import brentq


class ObliqueShockError(ValueError):
    """No attached shock: subsonic stream or a deflection beyond detachment."""


def deflection(mach: float, beta: float, gamma: float = 1.4) -> float:
    """Flow deflection theta behind a shock at angle ``beta`` (the theta-beta-M relation)."""
    m2s2 = (mach * math.sin(beta)) ** 2
    tan_theta = 2.0 / math.tan(beta) * (m2s2 - 1.0) / (mach**2 * (gamma + math.cos(2.0 * beta)) + 2.0)
    return math.atan(tan_theta)


def max_deflection_angle(mach: float, gamma: float = 1.4) -> float:
    """Shock angle beta of the largest deflection (NACA 1135, eq. 168)."""
    _require_supersonic(mach)
    g, m2 = gamma, mach**2
    sin2 = ((g + 1) * m2 - 4 + math.sqrt((g + 1) * ((g + 1) * m2**2 + 8 * (g - 1) * m2 + 16))) / (4 * g * m2)
    return math.asin(math.sqrt(sin2))


def detachment_angle(mach: float, gamma: float = 1.4) -> float:
    """The largest wedge half-angle with an attached shock."""
    return deflection(mach, max_deflection_angle(mach, gamma), gamma)


def shock_angle(mach: float, theta: float, gamma: float = 1.4, strong: bool = False) -> float:
    """Shock angle beta of the weak (default) or strong attached shock for deflection ``theta``."""
    _require_supersonic(mach)
    mu = math.asin(1.0 / mach)
    if theta == 0.0:
        return 0.5 * math.pi if strong else mu
    beta_max = max_deflection_angle(mach, gamma)
    theta_max = deflection(mach, beta_max, gamma)
    if not 0.0 < theta <= theta_max:
        raise ObliqueShockError(
            f"deflection {math.degrees(theta):.3f} deg is outside (0, {math.degrees(theta_max):.3f}] deg:"
            f" no attached shock at M = {mach:.4g}"
        )
    if theta == theta_max:
        return beta_max
    lo, hi = (beta_max, 0.5 * math.pi) if strong else (mu, beta_max)
    return brentq(lambda b: deflection(mach, b, gamma) - theta, lo, hi, xtol=1e-14)


@dataclass(frozen=True)
class ObliqueShock:
    """The state behind an attached shock of a wedge of half-angle ``theta``."""

    mach: float
    theta: float
    gamma: float = 1.4

    @property
    def beta(self) -> float:
        return shock_angle(self.mach, self.theta, self.gamma)

    @property
    def normal_mach(self) -> float:
        return self.mach * math.sin(self.beta)

    @property
    def pressure_ratio(self) -> float:
        """p2/p1, the wall pressure of the sharp wedge over the free-stream pressure."""
        g, mn = self.gamma, self.normal_mach
        return 1.0 + 2.0 * g / (g + 1.0) * (mn**2 - 1.0)

    @property
    def density_ratio(self) -> float:
        g, mn2 = self.gamma, self.normal_mach**2
        return (g + 1.0) * mn2 / ((g - 1.0) * mn2 + 2.0)

    @property
    def temperature_ratio(self) -> float:
        return self.pressure_ratio / self.density_ratio

    @property
    def mach_behind(self) -> float:
        """M2 = Mn2/sin(beta - theta)."""
        g, mn2 = self.gamma, self.normal_mach**2
        mn2_behind = math.sqrt((1.0 + 0.5 * (g - 1.0) * mn2) / (g * mn2 - 0.5 * (g - 1.0)))
        return mn2_behind / math.sin(self.beta - self.theta)


def wedge_pressure_ratio(mach: float, theta: float, gamma: float = 1.4) -> float:
    """Surface pressure of the sharp wedge of half-angle ``theta`` over p_inf."""
    return ObliqueShock(mach, theta, gamma).pressure_ratio


def _require_supersonic(mach: float) -> None:
    if not mach > 1.0:
        raise ObliqueShockError(f"M = {mach:.4g}: an oblique shock needs a supersonic stream")


# --------------------------------------------------------------------------- #
# The blunted wedge's references and verdict (tutorials/bluntedWedge/gas)
# --------------------------------------------------------------------------- #

TOLERANCES: dict[str, float] = {"standoff": 0.12, "p_stag": 0.01, "flank": 0.02}
"""Relative tolerances of the verdict: Billig's correlation (the cylinder case's
coarse standoff is itself +10 % from it), the pitot pressure, the sharp wedge."""

FLANK_START = 20.0
"""The flank window starts this many nose radii downstream of the stagnation point
(far along the flank: the blunt nose's excess over the sharp wedge decays about
like 1/x, on the 15 deg wedge at coarse from 7.6 % at 5 R_n to 3.0 % at 10 R_n,
1.7 % at 20 and 1.2 % at 29 R_n; within 2 % from 15 R_n on) ..."""
FLANK_END_MARGIN = 1.0
"""... and ends this many nose radii before the outlet."""


@dataclass(frozen=True)
class FlankProfile:
    """Wall pressure along the body from the stagnation point (x_s: x - x_stag over R_n)."""

    x_s: list[float]
    p: list[float]


def wall_profile(case: Path, time: str) -> FlankProfile:
    """Wall pressure (the wall cells') of the upper wall, ordered downstream, at ``time``."""
    import numpy as np
    from foamlib import FoamFieldFile

    from dustyfoam.gas import _read_label_list, read_boundary
    from dustyfoam.mesh import read_mesh_record

    record = read_mesh_record(case)
    wall_name = str(record.get("body", {}).get("wall", "cylinder"))
    radius = float(record["domain"]["nose_radius"])
    wall = read_boundary(case / "constant" / "polyMesh" / "boundary")[wall_name]
    start, nf = int(wall["startFace"]), int(wall["nFaces"])
    owner = _read_label_list(case / "constant" / "polyMesh" / "owner")[start : start + nf]
    cf = np.asarray(FoamFieldFile(case / "0" / "C").boundary_field[wall_name]["value"], dtype=float)
    p = np.asarray(FoamFieldFile(case / time / "p").internal_field, dtype=float)[owner]
    upper = cf[:, 1] >= 0
    order = np.argsort(cf[upper, 0])
    x_s = (cf[upper, 0][order] + radius) / radius
    return FlankProfile(x_s=[float(v) for v in x_s], p=[float(v) for v in p[upper][order]])


def flank_reference(case: Path) -> dict:
    """The sharp wedge of the flank's inclination at the case's free stream: angle, shock angle, pressure."""
    from dustyfoam.freestream import read_free_stream
    from dustyfoam.mesh import read_mesh_record

    fs = read_free_stream(case / "constant" / "caseParameters")
    theta = math.radians(float(read_mesh_record(case)["body"]["end_inclination_deg"]))
    shock = ObliqueShock(fs.mach, theta, fs.gamma)
    return {
        "theta_deg": math.degrees(theta),
        "beta_deg": math.degrees(shock.beta),
        "p_wedge_Pa": fs.pInf * shock.pressure_ratio,
        "mach_behind": shock.mach_behind,
    }


def wedge_summary(case: Path) -> dict:
    """The gas summary with the blunted wedge's references, errors and verdict."""
    import json

    from dustyfoam.mesh import read_mesh_record

    gas = json.loads((case / "postProcessing" / "gasSummary.json").read_text())
    record = read_mesh_record(case)
    ref = flank_reference(case)
    profile = wall_profile(case, gas["time"])
    end = (float(record["body"]["widest_section"][0]) + float(record["domain"]["nose_radius"])) \
        / float(record["domain"]["nose_radius"])
    window = [p for x, p in zip(profile.x_s, profile.p) if FLANK_START <= x <= end - FLANK_END_MARGIN]
    if not window:
        raise ValueError(f"{case}: no wall faces {FLANK_START:g} R_n or more from the nose (the flank is too short)")
    p_flank = sum(window) / len(window)
    errors = {
        "standoff": gas["standoff_m"] / gas["standoff_billig_m"] - 1.0,
        "p_stag": gas["p_stag_Pa"] / gas["p_pitot_Pa"] - 1.0,
        "flank": p_flank / ref["p_wedge_Pa"] - 1.0,
    }
    stations = [x for x in range(1, int(end)) if x <= end - FLANK_END_MARGIN]
    ratios = {float(x): _interp(profile, x) / ref["p_wedge_Pa"] for x in stations}
    return {
        "gas": gas,
        "nose_radius_m": float(record["domain"]["nose_radius"]),
        "wedge": ref,
        "flank_window_R": [FLANK_START, end - FLANK_END_MARGIN],
        "flank_faces": len(window),
        "p_flank_Pa": p_flank,
        "p_flank_spread": (max(window) - min(window)) / ref["p_wedge_Pa"],
        "flank_profile": {f"{x:g}": v for x, v in ratios.items()},
        "band_entry_R": band_entry(ratios, TOLERANCES["flank"]),
        "errors": errors,
        "tolerances": TOLERANCES,
        "passed": all(abs(errors[k]) <= TOLERANCES[k] for k in TOLERANCES),
    }


def band_entry(ratios: dict[float, float], tolerance: float) -> float | None:
    """The first station (x - x_stag over R_n) from which on every station is within ``tolerance`` of 1.

    None if the last station is outside: the profile has not reached the band on the body.
    """
    entry: float | None = None
    for x in sorted(ratios):
        if abs(ratios[x] - 1.0) <= tolerance:
            entry = x if entry is None else entry
        else:
            entry = None
    return entry


def flank_plot(case: Path, summary: dict, out: Path) -> Path:
    """p/p_wedge against (x - x_stag)/R_n along the wall, the tolerance band and the flank window."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    profile = wall_profile(case, summary["gas"]["time"])
    p_wedge = summary["wedge"]["p_wedge_Pa"]
    tol = summary["tolerances"]["flank"]
    lo, hi = summary["flank_window_R"]
    x = [v for v in profile.x_s if v >= 0.3]
    ratio = [p / p_wedge for v, p in zip(profile.x_s, profile.p) if v >= 0.3]
    fig, ax = plt.subplots(figsize=(7.0, 4.2))
    ax.axhspan(1.0 - tol, 1.0 + tol, color="0.88", label=f"sharp wedge \u00b1{100 * tol:g} %")
    ax.axhline(1.0, color="0.4", lw=0.8)
    ax.axvspan(lo, hi, color="tab:green", alpha=0.12, label=f"window {lo:g}\u2013{hi:g} $R_n$")
    ax.plot(x, ratio, "-", color="tab:blue", lw=1.4, label="wall pressure (wall cells)")
    entry = summary.get("band_entry_R")
    if entry is not None:
        ax.axvline(entry, color="tab:orange", lw=0.8, ls="--", label=f"within {100 * tol:g} % from {entry:g} $R_n$")
    e = summary["errors"]["flank"]
    ax.set_title(f"Blunted wedge {summary['wedge']['theta_deg']:.0f}\u00b0, M = {summary['gas'].get('mach', 0):.2f}:"
                 f" flank pressure {100 * e:+.2f} % in the window", fontsize=10)
    ax.set_xlabel("$(x - x_{stag})/R_n$")
    ax.set_ylabel("$p_w/p_{wedge}$ (exact oblique shock)")
    ax.set_xlim(0.0, max(x) + 0.5)
    ax.set_ylim(0.94, 1.18)  # the nose (up to the stagnation pressure, 4.5 p_wedge) lies above
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def _interp(profile: FlankProfile, x: float) -> float:
    import numpy as np

    return float(np.interp(x, profile.x_s, profile.p))


def verdict_text(summary: dict) -> str:
    """The PASS/FAIL line of the blunted wedge."""
    e, t = summary["errors"], summary["tolerances"]
    lo, hi = summary["flank_window_R"]
    return (
        f"{'PASS' if summary['passed'] else 'FAIL'}: bluntedWedge: standoff {100 * e['standoff']:+.2f} % from Billig"
        f" (tolerance {100 * t['standoff']:g} %), stagnation pressure {100 * e['p_stag']:+.2f} % from pitot"
        f" (tolerance {100 * t['p_stag']:g} %), flank pressure at {lo:g}-{hi:g} R_n {100 * e['flank']:+.2f} % from"
        f" the sharp wedge's oblique shock (tolerance {100 * t['flank']:g} %)"
    )


def main(argv: list[str] | None = None) -> int:
    """``python -m dustyfoam.oblique verdict [--case DIR]``: wedgeSummary.json and the verdict line."""
    import argparse
    import json

    parser = argparse.ArgumentParser(prog="python -m dustyfoam.oblique",
                                     description="The blunted wedge's references and verdict.")
    parser.add_argument("action", choices=("verdict",), help="write postProcessing/wedgeSummary.json, PASS/FAIL")
    parser.add_argument("--case", "-case", type=Path, default=Path("."), help="the gas case after its summary")
    args = parser.parse_args(argv)
    summary = wedge_summary(args.case)
    picture = flank_plot(args.case, summary, args.case / "postProcessing" / "pictures" / "flank_pressure.png")
    summary["picture"] = str(picture.relative_to(args.case))
    (args.case / "postProcessing" / "wedgeSummary.json").write_text(json.dumps(summary, indent=2) + "\n")
    ref = summary["wedge"]
    print(f"sharp wedge {ref['theta_deg']:.3f} deg: shock {ref['beta_deg']:.3f} deg, p = {ref['p_wedge_Pa']:.1f} Pa")
    print("flank p/p_wedge at x - x_stag = n R_n: "
          + ", ".join(f"{k}: {v:.4f}" for k, v in summary["flank_profile"].items()))
    entry = summary["band_entry_R"]
    band = f"{100 * summary['tolerances']['flank']:g} %"
    print(f"the flank pressure stays within {band} of the sharp wedge's from {entry:g} R_n on" if entry is not None
          else f"the flank pressure does not stay within {band} of the sharp wedge's before the outlet")
    print(f"picture: {summary['picture']}")
    print(verdict_text(summary))
    return 0 if summary["passed"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
