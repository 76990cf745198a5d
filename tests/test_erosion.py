"""The erosion correlations against hand-computed values and an independent evaluation.

``Test-erosion`` (tests/unit/Test-erosion) evaluates the library's models on
a grid of impact speeds, angles and diameters; this module evaluates the
published formulas itself (Finnie 1960 in stock OpenFOAM's form; Oka et al.
2005 in Fluent's form) with the documented defaults, and checks a few values
worked out by hand.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
from pathlib import Path

import pytest

# Documented defaults (doc/entries.md, the models' headers)
FINNIE = {"aluminium": {"p": 1.05e9, "K": 2.0, "psi": 2.0, "rho": 2700.0},
          "steel": {"p": 1.8e9, "K": 2.0, "psi": 2.0, "rho": 7850.0}}
OKA = {"steel": {"E90": 6.154e-4, "Hv": 1.8, "n1": 0.8, "n2": 1.3, "k2": 2.35, "k3": 0.19},
       "aluminium": {"E90": 1.745e-4, "Hv": 1.05, "n1": 0.715, "n2": 2.29, "k2": 2.30, "k3": 0.19}}
D_REF, V_REF = 326e-6, 104.0


def finnie(material: str, v: float, alpha_deg: float) -> float:
    c = FINNIE[material]
    a = math.radians(alpha_deg)
    f = (math.sin(2 * a) - 6 / c["K"] * math.sin(a) ** 2 if math.tan(a) < c["K"] / 6
         else c["K"] * math.cos(a) ** 2 / 6)
    return c["rho"] * v**2 * f / (c["p"] * c["psi"] * c["K"])


def oka(material: str, v: float, alpha_deg: float, d: float) -> float:
    c = OKA[material]
    s = math.sin(math.radians(alpha_deg))
    return (c["E90"] * (v / V_REF) ** c["k2"] * (d / D_REF) ** c["k3"]
            * s ** c["n1"] * (1 + c["Hv"] * (1 - s)) ** c["n2"])


def _exe() -> Path:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-erosion"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    return exe


def values(tmp_path: Path, text: str) -> dict[str, object]:
    out = tmp_path / "values.json"
    proc = subprocess.run([str(_exe()), text, "-output", str(out)], capture_output=True,
                          text=True, timeout=60, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    data: dict[str, object] = json.loads(out.read_text())
    return data


@pytest.mark.parametrize("model", ["finnie", "oka"])
@pytest.mark.parametrize("material", ["aluminium", "steel"])
def test_grid_matches_the_published_formula(tmp_path: Path, model: str, material: str) -> None:
    data = values(tmp_path, f"{{ model {model}; wallMaterial {material}; }}")
    assert data["wallDensity"] == FINNIE[material]["rho"]
    rows = data["values"]
    assert isinstance(rows, list) and len(rows) == 4 * 10 * 3
    for v, a, d, ratio in rows:
        ref = finnie(material, v, a) if model == "finnie" else oka(material, v, a, d)
        assert ratio == pytest.approx(ref, rel=1e-12, abs=1e-300), (v, a, d)


def test_hand_computed_values(tmp_path: Path) -> None:
    # Finnie, aluminium, 50 m/s at 1 deg: 2700 * 50^2 * (sin 2 deg - 3 sin^2 1 deg) / (1.05e9 * 2 * 2)
    # = 6.75e6 * (0.0348995 - 0.0009137) / 4.2e9 = 5.4620e-5
    f = values(tmp_path, "{ model finnie; wallMaterial aluminium; }")["values"]
    row = next(r for r in f if r[0] == 50 and r[1] == 1)  # type: ignore[union-attr]
    assert row[3] == pytest.approx(5.4620e-5, rel=1e-4)
    # Finnie removes nothing at normal impact, and the ductile maximum is near
    # tan 2 alpha = 2/3 (alpha = 16.8 deg) for K = 2
    assert all(r[3] == pytest.approx(0, abs=1e-20) for r in f if r[1] == 90)  # type: ignore[union-attr]
    at = {r[1]: r[3] for r in f if r[0] == 600 and r[2] == 1e-6}  # type: ignore[union-attr]
    assert at[18.4] > at[10] and at[18.4] > at[30]
    # Oka, steel, at its reference (104 m/s, 326 um, normal): E90 itself
    o = values(tmp_path, "{ model oka; wallMaterial steel; }")["values"]
    row = next(r for r in o if r[0] == 104 and r[1] == 90 and r[2] == 326e-6)  # type: ignore[union-attr]
    assert row[3] == pytest.approx(6.154e-4, rel=1e-12)
    # ... and at 30 deg: 6.154e-4 * 0.5^0.8 * (1 + 1.8 * 0.5)^1.3 = 6.154e-4 * 0.574349 * 2.303455
    row = next(r for r in o if r[0] == 104 and r[1] == 30 and r[2] == 326e-6)  # type: ignore[union-attr]
    assert row[3] == pytest.approx(6.154e-4 * 0.574349 * 2.303455, rel=1e-5)


def test_coefficients_override_the_material(tmp_path: Path) -> None:
    a = values(tmp_path, "{ model finnie; wallMaterial steel; finnieCoeffs { flowStress 0.9e9; } }")
    b = values(tmp_path, "{ model finnie; wallMaterial steel; }")
    for ra, rb in zip(a["values"], b["values"]):  # type: ignore[call-overload]
        assert ra[3] == pytest.approx(2 * rb[3], rel=1e-12)


@pytest.mark.parametrize("text, named", [
    ("{ model oka; wallMaterial steel; okaCoeffs { n1 -1; } }", "n1"),
    ("{ model finnie; wallMaterial copper; }", "copper"),
    ("{ model tabakoff; wallMaterial steel; }", "tabakoff"),
    ("{ model finnie; wallMaterial steel; wallDensity -5; }", "wallDensity"),
    ("{ model finnie; }", "wallMaterial"),
])
def test_bad_input_is_refused_by_name(text: str, named: str) -> None:
    proc = subprocess.run([str(_exe()), text], capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode != 0
    assert named in proc.stdout + proc.stderr, proc.stdout[-2000:] + proc.stderr[-2000:]
