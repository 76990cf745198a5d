"""The cloud functions: selectable, none mandatory, and consistent with each other.

On the cylinder (coarse gas, 400 parcels of spheres and prisms, 2e-4 s):

- the wall-face fields (wallFaceStatistics), read with pyvista's OpenFOAM
  reader at its default settings as a user would, integrated over the faces
  of each theta bin, reproduce the theta-bin statistics of wallStatistics
  (particles, energy lost, mean impact angle), and the erosion's face sums
  its bins;
- the erosion follows the impacts when the wall model changes: per bin it
  counts exactly the particles wallStatistics counts, and the first impacts
  (the same incoming cloud) erode the same with ``stick`` as with ``specular``;
- a restart continues the erosion and face sums exactly;
- a case with no cloud functions runs; an entry of the old layout, an
  unknown function type and a function without ``type`` are refused by name.
"""

from __future__ import annotations

import os
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import particles as P
from dustyfoam.foamrun import run
from dustyfoam.dictedit import set_values

CASE = "cylinderM3/particles"
END = "0.0002"
RTOL = 2e-6


def set_entries(case: Path, file: str, **entries: str) -> None:
    set_values(case, file, **entries)


def solver(case: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PWD=str(case))
    return subprocess.run(["dustyParcelFoam", *args], cwd=case, env=env, capture_output=True,
                          text=True, timeout=600)


def prepare(case: Path, gas: Path, **scenario: str) -> Path:
    set_entries(case, "constant/cloudParameters", gasCase=f'"{gas}"', nParcels="400",
                shapeFractions="{ sphere 0.5; prism 0.5; }", **scenario)
    set_entries(case, "system/controlDict", endTime=END, writeInterval="1e-4")
    run(["python", "-m", "dustyfoam.particles", "import-gas", str(gas), "."], cwd=case)
    return case


