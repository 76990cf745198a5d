"""The prepared rates (slip-independent parts once per particle and gas state).

Runs ``Test-fastRates`` (tests/unit/Test-fastRates): every drag, lift and
torque model's prepared form (``prepare`` + ``preparedRelaxationRate`` /
``preparedAcceleration``), which DustyCloud::rates uses, against the model's
direct formula over Re 1e-3..1e5 and M 0..6 (drag), the spin ratio across
the Magnus branch and Re (lift), Re_pw across Table 1 (torque) and random
inputs. The rearranged formulas are exact: they must agree to round-off
(1e-12 here; the project's limit for any cheaper evaluation is 1e-6).
Henderson's prepared rate is also checked against the independent Python
correlation (``dustyfoam.correlations``).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
from pathlib import Path

from dustyfoam import correlations as corr

ROUND_OFF = 1e-12


def _exe() -> Path:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-fastRates"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    return exe


def test_prepared_rates_equal_direct_formulas(tmp_path: Path) -> None:
    sample = tmp_path / "sample.json"
    proc = subprocess.run(
        [str(_exe()), "-tol", str(ROUND_OFF), "-sample", str(sample)],
        capture_output=True, text=True, timeout=300, check=False,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    res = json.loads(proc.stdout)
    for name in ("drag_henderson", "drag_stokes", "drag_schillerNaumann", "drag_none",
                 "lift_magnus", "lift_none", "torque_dennis", "torque_none"):
        assert res[name]["n"] > 10000, name
        assert res[name]["maxRelDiff"] <= ROUND_OFF, (name, res[name])
    # the models without a prepared form of their own use the direct one
    for name in ("drag_stokes", "drag_schillerNaumann", "lift_none", "torque_none"):
        assert res[name]["maxRelDiff"] == 0, (name, res[name])

    # against the independent correlation: rate = 3 mu C_D Re/(4 rhop d^2)
    points = json.loads(sample.read_text())
    assert len(points) == 4 * 33 * 48
    worst = 0.0
    for p in points:
        d = 2 * p["r"]
        re, mach = p["rho"] * p["U"] * d / p["mu"], p["U"] / p["c"]
        rate = 3 * p["mu"] * corr.henderson_cd(re, mach) * re / (4 * p["rhop"] * d**2)
        worst = max(worst, abs(p["rate"] - rate) / abs(rate))
    assert worst <= 1e-9, worst
    assert math.isfinite(worst)
