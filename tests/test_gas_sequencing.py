"""The gas case beyond coarse: grid sequencing, the cache's safety, the medium level.

Fast tests (no solver run) check what is refused, by name: unknown levels, a
sequencing source of another free stream, geometry or an unconverged one, and
cache entries recorded for other parameters; and that a failed run leaves the
cache's converged entries alone. The slow tests run (once, then cached in
build/test-cache) medium sequenced from coarse and medium cold from Billig's
shock.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

from dustyfoam import gascase
from dustyfoam.gas import GasCaseError, check_source, grid_study, richardson, solver_log
from dustyfoam.gascase import GasCacheError, ensure_gas_case, entry_name

GAS = "cylinderM3/gas"


def summary(case: Path) -> dict:
    return json.loads((case / "postProcessing" / "gasSummary.json").read_text())


def _meshed(case: Path, level: str = "xcoarse") -> Path:
    """A case with mesh.json (dustyfoam-mesh only; no OpenFOAM mesh)."""
    subprocess.run(["dustyfoam-mesh", "-level", level], cwd=case, check=True, capture_output=True)
    return case


def _fake_converged(case: Path) -> Path:
    out = case / "postProcessing" / "gasSummary.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"converged": True}))
    return case


def _set(case: Path, entry: str, value: str) -> None:
    subprocess.run(
        ["foamDictionary", "constant/caseParameters", "-entry", entry, "-set", value],
        cwd=case, check=True, capture_output=True,
    )


# --- refused by name


def test_unknown_level_refused_by_the_cache() -> None:
    proc = subprocess.run(
        ["python", "-m", "dustyfoam.gascase", "path", "-level", "superfine"], capture_output=True, text=True
    )
    assert proc.returncode != 0
    assert "unknown gas level 'superfine'" in proc.stderr
    with pytest.raises(GasCacheError, match="'superfine'"):
        entry_name("superfine", False, False)


def test_source_of_another_free_stream_refused(case_copy, tmp_path: Path) -> None:
    case = _meshed(case_copy(GAS))
    other = _fake_converged(_meshed(gascase.copy_case(case, tmp_path / "other")))
    _set(other, "TInf", "100")
    with pytest.raises(GasCaseError, match="'TInf' = 100"):
        check_source(case, other)


def test_source_of_another_geometry_refused(case_copy, tmp_path: Path) -> None:
    case = _meshed(case_copy(GAS))
    other = _fake_converged(_meshed(gascase.copy_case(case, tmp_path / "other")))
    record = json.loads((other / "mesh.json").read_text())
    record["domain"]["upstream"] = 2.0
    (other / "mesh.json").write_text(json.dumps(record))
    with pytest.raises(GasCaseError, match="'upstream'"):
        check_source(case, other)


def test_unconverged_source_refused(case_copy, tmp_path: Path) -> None:
    case = _meshed(case_copy(GAS))
    other = _meshed(gascase.copy_case(case, tmp_path / "other"))
    with pytest.raises(GasCaseError, match="not a converged run"):
        check_source(case, other)


def test_rebuilt_solver_is_another_cache_entry(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The entry's hash covers the gas solver's build: another dustyCentralFoam is another entry."""
    monkeypatch.setenv("FOAM_USER_APPBIN", str(tmp_path))
    solver = tmp_path / "dustyCentralFoam"
    solver.write_bytes(b"one build")
    first = entry_name("coarse", False, False)
    solver.write_bytes(b"another build")
    assert entry_name("coarse", False, False) != first
    solver.write_bytes(b"one build")
    assert entry_name("coarse", False, False) == first


def test_cache_entry_of_other_parameters_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(gascase, "CACHE_DIR", tmp_path)
    name = entry_name("coarse", False, False)
    entry = _fake_converged(tmp_path / name)
    record = gascase._record("coarse", False, False, gascase.GAS_TUTORIAL)
    record["caseParameters"]["TInf"] = 100.0
    (entry / "cacheEntry.json").write_text(json.dumps(record))
    with pytest.raises(GasCacheError, match=f"{name}.*'TInf' = 100"):
        ensure_gas_case("coarse")
    record = gascase._record("coarse", False, False, gascase.GAS_TUTORIAL)
    record["level"] = "medium"
    (entry / "cacheEntry.json").write_text(json.dumps(record))
    with pytest.raises(GasCacheError, match="'level' = 'medium'"):
        ensure_gas_case("coarse")


