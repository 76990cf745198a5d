"""The particle-relaxation verification case: parameters, history, reference.

``tutorials/validation/particleRelaxation`` moves parcels in a uniform gas.
This module writes the case's ``postProcessing/parameters.json`` (what the
run used, from ``constant/caseParameters``), reads
``postProcessing/parcelHistory.csv``, and integrates the same single-particle
equations independently (scipy, tight tolerances) with the correlations of
:mod:`dustyfoam.correlations`:

    m dU/dt     = f_D + f_M                        (eq. 6)
    I domega/dt = l_p                              (eq. 6, I = 2/5 m r^2)

so the C++ solver's output can be checked against it.

Usage: ``python -m dustyfoam.relaxation parameters <case>``
"""

from __future__ import annotations

import csv
import json
import math
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from foamlib import FoamFile
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from dustyfoam import correlations as corr

R_UNIVERSAL = 8314.46261815324  # J/(kmol K)


@dataclass
class RelaxationParameters:
    """The values a particle-relaxation run used (SI units)."""

    U_m_s: list[float]
    p_Pa: float
    T_K: float
    gamma: float
    R: float
    As: float
    Ts: float
    d_m: float
    rho_p: float
    U0_m_s: list[float]
    omega0_rad_s: list[float]
    shape_fractions: dict[str, float] = field(default_factory=lambda: {"sphere": 1.0})
    drag: str = "henderson"
    lift: str = "magnus"
    torque: str = "dennis"
    deltaT_s: float = 0.0
    endTime_s: float = 0.0
    maxCo: float = 0.3
    extra: dict[str, float] = field(default_factory=dict)

    @property
    def rho(self) -> float:
        return self.p_Pa / (self.R * self.T_K)

    @property
    def mu(self) -> float:
        return self.As * math.sqrt(self.T_K) / (1.0 + self.Ts / self.T_K)

    @property
    def sound_speed(self) -> float:
        return math.sqrt(self.gamma * self.R * self.T_K)


def read_parameters(case: Path) -> RelaxationParameters:
    """Read constant/caseParameters of a relaxation case."""
    e = FoamFile(case / "constant" / "caseParameters")
    return RelaxationParameters(
        U_m_s=list(map(float, e["U"])),
        p_Pa=float(e["p"]),
        T_K=float(e["T"]),
        gamma=float(e["gamma"]),
        R=float(e["R"]),
        As=float(e["As"]),
        Ts=float(e["Ts"]),
        d_m=float(e["d"]),
        rho_p=float(e["rho_p"]),
        U0_m_s=list(map(float, e["U0"])),
        omega0_rad_s=list(map(float, e["omega0"])),
        shape_fractions={str(k): float(v) for k, v in dict(e["shapeFractions"]).items()},
        drag=str(e["drag"]),
        lift=str(e["lift"]),
        torque=str(e["torque"]),
        deltaT_s=float(e["deltaT"]),
        endTime_s=float(e["endTime"]),
        maxCo=float(e["maxCo"]),
    )


def write_parameters(case: Path) -> Path:
    """Write postProcessing/parameters.json of a relaxation case."""
    params = read_parameters(case)
    out = case / "postProcessing" / "parameters.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    data = asdict(params)
    data.pop("extra")
    out.write_text(json.dumps(data, indent=2) + "\n")
    return out


def read_history(case: Path) -> dict[int, NDArray[np.float64]]:
    """parcelHistory.csv as {parcel id: array of rows t,x,y,z,U,omega}."""
    rows: dict[int, list[list[float]]] = {}
    with open(case / "postProcessing" / "parcelHistory.csv", newline="") as f:
        for r in csv.DictReader(f):
            rows.setdefault(int(r["id"]), []).append(
                [float(r[k]) for k in ("t", "x", "y", "z", "Ux", "Uy", "Uz",
                                       "omegax", "omegay", "omegaz")]
            )
    return {k: np.array(v) for k, v in rows.items()}


def drag_cd(params: RelaxationParameters, re: float, mach: float) -> float:
    """C_D of the run's drag model (independent Python correlations)."""
    if params.drag == "henderson":
        return corr.henderson_cd(re, mach, params.gamma)
    if params.drag == "stokes":
        return corr.stokes_cd(re)
    if params.drag == "schillerNaumann":
        return corr.schiller_naumann_cd(re)
    if params.drag == "none":
        return 0.0
    raise ValueError(f"unknown drag model {params.drag}")


def rhs(params: RelaxationParameters, y: NDArray[np.float64]) -> NDArray[np.float64]:
    """d/dt of (x, U, omega) of one sphere in the uniform gas (eq. 6)."""
    U = y[3:6]
    omega = y[6:9]
    r = 0.5 * params.d_m
    m = params.rho_p * 4.0 / 3.0 * math.pi * r**3
    inertia = 0.4 * m * r**2
    rho, mu, c = params.rho, params.mu, params.sound_speed
    ur = np.asarray(params.U_m_s) - U
    mag_ur = float(np.linalg.norm(ur))
    dU = np.zeros(3)
    if mag_ur > 0.0 and params.drag != "none":
        re = rho * mag_ur * params.d_m / mu
        cd = drag_cd(params, re, mag_ur / c)
        dU += 0.5 * cd * math.pi * r**2 * rho * mag_ur * ur / m
    omega_rel = -omega  # the uniform gas does not rotate
    if params.lift == "magnus":
        dU += corr.magnus_force(rho, mu, r, ur, omega_rel) / m
    domega = np.zeros(3)
    if params.torque == "dennis":
        domega = corr.torque(rho, mu, r, omega_rel) / inertia
    return np.concatenate([U, dU, domega])


def reference(
    params: RelaxationParameters, t: NDArray[np.float64], x0: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Reference (x, U, omega) at times t from x0, U0, omega0 at t = 0."""
    y0 = np.concatenate([x0, params.U0_m_s, params.omega0_rad_s])
    sol = solve_ivp(
        lambda _t, y: rhs(params, y), (0.0, float(t[-1])), y0,
        method="LSODA", t_eval=t, rtol=1e-10, atol=1e-12,
    )
    if not sol.success:
        raise RuntimeError(sol.message)
    return sol.y.T


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2 or args[0] != "parameters":
        print("usage: python -m dustyfoam.relaxation parameters <case>", file=sys.stderr)
        return 2
    print(write_parameters(Path(args[1])))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
