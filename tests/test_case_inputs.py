"""Inputs and restarts that once gave wrong results with exit status 0.

Each test runs what a user runs (the tutorial's Allrun, the solver, the
post-processing) on a changed case and checks that the run either gives the
new, right result or stops with a message naming what is wrong, with every
earlier result intact:

- edit and rerun: Allrun starts afresh, so an edited scenario is run anew;
  ``-resume`` continues, and a restart whose inputs changed is refused,
  naming each changed entry (``dustyParcelFoam -newParameters`` overrides);
- a written (complete) time whose cloud state, or its wall-statistics block,
  is missing is refused, never restarted from zero;
- appended CSVs hold no duplicated rows after a kill and restart;
- the gas import checks before it writes: a truncated or NaN field, an
  unconverged gas, a particle case with results; no stale 0/rho survives;
- the particle step never runs or writes the gas case (gasCase "." and a gas
  case without a summary are refused);
- the summary does not read the injection state (it was quadratic in it);
- unknown cloudParameters entries, absurd sizes, a deltaT that jumps over the
  mesh, fewer than one real particle per parcel, an endless shape sampler, a
  solver that had nothing to do.
"""

from __future__ import annotations

import json
import os
import shutil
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


def set_entries(case: Path, file: str, **entries: str) -> None:
    set_values(case, file, **entries)


def allrun(case: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PWD=str(case))
    return subprocess.run(["./Allrun", "-no-pictures", *args], cwd=case, env=env,
                          capture_output=True, text=True, timeout=600)


def solver(case: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PWD=str(case))
    return subprocess.run(["dustyParcelFoam", *args], cwd=case, env=env, capture_output=True,
                          text=True, timeout=600)


def results(case: Path) -> dict[str, bytes]:
    out: dict[str, bytes] = {}
    for t in P.time_dirs(case):
        if float(t) > 0:
            for f in (case / t).rglob("*"):
                if f.is_file():
                    out[str(f.relative_to(case))] = f.read_bytes()
    return out


@pytest.fixture
def case(case_copy: Callable[[str], Path], coarse_gas_case: Path) -> Path:
    c = case_copy(CASE)
    set_entries(c, "constant/cloudParameters", gasCase=f'"{coarse_gas_case}"', nParcels="400")
    set_entries(c, "system/controlDict", endTime=END, writeInterval="1e-4")
    return c


@pytest.fixture
def finished(case: Path) -> Path:
    proc = allrun(case)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return case


# ------------------------------------------------------------ edit and rerun

def test_edited_scenario_is_run_anew(finished: Path) -> None:
    before = json.loads((finished / "postProcessing" / "particleSummary.json").read_text())
    set_entries(finished, "constant/cloudParameters", nParcels="300")
    proc = allrun(finished)
    assert proc.returncode == 0, proc.stderr[-3000:]
    after = json.loads((finished / "postProcessing" / "particleSummary.json").read_text())
    assert before["injected"] == 400 and after["injected"] == 300


def test_resume_with_changed_inputs_is_refused(finished: Path) -> None:
    set_entries(finished, "system/controlDict", endTime="0.0003")
    set_entries(finished, "constant/cloudParameters",
                sizeDistribution="{ type lognormal; mostProbable 10e-6; sigma 1.2; }")
    before = results(finished)
    proc = allrun(finished, "-resume")
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "sizeDistribution" in out and "-newParameters" in out, out[-3000:]
    assert results(finished) == before

    proc = solver(finished, "-newParameters")
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert "Continuing time 0.0002 with new inputs" in proc.stdout


def test_resume_unchanged_continues(finished: Path) -> None:
    set_entries(finished, "system/controlDict", endTime="0.0003")
    proc = allrun(finished, "-resume")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert P.read_counters(finished)["injected"] == 400
    assert (finished / "postProcessing" / "particleSummary" / "0.0003.json").is_file()


def test_resume_with_nothing_to_do_fails(finished: Path) -> None:
    proc = allrun(finished, "-resume")
    assert proc.returncode != 0
    assert "no time step" in proc.stderr, proc.stderr[-2000:]


def test_bad_edit_keeps_the_result(finished: Path) -> None:
    before = results(finished)
    set_entries(finished, "constant/cloudParameters", density="-1")
    proc = allrun(finished)
    assert proc.returncode != 0 and "density" in proc.stdout + proc.stderr
    assert results(finished) == before


# ------------------------------------------------------------ restarts

