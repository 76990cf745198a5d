"""Independent reference implementation of the gas-particle correlations (§4).

Written from the published formulas, not from the C++ sources of
``src/particleForces``, so that the unit tests compare two independent
evaluations:

- Henderson's drag coefficient (Henderson, C.B., "Drag coefficients of spheres
  in continuum and rarefied flows", AIAA J. 14(6), 707-708, 1976), the seed
  paper's eq. (7), with the molecular speed ratio ``S = M sqrt(gamma/2)``; the
  supersonic branch is Henderson's original (the seed's printing has typos:
  ``8/(gamma M^2)`` and ``2.116/(gamma M)`` for ``2/S^2`` and
  ``1.058/S sqrt(Tp/T)``).  Between M = 1 and 1.75 C_D is interpolated
  linearly between the subsonic C_D(1, Re) and the supersonic C_D(1.75, Re).
- Stokes (24/Re) and Schiller-Naumann drag.
- The Magnus lift coefficient C_omega of eq. (8) (Rubinow & Keller 1961,
  Oesterle & Bui Dinh 1998).
- The torque coefficient C_l of eq. (9) with Table 1 (Dennis, Singh & Ingham
  1980; Sawatzki 1970).

Everything is in SI units; Re = rho |v - v_p| d / mu with d the diameter,
M = |v - v_p| / c.
"""

from __future__ import annotations

import math
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

PI: Final = math.pi

#: Table 1 of the seed paper: (upper bound of Re_pw, C_l1, C_l2).
TORQUE_TABLE: Final[tuple[tuple[float, float, float], ...]] = (
    (6.0, 0.0, 16.0 * PI),
    (20.0, 5.32, 37.2),
    (50.0, 6.44, 32.2),
    (4.0e4, 6.45, 32.1),
)


# --------------------------------------------------------------------------- #
# Drag
# --------------------------------------------------------------------------- #


def henderson_subsonic(re: float, mach: float, gamma: float = 1.4, tp_by_t: float = 1.0) -> float:
    """Henderson's (1976) subsonic C_D (valid for M <= 1), Re > 0."""
    s = mach * math.sqrt(0.5 * gamma)
    sq = math.sqrt(re)
    wall = (3.65 - 1.53 * tp_by_t) / (1.0 + 0.353 * tp_by_t)
    t1 = 24.0 / (re + s * (4.33 + wall * math.exp(-0.247 * re / s))) if s > 0 else 24.0 / re
    t2 = (
        (4.5 + 0.38 * (0.03 * re + 0.48 * sq)) / (1.0 + 0.03 * re + 0.48 * sq)
        + 0.1 * mach**2
        + 0.2 * mach**8
    ) * math.exp(-0.5 * mach / sq)
    t3 = 0.6 * s * (1.0 - math.exp(-mach / re))
    return t1 + t2 + t3


def henderson_supersonic(re: float, mach: float, gamma: float = 1.4, tp_by_t: float = 1.0) -> float:
    """Henderson's (1976) supersonic C_D (valid for M >= 1.75), Re > 0."""
    s = mach * math.sqrt(0.5 * gamma)
    k = 1.86 * math.sqrt(mach / re)
    fm = 2.0 + 2.0 / s**2 + 1.058 / s * math.sqrt(tp_by_t) - 1.0 / s**4
    return (0.9 + 0.34 / mach**2 + k * fm) / (1.0 + k)


def henderson_cd(re: float, mach: float, gamma: float = 1.4, tp_by_t: float = 1.0) -> float:
    """Henderson's C_D over the whole Mach range (eq. 7 of the seed paper)."""
    if mach <= 1.0:
        return henderson_subsonic(re, mach, gamma, tp_by_t)
    if mach >= 1.75:
        return henderson_supersonic(re, mach, gamma, tp_by_t)
    c1 = henderson_subsonic(re, 1.0, gamma, tp_by_t)
    c2 = henderson_supersonic(re, 1.75, gamma, tp_by_t)
    return c1 + (mach - 1.0) / 0.75 * (c2 - c1)


def stokes_cd(re: float) -> float:
    """Stokes drag, C_D = 24/Re."""
    return 24.0 / re


def schiller_naumann_cd(re: float, re_crit: float = 1000.0, cd_inf: float = 0.44) -> float:
    """Schiller & Naumann (1933): 24/Re (1 + 0.15 Re^0.687) below Re_crit, else C_D,inf."""
    if re < re_crit:
        return 24.0 / re * (1.0 + 0.15 * re**0.687)
    return cd_inf


# --------------------------------------------------------------------------- #
# Magnus lift, eq. (8)
# --------------------------------------------------------------------------- #


def magnus_c_omega(gamma_omega: float, re: float) -> float:
    """C_omega of eq. (8); gamma_omega = |Omega - Omega_p| r / |v - v_p|, Re on d."""
    if 2.0 * gamma_omega < 0.45:
        return 0.75
    c_hat = (0.45 + (2.0 * gamma_omega - 0.45) * math.exp(-0.075 * gamma_omega**0.4 * re**0.7)) / gamma_omega
    return 0.375 * c_hat


def magnus_force(
    rho: float, mu: float, r: float, u_rel: ArrayLike, omega_rel: ArrayLike
) -> NDArray[np.float64]:
    """Magnus force of eq. (6): 4/3 C_omega pi r^3 rho (Omega - Omega_p) x (v - v_p)."""
    u = np.asarray(u_rel, dtype=float)
    w = np.asarray(omega_rel, dtype=float)
    mag_u = float(np.linalg.norm(u))
    mag_w = float(np.linalg.norm(w))
    if mag_u == 0.0 or mag_w == 0.0:
        return np.zeros(3)
    re = 2.0 * rho * mag_u * r / mu
    c = magnus_c_omega(mag_w * r / mag_u, re)
    return 4.0 / 3.0 * c * PI * r**3 * rho * np.cross(w, u)


# --------------------------------------------------------------------------- #
# Torque, eq. (9) and Table 1
# --------------------------------------------------------------------------- #


def torque_cl(re_omega: float) -> float:
    """C_l of eq. (9), C_l1/sqrt(Re_pw) + C_l2/Re_pw, coefficients of Table 1.

    Ranges are closed on the left: Re_pw = 6 uses the 6-20 row.  Beyond
    4e4 the last row is extrapolated.
    """
    for upper, c1, c2 in TORQUE_TABLE:
        if re_omega < upper:
            return c1 / math.sqrt(re_omega) + c2 / re_omega
    _, c1, c2 = TORQUE_TABLE[-1]
    return c1 / math.sqrt(re_omega) + c2 / re_omega


def torque(rho: float, mu: float, r: float, omega_rel: ArrayLike) -> NDArray[np.float64]:
    """Torque of eq. (6): 1/2 C_l r^5 rho |Omega - Omega_p| (Omega - Omega_p)."""
    w = np.asarray(omega_rel, dtype=float)
    mag_w = float(np.linalg.norm(w))
    if mag_w == 0.0:
        return np.zeros(3)
    re_w = rho * mag_w * r**2 / mu
    return 0.5 * torque_cl(re_w) * r**5 * rho * mag_w * w
