"""The blunted-wedge gas case: its references, its dictionaries, and (slow) its run against them.

The run (``slow``, ``finegas``: the coarse gas, about 20 CPU minutes, so only
with DUSTYFOAM_TEST_FINE_GAS=1) goes in a copy of the tutorial;
``DUSTYFOAM_TEST_WEDGE_CASE`` names a finished run to check instead.
"""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
from collections.abc import Callable
from pathlib import Path

import pytest

from dustyfoam.bodymesh import BodyOptions, check_contour, place_body, predicted_shock, read_contour
from dustyfoam.foamrun import PROJECT_DIR
from dustyfoam.freestream import read_free_stream
from dustyfoam.oblique import TOLERANCES, ObliqueShock

CASE = PROJECT_DIR / "tutorials" / "bluntedWedge" / "gas"


def test_references_of_the_free_stream() -> None:
    """M 3.178: Billig's standoff 0.613 R_n, pitot 11 496 Pa, the 15 deg wedge at 2.962 p_inf.

    By hand: M = 600/sqrt(1.4 287 88.7) = 3.1782; Billig 0.386 exp(4.67/10.101) = 0.6130;
    beta = 31.01 deg: Mn = 3.1782 sin(31.01 deg) = 1.6372, p/p_inf = 1 + (7/6)(1.6372^2 - 1) = 2.9605.
    """
    fs = read_free_stream(CASE / "constant" / "caseParameters")
    assert fs.mach == pytest.approx(3.1782, abs=1e-4)
    assert fs.billig_standoff / (0.5 * fs.D) == pytest.approx(0.6130, abs=2e-4)
    assert fs.pPitot == pytest.approx(11496, abs=1)
    shock = ObliqueShock(fs.mach, math.radians(15.0), fs.gamma)
    assert math.degrees(shock.beta) == pytest.approx(31.01, abs=0.01)
    assert shock.pressure_ratio == pytest.approx(2.9605, abs=2e-3)


def test_geometry_is_the_blunted_wedge() -> None:
    """Nose radius D/2, flank at 15 deg, base 30 nose radii behind the nose centre."""
    fs = read_free_stream(CASE / "constant" / "caseParameters")
    body = place_body(check_contour(read_contour(CASE / "bluntedWedge.geo")))
    assert body.nose_radius == pytest.approx(0.5 * fs.D, rel=1e-4)
    assert math.degrees(body.end_inclination) == pytest.approx(15.0, abs=1e-6)
    assert body.widest[0] / body.nose_radius == pytest.approx(30.0, rel=1e-6)
    assert predicted_shock(fs, body).beta == pytest.approx(ObliqueShock(fs.mach, math.radians(15.0)).beta)


def test_dictionaries_include_the_cylinders() -> None:
    """Only caseParameters is this case's own; the rest includes the cylinder case's files."""
    for name in ("constant/derivedParameters", "constant/thermophysicalProperties", "constant/turbulenceProperties",
                 "system/controlDict", "system/fvSchemes", "system/fvSolution", "system/decomposeParDict",
                 "0.orig/U", "0.orig/p", "0.orig/T"):
        text = (CASE / name).read_text()
        assert f'#include "$DUSTYFOAM_DIR/tutorials/cylinderM3/gas/{name}"' in text, name
    assert BodyOptions().wall == "cylinder"


@pytest.fixture(scope="module")
def wedge_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    given = os.environ.get("DUSTYFOAM_TEST_WEDGE_CASE")
    if given:
        return Path(given)
    from dustyfoam.foamrun import copy_case

    case = copy_case(CASE, tmp_path_factory.mktemp("wedge") / "gas")
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    (case / "allrun.out").write_text(proc.stdout + proc.stderr)
    return case


@pytest.mark.slow
@pytest.mark.finegas  # the gas run costs ~20 CPU minutes: beyond the suite's budget
def test_run_passes_its_references(wedge_run: Path) -> None:
    summary = json.loads((wedge_run / "postProcessing" / "wedgeSummary.json").read_text())
    gas = summary["gas"]
    assert gas["converged"] and gas["level"] == "coarse" and gas["start"] == "billig"
    for key, tolerance in TOLERANCES.items():
        assert abs(summary["errors"][key]) <= tolerance, (key, summary["errors"][key])
    assert summary["passed"]
    assert summary["flank_window_R"][0] >= 10.0 and summary["flank_faces"] >= 5
    log = (wedge_run / "log.python.verdict").read_text()
    assert re.search(r"^PASS: bluntedWedge: ", log, flags=re.M)


@pytest.mark.slow
@pytest.mark.finegas  # the gas run costs ~20 CPU minutes: beyond the suite's budget
def test_flank_pressure_approaches_the_sharp_wedge(wedge_run: Path) -> None:
    """Behind the shoulder's recompression (about 2 R_n) the wall pressure falls towards the
    sharp wedge's from above, within 2 % from FLANK_START on and within 5 % from 10 R_n."""
    summary = json.loads((wedge_run / "postProcessing" / "wedgeSummary.json").read_text())
    profile = {float(k): v for k, v in summary["flank_profile"].items()}
    lo, hi = summary["flank_window_R"]
    assert lo >= 10.0
    along = [v for x, v in sorted(profile.items()) if 3.0 <= x <= hi]
    assert all(b <= a + 2e-3 for a, b in zip(along, along[1:]))  # falls, to within the noise
    assert all(abs(v - 1.0) <= 0.02 for x, v in profile.items() if lo <= x <= hi)
    assert all(abs(v - 1.0) <= 0.05 for x, v in profile.items() if 10.0 <= x <= hi)
    # it enters the 2 % band for good well before the window, and still falls across it
    assert summary["band_entry_R"] is not None and summary["band_entry_R"] <= lo
    assert profile[float(round(hi)) - 1.0] < profile[lo]
    assert (wedge_run / summary["picture"]).is_file()


@pytest.mark.slow
@pytest.mark.finegas  # the gas run costs ~20 CPU minutes: beyond the suite's budget
def test_standoff_is_the_cylinders(wedge_run: Path) -> None:
    """The flanks start at 75 deg on the nose, behind its sonic point (about 48 deg): the subsonic nose region,
    hence the standoff, is the cylinder's (coarse: 6.742 mm, +10.0 % from Billig)."""
    gas = json.loads((wedge_run / "postProcessing" / "wedgeSummary.json").read_text())["gas"]
    assert gas["standoff_m"] == pytest.approx(6.742e-3, rel=0.01)


def test_allclean_leaves_the_inputs(case_copy: Callable[[str], Path]) -> None:
    case = case_copy("bluntedWedge/gas")
    (case / "body.msh").write_text("")
    (case / "mesh.json").write_text("{}")
    (case / "0").mkdir()
    subprocess.run(["./Allclean"], cwd=case, check=True, capture_output=True)
    assert not (case / "body.msh").exists() and not (case / "mesh.json").exists() and not (case / "0").exists()
    assert (case / "bluntedWedge.geo").is_file() and (case / "0.orig" / "U").is_file()
