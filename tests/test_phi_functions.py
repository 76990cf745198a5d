"""The exponential integrator's factors phi1(x) = (1 - exp(-x))/x and
phi2(x) = (x - 1 + exp(-x))/x^2 (``Foam::exponentialFactors``, used by every
sub-step of DustyParcel::move) against the same formulas evaluated with 80
decimal digits.

The C++ takes the Taylor series below x = 0.2, with fewer terms below 0.02
and 0.002, and the expm1 forms above: the points include both sides of each
switch. Allowed: 2 ulp for phi1 and for the series of phi2; the expm1 form
of phi2 loses about 2/x ulp to cancellation, so there 2 + 2/x ulp.
``phi12`` must give the same values as phi1 and phi2.
"""

from __future__ import annotations

import os
import subprocess
from decimal import Decimal, getcontext
from pathlib import Path

import numpy as np

ULP = 2.0**-52

SWITCHES = (0.002, 0.02, 0.2)


def _points() -> list[float]:
    xs = [0.0, 1e-300, 1e-12, 1e-8, 1e-5, 1e-3, 0.01, 0.05, 0.1, 0.15, 0.5, 1.0, 2.0, 5.0, 20.0, 50.0, 700.0]
    for s in SWITCHES:
        xs += [float(np.nextafter(s, 0)), s, float(np.nextafter(s, 1)), s * (1 - 1e-9), s * (1 + 1e-9)]
    rng = np.random.default_rng(7)
    xs += (10.0 ** rng.uniform(-6, 1.5, 200)).tolist()
    return xs


def _exact(x: float) -> tuple[Decimal, Decimal]:
    """phi1, phi2 to 80 digits: below x = 1 by their Taylor series
    sum (-x)^n/(n+1)!, sum (-x)^n/(n+2)! (no cancellation), above by the
    formulas."""
    getcontext().prec = 80
    d = Decimal(x)
    if x < 1:
        p1, p2, term = Decimal(0), Decimal(0), Decimal(1)  # term = (-x)^n/(n+1)!
        for n in range(80):
            p1 += term
            p2 += term / (n + 2)
            term *= -d / (n + 2)
        return p1, p2
    e = (-d).exp()
    return (1 - e) / d, (d - 1 + e) / (d * d)


def test_phi_functions_against_80_digits() -> None:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-phiFunctions"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    xs = _points()
    out = subprocess.run([str(exe), *(repr(x) for x in xs)], capture_output=True, text=True, check=True).stdout
    rows = [[float(v) for v in line.split()] for line in out.splitlines()]
    assert len(rows) == len(xs)
    worst_phi1 = 0.0
    for x_in, (x, p1, p2, q1, q2) in zip(xs, rows):
        assert x == x_in
        assert (q1, q2) == (p1, p2), x  # phi12: the same values
        e1, e2 = _exact(x)
        r1 = abs(float((Decimal(p1) - e1) / e1)) / ULP
        r2 = abs(float((Decimal(p2) - e2) / e2)) / ULP
        allowed2 = 2.0 if x < 0.2 else 2.0 + 2.0 / x
        assert r1 <= 2.0, (x, r1)
        assert r2 <= allowed2, (x, r2)
        worst_phi1 = max(worst_phi1, r1)
    assert worst_phi1 > 0  # the comparison sees round-off, it is not vacuous
