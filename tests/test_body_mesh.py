"""The body mesh: a circle reproduces the cylinder mesh, bad geometry is refused by name, checkMesh passes."""

from __future__ import annotations

import json
import math
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam.bodymesh import (
    BodyError,
    BodyOptions,
    body_layout,
    build,
    check_contour,
    check_size,
    place_body,
    predicted_shock,
    read_contour,
)
from dustyfoam.foamrun import PROJECT_DIR, run
from dustyfoam.freestream import read_free_stream
from dustyfoam.gas import read_boundary
from dustyfoam.mesh import LEVELS, Domain, cell_count, ray_layout

PARAMS = PROJECT_DIR / "tutorials" / "cylinderM3" / "gas" / "constant" / "caseParameters"
WEDGE = PROJECT_DIR / "tutorials" / "bluntedWedge" / "gas" / "bluntedWedge.geo"
R = 0.01


def circle(n: int = 240, radius: float = R, centre: tuple[float, float] = (0.3, -0.1)) -> np.ndarray:
    a = np.linspace(0.0, 2.0 * math.pi, n + 1)
    return np.column_stack([centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a)])


def write_points(path: Path, points: np.ndarray, header: str = "x,y") -> Path:
    path.write_text(header + "\n" + "\n".join(f"{x:.12g},{y:.12g}" for x, y in points) + "\n")
    return path


def refused(points: np.ndarray) -> str:
    fs = read_free_stream(PARAMS)
    with pytest.raises(BodyError) as err:
        body = place_body(check_contour(points))
        check_size(fs, body, BodyOptions())
        body_layout(fs, LEVELS["coarse"], Domain(), body, BodyOptions())
    return str(err.value)


# --------------------------------------------------------------------------- #
# A circle given as points is the cylinder
# --------------------------------------------------------------------------- #


def test_circle_is_placed_like_the_cylinder(tmp_path: Path) -> None:
    body = place_body(check_contour(read_contour(write_points(tmp_path / "c.csv", circle()))))
    assert body.nose_radius == pytest.approx(R, rel=1e-6)
    assert not body.half
    np.testing.assert_allclose(body.upper[0], [-R, 0.0], atol=1e-12)
    np.testing.assert_allclose(body.widest, [0.0, R], atol=1e-9)
    assert body.shift == pytest.approx((-0.3, 0.1))


def test_circle_gets_billigs_cylinder_shock(tmp_path: Path) -> None:
    fs = read_free_stream(PARAMS)
    body = place_body(check_contour(circle()))
    shock = predicted_shock(fs, body)
    for y in (0.0, 0.01, 0.03, 0.06):
        assert shock.x(y) == pytest.approx(fs.billig_shock_x(y), rel=1e-6, abs=1e-9)


def test_circle_cells_as_the_cylinder_level() -> None:
    fs = read_free_stream(PARAMS)
    body = place_body(check_contour(circle()))
    for name in ("xcoarse", "coarse", "medium"):
        lev = LEVELS[name]
        layout = body_layout(fs, lev, Domain(), body, BodyOptions())
        cylinder = cell_count(lev, ray_layout(fs, lev, Domain()))
        assert len(layout.wall) - 1 == lev.n_contour
        assert 2 * (len(layout.wall) - 1) * (layout.n_bl + lev.n_shock + lev.n_free) == cylinder


def test_circle_gets_the_cylinders_wall_block() -> None:
    """No ray beyond the first quarter of the nose: every ray has the cylinder's block (thickness, growth)."""
    fs = read_free_stream(PARAMS)
    body = place_body(check_contour(circle()))
    for name in ("xcoarse", "coarse"):
        lev = LEVELS[name]
        layout = body_layout(fs, lev, Domain(), body, BodyOptions())
        cylinder = ray_layout(fs, lev, Domain())
        length = np.hypot(*(layout.outer - layout.wall).T)
        block = cylinder.t_bl[0] * float(np.hypot(*(cylinder.outer[0] - cylinder.wall[0])))
        np.testing.assert_allclose(layout.t_bl * length, block, rtol=1e-12)
        np.testing.assert_array_equal(layout.growth_bl, lev.growth)
        assert layout.n_bl == cylinder.n_bl


