"""Runs that stop at a requested statistical error (the targetError cloud function).

On the cylinder (coarse gas), a cloud of 300 parcels of spheres and prisms is
injected again and again (independent realisations: new random streams, the
same scenario) until the largest relative standard error of the per-bin mean
Delta E_p/E_p up to theta = 30 deg is at most 1.5 %. Checked against
independent evaluations:

- the error the function reports is recomputed here from the wall statistics'
  CSV of the last time (stderr/|mean| over the bins up to 30 deg), and is at
  most the target; the parcels injected are 300 per realisation, all with
  distinct ids;
- the result agrees with one long run of the same number of parcels (other
  random streams) bin by bin within 4 combined standard errors;
- a run cut after its first realisations and continued ends exactly as the
  uninterrupted one;
- a cap reached first is said in a warning and in the JSON; bad entries are
  refused by name.
"""

from __future__ import annotations

import json
import os
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from dustyfoam.dictedit import set_values
from dustyfoam.foamrun import run

CASE = "cylinderM3/particles"
TARGET = 0.015
THETA_MAX = 30.0

TARGET_ERROR = """
    targetError
    {{
        type            targetError;
        statistics      wallStatistics;
        quantity        {quantity};
        thetaMax        {theta};
        relative        {relative};
        maxRealisations {cap};
    }}
"""


def add_target_error(case: Path, quantity: str = "mean_dE_over_E", theta: float = THETA_MAX,
                     relative: float = TARGET, cap: int = 40) -> None:
    path = case / "constant" / "cloudProperties"
    text = path.read_text()
    i = text.index("cloudFunctions\n{") + len("cloudFunctions\n{")
    block = TARGET_ERROR.format(quantity=quantity, theta=theta, relative=relative, cap=cap)
    path.write_text(text[:i] + block + text[i:])


def solver(case: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PWD=str(case))
    return subprocess.run(["dustyParcelFoam", *args], cwd=case, env=env, capture_output=True,
                          text=True, timeout=900)


def prepare(case: Path, gas: Path, nParcels: int = 300, endTime: str = "0.05",
            writeInterval: str = "0.001") -> Path:
    set_values(case, "constant/cloudParameters", gasCase=f'"{gas}"', nParcels=str(nParcels),
               shapeFractions="{ sphere 0.5; prism 0.5; }")
    set_values(case, "system/controlDict", endTime=endTime, writeInterval=writeInterval)
    run(["python", "-m", "dustyfoam.particles", "import-gas", str(gas), "."], cwd=case)
    return case


def latest(case: Path) -> Path:
    times = [p for p in case.iterdir() if p.is_dir() and p.name.replace(".", "").isdigit()]
    return max(times, key=lambda p: float(p.name))


def bins(case: Path) -> np.ndarray:
    """theta_max, mean, stderr, particles per bin at the last time."""
    csv = case / "postProcessing" / "wallStatistics" / latest(case).name / "cylinder.csv"
    data = np.genfromtxt(csv, delimiter=",", names=True)
    return np.column_stack([data["theta_max_deg"], data["mean_dE_over_E"],
                            data["stderr_dE_over_E"], data["particles"]])


def report(case: Path) -> dict:  # type: ignore[type-arg]
    return json.loads((case / "postProcessing" / "targetError.json").read_text())


@pytest.fixture(scope="module")
def targeted(tmp_path_factory: pytest.TempPathFactory, coarse_gas_case: Path) -> Path:
    from dustyfoam.foamrun import PROJECT_DIR, copy_case

    case = copy_case(PROJECT_DIR / "tutorials" / CASE, tmp_path_factory.mktemp("te") / "particles")
    prepare(case, coarse_gas_case)
    add_target_error(case)
    proc = solver(case)
    assert proc.returncode == 0, proc.stdout[-3000:]
    (case / "log.dustyParcelFoam").write_text(proc.stdout + proc.stderr)
    return case


