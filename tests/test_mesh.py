"""The cylinder mesh generator: levels, bad input, and checkMesh quality of the coarse mesh."""

from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from dustyfoam.foamrun import PROJECT_DIR, run
from dustyfoam.freestream import CaseParameterError, read_free_stream
from dustyfoam.gas import read_boundary
from dustyfoam.mesh import LEVELS, Domain, MeshError, cell_count, level, ray_layout

GAS = "cylinderM3/gas"
PARAMS = PROJECT_DIR / "tutorials" / GAS / "constant" / "caseParameters"


def test_unknown_level_is_named() -> None:
    with pytest.raises(MeshError, match="'superfine'"):
        level("superfine")


def test_unknown_level_cli_stops_with_message(tmp_path: Path) -> None:
    (tmp_path / "constant").mkdir()
    shutil.copy(PARAMS, tmp_path / "constant")
    proc = subprocess.run(
        ["dustyfoam-mesh", "-case", str(tmp_path), "-level", "superfine"], capture_output=True, text=True
    )
    assert proc.returncode != 0
    assert "unknown mesh level 'superfine'" in proc.stderr


@pytest.mark.parametrize("entry, value", [("TInf", "-88.7"), ("Tw", "-300"), ("D", "0")])
def test_bad_parameter_is_named(tmp_path: Path, entry: str, value: str) -> None:
    params = tmp_path / "caseParameters"
    shutil.copy(PARAMS, params)
    text = re.sub(rf"^{entry}\s+[^;]+;", f"{entry} {value};", params.read_text(), flags=re.M)
    params.write_text(text)
    with pytest.raises(CaseParameterError, match=f"'{entry}'"):
        read_free_stream(params)


def test_missing_parameter_is_named(tmp_path: Path) -> None:
    params = tmp_path / "caseParameters"
    params.write_text(re.sub(r"^pInf\s+[^;]+;", "", PARAMS.read_text(), flags=re.M))
    with pytest.raises(CaseParameterError, match="'pInf' is missing"):
        read_free_stream(params)


def test_paper_level_matches_the_paper() -> None:
    """~250 000 cells in the shock layer, 1000 along the contour, ~15 across the boundary layer."""
    fs = read_free_stream(PARAMS)
    lev = LEVELS["paper"]
    layout = ray_layout(fs, lev, Domain())
    assert lev.n_contour == 1000
    shock_layer = 2 * lev.n_contour * (layout.n_bl + lev.n_shock)
    assert 225_000 <= shock_layer <= 275_000
    # Stagnation-point boundary layer, delta ~ 2.4 sqrt(nu_0/beta), beta = (1/R) sqrt(2 (p0' - pInf)/rho0)
    rho0 = fs.pPitot / (fs.R * fs.T0)
    beta = math.sqrt(2 * (fs.pPitot - fs.pInf) / rho0) / (0.5 * fs.D)
    delta = 2.4 * math.sqrt(fs.mu(fs.T0) / rho0 / beta)
    h1 = lev.first_cell * fs.D / math.sqrt(fs.reynolds)
    faces = h1 * (lev.growth ** np.arange(layout.n_bl + 1) - 1) / (lev.growth - 1)
    assert 12 <= np.count_nonzero(faces[1:] <= delta) <= 20
    assert cell_count(LEVELS["coarse"], ray_layout(fs, LEVELS["coarse"], Domain())) < 12_000


def test_levels_refine() -> None:
    fs = read_free_stream(PARAMS)
    counts = [cell_count(LEVELS[n], ray_layout(fs, LEVELS[n], Domain())) for n in ("coarse", "medium", "paper")]
    assert counts == sorted(counts)


def test_ratio_two_family() -> None:
    """xcoarse, coarse, medium, fine, xfine: every direction and the wall resolution refined by 2."""
    fs = read_free_stream(PARAMS)
    names = ("xcoarse", "coarse", "medium", "fine", "xfine")
    counts = [cell_count(LEVELS[n], ray_layout(fs, LEVELS[n], Domain())) for n in names]
    for a, b, ca, cb in zip(names, names[1:], counts, counts[1:]):
        la, lb = LEVELS[a], LEVELS[b]
        assert (lb.n_contour, lb.n_shock, lb.n_free) == (2 * la.n_contour, 2 * la.n_shock, 2 * la.n_free)
        assert lb.first_cell == pytest.approx(la.first_cell / 2)
        assert lb.growth == pytest.approx(la.growth**0.5)
        assert 3.9 <= cb / ca <= 4.0


