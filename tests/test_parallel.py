"""The cloud on any number of ranks: 1, 2, 3, 4 and 6, several decompositions.

On 3 or more ranks a rank has a different number of processor patches than
another; every exchange of the cloud must still match (the escaped-parcel
counters were once sized by the local patch count and crashed every run on
3+ ranks). Runs are oversubscribed on the 2-core machine (``mpirun
--oversubscribe``).

What the design promises, and what is checked:

- Injection and collision-free motion do not depend on the decomposition:
  every candidate parcel draws from its own stream, and a parcel's track is
  the same whichever rank moves it, up to the round-off of OpenFOAM's
  re-location of a parcel crossing a processor patch (its barycentric
  coordinates are recomputed in the neighbour's tetrahedron). So the
  counters (injected, escaped, deposited, lost, impacts) and the impacts per
  theta bin equal the serial run's exactly, the wall sums to 1e-9, and the
  parcels' properties after reconstructPar: integers (shape, contacts,
  impacts) exactly, velocities, spins and orientations to 1e-6 of their
  largest value (measured: 1e-12 relative for U, 1e-9 for the orientation
  after 400 steps).
- With ``dsmc`` the partners are drawn per cell and step from streams of
  their own, keyed by the cell's index in the undecomposed mesh (the same
  stream as in the serial run; no two cells of the ranks alike), but the
  order of the parcels in a cell follows their arrival,
  which depends on the decomposition: results agree within the statistical
  error.
- A run written on N ranks, reconstructed, continues on M ranks (or
  serially) as the uninterrupted serial run: the cloud state holds the
  totals over the ranks beside each rank's share.
- A parallel run killed and continued on the same ranks restores every
  rank's own counters and wall sums (they were once all taken from
  processor0).
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import particles as P
from dustyfoam.foamrun import run
from dustyfoam.dictedit import set_values

CASE = "cylinderM3/particles"
END = "0.0004"
SUB_STEPS = "55"  # test_max_sub_steps_across_ranks: the serial run loses some parcels
PROPS = ("U", "omega", "orientationW", "orientationV", "halfAxes", "nParticle", "rEq",
         "shape", "nContacts", "nImpacts")


def set_entries(case: Path, file: str, **entries: str) -> None:
    set_values(case, file, **entries)


def decompose_dict(case: Path, n: int, method: str, split: tuple[int, int, int]) -> None:
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        f"numberOfSubdomains {n};\nmethod {method};\n"
        f"coeffs {{ n ({split[0]} {split[1]} {split[2]}); order xyz; }}\n"
    )


def manual_decomposition(case: Path, rank: np.ndarray, n: int) -> None:
    """A manual decomposition of the case: cell i on rank[i] (every one of the n ranks used)."""
    assert sorted(set(rank.tolist())) == list(range(n))
    (case / "constant" / "cellDecomposition").write_text(
        "FoamFile { version 2.0; format ascii; class labelList; object cellDecomposition; }\n"
        f"{len(rank)}\n(\n" + "\n".join(map(str, rank)) + "\n)\n"
    )
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        f'numberOfSubdomains {n};\nmethod manual;\ncoeffs {{ dataFile "cellDecomposition"; }}\n'
    )


def _no_results(folder: str, names: list[str]) -> list[str]:
    """copytree filter: no time directories, processors, logs or postProcessing."""
    def is_time(n: str) -> bool:
        try:
            float(n)
        except ValueError:
            return False
        return True

    return [n for n in names if is_time(n) or n.startswith(("processor", "log.")) or n == "postProcessing"]


def box_on_ranks(ref: Path, name: str, n: int, split: tuple[int, int, int], parameters: str) -> Path:
    """A copy of a validation box (its inputs only) prepared and decomposed on n ranks."""
    case = ref.parent / name
    shutil.copytree(ref, case, ignore=_no_results)
    decompose_dict(case, n, "simple", split)
    shutil.copytree(case / "0.orig", case / "0", dirs_exist_ok=True)
    run(["blockMesh"], cwd=case, log="blockMesh")
    run(["python", "-m", "dustyfoam", parameters, "parameters", "."], cwd=case, log="parameters")
    run(["decomposePar", "-force"], cwd=case, log="decomposePar")
    return case


def mpirun_env(case: Path) -> dict[str, str]:
    env = dict(os.environ, PWD=str(case))
    env["FOAM_MPIRUN_FLAGS"] = "--oversubscribe"
    return env


def run_parallel(case: Path, n: int, log: str, extra: tuple[str, ...] = ()) -> None:
    """dustyParcelFoam on n oversubscribed ranks (the case is decomposed)."""
    args = ["mpirun", "--oversubscribe", "-np", str(n), "dustyParcelFoam", "-parallel", *extra]
    with open(case / f"log.{log}", "w") as f:
        proc = subprocess.run(args, cwd=case, env=mpirun_env(case), stdout=f, stderr=subprocess.STDOUT,
                              timeout=900, check=False)
    text = (case / f"log.{log}").read_text()
    assert proc.returncode == 0 and "End" in text, text[-3000:]


def prepare(case: Path, gas: Path) -> Path:
    """The cylinder particle case with its gas imported: spheres and prisms, 1200 parcels."""
    set_entries(case, "constant/cloudParameters", gasCase=f'"{gas}"', nParcels="1200",
                shapeFractions="{ sphere 1; prism 1; }")
    set_entries(case, "system/controlDict", endTime=END, writeInterval="1e-4")
    run(["python", "-m", "dustyfoam.particles", "import-gas", str(gas), "."], cwd=case)
    return case


@pytest.fixture
def prepared(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> Path:
    return prepare(case_copy(CASE), coarse_gas_case)


def serial(case: Path) -> Path:
    run(["dustyParcelFoam"], cwd=case, log="dustyParcelFoam")
    return case


def parallel(case: Path, n: int, method: str, split: tuple[int, int, int]) -> Path:
    decompose_dict(case, n, method, split)
    run(["decomposePar", "-force"], cwd=case, log="decomposePar")
    run_parallel(case, n, "dustyParcelFoam")
    run(["reconstructPar", "-newTimes"], cwd=case, log="reconstructPar")
    return case


def parcel_table(case: Path, time_name: str = END) -> np.ndarray:
    """Every parcel's properties as rows, sorted (the parcel order depends on the ranks)."""
    cols = []
    d = case / time_name / "lagrangian" / "cloud"
    for name in PROPS:
        a = _read_lagrangian(d / name)
        cols.append(a.reshape(len(a), -1))
    table = np.hstack(cols)
    # sorted by the parcel's velocity: the parcel order depends on the ranks
    return table[np.argsort(table[:, 0], kind="stable")]