@pytest.fixture
def case(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> Path:
    return prepare(case_copy(CASE), coarse_gas_case)


@pytest.fixture
def finished(case: Path) -> Path:
    proc = solver(case)
    assert proc.returncode == 0, proc.stdout[-3000:]
    return case


def _patch(case: Path, time: float):  # type: ignore[no-untyped-def]
    """The cylinder patch at a time, read with pyvista's OpenFOAM reader at its defaults
    (32-bit values: the sums below agree to 2e-6, the reader's round-off)."""
    import pyvista as pv

    (case / "case.foam").touch()
    reader = pv.OpenFOAMReader(str(case / "case.foam"))
    reader.set_active_time_value(time)
    return reader.read()["boundary"]["cylinder"]


def face_data(case: Path, time: float) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The theta extent [deg] of every face of the cylinder patch and its cell data."""
    patch = _patch(case, time)
    pts = np.asarray(patch.points)
    extents = []
    for i in range(patch.n_cells):
        p = pts[patch.get_cell(i).point_ids]
        t = _theta(p)
        extents.append((t.min(), t.max()))
    return np.array(extents), {k: np.asarray(patch.cell_data[k], dtype=float) for k in patch.cell_data.keys()}


def _theta(x: np.ndarray) -> np.ndarray:
    return np.degrees(np.arccos(np.clip(-x[:, 0] / np.hypot(x[:, 0], x[:, 1]), -1, 1)))


def test_face_fields_reproduce_the_theta_bins(finished: Path) -> None:
    bins = P.read_wall_statistics(finished, time=END)
    extent, f = face_data(finished, float(END))
    assert bins.parcels.sum() > 100, "too few impacts for the test"
    w = f["wallFaces_sumW"]
    # Totals over the wall: exact
    assert w.sum() == pytest.approx(bins.particles.sum(), rel=RTOL)
    assert f["wallFaces_sumWAlpha"].sum() == pytest.approx(
        (bins.particles * bins.mean_impact_angle_deg).sum(), rel=RTOL)
    # Per bin: the faces inside it hold at most its impacts, the faces that
    # touch it at least (an impact is binned by its point, a face spans bins)
    lo, hi = bins.theta_deg - 2.5, bins.theta_deg + 2.5
    for k in range(bins.theta_deg.size):
        inside = (extent[:, 0] >= lo[k] - 1e-9) & (extent[:, 1] <= hi[k] + 1e-9)
        touch = (extent[:, 1] > lo[k]) & (extent[:, 0] < hi[k])
        assert w[inside].sum() <= bins.particles[k] * (1 + RTOL) + 1e-6
        assert w[touch].sum() >= bins.particles[k] * (1 - RTOL) - 1e-6
    lost = np.loadtxt(finished / "postProcessing" / "wallStatistics" / END / "cylinder.csv",
                      delimiter=",", skiprows=1, usecols=11)
    assert f["wallFaces_sumWdE"].sum() == pytest.approx(lost.sum(), rel=RTOL)
    # The rates: sum over faces of rate * area * T gives the sums back
    area = np.asarray(_patch(finished, float(END)).compute_cell_sizes(length=False, volume=False)["Area"])
    t = float(END)
    assert (f["wallFaces_impactRate"] * area * t).sum() == pytest.approx(w.sum(), rel=RTOL)
    assert (f["wallFaces_lostEnergyFlux"] * area * t).sum() == pytest.approx(lost.sum(), rel=RTOL)
    ok = w > 0
    assert np.all(f["wallFaces_meanImpactAngle"][ok] > 0) and np.all(f["wallFaces_meanImpactAngle"][ok] <= 90)
    assert np.all(f["wallFaces_meanImpactAngleStdErr"] >= 0)
    # Erosion: face sums against its bins, its bins against wallStatistics
    ero = P.read_erosion(finished, time=END)
    assert f["erosion_mass"].sum() == pytest.approx(ero["eroded_mass_kg"].sum(), rel=RTOL)
    assert ero["wall_area_m2"].sum() == pytest.approx(area.sum(), rel=RTOL)
    assert np.allclose(ero["particles"], bins.particles, rtol=1e-9, atol=1e-6)


def test_erosion_follows_the_impacts(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> None:
    result = {}
    for wall in ("stick", "specular"):
        c = prepare(case_copy(CASE), coarse_gas_case, wallInteraction=wall)
        c = c.rename(c.parent / wall)
        proc = solver(c)
        assert proc.returncode == 0, proc.stdout[-3000:]
        ero = P.read_erosion(c, time=END)
        bins = P.read_wall_statistics(c, time=END)
        assert np.allclose(ero["particles"], bins.particles, rtol=1e-9, atol=1e-6), wall
        result[wall] = (ero, bins)
    (e_stick, b_stick), (e_spec, b_spec) = result["stick"], result["specular"]
    assert b_spec.parcels.sum() >= b_stick.parcels.sum() > 100
    # Where specular has no more impacts than stick, they are the same first impacts
    same = b_spec.parcels == b_stick.parcels
    assert same.sum() >= 5
    assert np.allclose(e_spec["eroded_mass_kg"][same], e_stick["eroded_mass_kg"][same], rtol=1e-9)
    assert e_spec["eroded_mass_kg"].sum() >= e_stick["eroded_mass_kg"].sum() > 0


def test_restart_continues_the_sums(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> None:
    full = prepare(case_copy(CASE), coarse_gas_case)
    assert solver(full).returncode == 0
    finished = full.rename(full.parent / "full")
    cut = prepare(case_copy(CASE), coarse_gas_case)
    set_entries(cut, "system/controlDict", endTime="0.0001")
    assert solver(cut).returncode == 0
    set_entries(cut, "system/controlDict", endTime=END)
    proc = solver(cut)
    assert proc.returncode == 0, proc.stdout[-3000:]
    a = P.read_erosion(finished, time=END)
    b = P.read_erosion(cut, time=END)
    for k in ("particles", "eroded_mass_kg", "rate_kg_m2_s"):
        assert np.allclose(a[k], b[k], rtol=1e-12, atol=0), k
    _, fa = face_data(finished, float(END))
    _, fb = face_data(cut, float(END))
    for k in ("wallFaces_sumW", "wallFaces_sumWdE", "wallFaces_impactRate", "erosion_mass"):
        assert np.array_equal(fa[k], fb[k]), k


def _replace_functions(case: Path, text: str) -> None:
    props = case / "constant" / "cloudProperties"
    s = props.read_text()
    start = s.index("cloudFunctions")
    depth, i = 0, s.index("{", start)
    for i in range(s.index("{", start), len(s)):
        depth += {"{": 1, "}": -1}.get(s[i], 0)
        if depth == 0:
            break
    props.write_text(s[:start] + text + s[i + 1:])


def test_no_cloud_functions(case: Path) -> None:
    _replace_functions(case, "cloudFunctions {}")
    proc = solver(case)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert not (case / "postProcessing").exists()
    assert (case / END / "lagrangian" / "cloud" / "U").is_file()
    set_entries(case, "system/controlDict", endTime="0.0003")
    assert solver(case).returncode == 0


@pytest.mark.parametrize("text, named", [
    ("cloudFunctions {} wallStatistics { centre (0 0 0); stagnationDirection (-1 0 0); "
     "referenceSpeed 600; }", "cloudFunctions { wallStatistics { type wallStatistics"),
    ("cloudFunctions { stats { type histogram; } }", "histogram"),
    ("cloudFunctions { stats { patches (cylinder); } }", "type"),
    ("cloudFunctions { ero { type erosion; model finnie; wallMaterial steel; centre (0 0 0); "
     "stagnationDirection (-1 0 0); patches (nowhere); } }", "nowhere"),
])
def test_bad_functions_are_refused(case: Path, text: str, named: str) -> None:
    _replace_functions(case, text)
    proc = solver(case, "-checkInputs")
    assert proc.returncode != 0
    assert named in proc.stdout + proc.stderr, (proc.stdout + proc.stderr)[-3000:]


# --- the particle phase's fields (particlePhaseFields, after eq. 12)


def _ascii_list(path: Path) -> list[str]:
    """The entries of an ascii lagrangian field file, one string each (``N{v}``: N times v)."""
    import re

    text = path.read_text()
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    uniform = re.search(r"^\s*(\d+)\s*\{(.*)\}\s*$", text, flags=re.M)
    if uniform:
        return [uniform.group(2).strip()] * int(uniform.group(1))
    body = text[text.index("(") + 1: text.rindex(")")]
    return [line.strip() for line in body.strip().splitlines() if line.strip()]


def _vectors(path: Path) -> np.ndarray:
    return np.array([[float(v) for v in e.strip("()").split()] for e in _ascii_list(path)])


def _cells(path: Path) -> np.ndarray:
    """The cell of every parcel: ``(x y z) celli`` in ``positions`` (ascii)."""
    return np.array([int(e.split(")")[1].split()[0]) for e in _ascii_list(path)])


def test_phase_fields_are_the_sums_of_the_parcels(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> None:
    """n_p, alpha_p, w_p (mass-weighted), w_pNumber (eq. 12's number-weighted
    <v_p>/n_p) and e_p of a polydisperse cloud in flight, recomputed per cell
    from the written parcels; and the two velocities differ there."""
    case = prepare(case_copy(CASE), coarse_gas_case,
                   sizeDistribution="{ type lognormal; mostProbable 10e-6; sigma 1.728; minD 1e-7; maxD 1e-4; }")
    set_entries(case, "system/controlDict", endTime="1e-4", writeInterval="1e-4", writeFormat="ascii",
                writePrecision="15")
    proc = solver(case)
    assert proc.returncode == 0, proc.stdout[-3000:]
    t = case / "0.0001"
    lag = t / "lagrangian" / "cloud"
    cells = _cells(lag / "positions")
    U = _vectors(lag / "U")
    n = np.array([float(v) for v in _ascii_list(lag / "nParticle")])
    r = np.array([float(v) for v in _ascii_list(lag / "rEq")])
    rho = np.array([float(v) for v in _ascii_list(lag / "rho")])
    assert len(cells) > 100 and np.ptp(r) > 1e-6  # a polydisperse cloud in flight

    vp = 4 / 3 * np.pi * r**3
    m = rho * vp
    run(["postProcess", "-func", "writeCellVolumes", "-time", "0.0001"], cwd=case)
    V = P.read_internal_field(t / "V")
    assert V is not None
    occupied = np.unique(cells)
    sums = {c: np.nonzero(cells == c)[0] for c in occupied}

    def field(name: str) -> np.ndarray:
        f = P.read_internal_field(t / name)
        assert f is not None, name
        return f

    n_p, alpha_p, e_p = field("n_p"), field("alpha_p"), field("e_p")
    w_p, w_pn = field("w_p"), field("w_pNumber")
    differ = 0
    for c, k in sums.items():
        assert n_p[c] == pytest.approx(n[k].sum() / V[c], rel=1e-12)
        assert alpha_p[c] == pytest.approx((n[k] * vp[k]).sum() / V[c], rel=1e-12)
        wm = (n[k] * m[k]).sum()
        mass_mean = (n[k, None] * m[k, None] * U[k]).sum(axis=0) / wm
        number_mean = (n[k, None] * U[k]).sum(axis=0) / n[k].sum()
        assert w_p[c] == pytest.approx(mass_mean, rel=1e-10, abs=1e-9)
        assert w_pn[c] == pytest.approx(number_mean, rel=1e-10, abs=1e-9)
        e = 0.5 * ((n[k] * m[k] * (U[k] ** 2).sum(axis=1)).sum() / wm - (mass_mean**2).sum())
        assert e_p[c] == pytest.approx(max(e, 0.0), rel=1e-6, abs=1e-6 * (mass_mean**2).sum())
        differ += int(np.abs(mass_mean - number_mean).max() > 1e-6 * np.abs(mass_mean).max())
    assert differ > 0  # some cell holds particles of several sizes and speeds
    empty = np.setdiff1d(np.arange(len(n_p)), occupied)
    assert np.all(n_p[empty] == 0) and np.all(w_pn[empty] == 0)


def test_restart_without_a_running_sum_is_refused(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> None:
    """A restart time holding averaged samples but not every phaseSums* field
    (e.g. from an earlier version) stops, naming the missing sum."""
    case = prepare(case_copy(CASE), coarse_gas_case)
    set_entries(case, "system/controlDict", endTime="0.0001")
    assert solver(case).returncode == 0
    (case / "0.0001" / "phaseSumsWU").unlink()
    set_entries(case, "system/controlDict", endTime=END)
    proc = solver(case)
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    assert "phaseSumsWU" in out and "PhaseSamples" in out