@pytest.mark.parametrize("damage", ["no state", "no cloud function sums"])
def test_complete_time_without_state_is_refused(finished: Path, damage: str) -> None:
    state = finished / END / "uniform" / "lagrangian" / "cloud" / "cloudState"
    if damage == "no state":
        state.unlink()
    else:
        text = state.read_text()
        start = text.index("cloudFunctions")
        depth = 0
        for i in range(text.index("{", start), len(text)):
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            if depth == 0:
                break
        state.write_text(text[:start] + text[i + 1:])
    set_entries(finished, "system/controlDict", endTime="0.0003")
    proc = solver(finished)
    assert proc.returncode != 0
    assert "cannot continue from it" in proc.stdout + proc.stderr


def test_appended_csv_rows_not_duplicated(case_copy: Callable[[str], Path]) -> None:
    """The cooling box restarted from an earlier time: the CSVs equal the uninterrupted run's."""
    box = case_copy("validation/homogeneousCooling")
    set_entries(box, "constant/caseParameters", nWrites="3")
    run(["./Allrun"], cwd=box)
    full = {n: (box / "postProcessing" / n).read_text() for n in ("granularTemperature.csv", "cloudMomentum.csv")}
    times = [t for t in P.time_dirs(box) if float(t) > 0]
    assert len(times) >= 2
    shutil.rmtree(box / times[-1])  # as if killed after the last but one write
    run(["dustyParcelFoam"], cwd=box, log="dustyParcelFoam.restart")
    for name, text in full.items():
        again = (box / "postProcessing" / name).read_text()
        assert again == text, name
        t = [line.split(",")[0] for line in again.splitlines()[1:]]
        assert len(t) == len(set(t)) > 10


# ------------------------------------------------------------ the gas import

@pytest.fixture
def gas(tmp_path: Path, coarse_gas_case: Path) -> Path:
    g = tmp_path / "gas"
    shutil.copytree(coarse_gas_case, g, ignore=shutil.ignore_patterns("processor*", "*.lock"))
    return g


def _latest(g: Path) -> Path:
    return g / [t for t in P.time_dirs(g) if float(t) > 0][-1]


def _import(case: Path, g: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["python", "-m", "dustyfoam.particles", "import-gas", str(g), ".", *args],
                          cwd=case, capture_output=True, text=True)