def _read_lagrangian(path: Path) -> np.ndarray:
    from foamlib import FoamFile

    data = FoamFile(path)[None]
    return np.asarray(data, dtype=float)


def assert_same_as_serial(a: Path, b: Path, exact_parcels: bool = True) -> None:
    ca, cb = P.read_counters(a, END), P.read_counters(b, END)
    assert ca == cb, (ca, cb)
    assert ca["lost"] == 0 and ca["impacts"] > 100
    sa = P.read_wall_statistics(a, time=END)
    sb = P.read_wall_statistics(b, time=END)
    np.testing.assert_array_equal(sa.parcels, sb.parcels)
    for field in ("particles", "mean_dE_over_E", "mean_contacts", "energy_lost_J", "mean_impact_speed_m_s"):
        np.testing.assert_allclose(getattr(sa, field), getattr(sb, field), rtol=1e-9, atol=0, err_msg=field)
    if exact_parcels:
        ta, tb = parcel_table(a), parcel_table(b)
        assert ta.shape == tb.shape and ta.shape[0] > 100
        scale = np.maximum(np.abs(ta).max(axis=0), 1e-300)
        assert np.all(np.abs(ta - tb) <= 1e-6 * scale), np.max(np.abs(ta - tb) / scale, axis=0)
        integers = ta.shape[1] - 3  # shape, nContacts, nImpacts: the last columns
        np.testing.assert_array_equal(ta[:, integers:], tb[:, integers:])


