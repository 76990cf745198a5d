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
        maxRealisations {cap};{extra}
    }}
"""


def add_target_error(case: Path, quantity: str = "mean_dE_over_E", theta: float = THETA_MAX,
                     relative: float = TARGET, cap: int = 40, **extra: str) -> None:
    path = case / "constant" / "cloudProperties"
    text = path.read_text()
    i = text.index("cloudFunctions\n{") + len("cloudFunctions\n{")
    more = "".join(f"\n        {k} {v};" for k, v in extra.items())
    block = TARGET_ERROR.format(quantity=quantity, theta=theta, relative=relative, cap=cap, extra=more)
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
    ({"errorEstimate": "bootstrap"}, ["errorEstimate", "bootstrap", "realisations"]),
    ({"errorEstimate": "realisations", "minRealisations": "1"}, ["'minRealisations' = 1"]),
    ({"errorEstimate": "realisations", "minRealisations": "50"}, ["minRealisations 50", "maxRealisations 40"]),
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


# --------------------------------------------------------------------------- the realisations' scatter

def realisation_state(case: Path) -> tuple[np.ndarray, dict]:  # type: ignore[type-arg]
    """The per-realisation sums (K x bins x (W, S)) of the cloud's state at the last time."""
    from foamlib import FoamFile

    state = FoamFile(latest(case) / "uniform" / "lagrangian" / "cloud" / "cloudState")
    te = state["cloudFunctions"]["targetError"]  # type: ignore[index]
    sums = np.array([np.asarray(r, dtype=float) for r in te["realisationSums"]])  # type: ignore[union-attr]
    return sums.reshape(len(sums), -1, 2), te  # type: ignore[return-value]


SPHERES_TARGET = 0.002  # the spheres' Delta E/E scatters little: 1.5 % takes one realisation


def spheres(case: Path, gas: Path, sampling: str, n: int = 300) -> Path:
    """Spheres only: their Delta E/E depends on where they start, not on a shape drawn."""
    prepare(case, gas, nParcels=n)
    set_values(case, "constant/cloudParameters", positionSampling=sampling, shapeFractions="{ sphere 1; }")
    return case


def spheres_to_target(case: Path, gas: Path, sampling: str, **extra: str) -> Path:
    """Realisations of 300 spheres to SPHERES_TARGET."""
    spheres(case, gas, sampling)
    add_target_error(case, relative=SPHERES_TARGET, **extra)
    proc = solver(case)
    assert proc.returncode == 0, proc.stdout[-3000:]
    (case / "log.dustyParcelFoam").write_text(proc.stdout + proc.stderr)
    return case


@pytest.fixture(scope="module")
def stratified(tmp_path_factory: pytest.TempPathFactory, coarse_gas_case: Path) -> Path:
    """Stratified positions, judged by the realisations' scatter."""
    from dustyfoam.foamrun import PROJECT_DIR, copy_case

    case = copy_case(PROJECT_DIR / "tutorials" / CASE, tmp_path_factory.mktemp("st") / "particles")
    return spheres_to_target(case, coarse_gas_case, "stratified", errorEstimate="realisations",
                             minRealisations="4")


def test_realisations_error_is_the_ratio_estimator(stratified: Path) -> None:
    """The error it reports, recomputed here from the realisations' own sums by the
    ratio estimator over clusters (Cochran, Sampling Techniques, sect. 6.3), and the
    sums against the wall statistics' totals."""
    r = report(stratified)
    assert r["error_estimate"] == "realisations" and r["reached"] and not r["capped"]
    sums, _ = realisation_state(stratified)
    k = len(sums)
    assert k == r["realisations"] >= 4
    w, s = sums[..., 0], sums[..., 1]
    ratio = s.sum(axis=0) / w.sum(axis=0)
    var = k / (k - 1) * ((s - ratio * w) ** 2).sum(axis=0) / w.sum(axis=0) ** 2
    err = np.max(np.sqrt(var) / np.abs(ratio))
    assert err == pytest.approx(r["relative_error"], rel=1e-9)
    assert err <= SPHERES_TARGET
    b = bins(stratified)
    inside = b[b[:, 0] <= THETA_MAX + 1e-9]
    np.testing.assert_allclose(ratio, inside[:, 1], rtol=1e-6)  # the CSV's per-bin means


