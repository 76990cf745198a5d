"""The case's free stream and body: read from one dictionary, checked, and derived.

The gas case keeps every free-stream and body value in ``constant/caseParameters``
(an OpenFOAM dictionary that the fields ``#include``). This module reads its
primary entries and derives what the mesh generator and the post-processing need:
Mach and Reynolds numbers, the normal-shock and Rayleigh-pitot values, and
Billig's bow-shock correlation for a circular cylinder.

Primary entries (SI units)::

    D 0.02;  Uinf 600;  pInf 853;  TInf 88.7;  Tw 300;
    gamma 1.4;  R 287;  Pr 0.71;  As 1.417e-06;  Ts 117;

Every one must be present, finite and positive (``gamma`` > 1); a bad value
raises ``CaseParameterError`` naming the entry.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

from foamlib import FoamFile


class CaseParameterError(ValueError):
    """A missing or unphysical entry of caseParameters."""


@dataclass(frozen=True)
class FreeStream:
    """Free stream, gas and body of the dusty-gas cylinder case."""

    D: float
    Uinf: float
    pInf: float
    TInf: float
    Tw: float
    gamma: float
    R: float
    Pr: float
    As: float
    Ts: float

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise CaseParameterError(f"caseParameters: entry '{f.name}' = {value!r} is not a finite number")
            if value <= 0:
                raise CaseParameterError(f"caseParameters: entry '{f.name}' = {value} must be positive")
        if self.gamma <= 1:
            raise CaseParameterError(f"caseParameters: entry 'gamma' = {self.gamma} must exceed 1")

    # --- gas properties
    @property
    def cp(self) -> float:
        return self.gamma * self.R / (self.gamma - 1)

    def mu(self, T: float) -> float:
        """Sutherland's viscosity, OpenFOAM's form mu = As sqrt(T)/(1 + Ts/T)."""
        return self.As * math.sqrt(T) / (1 + self.Ts / T)

    # --- free stream
    @property
    def rhoInf(self) -> float:
        return self.pInf / (self.R * self.TInf)

    @property
    def aInf(self) -> float:
        return math.sqrt(self.gamma * self.R * self.TInf)

    @property
    def mach(self) -> float:
        return self.Uinf / self.aInf

    @property
    def reynolds(self) -> float:
        """Re_D on free-stream values."""
        return self.rhoInf * self.Uinf * self.D / self.mu(self.TInf)

    @property
    def qInf(self) -> float:
        """Dynamic pressure."""
        return 0.5 * self.rhoInf * self.Uinf**2

    @property
    def T0(self) -> float:
        return self.TInf * (1 + 0.5 * (self.gamma - 1) * self.mach**2)

    # --- normal shock and pitot
    def _require_supersonic(self) -> float:
        M = self.mach
        if M <= 1:
            raise CaseParameterError(f"caseParameters: free stream is subsonic (M = {M:.3f}); the case needs M > 1")
        return M

    @property
    def p2(self) -> float:
        M, g = self._require_supersonic(), self.gamma
        return self.pInf * (1 + 2 * g / (g + 1) * (M**2 - 1))

    @property
    def rho2(self) -> float:
        M, g = self._require_supersonic(), self.gamma
        return self.rhoInf * (g + 1) * M**2 / ((g - 1) * M**2 + 2)

    @property
    def T2(self) -> float:
        return self.p2 / (self.R * self.rho2)

    @property
    def u2(self) -> float:
        return self.Uinf * self.rhoInf / self.rho2

    @property
    def pPitot(self) -> float:
        """Rayleigh pitot formula: stagnation pressure behind a normal shock."""
        M, g = self._require_supersonic(), self.gamma
        a = ((g + 1) ** 2 * M**2 / (4 * g * M**2 - 2 * (g - 1))) ** (g / (g - 1))
        return self.pInf * a * (1 - g + 2 * g * M**2) / (g + 1)

    # --- Billig's correlation for cylinders
    @property
    def billig_standoff(self) -> float:
        """Delta = R 0.386 exp(4.67/M^2)."""
        M = self._require_supersonic()
        return 0.5 * self.D * 0.386 * math.exp(4.67 / M**2)

    @property
    def billig_shock_radius(self) -> float:
        """Shock radius of curvature at the vertex, Rc = R 1.386 exp(1.8/(M - 1)^0.75)."""
        M = self._require_supersonic()
        return 0.5 * self.D * 1.386 * math.exp(1.8 / (M - 1) ** 0.75)

    def billig_shock_x(self, y: float) -> float:
        """x of Billig's hyperbolic bow shock at height y (body centre at the origin, flow along +x)."""
        M = self.mach
        tan_b = math.tan(math.asin(1 / M))
        Rc = self.billig_shock_radius
        upstream = 0.5 * self.D + self.billig_standoff - Rc / tan_b**2 * (
            math.sqrt(1 + (y * tan_b / Rc) ** 2) - 1
        )
        return -upstream


def read_free_stream(case_parameters: Path | str) -> FreeStream:
    """Read and check the primary entries of a ``caseParameters`` dictionary."""
    path = Path(case_parameters)
    if not path.is_file():
        raise CaseParameterError(f"no caseParameters dictionary at {path}")
    d = FoamFile(path)
    values = {}
    for f in fields(FreeStream):
        if f.name not in d:
            raise CaseParameterError(f"caseParameters ({path}): entry '{f.name}' is missing")
        value = d[f.name]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CaseParameterError(f"caseParameters ({path}): entry '{f.name}' = {value!r} is not a number")
        values[f.name] = float(value)
    return FreeStream(**values)