@pytest.fixture(scope="module")
def serial_reference(tmp_path_factory: pytest.TempPathFactory, coarse_gas_case: Path) -> Path:
    from dustyfoam.foamrun import PROJECT_DIR, copy_case

    case = copy_case(PROJECT_DIR / "tutorials" / CASE, tmp_path_factory.mktemp("serial") / "particles")
    return serial(prepare(case, coarse_gas_case))


DECOMPOSITIONS = [
    (2, "simple", (2, 1, 1)),
    (3, "hierarchical", (1, 3, 1)),
    (3, "hierarchical", (3, 1, 1)),
    (4, "hierarchical", (2, 2, 1)),  # cuts through the stagnation region and the rebounded layer
    (6, "simple", (3, 2, 1)),
]


@pytest.mark.slow
@pytest.mark.parametrize("n,method,split", DECOMPOSITIONS, ids=[f"{n}-{m}-{s[0]}{s[1]}{s[2]}" for n, m, s in DECOMPOSITIONS])
def test_ranks_equal_serial(prepared: Path, serial_reference: Path, n: int, method: str,
                            split: tuple[int, int, int]) -> None:
    """Spheres and prisms, patchInflow, no collisions: the serial result on any ranks."""
    parallel(prepared, n, method, split)
    assert_same_as_serial(serial_reference, prepared)


@pytest.mark.slow
@pytest.mark.parametrize("n", [3, 4])
def test_every_cell_on_a_random_rank(prepared: Path, serial_reference: Path, n: int) -> None:
    """A manual decomposition that puts each cell on a random rank: nearly every face is a
    processor face, so a parcel changes rank at almost every cell it enters (and the
    ranks' processor patches are many and unlike). Still the serial result."""
    from foamlib import FoamFile

    n_cells = int(np.max(np.asarray(FoamFile(prepared / "constant" / "polyMesh" / "owner")[None]))) + 1
    manual_decomposition(prepared, np.random.default_rng(7 + n).integers(0, n, n_cells), n)
    run(["decomposePar", "-force"], cwd=prepared, log="decomposePar")
    run_parallel(prepared, n, "dustyParcelFoam")
    run(["reconstructPar", "-newTimes"], cwd=prepared, log="reconstructPar")
    assert_same_as_serial(serial_reference, prepared)


@pytest.mark.slow
def test_cell_point_gas_on_three_ranks(coarse_gas_case: Path, tmp_path: Path) -> None:
    """The gas interpolated to the parcel (``interpolation cellPoint``: OpenFOAM's
    barycentric walk in every sub-step) gives the serial run's result on 3 ranks too."""
    from dustyfoam.foamrun import PROJECT_DIR, copy_case

    cases = []
    for name in ("serial", "ranks3"):
        case = copy_case(PROJECT_DIR / "tutorials" / CASE, tmp_path / name)
        set_entries(case, "constant/cloudParameters", interpolation="cellPoint")
        cases.append(prepare(case, coarse_gas_case))
    serial(cases[0])
    parallel(cases[1], 3, "hierarchical", (1, 3, 1))
    assert_same_as_serial(*cases)


@pytest.mark.slow
def test_restart_across_rank_counts(prepared: Path, serial_reference: Path, tmp_path: Path) -> None:
    """2 ranks to 2e-4, reconstructed, continued on 3 ranks; and 3 -> serial."""
    set_entries(prepared, "system/controlDict", endTime="0.0002")
    other = tmp_path / "other"
    shutil.copytree(prepared, other)

    parallel(prepared, 2, "simple", (2, 1, 1))
    for p in prepared.glob("processor*"):
        shutil.rmtree(p)
    set_entries(prepared, "system/controlDict", endTime=END)
    decompose_dict(prepared, 3, "hierarchical", (1, 3, 1))
    run(["decomposePar", "-force", "-time", "0,0.0002"], cwd=prepared, log="decomposePar.restart")
    run_parallel(prepared, 3, "dustyParcelFoam.restart")
    run(["reconstructPar", "-newTimes"], cwd=prepared, log="reconstructPar.restart")
    assert_same_as_serial(serial_reference, prepared)

    parallel(other, 3, "hierarchical", (3, 1, 1))
    set_entries(other, "system/controlDict", endTime=END)
    run(["dustyParcelFoam"], cwd=other, log="dustyParcelFoam.restart")
    assert_same_as_serial(serial_reference, other)


