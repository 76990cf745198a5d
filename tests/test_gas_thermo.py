"""libconstantPrSutherlandThermo: Sutherland viscosity with kappa = mu Cp/Pr exactly.

Runs ``Test-constantPrSutherland`` (tests/unit/Test-constantPrSutherland): kappa
and alphah against the formula at seven temperatures from the free stream to
1500 K, mu identical to v1912's sutherlandTransport (whose Eucken Prandtl number
0.690 is the contrast), the psiThermo package in the selection table under the
name the gas case's thermophysicalProperties uses, and bad entries (missing or
non-positive Pr, As, Ts) stopping with a FatalIOError naming the entry.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path


def _exe() -> Path:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-constantPrSutherland"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    return exe


def test_constant_prandtl_sutherland_unit_checks() -> None:
    proc = subprocess.run([str(_exe())], capture_output=True, text=True, timeout=120, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "FAIL" not in out
    assert "All passed" in out
    assert out.count("kappa") >= 7  # one line per temperature
    for section in ("Conductivity against the formula", "Bad entries"):
        assert section in out
    assert "stock Eucken 0.690335" in out
    assert out.count("pass:") >= 28
