"""Bad input, table-driven: every entry's refusal message.

Every row sets one entry of a case or model dictionary to something illegal
(missing, wrong type, out of range, an unknown name) and runs the case's own
command. Each must stop with a non-zero exit status and a message naming the
entry (and the allowed range where there is one), and nothing may be written
over an existing result: the cylinder particle rows start from a finished
run, whose result files must be byte-identical afterwards.

Rows already in tests/test_cylinder_particles.py (negative d, unknown wall or
collision model, density 0, alpha_p = 1, sigma = 1, b/a = 1.2, missing gas
time) are not repeated; the gas case's own rows are in test_gas_cylinder.py
(negative T_inf, unknown level) and here (the other free-stream entries).
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from dustyfoam.foamrun import PROJECT_DIR, copy_case, run
from dustyfoam.particles import time_dirs

REMOVE = None  # value of a row that removes the entry


@dataclass(frozen=True)
class Row:
    id: str
    file: str  # relative to the case
    entry: str  # foamDictionary entry path (a/b for sub-dictionaries)
    value: str | None  # None: remove the entry
    names: tuple[str, ...]  # all must appear in the output
    also: tuple[tuple[str, str], ...] = ()  # further (entry, value) of the same file


def _set_one(case: Path, file: str, entry: str, value: str | None) -> None:
    path = case / file
    if path.name == "cloudProperties":
        # edited as text: foamDictionary cannot expand its
        # #include "$FOAM_CASE/..." outside a run
        text = path.read_text()
        *scopes, key = entry.split("/")
        indent = "    " * len(scopes)
        pattern = re.compile(
            rf"^{indent}{re.escape(key)}\s+[^\n]*[;}}][ \t]*(//[^\n]*)?$", re.M
        )
        new = "" if value is None else f"{indent}{key} {value};"
        if pattern.search(text):
            text = pattern.sub(lambda _: new, text, count=1)
        else:
            assert not scopes and value is not None, entry
            text += f"\n{new}\n"
        path.write_text(text)
        return
    args = ["foamDictionary", file, "-entry", entry]
    args += ["-remove"] if value is None else ["-set", value]
    run(args, cwd=case)


def _set(case: Path, row: Row) -> None:
    for entry, value in row.also:
        _set_one(case, row.file, entry, value)
    _set_one(case, row.file, row.entry, row.value)


def _checksums(case: Path) -> dict[str, str]:
    """sha256 of every result file: time directories after 0, postProcessing."""
    out: dict[str, str] = {}
    roots = [case / t for t in time_dirs(case) if float(t) > 0] + [case / "postProcessing"]
    for root in roots:
        for f in sorted(root.rglob("*")):
            if f.is_file():
                out[str(f.relative_to(case))] = hashlib.sha256(f.read_bytes()).hexdigest()
    return out


def _output(case: Path, proc: subprocess.CompletedProcess[str]) -> str:
    return "".join(p.read_text() for p in sorted(case.glob("log.*"))) + proc.stdout + proc.stderr


# ---------------------------------------------------------------- the cylinder particle case

CP = "constant/cloudParameters"
CPROPS = "constant/cloudProperties"

CYLINDER_ROWS = [
    # missing
    Row("density missing", CP, "density", REMOVE, ("density",)),
    Row("nParcels missing", CP, "nParcels", REMOVE, ("nParcels",)),
    Row("volumeFraction missing", CP, "volumeFraction", REMOVE, ("volumeFraction",)),
    Row("sizeDistribution d missing", CP, "sizeDistribution/d", REMOVE, ("'d'",)),
    Row("restitution e missing", CP, "restitution", "{ mu 0.9; }", ("'e'",),
        also=(("wallInteraction", "restitution"),)),
    Row("gasCase missing", CP, "gasCase", REMOVE, ("gasCase",)),
    # wrong type
    Row("density a word", CP, "density", "heavy", ("density",)),
    Row("nParcels not an integer", CP, "nParcels", "1.5", ("nParcels",)),
    Row("volumeFraction a list", CP, "volumeFraction", "(1 2)", ("volumeFraction",)),
    Row("shape fraction a word", CP, "shapeFractions", "{ sphere many; }", ("sphere",)),
    # out of range
    Row("density negative", CP, "density", "-2650", ("'density' = -2650", "out of range (0,")),
    Row("nParcels zero", CP, "nParcels", "0", ("nParcels",)),
    Row("volumeFraction negative", CP, "volumeFraction", "-1e-4", ("volumeFraction", "(0, 1)")),
    Row("volumeFraction above 1", CP, "volumeFraction", "2", ("volumeFraction", "(0, 1)")),
    Row("cloudLength negative", CP, "cloudLength", "-0.1", ("length",)),
    Row("cloudWidth zero", CP, "cloudWidth", "0", ("width",)),
    Row("d zero", CP, "sizeDistribution", "{ type fixed; d 0; }", ("entry 'd' = 0", "> 0")),
    Row("mostProbable negative", CP, "sizeDistribution",
        "{ type lognormal; mostProbable -1e-5; sigma 1.2; }", ("mostProbable",)),
    Row("sigma below 1", CP, "sizeDistribution",
        "{ type lognormal; mostProbable 1e-5; sigma 0.5; }", ("sigma", "> 1")),
    Row("unknown size distribution", CP, "sizeDistribution", "{ type gaussian; d 1e-5; }", ("gaussian",)),
    Row("bByA zero", CP, "bByA", "0", ("bByA",)),
    Row("cByB above 1", CP, "cByB", "1.5", ("cByB",)),
    Row("shape fraction negative", CP, "shapeFractions", "{ sphere -1; }", ("sphere",)),
    Row("unknown shape", CP, "shapeFractions", "{ cube 1; }", ("cube",)),
    Row("unknown ratio distribution", CP, "ratioDistribution", "uniform", ("ratioDistribution",)),
    Row("restitution e negative", CP, "restitution", "{ e -0.1; mu 0.9; }", ("'e' = -0.1", "[0, 1]"),
        also=(("wallInteraction", "restitution"),)),
    Row("restitution mu above 1", CP, "restitution", "{ e 0.5; mu 1.5; }", ("'mu' = 1.5", "[0, 1]"),
        also=(("wallInteraction", "restitution"),)),
    Row("binWidth zero", CP, "binWidth", "0", ("binWidth",)),
    Row("binWidth above 180", CP, "binWidth", "200", ("binWidth",)),
    Row("gasCase not a case", CP, "gasCase", '"/nonexistent/gas"', ("/nonexistent/gas",)),
    Row("maxCo zero", CPROPS, "maxCo", "0", ("maxCo", "(0, 10]")),
    Row("maxCo above 10", CPROPS, "maxCo", "11", ("maxCo", "(0, 10]")),
    Row("maxSubSteps zero", CPROPS, "maxSubSteps", "0", ("maxSubSteps",)),
    Row("unknown drag", CPROPS, "drag", "{ type magic; }", ("magic",)),
    Row("unknown lift", CPROPS, "lift", "{ type wings; }", ("wings",)),
    Row("unknown torque", CPROPS, "torque", "{ type spinny; }", ("spinny",)),
    Row("unknown injection", CPROPS, "injectionModel", "teleport", ("teleport",)),
    Row("unknown inflow patch", CPROPS, "patchInflowCoeffs/inflowPatch", "nowhere", ("nowhere",)),
    Row("unknown statistics patch", CPROPS, "cloudFunctions/wallStatistics/patches", "(nowhere)", ("nowhere",)),
    Row("unknown gas interpolation", CP, "interpolation", "spline", ("spline",)),
    Row("rebound A negative", CP, "rebound", "{ normalRestitution lashkov; A -0.1; n 0.61; }",
        ("'A'",)),
    Row("rebound unknown friction", CP, "rebound", "{ friction sticky; }", ("sticky",)),
    Row("dsmc apn above 1", CP, "apn", "1.5", ("apn",), also=(("collisionModel", "dsmc"),)),
    Row("dsmc apt below -1", CP, "apt", "-2", ("apt",), also=(("collisionModel", "dsmc"),)),
    Row("dsmc maxCourant negative", CPROPS, "dsmcCoeffs/maxCourant", "-0.5", ("maxCourant", "-0.5"),
        also=(("collisionModel", "dsmc"),)),
]


@pytest.fixture(scope="module")
def finished_cylinder(tmp_path_factory: pytest.TempPathFactory, coarse_gas_case: Path) -> Path:
    """A finished short particle run: the result that bad input must not touch."""
    case = copy_case(PROJECT_DIR / "tutorials" / "cylinderM3" / "particles",
                     tmp_path_factory.mktemp("bad") / "particles")
    run(["foamDictionary", CP, "-entry", "gasCase", "-set", f'"{coarse_gas_case}"'], cwd=case)
    run(["foamDictionary", CP, "-entry", "nParcels", "-set", "200"], cwd=case)
    run(["foamDictionary", "system/controlDict", "-entry", "endTime", "-set", "1e-4"], cwd=case)
    run(["./Allrun", "-no-pictures"], cwd=case)
    assert (case / "1e-04").is_dir() or (case / "0.0001").is_dir()
    return case


@pytest.mark.parametrize("row", CYLINDER_ROWS, ids=[r.id for r in CYLINDER_ROWS])
def test_cylinder_bad_entry(row: Row, finished_cylinder: Path, tmp_path: Path) -> None:
    case = tmp_path / "particles"
    shutil.copytree(finished_cylinder, case, symlinks=True)
    for log in case.glob("log.*"):
        log.unlink()  # runApplication skips a step whose log exists
    before = _checksums(case)
    _set(case, row)
    env = dict(os.environ, PWD=str(case))
    proc = subprocess.run(["./Allrun", "-no-pictures"], cwd=case, env=env,
                          capture_output=True, text=True, timeout=300)
    out = _output(case, proc)
    assert proc.returncode != 0, (row.id, out[-2000:])
    for name in row.names:
        assert name in out, (row.id, name, out[-2500:])
    assert _checksums(case) == before, f"{row.id}: an existing result was changed"


# ---------------------------------------------------------------- particleRelaxation

CASE_P = "constant/caseParameters"
RELAXATION_ROWS = [
    Row("relaxation d missing", CASE_P, "d", REMOVE, ("'d'",)),
    Row("relaxation d negative", CASE_P, "d", "-1e-5", ("entry 'd' = -1e-05", "> 0")),
    # rho_p reaches the cloud as cloudBlockCoeffs/density: named so, with the file
    Row("relaxation rho_p zero", CASE_P, "rho_p", "0", ("'density' = 0", "cloudBlockCoeffs")),
    Row("relaxation rho_p a word", CASE_P, "rho_p", "sand", ("rho_p",)),
    Row("relaxation nParcels zero", CASE_P, "nParcels", "0", ("nParcels",)),
    Row("relaxation unknown drag", CASE_P, "drag", "magic", ("magic",)),
    Row("relaxation unknown shape", CASE_P, "shapeFractions", "{ cube 1; }", ("cube",)),
    Row("relaxation T negative", CASE_P, "T", "-88.7", ("gas field T", "not positive")),
    Row("relaxation maxCo above 10", CASE_P, "maxCo", "20", ("maxCo", "(0, 10]")),
    Row("relaxation deltaT negative", CASE_P, "deltaT", "-1e-5", ("deltaT", "> 0")),
]


@pytest.mark.parametrize("row", RELAXATION_ROWS, ids=[r.id for r in RELAXATION_ROWS])
def test_relaxation_bad_entry(row: Row, case_copy: Callable[[str], Path]) -> None:
    case = case_copy("validation/particleRelaxation")
    _set(case, row)
    env = dict(os.environ, PWD=str(case))
    proc = subprocess.run(["./Allrun"], cwd=case, env=env, capture_output=True, text=True, timeout=300)
    out = _output(case, proc)
    assert proc.returncode != 0, (row.id, out[-2000:])
    for name in row.names:
        assert name in out, (row.id, name, out[-2500:])
    assert not (case / "postProcessing" / "parcelHistory.csv").exists()


# ---------------------------------------------------------------- the rebound dictionary

RD = "system/reboundStatisticsDict"
REBOUND_ROWS = [
    Row("speed negative", RD, "speed", "-100", ("speed",)),
    Row("speed missing", RD, "speed", REMOVE, ("speed",)),
    Row("alpha1 above 90", RD, "alpha1", "(30 95)", ("alpha1", "90")),
    Row("alpha1 zero", RD, "alpha1", "(0)", ("alpha1",)),
    Row("nTrials zero", RD, "nTrials", "0", ("nTrials",)),
    Row("nTrials a word", RD, "nTrials", "many", ("nTrials",)),
    Row("population a negative", RD, "population/a", "-5e-6", ("'a'",)),
    Row("population unknown shape", RD, "population/fractions", "{ cube 1; }", ("cube",)),
    Row("ratioMax above 1", RD, "population/ratioMax", "1.5", ("ratioMax",)),
    Row("A negative", RD, "rebound/A", "-0.1", ("'A'",)),
    Row("unknown restitution law", RD, "rebound/normalRestitution", "bouncy", ("bouncy",)),
    Row("constant an above 1", RD, "rebound", "{ normalRestitution constant; an 1.5; }", ("an",)),
    Row("tolerance zero", RD, "rebound/tolerance", "0", ("tolerance",)),
    Row("maxContacts zero", RD, "rebound/maxContacts", "0", ("maxContacts",)),
    Row("unknown friction law", RD, "rebound/friction", "sticky", ("sticky",)),
]


@pytest.mark.parametrize("row", REBOUND_ROWS, ids=[r.id for r in REBOUND_ROWS])
def test_rebound_bad_entry(row: Row, case_copy: Callable[[str], Path]) -> None:
    case = case_copy("reboundStatistics")
    run(["foamDictionary", RD, "-entry", "nTrials", "-set", "100"], cwd=case)
    run(["reboundStatistics", "-nTrials", "100"], cwd=case, log="reboundStatistics.good")
    out_dir = case / "postProcessing" / "reboundStatistics"
    before = _checksums(case)
    assert before
    _set(case, row)
    env = dict(os.environ, PWD=str(case))
    proc = subprocess.run(["reboundStatistics"], cwd=case, env=env, capture_output=True,
                          text=True, timeout=120)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, (row.id, out[-2000:])
    for name in row.names:
        assert name in out, (row.id, name, out[-2500:])
    assert _checksums(case) == before and out_dir.is_dir(), f"{row.id}: the result was changed"


# ---------------------------------------------------------------- the gas case

GAS_ROWS = [
    Row("gas pInf negative", CASE_P, "pInf", "-853", ("pInf",)),
    Row("gas Uinf missing", CASE_P, "Uinf", REMOVE, ("Uinf",)),
    Row("gas D zero", CASE_P, "D", "0", ("'D'",)),
    Row("gas gamma 1", CASE_P, "gamma", "1", ("gamma",)),
    Row("gas Tw a word", CASE_P, "Tw", "hot", ("Tw",)),
]


@pytest.mark.parametrize("row", GAS_ROWS, ids=[r.id for r in GAS_ROWS])
def test_gas_bad_entry(row: Row, case_copy: Callable[[str], Path]) -> None:
    case = case_copy("cylinderM3/gas")
    _set(case, row)
    env = dict(os.environ, PWD=str(case))
    proc = subprocess.run(["./Allrun"], cwd=case, env=env, capture_output=True, text=True, timeout=300)
    out = _output(case, proc)
    assert proc.returncode != 0, (row.id, out[-2000:])
    for name in row.names:
        assert name in out, (row.id, name, out[-2500:])
    assert not (case / "constant" / "polyMesh").exists()