@pytest.mark.slow
def _kill_ranks(case: Path, timeout: float = 60) -> None:
    """SIGKILL every process running in ``case`` (or a processor folder of it) and wait until
    they are gone: Open MPI puts its ranks in process groups of their own, so killing mpirun's
    group leaves them writing for a moment -- into a time folder the continued run has set aside."""
    root = case.resolve()
    deadline = time.time() + timeout
    while True:
        alive = []
        for pid in filter(str.isdigit, os.listdir("/proc")):
            try:
                cwd = Path(os.readlink(f"/proc/{pid}/cwd"))
            except OSError:
                continue
            if cwd == root or root in cwd.parents:
                alive.append(int(pid))
        if not alive:
            return
        assert time.time() < deadline, f"processes {alive} still run in {case}"
        for pid in alive:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.05)


def test_parallel_kill_and_continue(prepared: Path, serial_reference: Path) -> None:
    """2 ranks killed after their first written time, continued on the same ranks."""
    decompose_dict(prepared, 2, "hierarchical", (1, 2, 1))
    run(["decomposePar", "-force"], cwd=prepared, log="decomposePar")
    args = ["mpirun", "--oversubscribe", "-np", "2", "dustyParcelFoam", "-parallel"]
    log = open(prepared / "log.dustyParcelFoam.killed", "w")
    proc = subprocess.Popen(args, cwd=prepared, env=mpirun_env(prepared), stdout=log, stderr=log,
                            start_new_session=True)
    marker = prepared / "processor1" / "0.0002" / "uniform" / "writeComplete"
    deadline = time.time() + 600
    while not marker.exists() and proc.poll() is None and time.time() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    _kill_ranks(prepared)
    assert marker.exists()
    run_parallel(prepared, 2, "dustyParcelFoam")
    run(["reconstructPar", "-newTimes"], cwd=prepared, log="reconstructPar")
    assert_same_as_serial(serial_reference, prepared)
    c = P.read_counters(prepared, END)
    assert c["injected"] == c["in_flight"] + c["escaped"] + c["deposited"] + c["lost"]


@pytest.mark.slow
def test_dsmc_prisms_on_three_ranks(prepared: Path, tmp_path: Path) -> None:
    """Collisions pair parcels per rank's cells: statistical agreement, nothing lost."""
    set_entries(prepared, "constant/cloudParameters", collisionModel="dsmc", volumeFraction="1e-3",
                shapeFractions="{ prism 1; }")
    set_entries(prepared, "system/controlDict", deltaT="2e-7")
    ref = tmp_path / "ref"
    shutil.copytree(prepared, ref)
    serial(ref)
    parallel(prepared, 3, "hierarchical", (1, 3, 1))
    a, b = P.read_counters(ref, END), P.read_counters(prepared, END)
    assert a["injected"] == b["injected"] and a["lost"] == b["lost"] == 0
    sa = P.read_wall_statistics(ref, time=END)
    sb = P.read_wall_statistics(prepared, time=END)
    ok = (sa.parcels > 50) & (sb.parcels > 50)
    diff = np.abs(sa.mean_dE_over_E - sb.mean_dE_over_E)[ok]
    err = np.hypot(sa.stderr_dE_over_E, sb.stderr_dE_over_E)[ok]
    # The impacts of one bin are not independent here: rebounded prisms,
    # pushed back by the incoming cloud through collisions, hit again near
    # the stagnation point, so the counts per bin scatter far beyond
    # Poisson (e.g. 627 against 347 in 5-10 deg). The per-impact standard
    # errors are widened by the observed overdispersion of the counts,
    # phi = mean (n_a - n_b)^2 / (n_a + n_b) over the bins (1 for
    # independent impacts; 1.1-10.7 over four seeds, and max |z|/sqrt(phi)
    # 1.3-2.2 there).
    n_a, n_b = sa.parcels[ok], sb.parcels[ok]
    phi = max(1.0, float(np.mean((n_a - n_b) ** 2 / (n_a + n_b))))
    assert ok.any() and np.all(diff <= 4 * np.sqrt(phi) * err + 1e-9)
    # the total impacts scatter by the same overdispersion (printed below): with
    # the cells' streams keyed by their undecomposed index, phi 11.6, 9.1, 7.5
    # and the totals 0.4, 2.0, 1.2 % apart for dsmc seeds 1, 2, 3 (keyed by the
    # local cell label, which the ranks shared: phi 35-45, totals 6-7 % apart)
    print(f"impacts {a['impacts']} serial, {b['impacts']} on 3 ranks, phi {phi:.2f}")
    assert abs(a["impacts"] - b["impacts"]) <= 4 * np.sqrt(phi * a["impacts"]) + 0.02 * a["impacts"]