def test_wedge_wall_block_follows_the_flank() -> None:
    """On the 15 deg wedge the wall block is the nose's (the cylinder's) on the nose and thickens with the shock
    layer beyond, its 11 cells scaled with it (growth 1.25); at the end of the 30 R_n flank it is 5.5 mm thick,
    first cell 0.13 mm (the laminar boundary layer there is about 3 mm: 5 s/sqrt(Re_s) = 2.4 mm at the near-wall
    entropy-layer state, 215 K and 345 m/s, more with the 300 K wall)."""
    fs = read_free_stream(PARAMS)
    body = place_body(check_contour(read_contour(WEDGE)), half=True)
    lev = LEVELS["coarse"]
    layout = body_layout(fs, lev, Domain(), body, BodyOptions(max_spacing=16))
    cylinder = ray_layout(fs, lev, Domain())
    length = np.hypot(*(layout.outer - layout.wall).T)
    thickness = layout.t_bl * length
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(layout.wall, axis=0).T))])
    nose = arc <= 0.5 * math.pi * R * (1 + 1e-9)
    block = cylinder.t_bl[0] * float(np.hypot(*(cylinder.outer[0] - cylinder.wall[0])))
    np.testing.assert_allclose(thickness[nose], block, rtol=1e-12)
    assert np.all(np.diff(thickness[~nose]) >= -1e-12)
    assert thickness[-1] == pytest.approx(5.47e-3, rel=0.02)
    assert layout.n_bl == cylinder.n_bl == 11
    np.testing.assert_array_equal(layout.growth_bl, lev.growth)
    g = lev.growth
    first = thickness * (g - 1) / (g**layout.n_bl - 1)
    assert first[0] == pytest.approx(lev.first_cell * fs.D / math.sqrt(fs.reynolds), rel=1e-9)
    assert first[-1] == pytest.approx(1.29e-4, rel=0.03)


def _mesh_case(case: Path, body: Path, *options: str) -> dict:
    """body-mesh, gmshToFoam, the patch types, checkMesh: the boundary's patches."""
    proc = subprocess.run(["python", "-m", "dustyfoam", "body-mesh", str(body), "--case", str(case), *options],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    run(["gmshToFoam", "body.msh"], cwd=case, log="gmshToFoam")
    boundary = case / "constant" / "polyMesh" / "boundary"
    for patch, kind in (("cylinder", "wall"), ("frontAndBack", "empty"), ("symmetry", "symmetry")):
        if patch in read_boundary(boundary):
            run(["foamDictionary", str(boundary), "-entry", f"entry0/{patch}/type", "-set", kind], cwd=case)
    check = run(["checkMesh", "-constant"], cwd=case, log="checkMesh")
    assert "Mesh OK." in check.stdout, check.stdout[-3000:]
    run(["python", "-m", "dustyfoam.gas", "check"], cwd=case)  # the gas case's patches and types
    return read_boundary(boundary)


def test_circle_mesh_has_the_cylinder_patches_and_passes_checkmesh(
    tmp_path: Path, case_copy: Callable[[str], Path]
) -> None:
    case = case_copy("cylinderM3/gas")
    patches = _mesh_case(case, write_points(tmp_path / "circle.csv", circle()))
    assert set(patches) == {"inlet", "outlet", "cylinder", "frontAndBack"}
    record = json.loads((case / "mesh.json").read_text())
    assert record["cells"] == 7560 == cell_count(LEVELS["coarse"], ray_layout(read_free_stream(PARAMS),
                                                                             LEVELS["coarse"], Domain()))
    assert patches["cylinder"]["nFaces"] == 2 * LEVELS["coarse"].n_contour


def test_circle_as_geo(tmp_path: Path) -> None:
    geo = tmp_path / "circle.geo"
    geo.write_text(
        "Point(1) = {0.1, 0.2, 0};\nPoint(2) = {0.09, 0.2, 0};\nPoint(3) = {0.11, 0.2, 0};\n"
        "Circle(1) = {2, 1, 3};\nCircle(2) = {3, 1, 2};\nCurve Loop(1) = {1, 2};\n"
    )
    body = place_body(check_contour(read_contour(geo)))
    assert body.nose_radius == pytest.approx(R, rel=1e-4)
    fs = read_free_stream(PARAMS)
    layout = body_layout(fs, LEVELS["coarse"], Domain(), body, BodyOptions())
    assert len(layout.wall) - 1 == LEVELS["coarse"].n_contour


def test_blunted_wedge_half_mesh_passes_checkmesh(case_copy: Callable[[str], Path]) -> None:
    case = case_copy("bluntedWedge/gas")
    patches = _mesh_case(case, WEDGE, "--half", "--level", "xcoarse")
    assert set(patches) == {"inlet", "outlet", "cylinder", "frontAndBack", "symmetry"}
    assert patches["symmetry"]["type"] == "symmetry"
    record = json.loads((case / "mesh.json").read_text())
    assert record["body"]["half"] and record["body"]["end_inclination_deg"] == pytest.approx(15.0, abs=1e-6)
    assert record["domain"]["nose_radius"] == pytest.approx(R, rel=1e-4)


def test_half_body_contour_is_a_half_body(tmp_path: Path) -> None:
    """The upper half of a circle closed along its axis: the symmetry patch, half the cells."""
    a = np.linspace(0.0, math.pi, 121)
    upper = np.column_stack([R * np.cos(a), R * np.sin(a)])
    points = np.vstack([upper, upper[:1]])  # back along the axis to the first point
    body = place_body(check_contour(points))
    assert body.half
    fs = read_free_stream(PARAMS)
    msh = tmp_path / "half.msh"
    n = build(fs, LEVELS["xcoarse"], Domain(), body, BodyOptions(), msh)
    assert n == cell_count(LEVELS["xcoarse"], ray_layout(fs, LEVELS["xcoarse"], Domain())) // 2
    assert '"symmetry"' in msh.read_text()


# --------------------------------------------------------------------------- #
# Bad geometry, refused by name
# --------------------------------------------------------------------------- #


def test_open_contour() -> None:
    assert "open contour" in refused(circle()[:-10])


def test_self_intersection() -> None:
    bow_tie = np.array([[0, 0], [1, 1], [1, 0.5], [1, 0], [0, 1], [-0.2, 0.8], [-0.3, 0.5], [-0.2, 0.2], [0, 0]])
    assert "self-intersection" in refused(0.01 * bow_tie)


def test_too_few_points() -> None:
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]) * 0.01
    assert "too few points" in refused(square)


