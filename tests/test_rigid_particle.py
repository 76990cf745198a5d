"""librigidParticle (shapes and the multi-contact rebound).

Runs ``Test-rigidParticle`` (tests/unit/Test-rigidParticle): its checks compare
the library with independent references (hand-derived and quadrature mass
properties, brute-force support points, conservation with a_n = 1 and no
tangential impulse, the sphere's closed form, nothing left inside the wall, bad
entries stopping with a FatalIOError) and it exits non-zero on any failure.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path


def _exe() -> Path:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-rigidParticle"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    return exe


def test_rigid_particle_unit_checks() -> None:
    proc = subprocess.run([str(_exe())], capture_output=True, text=True, timeout=300, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "FAIL" not in out
    assert "All passed" in out
    # Every family of checks ran
    for section in ("Mass properties", "Support and contact points", "Coefficient laws",
                    "Population and orientation", "Rebound", "Bad entries"):
        assert section in out
    assert out.count("pass:") >= 50