@pytest.mark.slow
@pytest.mark.parametrize("n,split", [(3, (3, 1, 1)), (4, (2, 2, 1))])
def test_cooling_box_on_more_ranks(case_copy: Callable[[str], Path], n: int, split: tuple[int, int, int]) -> None:
    """maxwellianBox + dsmc in the periodic box: the serial cooling within its error.

    With (2 2 1) every parcel crosses processor and cyclic boundaries many
    times around the box's edges shared by 4 ranks: none may be lost.
    """
    from dustyfoam import cooling as C

    ref = case_copy("validation/homogeneousCooling")
    run(["./Allrun"], cwd=ref)
    case = box_on_ranks(ref, f"ranks{n}", n, split, "cooling")
    run_parallel(case, n, "dustyParcelFoam")
    a, b = C.read_temperatures(ref), C.read_temperatures(case)
    np.testing.assert_allclose(a["t"], b["t"])
    # statistical error of T at one instant ~ sqrt(2/(3N)), 0.9 % at 8000 parcels
    np.testing.assert_allclose(b["T_tr"], a["T_tr"], rtol=0.04)
    np.testing.assert_allclose(b["T_rot"], a["T_rot"], rtol=0.04)
    a_c, b_c = P.read_counters(ref), P.read_counters(case)
    assert b_c["lost"] == 0 and b_c["in_flight"] == a_c["in_flight"] == a_c["injected"] > 0


def test_state_is_per_rank(prepared: Path) -> None:
    """The state file of a parallel run holds the totals and each rank's own share."""
    from foamlib import FoamFile

    set_entries(prepared, "system/controlDict", endTime="0.0001")
    parallel(prepared, 3, "hierarchical", (1, 3, 1))
    shares = []
    for r in range(3):
        s = FoamFile(prepared / f"processor{r}" / "0.0001" / "uniform" / "lagrangian" / "cloud" / "cloudState")
        assert s["rank"] == r and s["nProcs"] == 3
        shares.append(s["thisRank"]["counters"]["injected"])
        total = s["counters"]["injected"]
    assert sum(shares) == total == P.read_counters(prepared, "0.0001")["injected"] > 0
    assert json.loads((prepared / "postProcessing" / "particleSummary" / "0.0001.json").read_text())["ranks"] == 3


@pytest.mark.slow
@pytest.mark.parametrize("n,split", [(3, (3, 1, 1)), (4, (2, 2, 1))])
def test_cloud_block_on_more_ranks(case_copy: Callable[[str], Path], n: int, split: tuple[int, int, int]) -> None:
    """cloudBlock injection in the relaxation box: the serial parcels on n ranks."""
    ref = case_copy("validation/particleRelaxation")
    run(["./Allrun"], cwd=ref)
    case = box_on_ranks(ref, f"ranks{n}", n, split, "relaxation")
    run_parallel(case, n, "dustyParcelFoam")
    run(["reconstructPar", "-latestTime"], cwd=case, log="reconstructPar")
    last = [t for t in P.time_dirs(ref) if float(t) > 0][-1]
    ta, tb = parcel_table(ref, last), parcel_table(case, last)
    assert ta.shape == tb.shape and ta.shape[0] > 0
    np.testing.assert_allclose(ta, tb, rtol=1e-12, atol=1e-300)
    # the parcel history follows the same parcels (their candidate ids) on any ranks
    ha = np.loadtxt(ref / "postProcessing" / "parcelHistory.csv", delimiter=",", skiprows=1)
    hb = np.loadtxt(case / "postProcessing" / "parcelHistory.csv", delimiter=",", skiprows=1)
    assert ha.shape == hb.shape and ha.shape[0] > 10
    np.testing.assert_allclose(ha, hb, rtol=1e-10, atol=1e-300)