def test_body_larger_than_the_domain() -> None:
    """A 20 mm circle given in millimetres is a 20 m body."""
    assert "body larger than the domain" in refused(circle(radius=10.0, centre=(0.0, 0.0)))


def test_sharp_nose() -> None:
    diamond = np.array([[-1, 0], [0, 0.3], [1, 0], [0, -0.3], [-1, 0]], dtype=float)
    t = np.linspace(0, 1, 5)[:-1, None]
    dense = np.vstack([diamond[k] + t * (diamond[k + 1] - diamond[k]) for k in range(4)] + [diamond[:1]])
    assert "sharp nose" in refused(0.01 * dense)


def test_not_symmetric() -> None:
    c = circle()
    c[30:50, 1] += 0.002  # a bump on one side only
    assert "not symmetric" in refused(c)


def test_open_geo_loop(tmp_path: Path) -> None:
    geo = tmp_path / "open.geo"
    geo.write_text(
        "Point(1) = {0, 0, 0};\nPoint(2) = {-0.01, 0, 0};\nPoint(3) = {0, 0.01, 0};\nPoint(4) = {0, -0.01, 0};\n"
        "Circle(1) = {3, 1, 2};\nCircle(2) = {2, 1, 4};\nLine(3) = {4, 1};\n"
    )
    with pytest.raises(BodyError, match="open contour"):
        read_contour(geo)


def test_unreadable_geo(tmp_path: Path) -> None:
    geo = tmp_path / "bad.geo"
    geo.write_text("Point(1) = {0, 0;\n")
    with pytest.raises(BodyError, match="gmsh cannot read it"):
        read_contour(geo)


def test_cli_refuses_by_name(tmp_path: Path) -> None:
    (tmp_path / "constant").mkdir()
    (tmp_path / "constant" / "caseParameters").write_text(PARAMS.read_text())
    body = write_points(tmp_path / "open.csv", circle()[:-5])
    proc = subprocess.run(["python", "-m", "dustyfoam", "body-mesh", str(body), "--case", str(tmp_path)],
                          capture_output=True, text=True)
    assert proc.returncode == 1
    assert "open contour" in proc.stderr
    assert not (tmp_path / "body.msh").exists()


def test_cli_help() -> None:
    proc = subprocess.run(["python", "-m", "dustyfoam", "body-mesh", "--help"], capture_output=True, text=True)
    assert proc.returncode == 0
    for option in ("--level", "--first-cell", "--growth", "--half", "--wall", "--outer-factor"):
        assert option in proc.stdout
