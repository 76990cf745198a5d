"""Restart and data safety of the particle solver (kills, restarts, half-written times).

- A run killed mid-way (SIGTERM, SIGKILL) restarts from its last written time
  and ends like the uninterrupted run: the same parcels byte for byte, the
  same counters and impact counts, the wall statistics' sums to 1e-9 (the
  cloud's state, counters and wall sums are in
  <time>/uniform/lagrangian/cloud/cloudState; the start time's exact value is
  in <time>/uniform/time).
- A time directory cut off mid-write (no uniform/writeComplete, which
  dustyParcelFoam writes last) is never taken as the latest time: the solver
  sets it aside as <time>.incomplete and restarts from the last complete one.
- The gas case the particle case was made from is never modified (checksum of
  every file before and after the particle run).
"""

from __future__ import annotations

import hashlib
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

CASE = "cylinderM3/particles"
END = "0.0003"
FIELDS = ("U", "omega", "orientationW", "orientationV", "nContacts", "nImpacts", "positions")


def _set(case: Path, file: str, **entries: str) -> None:
    for key, value in entries.items():
        run(["foamDictionary", file, "-entry", key, "-set", value], cwd=case)


@pytest.fixture
def prepared(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> Path:
    """The particle case with the gas imported, ready for dustyParcelFoam."""
    case = case_copy(CASE)
    _set(case, "constant/cloudParameters", gasCase=f'"{coarse_gas_case}"', nParcels="3000",
         shapeFractions="{ prism 1; sphere 1; }")
    _set(case, "system/controlDict", endTime=END, writeInterval="5e-5")
    run(["python", "-m", "dustyfoam.particles", "import-gas", str(coarse_gas_case), "."], cwd=case)
    return case


def _solver(case: Path) -> subprocess.Popen[bytes]:
    env = dict(os.environ, PWD=str(case))
    log = open(case / "log.dustyParcelFoam", "ab")
    return subprocess.Popen(["dustyParcelFoam"], cwd=case, env=env, stdout=log, stderr=log)


def _assert_same_result(a: Path, b: Path) -> None:
    """The same parcels byte for byte; the same wall statistics: integer
    counts exactly, sums to 1e-9 (the wall statistics' sums are continued
    from cloudState to ~10 significant digits: the state file's precision)."""
    for f in FIELDS:
        fa = a / END / "lagrangian" / "cloud" / f
        fb = b / END / "lagrangian" / "cloud" / f
        if fa.exists() or fb.exists():
            assert fa.read_bytes() == fb.read_bytes(), f
    wa = a / "postProcessing" / "wallStatistics" / END
    wb = b / "postProcessing" / "wallStatistics" / END
    names = sorted(p.name for p in wa.iterdir())
    assert names and names == sorted(p.name for p in wb.iterdir())
    sa = P.read_wall_statistics(a, time=END)
    sb = P.read_wall_statistics(b, time=END)
    assert sa.parcels.sum() > 100
    np.testing.assert_array_equal(sa.parcels, sb.parcels)
    for field in ("particles", "mean_contacts", "mean_dE_over_E", "mean_impact_angle_deg",
                  "mean_impact_speed_m_s", "energy_lost_J"):
        np.testing.assert_allclose(getattr(sa, field), getattr(sb, field), rtol=1e-9, atol=0,
                                   err_msg=field)
    ca = P.read_counters(a / "log.dustyParcelFoam")
    cb = P.read_counters(b / "log.dustyParcelFoam")
    assert ca == cb


@pytest.fixture
def reference(prepared: Path, tmp_path: Path) -> Path:
    """The uninterrupted run (a copy of the prepared case)."""
    ref = tmp_path / "reference"
    shutil.copytree(prepared, ref, symlinks=True)
    proc = _solver(ref)
    assert proc.wait(timeout=600) == 0
    assert (ref / END / "uniform" / "writeComplete").is_file()
    return ref


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_killed_run_restarts_to_the_same_result(prepared: Path, reference: Path, sig: int) -> None:
    proc = _solver(prepared)
    # killed after a write that follows the first impacts, mid-injection
    first = prepared / "0.0001" / "uniform" / "writeComplete"
    deadline = time.monotonic() + 300
    while not first.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.002)
    proc.send_signal(sig)
    rc = proc.wait(timeout=60)
    assert rc == -sig, "the run ended before it could be killed mid-way"
    assert not (prepared / END / "uniform" / "writeComplete").exists()

    # the restart: from the last complete time, to the same end
    proc = _solver(prepared)
    assert proc.wait(timeout=600) == 0
    log = (prepared / "log.dustyParcelFoam").read_text()
    assert log.count("Starting time loop") == 2
    _assert_same_result(reference, prepared)


def test_half_written_time_is_never_the_latest(reference: Path, tmp_path: Path) -> None:
    cut = tmp_path / "cut"
    shutil.copytree(reference, cut, symlinks=True)
    # the state of a run killed while writing 0.0002: 0.00015 complete,
    # 0.0002 half-written (some parcel fields, no state, no marker)
    for t in P.time_dirs(cut):
        if float(t) > 1.6e-4:
            shutil.rmtree(cut / t)
    half = cut / "0.0002" / "lagrangian" / "cloud"
    half.mkdir(parents=True)
    shutil.copy2(cut / "0.00015" / "lagrangian" / "cloud" / "U", half / "U")
    for t in P.time_dirs(cut / "postProcessing" / "wallStatistics"):
        if float(t) > 1.6e-4:
            shutil.rmtree(cut / "postProcessing" / "wallStatistics" / t)
    (cut / "log.dustyParcelFoam").unlink()

    proc = _solver(cut)
    assert proc.wait(timeout=600) == 0
    log = (cut / "log.dustyParcelFoam").read_text()
    assert "Time 0.0002" in log and "no uniform/writeComplete" in log
    assert (cut / "0.0002.incomplete" / "lagrangian" / "cloud" / "U").is_file()
    _assert_same_result(reference, cut)


def _tree_digest(root: Path) -> dict[str, str]:
    out: dict[str, str] = {}
    for f in sorted(root.rglob("*")):
        if f.is_file() and not f.name.endswith(".lock"):
            out[str(f.relative_to(root))] = hashlib.sha256(f.read_bytes()).hexdigest()
    return out


def test_gas_case_never_modified(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> None:
    before = _tree_digest(coarse_gas_case)
    mtimes = {p: p.stat().st_mtime_ns for p in coarse_gas_case.rglob("*")}
    case = case_copy(CASE)
    _set(case, "constant/cloudParameters", gasCase=f'"{coarse_gas_case}"', nParcels="500")
    _set(case, "system/controlDict", endTime="2e-4")
    run(["./Allrun", "-no-pictures"], cwd=case)
    _set(case, "system/controlDict", endTime="3e-4")
    run(["dustyParcelFoam"], cwd=case, log="dustyParcelFoam.restart")
    assert _tree_digest(coarse_gas_case) == before
    assert {p: p.stat().st_mtime_ns for p in coarse_gas_case.rglob("*")} == mtimes
    # and nothing of the particle run ended up there
    assert not any(p.name == "lagrangian" for p in coarse_gas_case.rglob("*"))