def _positions(case: Path, time_name: str) -> np.ndarray:
    """Cartesian positions of the reconstructed parcels (ASCII positions file), sorted."""
    import re

    text = (case / time_name / "lagrangian" / "cloud" / "positions").read_text()
    rows = re.findall(r"\(\s*([-0-9.eE+]+)\s+([-0-9.eE+]+)\s+([-0-9.eE+]+)\s*\)\s+-?\d+", text)
    a = np.array(rows, dtype=float)
    return a[np.lexsort(a.T[::-1])]


@pytest.mark.slow
def test_parcels_orbiting_a_corner_of_four_ranks(case_copy: Callable[[str], Path]) -> None:
    """Collision-free periodic box on (2 2 1): every parcel crosses processor and cyclic
    patches many times (7 box lengths, around the corner all 4 ranks share) and keeps
    every property; the parcels equal the serial run's."""
    ref = case_copy("validation/homogeneousCooling")
    set_entries(ref, "constant/caseParameters", endTime="3e-3", nParcels="2000")
    props = ref / "constant" / "cloudProperties"
    props.write_text(props.read_text().replace("collisionModel  dsmc;", "collisionModel  none;"))
    ctrl = ref / "system" / "controlDict"
    ctrl.write_text(ctrl.read_text().replace("writeFormat     binary;", "writeFormat     ascii;"))
    case = box_on_ranks(ref, "ranks4", 4, (2, 2, 1), "cooling")
    shutil.copytree(ref / "0.orig", ref / "0", dirs_exist_ok=True)
    run(["blockMesh"], cwd=ref, log="blockMesh")
    run(["python", "-m", "dustyfoam", "cooling", "parameters", "."], cwd=ref, log="parameters")
    run(["dustyParcelFoam"], cwd=ref, log="dustyParcelFoam")  # no cooling: no verdict here
    run_parallel(case, 4, "dustyParcelFoam")
    run(["reconstructPar", "-latestTime"], cwd=case, log="reconstructPar")
    last = [t for t in P.time_dirs(ref) if float(t) > 0][-1]
    ta, tb = parcel_table(ref, last), parcel_table(case, last)
    assert ta.shape == tb.shape == (2000, ta.shape[1])
    np.testing.assert_allclose(ta, tb, rtol=1e-12, atol=1e-300)
    xa, xb = _positions(ref, last), _positions(case, last)
    assert xa.shape == xb.shape == (2000, 3)
    np.testing.assert_allclose(xa, xb, rtol=0, atol=1e-9 * 4e-3)


def _layer_decomposition(case: Path, n: int) -> None:
    """constant/cellDecomposition of a manual decomposition: rank 0 the six layers of
    cells next to the cylinder's wall, the rest rank 1 (n = 2) or ranks 1 and 2 by the
    sign of y (n = 3). The processor faces between the sixth and the seventh layer are
    where a parcel of the large-step case below went back and forth in the serial run."""
    from foamlib import FoamFile

    run(["postProcess", "-func", "writeCellCentres", "-time", "0"], cwd=case, log="writeCellCentres")
    c = np.asarray(FoamFile(case / "0" / "C")["internalField"], dtype=float)
    r = np.hypot(c[:, 0], c[:, 1])
    layers = np.unique(np.round(r[(c[:, 0] < 0) & (np.abs(c[:, 1]) < 4e-3)], 9))
    split = 0.5 * (layers[5] + layers[6])
    manual_decomposition(case, np.where(r < split, 0, 1 if n == 2 else np.where(c[:, 1] > 0, 1, 2)), n)


@pytest.mark.parametrize("n,by_position", [(2, True), (3, True), (2, False)],
                         ids=["2-ranks", "3-ranks", "2-ranks-barycentric"])