def test_failed_run_leaves_converged_entries_alone(
    case_copy, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    cache = tmp_path / "cache"
    monkeypatch.setattr(gascase, "CACHE_DIR", cache)
    case = case_copy(GAS)
    # A converged entry of these inputs is used as it is (never rerun) ...
    name = entry_name("xcoarse", False, False, case)
    entry = _fake_converged(cache / name)
    (entry / "cacheEntry.json").write_text(json.dumps(gascase._record("xcoarse", False, False, case)))
    before = (entry / "postProcessing" / "gasSummary.json").read_text()
    assert ensure_gas_case("xcoarse", tutorial=case) == entry
    # ... and a run that fails (capped at 20 iterations: no steady state) creates
    # no entry of its own and touches none
    subprocess.run(
        ["foamDictionary", "system/controlDict", "-entry", "endTime", "-set", "20"],
        cwd=case, check=True, capture_output=True,
    )
    with pytest.raises(RuntimeError, match="failed|did not converge"):
        ensure_gas_case("xcoarse", tutorial=case)
    failed = [p.name for p in cache.iterdir() if p.name.endswith(".failed")]
    assert len(failed) == 1
    assert not (cache / failed[0].removesuffix(".failed") / "postProcessing").exists()
    assert (entry / "postProcessing" / "gasSummary.json").read_text() == before


def test_cold_allrun_option_and_unknown_option(case_copy) -> None:
    case = case_copy(GAS)
    proc = subprocess.run(["./Allrun", "-level", "medium", "-hot"], cwd=case, capture_output=True, text=True)
    assert proc.returncode != 0
    assert "unknown option '-hot'" in proc.stderr


# --- the time integration per level (system/levelControls)


def test_level_controls_cover_every_level(project_dir: Path) -> None:
    """Every mesh level has its Courant number and update; xcoarse stock, coarse and finer LU-SGS."""
    from dustyfoam.mesh import LEVELS

    controls = project_dir / "tutorials" / GAS / "system" / "levelControls"

    def value(entry: str) -> str:
        return subprocess.run(
            ["foamDictionary", str(controls), "-entry", entry, "-value"], check=True, capture_output=True, text=True
        ).stdout.strip()

    def found(entry: str) -> bool:
        return subprocess.run(["foamDictionary", str(controls), "-entry", entry], capture_output=True).returncode == 0

    for level in LEVELS:
        co = float(value(f"{level}/maxCo"))
        coeffs = [float(c) for c in value(f"{level}/multiStage/coeffs").strip("()").split()]
        assert coeffs[-1] == 1.0 and co > 0, level
        if level == "xcoarse":
            assert coeffs == [1.0] and co == 0.2 and not found(f"{level}/LUSGS"), level  # stock, as before
        else:
            assert coeffs == [1.0] and found(f"{level}/LUSGS"), level  # the implicit step
            assert float(value(f"{level}/LUSGS/omega")) == 1.0 and co >= 30, level


def test_bad_stage_coefficients_refused(tmp_path: Path) -> None:
    """dustyCentralFoam names the entry and the rule (FatalIOError) for decreasing coefficients."""
    source = ensure_gas_case("xcoarse")
    case = tmp_path / "case"
    shutil.copytree(source, case, symlinks=True)  # with its mesh and fields
    subprocess.run(
        ["foamDictionary", "system/fvSolution", "-entry", "multiStage/coeffs", "-set", "(0.5 0.3 1)"],
        cwd=case, check=True, capture_output=True,
    )
    proc = subprocess.run(["dustyCentralFoam"], cwd=case, capture_output=True, text=True)
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    assert "entry 'coeffs'" in out and "fvSolution" in out and "increase" in out


def _lusgs_case(tmp_path: Path, lusgs: str, coeffs: str = "(1)") -> Path:
    """The converged xcoarse case, restarted from its Billig start with an LU-SGS entry."""
    source = ensure_gas_case("xcoarse")
    case = tmp_path / "case"
    shutil.copytree(source, case, symlinks=True)
    for t in case.iterdir():
        if t.is_dir() and t.name.replace(".", "").isdigit() and float(t.name) > 0:
            shutil.rmtree(t)
    shutil.rmtree(case / "postProcessing")
    (case / "timeIntegration").write_text(f"maxCo 100;\nmultiStage {{ coeffs {coeffs}; }}\nLUSGS {lusgs}\n")
    return case


@pytest.mark.parametrize(
    ("lusgs", "coeffs", "message"),
    [("{ omega 0.5; }", "(1)", "entry 'omega'"), ("{ omega 1; }", "(0.5 1)", "one stage")],
)
def test_bad_lusgs_entries_refused(tmp_path: Path, lusgs: str, coeffs: str, message: str) -> None:
    """dustyCentralFoam refuses omega < 1 and LU-SGS with stages, naming the entry (FatalIOError)."""
    case = _lusgs_case(tmp_path, lusgs, coeffs)
    proc = subprocess.run(["dustyCentralFoam"], cwd=case, capture_output=True, text=True)
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    assert message in out and "fvSolution" in out


@pytest.mark.slow
def test_lusgs_gives_the_explicit_answer_faster(tmp_path: Path) -> None:
    """LU-SGS from Billig's shock on xcoarse: the stock steady state within 0.1 %, at a tenth of the iterations.

    The implicit step solves the same discrete residual (rhoCentralFoam's
    fluxes, viscous terms and conduction), so the steady states agree to the
    explicit run's own convergence (it stopped at its shock-capturing floor).
    """
    explicit = summary(ensure_gas_case("xcoarse"))
    case = _lusgs_case(tmp_path, "{ omega 1; }")
    with open(case / "log.dustyCentralFoam", "w") as log:
        subprocess.run(["dustyCentralFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT, check=True)
    subprocess.run(["python", "-m", "dustyfoam.gas", "summary"], cwd=case, check=True, capture_output=True)
    implicit = summary(case)
    assert implicit["converged"]
    assert "LUSGS: implicit pseudo-time step" in solver_log(case).read_text()
    assert implicit["iterations"] < explicit["iterations"] / 4
    for key in ("standoff_m", "p_stag_Pa", "cd", "q_stag_W_m2", "T_peak_K"):
        assert implicit[key] == pytest.approx(explicit[key], rel=1e-3), key


# --- grid-study arithmetic


def test_richardson_recovers_a_second_order_sequence() -> None:
    exact, c = 1.2, 0.01
    f = [exact + c * h**2 for h in (4.0, 2.0, 1.0)]
    g = richardson(*f)
    assert g["order"] == pytest.approx(2.0, rel=1e-12)
    assert g["extrapolated"] == pytest.approx(exact, rel=1e-12)
    assert g["gci_fine"] == pytest.approx(1.25 * abs((f[2] - f[1]) / f[2]) / 3, rel=1e-12)
    assert richardson(1.0, 2.0, 1.5)["behaviour"] == "oscillatory"


def test_grid_study_needs_one_ratio() -> None:
    s = {"level": "coarse", "cells": 1, "iterations": 1, "converged": True, "p_pitot_Pa": 1, "standoff_billig_m": 1}
    with pytest.raises(GasCaseError, match="not three consecutive levels"):
        grid_study([dict(s, level="coarse"), dict(s, level="medium"), dict(s, level="paper")])


# --- the medium level (slow: minutes, then cached)


@pytest.fixture(scope="module")
def medium_case() -> Path:
    return ensure_gas_case("medium")


@pytest.mark.slow  # medium sequenced from coarse: ~100 CPU s once, then cached
def test_medium_converges(medium_case: Path) -> None:
    s = summary(medium_case)
    assert s["converged"], "stopped by the iteration cap, not by the steady-state criterion"
    assert s["level"] == "medium" and s["start"] == "coarse"
    assert s["Pr"] == pytest.approx(0.71)
    assert 6.1e-3 <= s["standoff_m"] <= 6.8e-3
    assert s["p_stag_Pa"] == pytest.approx(s["p_pitot_Pa"], rel=0.005)
    assert s["q_stag_W_m2"] < 0
    log = solver_log(medium_case).read_text()
    assert "steady state reached" in log
    assert "LUSGS: implicit pseudo-time step" in log  # levelControls: the implicit step on medium


@pytest.mark.slow  # medium cold: ~140 CPU s once, then cached
def test_sequenced_medium_agrees_with_cold_medium(medium_case: Path) -> None:
    cold = summary(ensure_gas_case("medium", cold=True))
    seq = summary(medium_case)
    assert cold["start"] == "billig"
    for key in ("standoff_m", "p_stag_Pa", "cd", "q_stag_W_m2"):
        assert seq[key] == pytest.approx(cold[key], rel=0.002), key