@pytest.mark.parametrize("damage", ["truncated", "nan", "unconverged"])
def test_gas_import_checks_before_it_writes(case: Path, gas: Path, damage: str) -> None:
    assert _import(case, gas).returncode == 0
    zero = {f.name: f.read_bytes() for f in (case / "0").iterdir()}
    mesh = (case / "constant" / "polyMesh" / "points").read_bytes()
    if damage == "truncated":
        f = _latest(gas) / "T"
        f.write_bytes(f.read_bytes()[: len(f.read_bytes()) // 2])
    elif damage == "nan":
        from foamlib import FoamFieldFile

        ff = FoamFieldFile(_latest(gas) / "p")
        v = np.asarray(ff.internal_field, dtype=float).copy()
        v[10] = np.nan
        ff.internal_field = v
    else:
        s = gas / "postProcessing" / "gasSummary.json"
        d = json.loads(s.read_text())
        d["converged"] = False
        s.write_text(json.dumps(d))
    proc = _import(case, gas)
    assert proc.returncode != 0
    assert {"truncated": "gas field", "nan": "not finite", "unconverged": "converged: false"}[damage] in proc.stderr
    assert {f.name: f.read_bytes() for f in (case / "0").iterdir()} == zero
    assert (case / "constant" / "polyMesh" / "points").read_bytes() == mesh
    if damage == "unconverged":
        assert _import(case, gas, "--allow-unconverged").returncode == 0


def test_gas_import_removes_a_stale_rho(case: Path, gas: Path) -> None:
    rho = _latest(gas) / "rho"
    if not rho.is_file():  # a gas written without rho: give it one (values irrelevant here)
        rho.write_text((_latest(gas) / "T").read_text().replace("object      T;", "object      rho;"))
    assert _import(case, gas).returncode == 0
    assert (case / "0" / "rho").is_file()
    (_latest(gas) / "rho").unlink()
    assert _import(case, gas).returncode == 0
    assert not (case / "0" / "rho").exists()


def test_gas_import_refuses_a_case_with_results(finished: Path, coarse_gas_case: Path) -> None:
    before = results(finished)
    proc = _import(finished, coarse_gas_case)
    assert proc.returncode != 0 and "Allclean" in proc.stderr
    assert results(finished) == before


def test_particle_step_never_runs_the_gas_case(case: Path, tmp_path: Path) -> None:
    set_entries(case, "constant/cloudParameters", gasCase='"."')
    proc = allrun(case)
    assert proc.returncode != 0 and "particle case itself" in proc.stderr, proc.stderr[-2000:]

    unrun = tmp_path / "unrunGas"
    shutil.copytree(Path(os.environ["DUSTYFOAM_DIR"]) / "tutorials" / "cylinderM3" / "gas", unrun,
                    ignore=shutil.ignore_patterns("log.*", "processor*", "postProcessing"))
    before = sorted(p.name for p in unrun.rglob("*"))
    set_entries(case, "constant/cloudParameters", gasCase=f'"{unrun}"')
    proc = allrun(case)
    assert proc.returncode != 0 and "never runs or writes the gas case" in proc.stderr
    assert sorted(p.name for p in unrun.rglob("*")) == before


def test_summary_does_not_read_the_injection_state(case: Path) -> None:
    """Mid-injection with 10^5 parcels: the summary needs only the counters and the wall CSVs."""
    set_entries(case, "constant/cloudParameters", nParcels="100000", volumeFraction="1e-3")
    set_entries(case, "system/controlDict", endTime="1e-4")
    proc = allrun(case)
    assert proc.returncode == 0, proc.stderr[-3000:]
    state = case / "0.0001" / "uniform" / "lagrangian" / "cloud" / "cloudState"
    assert "doneRuns" in state.read_text()
    state.unlink()
    summary = P.summary(case)
    c = P.read_counters(case)
    assert summary["injected"] == c["injected"] and 0 < c["injected"] < 100000


# ------------------------------------------------------------ scenario entries

def test_unknown_cloud_parameter_is_refused(case: Path) -> None:
    with open(case / "constant" / "cloudParameters", "a") as f:
        f.write("shapeFraction { prism 1; }\n")
    proc = allrun(case)
    assert proc.returncode != 0
    assert "'shapeFraction'" in proc.stderr and "'shapeFractions'" in proc.stderr


def test_particles_larger_than_the_domain_refused(finished: Path) -> None:
    before = results(finished)
    set_entries(finished, "constant/cloudParameters",
                sizeDistribution="{ type lognormal; mostProbable 10e-6; sigma 100; }")
    proc = allrun(finished)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "maxParticleSize" in out and "sizeDistribution" in out
    assert results(finished) == before


def test_fewer_than_one_particle_per_parcel_is_warned_on_the_terminal(case: Path) -> None:
    set_entries(case, "constant/cloudParameters", nParcels="1000000")
    set_entries(case, "system/controlDict", endTime="2e-6")
    proc = allrun(case)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "real particles per parcel (< 1)" in proc.stderr


def test_deltaT_jumping_over_the_mesh_is_refused(case: Path) -> None:
    set_entries(case, "system/controlDict", deltaT="1e-4")
    proc = allrun(case)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "deltaT" in out and "jump over the mesh" in out


def test_endless_ratio_sampler_is_refused(case_copy: Callable[[str], Path]) -> None:
    rb = case_copy("reboundStatistics")
    run(["foamDictionary", "system/reboundStatisticsDict", "-entry", "population/ratioStandardDeviation",
         "-set", "1e6"], cwd=rb)
    env = dict(os.environ, PWD=str(rb))
    proc = subprocess.run(["reboundStatistics", "-nTrials", "100"], cwd=rb, env=env, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode != 0 and "ratioStandardDeviation" in proc.stdout + proc.stderr


def test_parallel_script_says_what_failed(case: Path) -> None:
    """A decomposition that does not multiply to the number of domains: decomposePar's message shown."""
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        "numberOfSubdomains 3;\nmethod simple;\ncoeffs { n (2 1 1); }\n"
    )
    env = dict(os.environ, PWD=str(case))
    proc = subprocess.run(["./Allrun-parallel", "-no-pictures"], cwd=case, env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode != 0
    assert "log.decomposePar" in proc.stderr and "FATAL" in proc.stderr, proc.stderr[-3000:]


def test_paraview_shows_gas_and_parcels_in_one_reader(finished: Path) -> None:
    """particles/case.foam with the reader's defaults: the frozen gas and the parcels at each time."""
    import pyvista as pv

    reader = pv.OpenFOAMReader(str(finished / "case.foam"))
    later = [t for t in reader.time_values if t > 0]
    assert len(later) >= 2
    for t in later:
        reader.set_active_time_value(t)
        mesh = reader.read()
        cells = mesh["internalMesh"].cell_data
        for name in ("U", "p", "T", "Ma"):
            assert name in cells, (t, name, list(cells.keys()))
        assert float(np.max(cells["Ma"])) > 3.0
    # the gas is linked, not copied, into the written times
    assert (finished / later_name(finished) / "U").is_symlink()
    assert mesh["lagrangian"]["cloud"].n_points > 0


def later_name(case: Path) -> str:
    return [t for t in P.time_dirs(case) if float(t) > 0][-1]
