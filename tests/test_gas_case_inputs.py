"""Inputs of the gas case steps that need no solver run: the wall patch's name, the stop criterion's reference.

- The wall patch is ``cylinder`` unless caseParameters (``wallPatch``) or the
  body mesh's record (mesh.json ``body/wall``) names another; both naming
  different ones is refused by name.
- A level with ``steadyReference`` in system/levelControls gets it as the
  solutionChange function object's entry ``reference`` (the file
  ``steadyReference`` that system/monitors includes); a level without gets
  none; a bad value is refused by name.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest
from dustyfoam.gas import GasCaseError, change_reference, required_patches, wall_patch, write_change_reference

GAS = "cylinderM3/gas"


def _record(case: Path, level: str = "medium", wall: str | None = None) -> None:
    record: dict = {"level": level, "domain": {}}
    if wall is not None:
        record["body"] = {"wall": wall}
    (case / "mesh.json").write_text(json.dumps(record))


def _set(case: Path, file: str, entry: str, value: str) -> None:
    subprocess.run(["foamDictionary", file, "-entry", entry, "-set", value], cwd=case, check=True, capture_output=True)


# --- the wall patch


def test_wall_patch_defaults_to_cylinder(case_copy) -> None:
    case = case_copy(GAS)
    assert wall_patch(case) == "cylinder"  # no mesh.json yet
    _record(case)
    assert wall_patch(case) == "cylinder"
    assert required_patches(case)["cylinder"] == "wall"


def test_wall_patch_from_the_body_mesh_record(case_copy) -> None:
    case = case_copy(GAS)
    _record(case, wall="body")
    assert wall_patch(case) == "body"
    patches = required_patches(case)
    assert patches["body"] == "wall" and "cylinder" not in patches
    assert set(patches) == {"inlet", "outlet", "body", "frontAndBack"}


def test_wall_patch_from_case_parameters(case_copy) -> None:
    case = case_copy(GAS)
    params = case / "constant" / "caseParameters"
    params.write_text(params.read_text() + "\nwallPatch   nose;\n")
    assert wall_patch(case) == "nose"
    _record(case, wall="nose")
    assert wall_patch(case) == "nose"
    _record(case, wall="body")
    with pytest.raises(GasCaseError, match="'wallPatch' = 'nose'.*'body'"):
        wall_patch(case)


# --- the stop criterion's reference


def test_change_reference_written_for_a_level_that_has_one(case_copy) -> None:
    case = case_copy(GAS)
    _record(case, level="medium")
    assert write_change_reference(case) == pytest.approx(1e-2)  # the tutorial's medium
    # system/monitors includes it in the stop criterion's dictionary
    proc = subprocess.run(
        ["foamDictionary", "system/controlDict", "-entry", "functions/steadyState/reference", "-value"],
        cwd=case, capture_output=True, text=True, env=os.environ | {"PWD": str(case)},
    )
    assert proc.returncode == 0, proc.stderr
    assert float(proc.stdout.split()[-1]) == pytest.approx(1e-2)

    _record(case, level="xcoarse")
    assert change_reference(case) is None  # xcoarse counts from its own largest change
    assert write_change_reference(case) is None
    assert not (case / "steadyReference").exists()  # the medium one is gone


def test_bad_change_reference_refused(case_copy) -> None:
    case = case_copy(GAS)
    _record(case, level="medium")
    _set(case, "system/levelControls", "medium/steadyReference", "-1")
    with pytest.raises(GasCaseError, match="'medium/steadyReference' = '-1'.*positive"):
        write_change_reference(case)


# --- a rerun never answers with the earlier run


def _earlier_run(case: Path) -> None:
    """The traces of an earlier run: a solver log, a time, a summary."""
    (case / "log.dustyCentralFoam").write_text("earlier run\n")
    (case / "940").mkdir()
    (case / "postProcessing").mkdir(exist_ok=True)
    (case / "postProcessing" / "gasSummary.json").write_text('{"iterations": 940}')


def test_allrun_starts_afresh(case_copy) -> None:
    """RunFunctions skip a step whose log exists: Allrun.pre removes the earlier run first."""
    case = case_copy(GAS)
    _earlier_run(case)
    proc = subprocess.run(["./Allrun.pre", "-level", "xcoarse"], cwd=case, capture_output=True, text=True,
                          env=os.environ | {"PWD": str(case)})
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert not (case / "log.dustyCentralFoam").exists() and not (case / "940").exists()
    assert not (case / "postProcessing" / "gasSummary.json").exists()
    assert (case / "constant" / "polyMesh" / "faces").is_file()  # meshed anew


def test_bad_input_loses_no_earlier_run(case_copy) -> None:
    """A refused input stops Allrun.pre before anything of the earlier run is removed."""
    case = case_copy(GAS)
    _earlier_run(case)
    _set(case, "constant/caseParameters", "pInf", "-853")
    proc = subprocess.run(["./Allrun.pre"], cwd=case, capture_output=True, text=True,
                          env=os.environ | {"PWD": str(case)})
    assert proc.returncode != 0
    assert "pInf" in proc.stdout + proc.stderr
    assert (case / "log.dustyCentralFoam").read_text() == "earlier run\n" and (case / "940").is_dir()
