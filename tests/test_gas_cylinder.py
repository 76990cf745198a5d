"""The gas case tutorials/cylinderM3/gas on the coarse level: physics, symmetry, parallel, bad input.

Conventions: the free stream runs along +x, the body centre is the origin;
``q_stag_W_m2`` is the heat flux *into the wall* (negative here: the 300 K
wall is hotter than T0 = 267.9 K and heats the gas).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile
from scipy.spatial import cKDTree

from dustyfoam.freestream import read_free_stream
from dustyfoam.gas import latest_time, solver_log
from dustyfoam.gascase import ensure_gas_case

GAS = "cylinderM3/gas"
KEYS = ("standoff_m", "p_stag_Pa", "q_stag_W_m2", "cd", "T_peak_K", "cells", "iterations", "wall_time_s",
        "Pr", "level", "start")


def summary(case: Path) -> dict:
    return json.loads((case / "postProcessing" / "gasSummary.json").read_text())


def fields(case: Path) -> dict[str, np.ndarray]:
    time = latest_time(case)
    out = {"C": np.asarray(FoamFieldFile(case / "0" / "C").internal_field, dtype=float)}
    for name in ("p", "T", "U"):
        out[name] = np.asarray(FoamFieldFile(case / time / name).internal_field, dtype=float)
    return out


# --- bad input: stops at once, naming the culprit (no solver run)


def test_negative_temperature_stops_allrun(case_copy) -> None:
    case = case_copy(GAS)
    subprocess.run(["foamDictionary", "constant/caseParameters", "-entry", "TInf", "-set", "-88.7"], cwd=case, check=True)
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    assert proc.returncode != 0
    assert "'TInf'" in proc.stderr and "positive" in proc.stderr
    assert not (case / "constant" / "polyMesh").exists()


def test_unknown_level_stops_allrun(case_copy) -> None:
    case = case_copy(GAS)
    proc = subprocess.run(["./Allrun", "-level", "superfine"], cwd=case, capture_output=True, text=True)
    assert proc.returncode != 0
    assert "unknown mesh level 'superfine'" in proc.stderr


def test_iteration_cap_fails_allrun(case_copy) -> None:
    """A run stopped by the iteration cap, not by the steady-state monitor: the summary
    says converged: false, and Allrun fails with the change it stopped at (it used to
    exit 0, leaving the verdict to the particle case's import)."""
    case = case_copy(GAS)
    for entry, value in (("endTime", "30"), ("writeInterval", "10")):
        subprocess.run(["foamDictionary", "system/controlDict", "-entry", entry, "-set", value], cwd=case,
                       check=True, capture_output=True)
    proc = subprocess.run(["./Allrun", "-level", "xcoarse"], cwd=case, capture_output=True, text=True)
    assert proc.returncode != 0, proc.stdout[-2000:]
    assert "NOT converged: stopped by the iteration cap after 30 iterations" in proc.stderr, proc.stderr[-2000:]
    assert "orders short of the stop" in proc.stderr
    s = summary(case)
    assert s["converged"] is False and s["iterations"] == 30


@pytest.mark.slow
def test_stalled_run_ends_early(case_copy) -> None:
    """M 4.5 on coarse does not converge (the bow shock's cells at the outlet flicker
    in a limit cycle; the gas README, "Other free streams"): the run ends as stalled
    after steadyStall iterations without 0.1 orders of progress, not at the cap of
    40 000, and Allrun fails saying so."""
    case = case_copy(GAS)
    subprocess.run(["foamDictionary", "constant/caseParameters", "-entry", "Uinf", "-set", "850"], cwd=case,
                   check=True, capture_output=True)
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    assert proc.returncode != 0, proc.stdout[-2000:]
    assert "NOT converged: ended as stalled" in proc.stderr, proc.stderr[-2000:]
    s = summary(case)
    # (here at 3 030: no progress after iteration ~30; the cap is 40 000)
    assert s["converged"] is False and 3000 <= s["iterations"] <= 10000
    assert "NOT steady: stalled at iteration" in (case / "log.dustyCentralFoam").read_text()


# --- the steady coarse solution (run once per session, cached by input hash)


@pytest.mark.slow
def test_summary_complete(coarse_gas_case: Path) -> None:
    s = summary(coarse_gas_case)
    for key in KEYS:
        assert key in s
    assert s["converged"], "stopped by the iteration cap, not by the steady-state monitor"
    assert s["iterations"] < 40000
    assert s["level"] == "coarse" and s["start"] == "billig"
    assert s["Pr"] == pytest.approx(0.71)  # constantPrSutherland, not Eucken's 0.690
    assert (coarse_gas_case / "case.foam").is_file()
    time = coarse_gas_case / latest_time(coarse_gas_case)
    for name in ("Ma", "wallHeatFlux", "Cp", "wallShearStress"):
        assert (time / name).is_file(), f"{name} not written for ParaView"


@pytest.mark.slow
def test_coarse_answer_kept(coarse_gas_case: Path) -> None:
    """The coarse answer before the limiter, stop-criterion and Pr changes: 6.734 mm, 11 467 Pa, 1.2365."""
    s = summary(coarse_gas_case)
    assert s["standoff_m"] == pytest.approx(6.734e-3, rel=0.005)
    assert s["p_stag_Pa"] == pytest.approx(11467, rel=0.003)
    assert s["cd"] == pytest.approx(1.2365, rel=0.003)


@pytest.mark.slow
def test_solver_log_has_progress_lines(coarse_gas_case: Path) -> None:
    log = solver_log(coarse_gas_case).read_text()
    lines = [line for line in log.splitlines() if line.startswith("solutionChange: iteration")]
    # one every steadyWindow (500) iterations, the first and the last
    assert len(lines) >= summary(coarse_gas_case)["iterations"] // 500 + 1
    assert any("iterations left" in line for line in lines)
    assert "orders counted from the reference change 0.01" in log  # levelControls coarse/steadyReference
    assert "steady state reached" in log


def monitor_rule(case: Path, tmp_path: Path) -> tuple[np.ndarray, list[str], dict[str, float], dict[str, str]]:
    """solutionChange.dat's rows and column names, the monitors' tolerances and the steadyState
    entries window and nStartUp, read with foamDictionary from the expanded controlDict."""
    expanded = tmp_path / "controlDict"
    env = {**os.environ, "PWD": str(case)}  # else OpenFOAM warns on stdout that PWD is not the cwd
    expanded.write_text(subprocess.run(["foamDictionary", "system/controlDict", "-expand"], cwd=case, env=env,
                                       capture_output=True, text=True, check=True).stdout)

    def entry(name: str, *flags: str) -> str:
        return subprocess.run(["foamDictionary", str(expanded), "-entry", f"functions/steadyState/{name}", *flags],
                              capture_output=True, text=True, check=True).stdout.strip()

    tolerances = {m: float(entry(f"monitors/{m}/tolerance", "-value")) for m in entry("monitors", "-keywords").split()}
    coeffs = {k: entry(k, "-value") for k in ("window", "nStartUp")}
    dat = next((case / "postProcessing" / "steadyState").glob("*/solutionChange.dat"))
    header = [line for line in dat.read_text().splitlines() if line.startswith("#")][-1]
    return np.loadtxt(dat, comments="#", ndmin=2), header.lstrip("#").split(), tolerances, coeffs


@pytest.mark.slow
def test_stop_and_iterations_left_recomputed(coarse_gas_case: Path, tmp_path: Path) -> None:
    """The stop iteration and the progress lines' "at least N iterations left (monitors' window)"
    recomputed from solutionChange.dat with the rule as system/monitors states it: stop at the first
    iteration (>= nStartUp, a full window after the first sample) where no order is missing and every
    monitor's samples of the last `window` iterations lie within its tolerance of their mean; while a
    monitor is not steady it needs at least until its last sample outside the tolerance has left the
    window (and the first window is full)."""
    rows, names, tol, coeffs = monitor_rule(coarse_gas_case, tmp_path)
    window, start_up = int(coeffs["window"]), int(coeffs["nStartUp"])
    monitors = list(tol)
    col = {m: names.index(m) for m in monitors}
    it, missing = rows[:, 0].astype(int), rows[:, names.index("missingOrders")]
    first = it[0]

    def settling(i: int) -> int:
        sel = (it > i - window) & (it <= i)
        left_all = max(start_up - i, 0)
        for m in monitors:
            v = rows[sel, col[m]]
            out = it[sel][np.abs(v - v.mean()) > tol[m]]
            if i - first >= window and out.size == 0:
                continue  # steady
            left = max([first + window - i] + [int(s) + window - i for s in out])
            left_all = max(left_all, max(left, 1))
        return left_all

    stops = [int(i) for i, miss in zip(it, missing) if miss <= 0 and i >= start_up and settling(int(i)) == 0]
    assert stops and stops[0] == it[-1] == summary(coarse_gas_case)["iterations"]

    lines = [line for line in solver_log(coarse_gas_case).read_text().splitlines()
             if line.startswith("solutionChange: iteration") and "monitors' window" in line]
    assert lines, "no progress line with the monitors' estimate"
    for line in lines:
        i = int(line.split()[2].rstrip(":"))
        n = int(line.split("at least ")[1].split()[0])
        assert n == settling(i), line


@pytest.mark.slow
def test_standoff(coarse_gas_case: Path) -> None:
    """Billig's correlation gives 6.13 mm, a grid-converged inviscid solution ~6.6 mm."""
    assert 6.1e-3 <= summary(coarse_gas_case)["standoff_m"] <= 6.8e-3


@pytest.mark.slow
def test_stagnation_pressure_is_pitot(coarse_gas_case: Path) -> None:
    fs = read_free_stream(coarse_gas_case / "constant" / "caseParameters")
    assert fs.pPitot == pytest.approx(11.50e3, rel=1e-3)
    assert summary(coarse_gas_case)["p_stag_Pa"] == pytest.approx(11.50e3, rel=0.01)


@pytest.mark.slow
def test_wall_heats_the_gas(coarse_gas_case: Path) -> None:
    fs = read_free_stream(coarse_gas_case / "constant" / "caseParameters")
    assert fs.T0 < fs.Tw
    assert summary(coarse_gas_case)["q_stag_W_m2"] < 0  # into the wall: negative


@pytest.mark.slow
def test_free_stream_undisturbed_upstream(coarse_gas_case: Path) -> None:
    fs = read_free_stream(coarse_gas_case / "constant" / "caseParameters")
    f = fields(coarse_gas_case)
    x, y = f["C"][:, 0], f["C"][:, 1]
    shock = np.array([fs.billig_shock_x(v) for v in y])
    ahead = x < shock - 0.2 * fs.D  # well ahead of the predicted bow shock
    assert ahead.sum() > 100
    assert np.allclose(f["p"][ahead], fs.pInf, rtol=1e-3)
    assert np.allclose(f["T"][ahead], fs.TInf, rtol=1e-3)
    assert np.allclose(f["U"][ahead], [fs.Uinf, 0, 0], atol=1e-3 * fs.Uinf)


@pytest.mark.slow
def test_symmetric_about_the_axis(coarse_gas_case: Path) -> None:
    """Mirror cells (x, -y) carry the same p, T, U_x and opposite U_y; the wall heat flux too."""
    f = fields(coarse_gas_case)
    C = f["C"][:, :2]
    dist, mirror = cKDTree(C).query(C * np.array([1.0, -1.0]))
    assert dist.max() < 1e-9  # the mesh itself is mirror-symmetric
    for name in ("p", "T"):
        assert np.abs(f[name] - f[name][mirror]).max() < 5e-3 * f[name].max(), name
    U, Um, Umax = f["U"], f["U"][mirror], np.abs(f["U"]).max()
    assert np.abs(U[:, 0] - Um[:, 0]).max() < 5e-3 * Umax
    assert np.abs(U[:, 1] + Um[:, 1]).max() < 5e-3 * Umax

    time = latest_time(coarse_gas_case)
    Cf = np.asarray(FoamFieldFile(coarse_gas_case / "0" / "C").boundary_field["cylinder"]["value"])[:, :2]
    q = np.asarray(FoamFieldFile(coarse_gas_case / time / "wallHeatFlux").boundary_field["cylinder"]["value"])
    dist, mirror = cKDTree(Cf).query(Cf * np.array([1.0, -1.0]))
    assert dist.max() < 1e-9
    assert np.abs(q - q[mirror]).max() < 0.03 * np.abs(summary(coarse_gas_case)["q_stag_W_m2"])


@pytest.mark.slow
def test_parallel_agrees_with_serial(coarse_gas_case: Path) -> None:
    serial = summary(coarse_gas_case)
    parallel = summary(ensure_gas_case("coarse", parallel=True))
    for key in ("standoff_m", "p_stag_Pa"):
        assert parallel[key] == pytest.approx(serial[key], rel=0.005), key


def test_change_cells_finds_the_changed_cells(coarse_gas_case: Path, tmp_path: Path) -> None:
    """``python -m dustyfoam gas change-cells``: between two written times that
    differ in p by +10 %, -5 % and +2 % in three cells only (T unchanged), the
    command names those cells in that order with their centres; the squared
    changes 0.01, 0.0025, 0.0004 (sum 0.0129) put 50 % of the sum in 1 cell,
    90 % in 2 and 99 % in 3; RMS sqrt(0.0129/N). A missing time or field is
    refused by name."""
    from dustyfoam.gas import GasCaseError, _replace_internal_field
    from dustyfoam.gaschange import change_cells

    case = tmp_path / "gas"
    (case / "0").mkdir(parents=True)
    (case / "0" / "C").write_bytes((coarse_gas_case / "0" / "C").read_bytes())
    t = latest_time(coarse_gas_case)
    p = np.asarray(FoamFieldFile(coarse_gas_case / t / "p").internal_field, dtype=float)
    cells = [1234, 17, 5000]
    q = p.copy()
    for k, f in zip(cells, (1.1, 0.95, 1.02)):
        q[k] *= f
    for time, values in (("1", p), ("2", q)):
        (case / time).mkdir()
        for name in ("p", "T"):
            (case / time / name).write_bytes((coarse_gas_case / t / name).read_bytes())
        _replace_internal_field(case / time / "p", values)
    proc = subprocess.run(
        ["python", "-m", "dustyfoam", "gas", "change-cells", "--case", str(case), "--times", "1", "2", "--top", "4",
         "-o", str(tmp_path / "change.json")], capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    assert "cells holding 50/90/99 % of the squared change: 1/2/3" in proc.stdout
    result = json.loads((tmp_path / "change.json").read_text())
    fp = result["fields"]["p"]
    assert [c["cell"] for c in fp["largest"][:3]] == cells
    for c, d in zip(fp["largest"], (0.1, 0.05, 0.02)):
        assert c["change"] == pytest.approx(d, rel=1e-7)  # the fields are written to 10 digits
    C = np.asarray(FoamFieldFile(case / "0" / "C").internal_field, dtype=float)
    assert (fp["largest"][0]["x"], fp["largest"][0]["y"]) == (C[1234, 0], C[1234, 1])
    assert fp["largest"][3]["change"] < 1e-9  # the others did not change (but for the written digits)
    assert fp["rms"] == pytest.approx(math.sqrt(0.0129 / len(C)), rel=1e-6)
    assert result["fields"]["T"]["max"] == 0 and result["fields"]["T"]["cells_holding_percent"]["50"] == 0

    with pytest.raises(GasCaseError, match="no time folder 3"):
        change_cells(case, "1", "3", ["p"])
    with pytest.raises(GasCaseError, match="no field 'rho'"):
        change_cells(case, "1", "2", ["rho"])
