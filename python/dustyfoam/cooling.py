"""The homogeneous-cooling verification case of the DSMC collisions.

``tutorials/validation/homogeneousCooling`` lets a periodic box of rough
inelastic spheres with Maxwellian velocities and spins cool by collisions
only (no gas forces).  This module writes the case's
``postProcessing/parameters.json`` (from ``constant/caseParameters``),
reads the solver's ``postProcessing/granularTemperature.csv`` and
``cloudMomentum.csv``, and gives the kinetic-theory reference of
:mod:`dustyfoam.kinetic` for the same parameters:

- the collision frequency per particle ``4 n d^2 sqrt(pi T_tr/m)`` with
  ``T_tr = m <|v - w|^2>/3`` in joules per particle;
- the homogeneous-cooling ODEs of dilute rough spheres (Huthmann &
  Zippelius 1997; Luding et al. 1998) with ``e_n = a_pn`` and
  ``beta = -a_pt`` (the paper's eq. 15 keeps the sign of the tangential
  slip: ``U_t+ = a_pt U_t-``).

Units: the solver writes the granular temperatures in joules per particle
(``k T`` of a molecular gas); divided by the particle mass they are the
temperatures per unit mass ``theta = <|v - w|^2>/3`` in m^2/s^2. The
verdict prints and plots both.

The verdict (``verdict <case>``, the last step of the case's Allrun)
compares the run with the ODEs started from the run's own first row, and
the collisions per particle with the integral of the dilute-gas collision
frequency over the measured T_tr(t). Tolerance: the entry ``tolerance`` of
``constant/caseParameters`` (the allowed max relative deviation at 16000
parcels), scaled by ``sqrt(16000/nParcels)`` for the statistical error. It
writes ``postProcessing/verdict.json`` and ``verdict.png``; its last line is
``PASS`` or ``FAIL`` with the largest error and the tolerance, and it exits
non-zero on FAIL.

Usage: ``python -m dustyfoam cooling {parameters,verdict} <case>``
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from foamlib import FoamFile
from numpy.typing import NDArray

from dustyfoam.foamrun import add_verification_arguments, run_verification, verdict_line
from dustyfoam.kinetic import CoolingCase, RoughSpheres, collision_frequency

REFERENCE_PARCELS = 16000
"""Parcels at which the entry ``tolerance`` applies (it scales as 1/sqrt(N))."""


@dataclass
class CoolingParameters:
    """The values a homogeneous-cooling run used (SI units, energies in J)."""

    a_pn: float
    a_pt: float
    d_m: float
    rho_p: float
    n_per_m3: float
    T_tr0: float
    T_rot0: float
    nParcels: int
    weightSpread: float
    deltaT_s: float
    endTime_s: float
    tolerance: float = 0.03

    @property
    def mass(self) -> float:
        return self.rho_p * math.pi * self.d_m**3 / 6.0

    @property
    def scaled_tolerance(self) -> float:
        """The verdict's tolerance for this run's parcels: tolerance sqrt(16000/nParcels)."""
        return self.tolerance * math.sqrt(REFERENCE_PARCELS / self.nParcels)

    def cooling_case(self) -> CoolingCase:
        return CoolingCase(RoughSpheres(self.a_pn, self.a_pt), self.n_per_m3, self.d_m, self.mass)

    def collision_frequency(self, T_tr: float) -> float:
        """Dilute-gas collision frequency per particle at T_tr [1/s]."""
        return collision_frequency(self.n_per_m3, self.d_m, T_tr, self.mass)


def read_parameters(case: Path) -> CoolingParameters:
    """Read constant/caseParameters of a homogeneous-cooling case."""
    e = FoamFile(Path(case) / "constant" / "caseParameters")
    return CoolingParameters(
        a_pn=float(e["a_pn"]),
        a_pt=float(e["a_pt"]),
        d_m=float(e["d"]),
        rho_p=float(e["rho_p"]),
        n_per_m3=float(e["n_per_m3"]),
        T_tr0=float(e["T_tr0"]),
        T_rot0=float(e["T_rot0"]),
        nParcels=int(e["nParcels"]),
        weightSpread=float(e["weightSpread"]),
        deltaT_s=float(e["deltaT"]),
        endTime_s=float(e["endTime"]),
        tolerance=float(e.get("tolerance", 0.03)),
    )


def write_parameters(case: Path) -> Path:
    """Write postProcessing/parameters.json of a homogeneous-cooling case."""
    params = read_parameters(case)
    out = Path(case) / "postProcessing" / "parameters.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(asdict(params), indent=2) + "\n")
    return out


def _read_csv(path: Path) -> dict[str, NDArray[np.float64]]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def read_temperatures(case: Path) -> dict[str, NDArray[np.float64]]:
    """granularTemperature.csv as arrays t, T_tr, T_rot, collisions."""
    return _read_csv(Path(case) / "postProcessing" / "granularTemperature.csv")


def read_momentum(case: Path) -> dict[str, NDArray[np.float64]]:
    """cloudMomentum.csv as arrays t, Px, Py, Pz, Lx, Ly, Lz, E."""
    return _read_csv(Path(case) / "postProcessing" / "cloudMomentum.csv")


def reference(
    params: CoolingParameters, t: NDArray[np.float64], T_tr0: float, T_rot0: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """T_tr(t), T_rot(t) of the cooling ODEs from (T_tr0, T_rot0) at t[0]."""
    tt = np.asarray(t, dtype=float)
    T_tr, T_rot = params.cooling_case().solve(tt - tt[0], T_tr0, T_rot0)
    return T_tr, T_rot


@dataclass
class CoolingVerdict:
    """The run against the kinetic theory: largest relative errors and the verdict.

    Temperatures in joules per particle (``*_J``) and per unit mass
    (``*_m2_s2``, T/m).
    """

    T_tr_error: float
    T_rot_error: float
    collisions_error: float
    collisions_measured: float
    collisions_expected: float
    tolerance: float
    parcels: int
    T_tr_J: tuple[float, float]
    T_rot_J: tuple[float, float]
    T_tr_m2_s2: tuple[float, float]
    T_rot_m2_s2: tuple[float, float]

    @property
    def error(self) -> float:
        return max(self.T_tr_error, self.T_rot_error, self.collisions_error)

    @property
    def passed(self) -> bool:
        return bool(self.error <= self.tolerance)


def expected_collisions(params: CoolingParameters, t: NDArray[np.float64], T_tr: NDArray[np.float64]) -> float:
    """Collisions per particle over the run: the collision frequency at T_tr(t) integrated."""
    rate = np.array([params.collision_frequency(max(float(x), 0.0)) for x in T_tr])
    return float(np.sum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t)))


def compare(params: CoolingParameters, d: dict[str, NDArray[np.float64]]) -> CoolingVerdict:
    """Errors of a run's temperatures and collision count against the references."""
    T_tr, T_rot = reference(params, d["t"], d["T_tr"][0], d["T_rot"][0])
    e_tr = float(np.max(np.abs(d["T_tr"] / T_tr - 1)))
    e_rot = float(np.max(np.abs(d["T_rot"] / T_rot - 1))) if d["T_rot"][0] > 0 else 0.0
    measured = float(d["collisions"][-1] - d["collisions"][0])
    expected = expected_collisions(params, d["t"], d["T_tr"])
    e_c = abs(measured / expected - 1) if expected > 0 else abs(measured)
    m = params.mass
    first_last = lambda a: (float(a[0]), float(a[-1]))  # noqa: E731
    return CoolingVerdict(
        e_tr, e_rot, e_c, measured, expected, params.scaled_tolerance, params.nParcels,
        first_last(d["T_tr"]), first_last(d["T_rot"]),
        first_last(d["T_tr"] / m), first_last(d["T_rot"] / m),
    )


