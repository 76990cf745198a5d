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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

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