def test_track_turned_back_across_a_processor_face(tmp_path: Path, coarse_gas_case: Path, n: int,
                                                   by_position: bool) -> None:
    """0.1-1 um at deltaT 16 us and maxCo 5 (test_stress): the cell-constant gas of two
    neighbouring cells turns a parcel's track back across their common face each way.
    Serially the parcel slides along the face; with that face a processor face, it went
    from rank to rank and back without end (the run never finished). It slides there as
    well now: the run ends, with the serial run's counters and wall sums. The same with
    ``trackByPosition false`` (OpenFOAM's barycentric walk in every sub-step), where the
    serial run itself lost the parcel before (it did not slide on that path)."""
    from dustyfoam.dictedit import set_entries as set_dict_entries
    from dustyfoam.foamrun import PROJECT_DIR, copy_case

    cases = []
    for name in ("serial", f"ranks{n}"):
        case = copy_case(PROJECT_DIR / "tutorials" / CASE, tmp_path / name)
        set_entries(case, "constant/cloudParameters", gasCase=f'"{coarse_gas_case}"', nParcels="400",
                    cloudLength="0.02",
                    sizeDistribution="{ type lognormal; mostProbable 5e-7; sigma 1.728; }")
        set_dict_entries(case, "constant/cloudProperties", [("maxCo", "5")])
        if not by_position:
            props = case / "constant" / "cloudProperties"
            props.write_text(props.read_text() + "\ntrackByPosition false;\n")
        set_entries(case, "system/controlDict", endTime="6e-4", deltaT="1.6e-5", writeInterval="1e-4")
        run(["python", "-m", "dustyfoam.particles", "import-gas", str(coarse_gas_case), "."], cwd=case)
        cases.append(case)
    ref, case = cases
    serial(ref)
    _layer_decomposition(case, n)
    run(["decomposePar", "-force"], cwd=case, log="decomposePar")
    run_parallel(case, n, "dustyParcelFoam")
    run(["reconstructPar", "-newTimes"], cwd=case, log="reconstructPar")
    last = [t for t in P.time_dirs(ref) if float(t) > 0][-1]
    a, b = P.read_counters(ref, last), P.read_counters(case, last)
    assert a == b and a["lost"] == 0 and a["impacts"] > 50 and a["in_flight"] == 0, (a, b)
    sa, sb = P.read_wall_statistics(ref, time=last), P.read_wall_statistics(case, time=last)
    np.testing.assert_array_equal(sa.parcels, sb.parcels)
    # 60 response times per step magnify the round-off of the re-location at a
    # processor face: the wall sums to 1e-6 (the parcels' tolerance above)
    for field in ("particles", "mean_dE_over_E", "mean_contacts", "energy_lost_J"):
        np.testing.assert_allclose(getattr(sa, field), getattr(sb, field), rtol=1e-6, atol=0, err_msg=field)


SUB_STEP_DECOMPOSITIONS = [(2, "simple", (2, 1, 1)), (3, "hierarchical", (1, 3, 1)), (4, "hierarchical", (2, 2, 1))]


@pytest.mark.slow
@pytest.mark.parametrize("n,method,split", SUB_STEP_DECOMPOSITIONS,
                         ids=[f"{n}-{m}-{s[0]}{s[1]}{s[2]}" for n, m, s in SUB_STEP_DECOMPOSITIONS])
