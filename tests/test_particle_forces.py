"""libparticleForces against the independent Python correlations (§4 of the paper).

Runs ``Test-particleForces`` (tests/unit/Test-particleForces): its own
self-checks must pass (exit 0), and the values it writes as JSON must agree
with ``dustyfoam.correlations``, written separately from the published
formulas (Henderson 1976, eqs. 6-9 and Table 1).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from dustyfoam import correlations as corr

REL = 1e-10  # two double-precision evaluations of the same formula

# doc/model-readings.md §8: Henderson's C_D with gamma = 1.4, six significant digits
HENDERSON_CHECK_VALUES = [
    (1.0, 0.1, 20.4921),
    (100.0, 0.5, 1.08937),
    (1000.0, 0.8, 0.583900),
    (100.0, 2.0, 1.45026),
    (10.0, 3.0, 1.83403),
    (50.0, 1.75, 1.63752),
]


def _exe() -> Path:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-particleForces"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    return exe


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(_exe()), *args], capture_output=True, text=True, timeout=120, check=False
    )


@pytest.fixture(scope="module")
def values(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    out = tmp_path_factory.mktemp("particleForces") / "values.json"
    proc = _run("-output", str(out))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "FAIL" not in proc.stdout
    return json.loads(out.read_text())


def _close(a: float, b: float, rel: float = REL, abs_: float = 0.0) -> bool:
    return abs(a - b) <= rel * max(abs(a), abs(b)) + abs_


# --------------------------------------------------------------------------- #
# Python reference on its own
# --------------------------------------------------------------------------- #


@pytest.mark.parametrize(("re", "mach", "expected"), HENDERSON_CHECK_VALUES)
def test_reference_check_values(re: float, mach: float, expected: float) -> None:
    assert float(f"{corr.henderson_cd(re, mach):.6g}") == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("re", [1e-3, 0.1, 1.0, 10.0, 100.0, 1e3, 1e5])
@pytest.mark.parametrize("mach", [1.0, 1.75])
def test_reference_continuous(re: float, mach: float) -> None:
    eps = 1e-9
    assert corr.henderson_cd(re, mach * (1 - eps)) == pytest.approx(
        corr.henderson_cd(re, mach * (1 + eps)), rel=1e-7
    )


def test_reference_seed_typos_matter() -> None:
    """The seed's printed supersonic branch differs from Henderson's original."""
    re, mach, g = 100.0, 2.0, 1.4
    k = 1.86 * math.sqrt(mach / re)
    seed = (
        0.9
        + 0.34 / mach**2
        + k * (2 + 8 / (g * mach**2) + 2.116 / (g * mach) - 4 / (g**2 * mach**4))
    ) / (1 + k)
    assert abs(seed - corr.henderson_cd(re, mach)) > 1e-3
    assert f"{corr.henderson_cd(re, mach):.6g}" == "1.45026"


# --------------------------------------------------------------------------- #
# C++ models against the reference
# --------------------------------------------------------------------------- #


def test_self_checks_pass() -> None:
    proc = _run()
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "all checks passed" in proc.stdout
    assert proc.stdout.count("pass:") >= 30


def test_henderson_grid(values: dict[str, Any]) -> None:
    rows = values["henderson"]
    assert len(rows) >= 4 * 15 * 24  # gases x Re x M, far more than 10 points
    bad = []
    for r in rows:
        ref = corr.henderson_cd(r["Re"], r["M"], r["gamma"], r["TpByT"])
        if not _close(r["Cd"], ref) or not _close(r["CdRe"], ref * r["Re"]):
            bad.append((r, ref))
    assert not bad, bad[:5]


def test_henderson_check_values_cpp(values: dict[str, Any]) -> None:
    table = {(r["Re"], r["M"]): r["Cd"] for r in values["henderson"]
             if r["gamma"] == 1.4 and r["TpByT"] == 1}
    for re, mach, expected in HENDERSON_CHECK_VALUES:
        if (re, mach) in table:
            assert float(f"{table[(re, mach)]:.6g}") == expected


def test_henderson_continuity_cpp(values: dict[str, Any]) -> None:
    """C++ C_D just below and above M = 1 and 1.75 (relative step 1e-9)."""
    rows = values["henderson"]
    n = 0
    for m0 in (1.0, 1.75):
        below = {(r["gamma"], r["TpByT"], r["Re"]): r["Cd"] for r in rows
                 if r["M"] == m0 * (1 - 1e-9)}
        above = {(r["gamma"], r["TpByT"], r["Re"]): r["Cd"] for r in rows
                 if r["M"] == m0 * (1 + 1e-9)}
        assert below.keys() == above.keys() and below
        for key, cd in below.items():
            assert abs(above[key] - cd) <= 1e-6 * cd, (m0, key, cd, above[key])
            n += 1
    assert n >= 100


def test_henderson_free_molecular_limit(values: dict[str, Any]) -> None:
    """Re -> 0 at M > 0: finite C_D (Henderson's free-molecular limits)."""
    g = 1.4
    for r in values["hendersonRe0"]:
        m = r["M"]
        s = m * math.sqrt(g / 2)
        wall = (3.65 - 1.53) / (1 + 0.353)
        sub = 24 / (s * (4.33 + wall)) + 0.6 * s
        sup = 2 + 2 / s**2 + 1.058 / s - 1 / s**4
        if m <= 1:
            ref = sub
        elif m >= 1.75:
            ref = sup
        else:
            s1, s2 = math.sqrt(g / 2), 1.75 * math.sqrt(g / 2)
            c1 = 24 / (s1 * (4.33 + wall)) + 0.6 * s1
            c2 = 2 + 2 / s2**2 + 1.058 / s2 - 1 / s2**4
            ref = c1 + (m - 1) / 0.75 * (c2 - c1)
        assert _close(r["Cd"], ref, 1e-12), r
        assert r["CdRe"] == 0.0


def _zero_slip_cdre(ratio_m_re: float, gamma: float = 1.4) -> float:
    """Henderson's C_D Re as the slip vanishes with M/Re fixed (hand-derived)."""
    s_by_re = ratio_m_re * math.sqrt(gamma / 2)
    wall = (3.65 - 1.53) / (1 + 0.353)
    return 24 / (1 + s_by_re * (4.33 + wall * math.exp(-0.247 / s_by_re)))


def test_relaxation_rate(values: dict[str, Any]) -> None:
    for r in values["relaxationRate"]:
        rho, mu, c, rhop, rad, u = r["rho"], r["mu"], r["c"], r["rhop"], r["r"], r["U"]
        d = 2 * rad
        model = r["model"]
        if model == "none":
            assert r["rate"] == 0.0 and r["F"] == [0.0, 0.0, 0.0]
            continue
        if u == 0:
            if model == "henderson":
                cdre = _zero_slip_cdre(mu / (rho * d * c))
            else:
                cdre = 24.0
        else:
            re, mach = rho * u * d / mu, u / c
            cd = {
                "henderson": lambda: corr.henderson_cd(re, mach),
                "stokes": lambda: corr.stokes_cd(re),
                "schillerNaumann": lambda: corr.schiller_naumann_cd(re),
            }[model]()
            cdre = cd * re
        rate = 3 * mu * cdre / (4 * rhop * d**2)
        assert _close(r["rate"], rate, 1e-9), r
        # force = m_p rate Ur
        mp = 4 / 3 * math.pi * rad**3 * rhop
        f = mp * rate * np.asarray(r["Ur"])
        assert np.allclose(r["F"], f, rtol=1e-9, atol=1e-300), r


def test_continuum_models(values: dict[str, Any]) -> None:
    for r in values["continuum"]:
        re = r["Re"]
        assert _close(r["stokes"], corr.stokes_cd(re))
        assert _close(r["schillerNaumann"], corr.schiller_naumann_cd(re))
        assert _close(r["schillerNaumann500"], corr.schiller_naumann_cd(re, 500.0, 0.5))


def test_magnus(values: dict[str, Any]) -> None:
    n_low = n_high = 0
    for r in values["magnus"]:
        f = corr.magnus_force(r["rho"], r["mu"], r["r"], r["Ur"], r["dOmega"])
        scale = float(np.linalg.norm(f))
        assert np.allclose(r["F"], f, rtol=1e-10, atol=1e-12 * scale), r
        gamma_w = np.linalg.norm(r["dOmega"]) * r["r"] / np.linalg.norm(r["Ur"])
        if 2 * gamma_w < 0.45:
            n_low += 1
            # Rubinow & Keller
            rk = math.pi * r["r"] ** 3 * r["rho"] * np.cross(r["dOmega"], r["Ur"])
            assert np.allclose(r["F"], rk, rtol=1e-12, atol=0), r
        else:
            n_high += 1
    assert n_low > 20 and n_high > 20, (n_low, n_high)


def test_magnus_coefficient(values: dict[str, Any]) -> None:
    for r in values["Comega"]:
        assert _close(r["Comega"], corr.magnus_c_omega(r["gammaOmega"], r["Re"]))
    # continuity at 2 gamma_omega = 0.45
    for re in (0.1, 1.0, 100.0):
        assert corr.magnus_c_omega(0.225 * (1 + 1e-9), re) == pytest.approx(0.75, rel=1e-8)


def test_torque_coefficient(values: dict[str, Any]) -> None:
    for r in values["Cl"]:
        assert _close(r["Cl"], corr.torque_cl(r["ReOmega"])), r
    # the published jumps of Table 1 at the range boundaries (documented)
    jumps = {6.0: -0.068, 20.0: 0.014, 50.0: -0.038}
    for re, pct in jumps.items():
        below = corr.torque_cl(re * (1 - 1e-12))
        above = corr.torque_cl(re)
        assert 100 * (above - below) / below == pytest.approx(pct, abs=0.001)


def test_torque(values: dict[str, Any]) -> None:
    n_stokes = 0
    for r in values["torque"]:
        l_ref = corr.torque(r["rho"], r["mu"], r["r"], r["dOmega"])
        scale = float(np.linalg.norm(l_ref))
        assert np.allclose(r["l"], l_ref, rtol=1e-10, atol=1e-12 * scale), r
        w = float(np.linalg.norm(r["dOmega"]))
        re_w = r["rho"] * w * r["r"] ** 2 / r["mu"]
        assert r["rate"] == pytest.approx(np.linalg.norm(l_ref) / (w * r["I"]), rel=1e-10)
        if re_w < 6:
            n_stokes += 1
            l_stokes = 8 * math.pi * r["mu"] * r["r"] ** 3 * np.asarray(r["dOmega"])
            assert np.allclose(r["l"], l_stokes, rtol=1e-12, atol=0)
    assert n_stokes > 20


# --------------------------------------------------------------------------- #
# Bad input
# --------------------------------------------------------------------------- #


@pytest.mark.parametrize(
    ("option", "text", "words"),
    [
        ("-drag", "type hendersen;", ["Unknown dragModel type hendersen", "henderson",
                                      "schillerNaumann", "stokes", "none"]),
        ("-lift", "type magnuss;", ["Unknown liftModel type magnuss", "magnus"]),
        ("-torque", "type denis;", ["Unknown torqueModel type denis", "dennis"]),
        ("-drag", "gamma 1.4;", ["type"]),
        ("-drag", "type henderson; gamma -1.4;", ["'gamma'", "-1.4"]),
        ("-drag", "type henderson; gamma 1;", ["'gamma'"]),
        ("-drag", "type henderson; TpByT -1;", ["'TpByT'"]),
        ("-drag", "type schillerNaumann; CdInf -0.44;", ["'CdInf'"]),
        ("-drag", "type schillerNaumann; ReCrit -1;", ["'ReCrit'"]),
    ],
)
def test_bad_input(option: str, text: str, words: list[str]) -> None:
    proc = _run(option, text)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out
    assert "FOAM FATAL IO ERROR" in out, out
    for w in words:
        assert w in out, (w, out)


def test_good_input() -> None:
    proc = _run("-drag", "type henderson; gamma 1.4; TpByT 1;")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Cd(100, 0.5) = 1.08937" in proc.stdout
