"""Stratified start positions (``positionSampling stratified``: a Latin hypercube).

The cylinder's particle case (coarse gas, patchInflow: the cloud block moving
with the free stream) with 10 um spheres. Checked against independent
references:

- the definition: with N parcels, each of the N equal slices of the block
  along y holds exactly one parcel, and so does each slice along x (the
  parcels' start x recovered from where they are, in the uniform stream,
  at a time when all have entered and none has reached the bow shock); the
  same check fails for the random positions, which keep every other parcel
  property (size, shape, orientation: the parcels by id);
- unbiased, with less scatter: the fraction of the parcels that hit the
  cylinder over four seeds of 400 stratified parcels agrees with that of
  one run of 6 400 random parcels within four of its binomial standard
  errors, while the stratified counts scatter over the seeds by at most
  two parcels, where independent positions scatter by the binomial
  sqrt(N f (1 - f)) (about 10 here); the per-bin mean Delta E/E agrees with
  the random run's within four combined standard errors.
"""

from __future__ import annotations

import os
import re
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import particles as P
from dustyfoam.dictedit import set_values
from dustyfoam.foamrun import run

CASE = "cylinderM3/particles"
D = 0.02  # the cylinder's diameter [m] (the cloud starts 2.5 D upstream)


def prepare(case: Path, gas: Path, n: int, sampling: str, seed: int, length: float, width: float,
            end: str, write: str) -> Path:
    set_values(case, "constant/cloudParameters", gasCase=f'"{gas}"', nParcels=str(n),
               positionSampling=sampling, cloudLength=f"{length:g}", cloudWidth=f"{width:g}")
    set_values(case, "system/controlDict", endTime=end, writeInterval=write, writeFormat="ascii")
    props = case / "constant" / "cloudProperties"
    text = props.read_text()
    text, k = re.subn(r"(patchInflowCoeffs\s*\{[^}]*?\n\s*seed\s+)1;", rf"\g<1>{seed};", text, count=1)
    assert k == 1
    props.write_text(text)
    run(["python", "-m", "dustyfoam.particles", "import-gas", str(gas), "."], cwd=case)
    return case