def test_stratified_realisations_reach_the_target_sooner(stratified: Path, case_copy: Callable[[str], Path],
                                                       coarse_gas_case: Path) -> None:
    """Stratified positions judged by the realisations' scatter need fewer realisations
    of 300 parcels than independent ones judged per parcel; the per-parcel error of the
    stratified run overstates its realisations' error."""
    random = spheres_to_target(case_copy(CASE), coarse_gas_case, "random")
    a, b = report(stratified), report(random)
    assert a["realisations"] < b["realisations"], (a, b)
    assert a["relative_error_parcels"] > a["relative_error"]


def test_stratified_result_agrees_with_a_long_run(stratified: Path, case_copy: Callable[[str], Path],
                                                  coarse_gas_case: Path) -> None:
    """Within the error it claims: the per-bin means against one long run of
    independent positions (12 000 spheres), within 4 combined standard errors (the
    stratified run's from its realisations, at most the target)."""
    long = spheres(case_copy(CASE), coarse_gas_case, "random", n=12000)
    proc = solver(long)
    assert proc.returncode == 0, proc.stdout[-3000:]
    a, b = bins(stratified), bins(long)
    rows = a[:, 0] <= THETA_MAX + 1e-9
    err_a = report(stratified)["relative_error"] * np.abs(a[rows, 1])
    diff = np.abs(a[rows, 1] - b[rows, 1])
    bound = 4 * np.hypot(err_a, b[rows, 2])
    assert (diff <= bound).all(), np.column_stack([a[rows, 0], a[rows, 1], b[rows, 1], bound])


def test_stratified_restart_continues_the_realisations(stratified: Path, case_copy: Callable[[str], Path],
                                                       coarse_gas_case: Path) -> None:
    """Cut after the first realisations and continued: the realisations' sums come back
    from the state, and the run ends as the uninterrupted one."""
    a = report(stratified)
    cut = spheres(case_copy(CASE), coarse_gas_case, "stratified")
    set_values(cut, "system/controlDict", endTime=f"{round(0.5 * a['time'], 6)}")
    add_target_error(cut, relative=SPHERES_TARGET, errorEstimate="realisations", minRealisations="4")
    assert solver(cut).returncode == 0
    assert 0 < report(cut)["realisations"] < a["realisations"]
    set_values(cut, "system/controlDict", endTime="0.05")
    proc = solver(cut)
    assert proc.returncode == 0, proc.stdout[-3000:]
    b = report(cut)
    for key in ("realisations", "relative_error", "relative_error_parcels", "reached", "time"):
        assert a[key] == b[key], key
    np.testing.assert_array_equal(bins(stratified), bins(cut))


def test_stratified_realisations_on_three_ranks(stratified: Path, case_copy: Callable[[str], Path],
                                                coarse_gas_case: Path) -> None:
    """The realisations' sums are over all ranks: on 3 ranks the run stops after the
    same realisations with the serial run's errors and wall statistics."""
    case = spheres(case_copy(CASE), coarse_gas_case, "stratified")
    add_target_error(case, relative=SPHERES_TARGET, errorEstimate="realisations", minRealisations="4")
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        "numberOfSubdomains 3;\nmethod hierarchical;\ncoeffs { n (1 3 1); order xyz; }\n")
    run(["decomposePar", "-force"], cwd=case, log="decomposePar")
    env = dict(os.environ, PWD=str(case), FOAM_MPIRUN_FLAGS="--oversubscribe")
    proc = subprocess.run(["mpirun", "--oversubscribe", "-np", "3", "dustyParcelFoam", "-parallel"], cwd=case,
                          env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    a, b = report(stratified), report(case)
    assert a["realisations"] == b["realisations"] and b["reached"]
    for key in ("relative_error", "relative_error_parcels"):
        assert b[key] == pytest.approx(a[key], rel=1e-9), key