def test_max_sub_steps_across_ranks(tmp_path: Path, coarse_gas_case: Path, n: int, method: str,
                                    split: tuple[int, int, int]) -> None:
    """maxSubSteps bounds a parcel's sub-steps over its whole step, on any number of
    ranks: the count travels with a parcel that crosses to another rank. Large steps
    (16 us, maxCo 5: a sub-step per cell crossed, up to some 80 per step through the
    cells graded towards the wall) with maxSubSteps SUB_STEPS, so that the serial run
    loses some of the parcels (about a third). When each rank counted afresh,
    a parcel whose step was split between ranks got the bound anew on every rank, and
    the parallel run lost fewer parcels than the serial one (and a parcel going from
    rank to rank without progress was never bounded). Now the counters, the lost
    parcels among them, and the wall sums are the serial run's."""
    from dustyfoam.dictedit import set_entries as set_dict_entries
    from dustyfoam.foamrun import PROJECT_DIR, copy_case

    cases = []
    for name in ("serial", f"ranks{n}"):
        case = copy_case(PROJECT_DIR / "tutorials" / CASE, tmp_path / name)
        set_entries(case, "constant/cloudParameters", gasCase=f'"{coarse_gas_case}"', nParcels="400",
                    cloudLength="0.02")
        set_dict_entries(case, "constant/cloudProperties", [("maxCo", "5")])
        props = case / "constant" / "cloudProperties"
        props.write_text(props.read_text() + f"\nmaxSubSteps {SUB_STEPS};\n")
        set_entries(case, "system/controlDict", endTime="6e-4", deltaT="1.6e-5", writeInterval="1e-4")
        run(["python", "-m", "dustyfoam.particles", "import-gas", str(coarse_gas_case), "."], cwd=case)
        cases.append(case)
    ref, case = cases
    serial(ref)
    parallel(case, n, method, split)
    last = [t for t in P.time_dirs(ref) if float(t) > 0][-1]
    a, b = P.read_counters(ref, last), P.read_counters(case, last)
    assert a == b and 0 < a["lost"] < a["injected"], (a, b)
    assert "no progress after maxSubSteps" in (ref / "log.dustyParcelFoam").read_text()
    sa, sb = P.read_wall_statistics(ref, time=last), P.read_wall_statistics(case, time=last)
    np.testing.assert_array_equal(sa.parcels, sb.parcels)
    for field in ("particles", "mean_dE_over_E", "energy_lost_J"):
        np.testing.assert_allclose(getattr(sa, field), getattr(sb, field), rtol=1e-6, atol=0, err_msg=field)


def _cell_index_table(case: Path) -> np.ndarray:
    """Rows (rank, serialCellIndex, x, y, z) that Test-serialCellIndex wrote."""
    return np.loadtxt(case / "serialCellIndex.txt", ndmin=2)


@pytest.mark.parametrize("n,split", [(3, (3, 1, 1)), (4, (2, 2, 1))])
def test_cell_streams_keyed_by_the_serial_cell(case_copy: Callable[[str], Path], n: int,
                                               split: tuple[int, int, int]) -> None:
    """The key of a cell's random stream (DSMC pairs, per-cell injection) on n ranks is
    the index of that cell in the undecomposed mesh: every rank's cell centre equals
    the serial mesh's centre of the cell with that index, and no two cells share a
    key (keyed by the local index, cells with the same index on different ranks drew
    the same numbers). Without the decomposition's cellProcAddressing the keys stay
    unique (the ranks' concatenated numbering), and the log says so."""
    ref = case_copy("validation/homogeneousCooling")
    set_entries(ref, "constant/caseParameters", nCells="24")
    case = box_on_ranks(ref, f"ranks{n}", n, split, "cooling")
    exe = "Test-serialCellIndex"
    run([exe], cwd=case, log="serial")
    serial_rows = _cell_index_table(case)
    n_cells = serial_rows.shape[0]
    assert n_cells > 100 and np.array_equal(serial_rows[:, 1], np.arange(n_cells))
    serial_centres = serial_rows[:, 2:]

    args = ["mpirun", "--oversubscribe", "-np", str(n), exe, "-parallel"]
    subprocess.run(args, cwd=case, env=mpirun_env(case), check=True, capture_output=True, timeout=300)
    rows = _cell_index_table(case)
    keys = rows[:, 1].astype(int)
    assert rows.shape[0] == n_cells and len(set(rows[:, 0].astype(int))) == n
    assert np.array_equal(np.sort(keys), np.arange(n_cells))
    np.testing.assert_allclose(rows[:, 2:], serial_centres[keys], rtol=0, atol=1e-12 * 4e-3)

    for addr in case.glob("processor*/constant/polyMesh/cellProcAddressing*"):
        addr.unlink()
    proc = subprocess.run(args, cwd=case, env=mpirun_env(case), check=True, capture_output=True,
                          text=True, timeout=300)
    assert "no cellProcAddressing" in proc.stdout
    keys = _cell_index_table(case)[:, 1].astype(int)
    assert np.array_equal(np.sort(keys), np.arange(n_cells))