def solve(case: Path) -> str:
    r = subprocess.run(["dustyParcelFoam"], cwd=case, env=dict(os.environ, PWD=str(case)),
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    (case / "log.dustyParcelFoam").write_text(r.stdout)
    return r.stdout


_ROW = re.compile(r"\(([^()]+)\)")


def lagrangian(case: Path, time: str, name: str) -> np.ndarray:
    """An ASCII lagrangian field of the cloud (vectors: rows of 3; labels and
    scalars: one column)."""
    text = (case / time / "lagrangian" / "cloud" / name).read_text()
    body = text[text.index("//", text.index("FoamFile")):]
    uniform = re.search(r"\n(\d+)\{([^}]*)\}", body)
    if uniform:  # n{value}: the same for every parcel
        n, value = int(uniform.group(1)), uniform.group(2).strip("() ").split()
        return np.tile(np.array(value, dtype=float), (n, 1)).squeeze()
    m = re.search(r"\n(\d+)\s*\n\(\s*\n(.*)\n\)", body, re.S)
    assert m, name
    inner = m.group(2)
    rows = [list(map(float, r.split())) for r in _ROW.findall(inner)]
    if rows and len(rows[0]) >= 3 and name != "positions":
        return np.array(rows, dtype=float)
    if name == "positions":
        return np.array([r[:3] for r in rows], dtype=float)
    return np.array(inner.split(), dtype=float)


def slice_filling(u: np.ndarray, tol: float = 0.0) -> float:
    """Largest distance of the sorted u (in slice units) from k + 1/2, minus 1/2:
    <= tol when the k-th smallest lies in slice k (one per slice)."""
    s = np.sort(u)
    return float(np.max(np.abs(s - (np.arange(len(s)) + 0.5))) - 0.5)


N_SLICES = 200
LENGTH, WIDTH = 0.002, 0.02
WRITE = "4e-05"  # all in (the inlet is ~12 mm downstream of the block), none at the shock yet


@pytest.fixture(scope="module")
def block_runs(tmp_path_factory: pytest.TempPathFactory, coarse_gas_case: Path) -> dict[str, Path]:
    from dustyfoam.foamrun import PROJECT_DIR, copy_case

    out = {}
    for sampling in ("stratified", "random"):
        case = copy_case(PROJECT_DIR / "tutorials" / CASE, tmp_path_factory.mktemp(sampling) / "particles")
        prepare(case, coarse_gas_case, N_SLICES, sampling, 1, LENGTH, WIDTH, WRITE, WRITE)
        # a polydisperse mixture: every drawn property varies from parcel to parcel
        set_values(case, "constant/cloudParameters", **{
            "sizeDistribution/type": "lognormal", "sizeDistribution/sigma": "1.728",
            "shapeFractions": "{ sphere 0.25; ellipsoid 0.25; prism 0.25; cutPrism 0.25; }",
            "ratioDistribution": "truncatedNormal"})
        solve(case)
        out[sampling] = case
    return out


def start_slices(case: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each parcel's start place in slice units of x and y, by origId."""
    t = float(WRITE)
    x = lagrangian(case, WRITE, "positions")
    ids = lagrangian(case, WRITE, "origId").astype(int)
    assert len(x) == len(ids) == N_SLICES, "every parcel in, none out"
    U_stream = 600.0  # the free stream of caseParameters (Uinf)
    x0 = -2.5 * D - LENGTH
    y0 = -0.5 * WIDTH
    ux = (x[:, 0] - U_stream * t - x0) / LENGTH * N_SLICES
    uy = (x[:, 1] - y0) / WIDTH * N_SLICES
    return ids, ux, uy


def test_stratified_positions_fill_every_slice_once(block_runs: dict[str, Path]) -> None:
    ids, ux, uy = start_slices(block_runs["stratified"])
    assert slice_filling(uy) <= 1e-6
    assert slice_filling(ux) <= 0.02  # the gas's own 600 m/s to ~1e-5
    # independent positions do not (N!/N^N of a chance)
    _, rx, ry = start_slices(block_runs["random"])
    assert slice_filling(ry) > 0.5 and slice_filling(rx) > 0.5
    # still inside the block
    assert uy.min() >= 0 and uy.max() <= N_SLICES


def test_stratified_positions_keep_the_other_properties(block_runs: dict[str, Path]) -> None:
    s, r = block_runs["stratified"], block_runs["random"]
    for name in ("d", "halfAxes", "shape", "orientationV", "orientationW"):
        a = lagrangian(s, WRITE, name)[np.argsort(lagrangian(s, WRITE, "origId"))]
        b = lagrangian(r, WRITE, name)[np.argsort(lagrangian(r, WRITE, "origId"))]
        np.testing.assert_array_equal(a, b, err_msg=name)
        assert len(np.unique(a, axis=0)) > (3 if name == "shape" else N_SLICES // 2), name


def test_stratified_positions_on_three_ranks(block_runs: dict[str, Path], tmp_path: Path) -> None:
    """The slices' permutations are drawn alike on every rank: the stratified block
    decomposed across y (3 ranks) starts every parcel where the serial run does (by
    origId: the drawn properties to the bit, the positions and velocities after the
    flight to the round-off of the re-location at processor faces)."""
    import shutil

    ref = block_runs["stratified"]
    case = tmp_path / "ranks3"
    shutil.copytree(ref, case, ignore=lambda d, names: [n for n in names if n.startswith(("processor", "log."))
                                                          or (n != "0" and n[0].isdigit())])
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        "numberOfSubdomains 3;\nmethod hierarchical;\ncoeffs { n (1 3 1); order xyz; }\n")
    env = dict(os.environ, PWD=str(case), FOAM_MPIRUN_FLAGS="--oversubscribe")
    run(["decomposePar", "-force"], cwd=case, log="decomposePar")
    r = subprocess.run(["mpirun", "--oversubscribe", "-np", "3", "dustyParcelFoam", "-parallel"], cwd=case,
                       env=env, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    run(["reconstructPar", "-newTimes"], cwd=case, log="reconstructPar")

    def by_id(c: Path, name: str) -> np.ndarray:
        return lagrangian(c, WRITE, name)[np.argsort(lagrangian(c, WRITE, "origId"))]

    assert len(by_id(case, "origId")) == N_SLICES
    for name in ("d", "halfAxes", "shape", "orientationV", "orientationW"):
        np.testing.assert_array_equal(by_id(ref, name), by_id(case, name), err_msg=name)
    np.testing.assert_allclose(by_id(ref, "positions"), by_id(case, "positions"), rtol=0, atol=1e-9)
    np.testing.assert_allclose(by_id(ref, "U"), by_id(case, "U"), rtol=1e-9, atol=1e-9)


def test_bad_position_sampling_is_refused(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> None:
    case = prepare(case_copy(CASE), coarse_gas_case, 10, "sobol", 1, LENGTH, WIDTH, WRITE, WRITE)
    r = subprocess.run(["dustyParcelFoam"], cwd=case, env=dict(os.environ, PWD=str(case)),
                       capture_output=True, text=True, timeout=900)
    assert r.returncode != 0
    err = r.stdout + r.stderr
    assert "positionSampling" in err and "sobol" in err and "stratified" in err


def test_stratified_hits_are_unbiased_with_less_scatter(
    tmp_path_factory: pytest.TempPathFactory, coarse_gas_case: Path
) -> None:
    from dustyfoam.foamrun import PROJECT_DIR, copy_case

    length, width, n = 0.01, 0.03, 400  # wider than the cylinder: a fraction f of the parcels hits
    end = "1.6e-4"

    def one(sampling: str, parcels: int, seed: int) -> tuple[int, P.WallBins]:
        case = copy_case(PROJECT_DIR / "tutorials" / CASE,
                         tmp_path_factory.mktemp(f"{sampling}{seed}") / "particles")
        prepare(case, coarse_gas_case, parcels, sampling, seed, length, width, end, end)
        solve(case)
        c = P.read_counters(case / "log.dustyParcelFoam")
        assert c["lost"] == 0 and c["injected"] == parcels
        bins = P.read_wall_statistics(case)
        return int(bins.parcels.sum()), bins

    n_ref = 16 * n
    hits_ref, ref = one("random", n_ref, 1000)
    f = hits_ref / n_ref
    assert 0.3 < f < 0.9, f  # the case really samples an edge
    se_f = np.sqrt(f * (1 - f) / n_ref)

    hits, runs = zip(*(one("stratified", n, seed) for seed in (1, 2, 3, 4)))
    hits_a = np.array(hits, dtype=float)
    binomial_sd = np.sqrt(n * f * (1 - f))
    assert binomial_sd > 5
    assert hits_a.max() - hits_a.min() <= 2, hits
    assert abs(hits_a.mean() / n - f) < 4 * np.hypot(se_f, 1.0 / n), (hits, f)

    # per-bin mean Delta E/E over the four stratified seeds against the random run
    for k in range(len(ref.theta_deg)):
        if ref.parcels[k] < 50 or ref.theta_deg[k] > 90:
            continue
        m = np.array([b.mean_dE_over_E[k] for b in runs])
        se_m = m.std(ddof=1) / 2
        assert abs(m.mean() - ref.mean_dE_over_E[k]) < 4 * np.hypot(se_m, ref.stderr_dE_over_E[k]), (
            ref.theta_deg[k], m, ref.mean_dE_over_E[k])