def plot_verdict(params: CoolingParameters, d: dict[str, NDArray[np.float64]], out: Path) -> Path:
    """T_tr, T_rot (J and m^2/s^2) and the collisions per particle against the references."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = d["t"]
    T_tr, T_rot = reference(params, t, d["T_tr"][0], d["T_rot"][0])
    rate = np.array([params.collision_frequency(max(float(x), 0.0)) for x in d["T_tr"]])
    expected = d["collisions"][0] + np.concatenate(
        [[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t))])
    m = params.mass
    t_ms = t * 1e3
    fig, (ax_t, ax_c) = plt.subplots(1, 2, figsize=(10.5, 3.9))
    ax_t.plot(t_ms, d["T_tr"], lw=2, label=r"$T_{tr}$ DSMC")
    ax_t.plot(t_ms, T_tr, "k--", lw=1, label=r"$T_{tr}$ kinetic theory")
    if d["T_rot"][0] > 0:
        ax_t.plot(t_ms, d["T_rot"], lw=2, label=r"$T_{rot}$ DSMC")
        ax_t.plot(t_ms, T_rot, "k:", lw=1, label=r"$T_{rot}$ kinetic theory")
    ax_t.set_xlabel("t [ms]")
    ax_t.set_ylabel("granular temperature [J per particle]")
    ax_t.set_ylim(bottom=0)
    per_mass = ax_t.secondary_yaxis("right", functions=(lambda x: x / m, lambda y: y * m))
    per_mass.set_ylabel(r"T/m [m$^2$/s$^2$]")
    ax_t.legend(fontsize=8)
    ax_t.grid(alpha=0.3)
    ax_c.plot(t_ms, d["collisions"], lw=2, label="DSMC")
    ax_c.plot(t_ms, expected, "k--", lw=1, label=r"$\int 4 n d^2 \sqrt{\pi T_{tr}/m}\,dt$")
    ax_c.set_xlabel("t [ms]")
    ax_c.set_ylabel("collisions per particle")
    ax_c.legend(fontsize=8)
    ax_c.grid(alpha=0.3)
    fig.suptitle(f"homogeneous cooling: a_pn = {params.a_pn:g}, a_pt = {params.a_pt:g},"
                 f" d = {params.d_m * 1e6:g} μm, n = {params.n_per_m3:g} 1/m³, {params.nParcels} parcels")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def verdict(case: Path) -> CoolingVerdict:
    """Compare a finished run with the references; write verdict.json and verdict.png."""
    case = Path(case)
    params = read_parameters(case)
    d = read_temperatures(case)
    if len(d["t"]) < 2:
        raise RuntimeError(f"{case}: granularTemperature.csv has fewer than two rows")
    v = compare(params, d)
    plot_verdict(params, d, case / "postProcessing" / "verdict.png")
    data = asdict(v) | {"error": v.error, "passed": v.passed,
                        "units": "T_*_J: joules per particle; T_*_m2_s2: T/m in m^2/s^2;"
                                 " pairs are (start, end)"}
    (case / "postProcessing" / "verdict.json").write_text(json.dumps(data, indent=2) + "\n")
    return v


def print_verdict(v: CoolingVerdict) -> None:
    """The verdict's lines; the last one is PASS or FAIL."""
    print(f"homogeneous cooling: {v.parcels} parcels against the kinetic theory"
          " (cooling ODEs of rough inelastic spheres, dilute-gas collision frequency)")
    for name, J, per_mass in (("T_tr ", v.T_tr_J, v.T_tr_m2_s2), ("T_rot", v.T_rot_J, v.T_rot_m2_s2)):
        print(f"  {name} {J[0]:.4e} -> {J[1]:.4e} J per particle"
              f" ({per_mass[0]:.4g} -> {per_mass[1]:.4g} m^2/s^2 as T/m)")
    print(f"  T_tr       max |T_tr/T_tr,ODE - 1|   = {v.T_tr_error:.4f}")
    print(f"  T_rot      max |T_rot/T_rot,ODE - 1| = {v.T_rot_error:.4f}")
    print(f"  collisions per particle {v.collisions_measured:.4f}, expected"
          f" {v.collisions_expected:.4f}: error {v.collisions_error:.4f}")
    print("  plot postProcessing/verdict.png, numbers postProcessing/verdict.json")
    print(verdict_line("homogeneousCooling", v.error, v.tolerance, ".4f",
                       f"tolerance x sqrt({REFERENCE_PARCELS}/{v.parcels})"))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The command line of ``python -m dustyfoam cooling``."""
    add_verification_arguments(parser, "homogeneousCooling", "the kinetic theory")


def check(case: Path) -> bool:
    """The verdict of a finished run, printed; True on PASS."""
    v = verdict(case)
    print_verdict(v)
    return v.passed


def run(args: argparse.Namespace) -> int:
    """Carry out ``cooling parameters|verdict``; 1 on FAIL."""
    return run_verification(args, write_parameters, check)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam cooling",
                                     description=__doc__.splitlines()[0])
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
