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

Usage: ``python -m dustyfoam.cooling parameters <case>``
"""

from __future__ import annotations

import csv
import json
import math
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from foamlib import FoamFile
from numpy.typing import NDArray

from dustyfoam.kinetic import CoolingCase, RoughSpheres, collision_frequency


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

    @property
    def mass(self) -> float:
        return self.rho_p * math.pi * self.d_m**3 / 6.0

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


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2 or args[0] != "parameters":
        print("usage: python -m dustyfoam.cooling parameters <case>", file=sys.stderr)
        return 2
    print(write_parameters(Path(args[1])))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