def test_mesh_record(tmp_path: Path) -> None:
    (tmp_path / "constant").mkdir()
    shutil.copy(PARAMS, tmp_path / "constant")
    subprocess.run(["dustyfoam-mesh", "-case", str(tmp_path), "-level", "xcoarse"], check=True, capture_output=True)
    record = json.loads((tmp_path / "mesh.json").read_text())
    assert record["level"] == "xcoarse" and record["cells"] == 1920
    assert record["domain"]["upstream"] == Domain().upstream


@pytest.fixture(scope="module")
def coarse_mesh(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The coarse mesh converted to OpenFOAM, with checkMesh run (as Allrun.pre does)."""
    case = tmp_path_factory.mktemp("mesh") / "gas"
    src = PROJECT_DIR / "tutorials" / GAS
    for d in ("system", "constant"):
        shutil.copytree(src / d, case / d, ignore=shutil.ignore_patterns("polyMesh"))
    run(["dustyfoam-mesh", "-case", str(case)], cwd=case, log="dustyfoam-mesh")
    run(["gmshToFoam", "cylinder.msh"], cwd=case, log="gmshToFoam")
    for patch, kind in (("cylinder", "wall"), ("frontAndBack", "empty")):
        run(["foamDictionary", "constant/polyMesh/boundary", "-entry", f"entry0/{patch}/type", "-set", kind], cwd=case)
    run(["checkMesh", "-constant"], cwd=case, log="checkMesh", check=False)
    return case


def test_checkmesh_quality(coarse_mesh: Path) -> None:
    log = (coarse_mesh / "log.checkMesh").read_text()
    assert "Mesh OK." in log, log[-2000:]
    assert "***" not in log
    non_ortho = float(re.search(r"non-orthogonality Max: (\S+)", log).group(1))
    skew = float(re.search(r"Max skewness = (\S+)", log).group(1))
    assert non_ortho < 55
    assert skew < 4
    cells = int(re.search(r"^\s+cells:\s+(\d+)", log, flags=re.M).group(1))
    hexes = int(re.search(r"hexahedra:\s+(\d+)", log).group(1))
    assert hexes == cells  # all hexahedra: structured quads extruded


def test_patches_named_and_typed(coarse_mesh: Path) -> None:
    patches = read_boundary(coarse_mesh / "constant" / "polyMesh" / "boundary")
    assert {n: p["type"] for n, p in patches.items()} == {
        "inlet": "patch",
        "outlet": "patch",
        "cylinder": "wall",
        "frontAndBack": "empty",
    }
    assert patches["cylinder"]["nFaces"] == 2 * LEVELS["coarse"].n_contour


def test_mesh_is_mirror_symmetric(coarse_mesh: Path) -> None:
    points = np.asarray(FoamFile(coarse_mesh / "constant" / "polyMesh" / "points")[None], dtype=float)
    mirrored = points * np.array([1.0, -1.0, 1.0])
    key = lambda a: np.lexsort(np.round(a / 1e-9).T)  # noqa: E731
    assert np.allclose(points[key(points)], mirrored[key(mirrored)], atol=1e-10)


def test_missing_patch_is_named(coarse_mesh: Path, tmp_path: Path) -> None:
    case = tmp_path / "gas"
    shutil.copytree(coarse_mesh, case)
    boundary = case / "constant" / "polyMesh" / "boundary"
    boundary.write_text(boundary.read_text().replace("cylinder", "body"))
    proc = subprocess.run(["python", "-m", "dustyfoam.gas", "check", "-case", str(case)], capture_output=True, text=True)
    assert proc.returncode != 0
    assert "patch 'cylinder' is missing" in proc.stderr
