"""A study reuses a finished particle run only if it was made with the same
inputs: entries, parcels, the gas solution and the particle tutorial
(dustyfoam.studies.run_scenario); the rebound study of the claims table only
for the same trials, seed, reading and dictionaries (dustyfoam.claims.run_rebound).

The particle solver is replaced by a stand-in that writes a finished summary,
so these tests count the runs without running the cloud.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from dustyfoam import studies as S


@pytest.fixture
def runs(monkeypatch: pytest.MonkeyPatch) -> list[Path]:
    """Replace ./Allrun of a scenario by a stand-in; return the cases it ran in."""
    made: list[Path] = []
    real = S._foam

    def fake(args: list[str], cwd: Path) -> None:
        if args[0] != "./Allrun":
            real(args, cwd)
            return
        (cwd / "postProcessing").mkdir(exist_ok=True)
        (cwd / "postProcessing" / "particleSummary.json").write_text(json.dumps({"dE_over_E_incoming": 0.1}))
        made.append(cwd)

    monkeypatch.setattr(S, "_foam", fake)
    return made


def _gas(folder: Path, iterations: int) -> Path:
    (folder / "postProcessing").mkdir(parents=True, exist_ok=True)
    (folder / "postProcessing" / "gasSummary.json").write_text(
        json.dumps({"level": "coarse", "iterations": iterations, "cd": 1.2389})
    )
    return folder


def test_a_finished_run_is_reused_only_with_the_same_inputs(tmp_path: Path, runs: list[Path]) -> None:
    gas = _gas(tmp_path / "gas", 940)
    out = tmp_path / "runs"
    s = S.Scenario("spheres", {"volumeFraction": "1e-4"}, properties=S.seed_properties(3))
    S.run_scenario(s, gas, out, 40)
    S.run_scenario(s, gas, out, 40)
    assert len(runs) == 1  # the same inputs: reused

    S.run_scenario(s, gas, out, 80)
    assert len(runs) == 2  # other parcels

    S.run_scenario(S.Scenario("spheres", {"volumeFraction": "1e-3"}, properties=S.seed_properties(3)), gas, out, 80)
    assert len(runs) == 3  # an edited entry

    _gas(gas, 1260)  # the gas case run again (another level, another answer)
    S.run_scenario(S.Scenario("spheres", {"volumeFraction": "1e-3"}, properties=S.seed_properties(3)), gas, out, 80)
    assert len(runs) == 4

    S.run_scenario(S.Scenario("spheres", {"volumeFraction": "1e-3"}, properties=S.seed_properties(4)), gas, out, 80)
    assert len(runs) == 5  # another seed
    record = json.loads((out / "spheres" / "postProcessing" / S.SCENARIO_RECORD).read_text())
    assert record["parcels"] == 80 and record["gas_summary"]["iterations"] == 1260


def test_a_run_without_a_record_is_not_trusted(tmp_path: Path, runs: list[Path]) -> None:
    """A finished case of an earlier version (no record) is run again, not reused."""
    gas = _gas(tmp_path / "gas", 940)
    out = tmp_path / "runs"
    s = S.Scenario("prisms", {"shapeFractions": "{ prism 1; }"})
    S.run_scenario(s, gas, out, 40)
    (out / "prisms" / "postProcessing" / S.SCENARIO_RECORD).unlink()
    S.run_scenario(s, gas, out, 40)
    assert len(runs) == 2


def test_rebound_study_reused_only_for_the_same_trials(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from dustyfoam import claims as C

    calls: list[list[str]] = []

    def fake_run(args: list[str], cwd: Path, **kwargs: object) -> None:
        calls.append(args)
        result = Path(cwd) / "postProcessing" / "reboundStatistics"
        result.mkdir(parents=True, exist_ok=True)
        (result / "summary.csv").write_text("x\n")

    monkeypatch.setattr(C.subprocess, "run", fake_run)
    monkeypatch.setattr(C, "_set", lambda case, name, pairs: None)
    reading = C.READINGS["default"]
    C.run_rebound(reading, 1, 1000, tmp_path)
    C.run_rebound(reading, 1, 1000, tmp_path)
    assert len(calls) == 1
    C.run_rebound(reading, 1, 2000, tmp_path)
    assert len(calls) == 2
    assert "2000" in calls[-1]


def test_a_rebuilt_solver_runs_again(tmp_path: Path, runs: list[Path], monkeypatch: pytest.MonkeyPatch) -> None:
    gas = _gas(tmp_path / "gas", 940)
    s = S.Scenario("spheres", {})
    S.run_scenario(s, gas, tmp_path / "runs", 40)
    monkeypatch.setattr(S, "build_fingerprint", lambda: "another build")
    S.run_scenario(s, gas, tmp_path / "runs", 40)
    assert len(runs) == 2
    S.run_scenario(s, gas, tmp_path / "runs", 40)
    assert len(runs) == 2


def test_an_interrupted_run_continues_only_with_the_same_inputs(tmp_path: Path, runs: list[Path],
                                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """A run stopped before its summary (killed, the machine stopped) continues from its
    written times (Allrun -resume) when asked again with the same record; with other
    inputs, or after a failed continuation, it is run anew."""
    gas = _gas(tmp_path / "gas", 940)
    out = tmp_path / "runs"
    s = S.Scenario("spheres", {"volumeFraction": "1e-4"}, properties=S.seed_properties(3))
    fake = S._foam
    calls: list[list[str]] = []

    def interrupted(args: list[str], cwd: Path) -> None:
        if args[0] == "./Allrun":
            calls.append(args)
            raise KeyboardInterrupt  # stopped while the solver runs
        fake(args, cwd)

    def recorded(args: list[str], cwd: Path) -> None:
        if args[0] == "./Allrun":
            calls.append(args)
        fake(args, cwd)

    monkeypatch.setattr(S, "_foam", interrupted)
    with pytest.raises(KeyboardInterrupt):
        S.run_scenario(s, gas, out, 40)
    case = out / "spheres"
    assert (case / S.PENDING_RECORD).is_file() and not (case / "postProcessing" / S.SCENARIO_RECORD).exists()

    # the interrupted attempt ran 100 s (its solver log last changed then)
    started = json.loads((case / S.WALL_TIME_PENDING).read_text())["started"]
    (case / "log.dustyParcelFoam").write_text("Time = 1e-05\n")
    os.utime(case / "log.dustyParcelFoam", (started + 100, started + 100))

    monkeypatch.setattr(S, "_foam", recorded)
    S.run_scenario(s, gas, out, 40)
    assert calls[-1] == ["./Allrun", "-resume", "-no-pictures"] and len(runs) == 1
    wall = float((case / "postProcessing" / "wallTime.txt").read_text())
    assert 100 <= wall < 150 and not (case / S.WALL_TIME_PENDING).exists()  # both attempts
    assert not (case / S.PENDING_RECORD).exists()
    assert json.loads((case / "postProcessing" / S.SCENARIO_RECORD).read_text())["parcels"] == 40
    S.run_scenario(s, gas, out, 40)
    assert len(calls) == 2 and len(runs) == 1  # finished: reused

    # interrupted again, asked with other parcels: run anew
    monkeypatch.setattr(S, "_foam", interrupted)
    with pytest.raises(KeyboardInterrupt):
        S.run_scenario(s, gas, out, 80)
    monkeypatch.setattr(S, "_foam", recorded)
    S.run_scenario(s, gas, out, 160)
    assert calls[-1] == ["./Allrun", "-no-pictures"] and len(runs) == 2

    # interrupted, then the continuation fails (e.g. its last time is unreadable): run anew
    monkeypatch.setattr(S, "_foam", interrupted)
    with pytest.raises(KeyboardInterrupt):
        S.run_scenario(s, gas, out, 320)

    def resume_fails(args: list[str], cwd: Path) -> None:
        if args[:2] == ["./Allrun", "-resume"]:
            calls.append(args)
            raise RuntimeError("./Allrun -resume failed")
        recorded(args, cwd)

    monkeypatch.setattr(S, "_foam", resume_fails)
    S.run_scenario(s, gas, out, 320)
    assert calls[-2][:2] == ["./Allrun", "-resume"] and calls[-1] == ["./Allrun", "-no-pictures"]
    assert len(runs) == 3