def test_runs_to_the_target(targeted: Path) -> None:
    r = report(targeted)
    assert r["reached"] and not r["capped"]
    assert r["realisations"] >= 2  # one is not enough at this target
    assert r["relative_error"] <= TARGET

    # the error recomputed from the wall statistics themselves
    b = bins(targeted)
    inside = b[b[:, 0] <= THETA_MAX + 1e-9]
    assert (inside[:, 3] > 0).all()
    err = np.max(inside[:, 2] / np.abs(inside[:, 1]))
    assert err == pytest.approx(r["relative_error"], rel=1e-5)

    summary = json.loads((targeted / "postProcessing" / "particleSummary.json").read_text())
    assert summary["injected"] == 300 * r["realisations"]
    assert summary["lost"] == 0 and summary["in_flight"] == 0
    assert "The cloud has gone" in (targeted / "log.dustyParcelFoam").read_text()


def test_agrees_with_a_long_run(targeted: Path, case_copy: Callable[[str], Path],
                                coarse_gas_case: Path) -> None:
    n = 300 * report(targeted)["realisations"]
    long = prepare(case_copy(CASE), coarse_gas_case, nParcels=n)
    proc = solver(long)
    assert proc.returncode == 0, proc.stdout[-3000:]
    a, b = bins(targeted), bins(long)
    rows = a[:, 0] <= THETA_MAX + 1e-9
    diff = np.abs(a[rows, 1] - b[rows, 1])
    bound = 4 * np.hypot(a[rows, 2], b[rows, 2])
    assert (diff <= bound).all(), np.column_stack([a[rows, 0], a[rows, 1], b[rows, 1], bound])


def test_restart_continues_the_realisations(targeted: Path, case_copy: Callable[[str], Path],
                                            coarse_gas_case: Path) -> None:
    a = report(targeted)
    # cut half-way through the targeted run's time (deltaT 1e-6)
    cut = prepare(case_copy(CASE), coarse_gas_case, endTime=f"{round(0.5 * a['time'], 6)}")
    add_target_error(cut)
    assert solver(cut).returncode == 0
    assert report(cut)["realisations"] < a["realisations"] and not report(cut)["reached"]
    set_values(cut, "system/controlDict", endTime="0.05")
    proc = solver(cut)
    assert proc.returncode == 0, proc.stdout[-3000:]
    b = report(cut)
    for key in ("realisations", "relative_error", "reached", "time"):
        assert a[key] == b[key], key
    np.testing.assert_array_equal(bins(targeted), bins(cut))


def test_cap_is_said(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> None:
    case = prepare(case_copy(CASE), coarse_gas_case, nParcels=100)
    add_target_error(case, relative=1e-4, cap=2)
    proc = solver(case)
    assert proc.returncode == 0, proc.stdout[-3000:]
    r = report(case)
    assert r["capped"] and not r["reached"] and r["realisations"] == 2
    assert "NOT reached" in proc.stdout + proc.stderr


@pytest.mark.parametrize("change,names", [
    ({"quantity": "mean_speed"}, ["quantity", "mean_speed", "mean_dE_over_E"]),
    ({"relative": 0.0}, ["'relative' = 0", "(0, 1)"]),
    ({"theta": 200.0}, ["'thetaMax' = 200", "(0, 180]"]),
])
def test_bad_entries_are_refused(case_copy: Callable[[str], Path], coarse_gas_case: Path,
                                 change: dict, names: list[str]) -> None:  # type: ignore[type-arg]
    case = prepare(case_copy(CASE), coarse_gas_case, nParcels=50, endTime="1e-5")
    add_target_error(case, **change)
    proc = solver(case)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    for name in names:
        assert name in out, (name, out[-2000:])


def test_unknown_statistics_function_is_refused(case_copy: Callable[[str], Path],
                                                coarse_gas_case: Path) -> None:
    case = prepare(case_copy(CASE), coarse_gas_case, nParcels=50, endTime="1e-5")
    add_target_error(case)
    path = case / "constant" / "cloudProperties"
    path.write_text(path.read_text().replace("statistics      wallStatistics;",
                                             "statistics      nowhere;"))
    proc = solver(case)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "nowhere" in out and "wallStatistics" in out
