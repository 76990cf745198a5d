"""``python -m dustyfoam set``: entries edited as text, documentation kept.

- every entry of each tutorial's scenario file, set in turn on a copy:
  the file differs from the original in that value only (one line), the
  comments and the column of a trailing comment are kept, and the value is
  read back at full precision;
- through the command line: what OpenFOAM reads (``foamDictionary
  -expand`` of the dictionaries that ``#include`` the scenario file, the
  derived ``#eval`` values) follows the change;
- unknown entries (with the nearest name), computed entries and malformed
  values are refused and the file is left as it was;
- the text editor's own rules: nested ``a/b`` entries, the last of
  duplicate keywords, keywords with parentheses, a change of kind between
  a value and a sub-dictionary.
"""

from __future__ import annotations

import difflib
import math
import re
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path

import pytest
from foamlib import FoamFile

from dustyfoam import dictedit
from dustyfoam.foamrun import PROJECT_DIR, copy_case, run

TUTORIALS = PROJECT_DIR / "tutorials"

#: The files users edit to change a scenario: (case, dictionary)
SCENARIO_FILES = [
    ("cylinderM3/particles", "constant/cloudParameters"),
    ("cylinderM3/gas", "constant/caseParameters"),
    ("validation/particleRelaxation", "constant/caseParameters"),
    ("validation/homogeneousCooling", "constant/caseParameters"),
    ("reboundStatistics", "system/reboundStatisticsDict"),
]


def leaves(entries: list[dictedit.Entry], prefix: str = "") -> Iterator[tuple[str, dictedit.Entry]]:
    """(a/b path, entry) of every primitive entry, sub-dictionaries walked."""
    for e in entries:
        if e.keyword == "FoamFile":
            continue
        path = f"{prefix}{e.keyword}"
        if e.is_dict:
            yield from leaves(e.children or [], path + "/")
        else:
            yield path, e


def new_value(old: str) -> str:
    """A different value of the same kind, with more digits than foamDictionary keeps."""
    try:
        x = float(old)
    except ValueError:
        pass
    else:
        return repr(x * 1.000000123456789 + 1.234567890123e-7) if x != 0 else "1.234567890123e-7"
    if old.startswith("("):
        return "(1.234567890123 0 -7)"
    if old.startswith('"'):
        return '"../some/other/place"'
    return old + "Other"


def changed_lines(before: str, after: str) -> list[tuple[str, str]]:
    """(old line, new line) pairs of the lines that differ (same number of lines)."""
    a, b = before.splitlines(), after.splitlines()
    assert len(a) == len(b), "".join(difflib.unified_diff(a, b, lineterm="\n"))
    return [(x, y) for x, y in zip(a, b) if x != y]


def comment_column(line: str) -> int:
    return line.find("//")


@pytest.mark.parametrize("case, name", SCENARIO_FILES, ids=[c for c, _ in SCENARIO_FILES])
def test_every_entry_changes_one_value_only(case: str, name: str) -> None:
    original = (TUTORIALS / case / name).read_text()
    paths = list(leaves(dictedit.parse(original)))
    assert len(paths) >= 6
    for path, entry in paths:
        old = original[entry.value_start:entry.value_end].strip()
        if any(d in old for d in dictedit.COMPUTED) or old.startswith("$"):
            continue
        value = new_value(old)
        edited = dictedit.set_entry(original, path, value)
        lines = changed_lines(original, edited)
        assert len(lines) == 1, (path, lines)
        before, after = lines[0]
        # the line is the old one with the value's text replaced, spacing aside
        squeeze = lambda s: re.sub(r"\s+", " ", s)  # noqa: E731
        assert squeeze(after) == squeeze(before.replace(old, value, 1)), (path, before, after)
        # a trailing comment keeps its column where the value leaves room
        if "//" in before and len(value) <= len(old):
            assert comment_column(after) == comment_column(before), (path, before, after)
        assert dictedit.get_entry(edited, path) == value
        if re.fullmatch(r"[-+0-9.eE]+", value):
            # full precision, as foamlib (an independent parser) reads it
            parsed = _foamlib_value(edited, path)
            assert float(parsed) == float(value), (path, parsed, value)


def _foamlib_value(text: str, path: str) -> object:
    """An entry's value as foamlib parses it (a second, independent parser)."""
    from foamlib._files._parsing import ParsedFile

    return ParsedFile(text.encode())[tuple(path.split("/"))]


def set_cli(case: Path, name: str, *pairs: str, check: bool = True) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run(["python", "-m", "dustyfoam", "set", str(case), name, *pairs],
                          capture_output=True, text=True)
    if check:
        assert proc.returncode == 0, proc.stderr
    return proc


def expand(case: Path, name: str, entry: str) -> str:
    """What OpenFOAM reads: one entry of ``foamDictionary -expand`` (6 digits)."""
    out = run(["foamDictionary", "-case", ".", "-expand", name], cwd=case)
    return dictedit.get_entry(out.stdout, entry)


def test_cloud_parameters_reach_cloud_properties(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "cylinderM3" / "particles", tmp_path / "particles")
    # the Allrun copies the gas case's parameters; cloudProperties includes both
    shutil.copy(TUTORIALS / "cylinderM3" / "gas" / "constant" / "caseParameters", case / "constant")
    before = (case / "constant" / "cloudParameters").read_text()
    proc = set_cli(case, "constant/cloudParameters", "shapeFractions", "{ prism 1; }",
                   "volumeFraction", "1.2345678901e-3", "sizeDistribution/sigma", "1.000001",
                   "cloudLength", "0.05")
    assert "shapeFractions: { sphere 1; } -> { prism 1; }" in proc.stdout
    after = (case / "constant" / "cloudParameters").read_text()
    assert len(changed_lines(before, after)) == 4
    assert "// alpha_p_inf" in after and "1e-7 there" in after  # comments kept
    assert "1.2345678901e-3" in after and "1.000001" in after  # digits kept
    cloud = "constant/cloudProperties"
    assert float(expand(case, cloud, "patchInflowCoeffs/volumeFraction")) == pytest.approx(1.2345678901e-3, rel=1e-5)
    fractions = expand(case, cloud, "patchInflowCoeffs/shapes/fractions")
    assert "prism" in fractions and "sphere" not in fractions
    # a derived value of cloudProperties follows (cloudX0 = -2.5 D - L)
    assert float(expand(case, cloud, "cloudX0")) == pytest.approx(-2.5 * 0.02 - 0.05)


def test_gas_parameters_reach_derived_values(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "cylinderM3" / "gas", tmp_path / "gas")
    set_cli(case, "caseParameters", "gamma", "1.3", "R", "296.8", "Uinf", "612.5")
    derived = "constant/derivedParameters"
    assert float(expand(case, derived, "Cp")) == pytest.approx(1.3 * 296.8 / 0.3, rel=5e-6)
    assert float(expand(case, derived, "molWeight")) == pytest.approx(8314.46261815324 / 296.8, rel=5e-6)
    assert expand(case, derived, "UinfVector").split() == ["(", "612.5", "0", "0", ")"]


@pytest.mark.parametrize("case", ["particleRelaxation", "homogeneousCooling"])
def test_validation_gamma_reaches_thermo(tmp_path: Path, case: str) -> None:
    path = copy_case(TUTORIALS / "validation" / case, tmp_path / case)
    text = (path / "constant" / "caseParameters").read_text()
    assert "#eval" not in text, "derived values belong in constant/derivedParameters"
    set_cli(path, "caseParameters", "gamma", "1.6667", "R", "208.13")
    cp = float(expand(path, "constant/thermophysicalProperties", "mixture/thermodynamics/Cp"))
    assert cp == pytest.approx(1.6667 * 208.13 / 0.6667, rel=5e-6)


def test_cooling_coefficient_reaches_dsmc(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "validation" / "homogeneousCooling", tmp_path / "hc")
    set_cli(case, "constant/caseParameters", "a_pn", "0.812345678")
    assert float(expand(case, "constant/cloudProperties", "dsmcCoeffs/apn")) == pytest.approx(0.812345678, rel=5e-6)


def test_rebound_dictionary_nested_entry(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "reboundStatistics", tmp_path / "rs")
    set_cli(case, "system/reboundStatisticsDict", "nTrials", "1000", "rebound/A", "0.03",
            "population/fractions", "{ prism 1; }")
    name = "system/reboundStatisticsDict"
    assert expand(case, name, "nTrials") == "1000"
    assert float(expand(case, name, "rebound/A")) == pytest.approx(0.03)
    fractions = expand(case, name, "population/fractions")
    assert "prism" in fractions and "ellipsoid" not in fractions


@pytest.mark.parametrize(
    "pairs, message",
    [
        (["volumeFractio", "1e-3"], "unknown entry 'volumeFractio'"),
        (["volumeFractio", "1e-3"], "did you mean 'volumeFraction'"),
        (["sizeDistribution/sigmaa", "1.5"], "no 'sigmaa' in sizeDistribution"),
        (["nParcels", "10; x 2"], "malformed value"),
        (["nParcels", "(1 2"], "malformed value"),
        (["nParcels"], "pairs"),
        (["nParcels", "100", "bogus", "1"], "unknown entry 'bogus'"),
    ],
)
def test_refusals_leave_the_file(tmp_path: Path, pairs: list[str], message: str) -> None:
    case = copy_case(TUTORIALS / "cylinderM3" / "particles", tmp_path / "particles")
    before = (case / "constant" / "cloudParameters").read_text()
    proc = set_cli(case, "cloudParameters", *pairs, check=False)
    assert proc.returncode != 0
    assert message in proc.stderr, proc.stderr
    assert (case / "constant" / "cloudParameters").read_text() == before


def test_computed_entry_refused() -> None:
    text = 'a 1; b #eval "2*$a"; c { d #calc "1+1"; }\n'
    for path in ("b", "c/d"):
        with pytest.raises(dictedit.DictEditError, match="computed"):
            dictedit.set_entry(text, path, "3")
    text = (TUTORIALS / "cylinderM3" / "gas" / "constant" / "derivedParameters").read_text()
    with pytest.raises(dictedit.DictEditError, match="computed"):
        dictedit.set_entry(text, "Cp", "1005")


def test_text_editor_rules() -> None:
    text = (
        "/* header { not an entry; } */\n"
        "#include \"other\"\n"
        "a  1;   // one\n"
        "div(phi,U)  Gauss linear;  // a keyword with parentheses\n"
        "s { x 1; y { z 2; } }\n"
        "w  \"a;b\";  // a string holding ';'\n"
        "a  5;   // the last occurrence is the one read\n"
        "m  { $s }\n"
    )
    assert dictedit.get_entry(text, "a") == "5"
    assert dictedit.get_entry(text, "div(phi,U)") == "Gauss linear"
    assert dictedit.get_entry(text, "s/y/z") == "2"
    assert dictedit.get_entry(text, "w") == '"a;b"'
    t = dictedit.set_entry(text, "a", "6.02214076e23")
    assert "a  1;   // one" in t and "a  6.02214076e23; // the last" in t
    t = dictedit.set_entry(text, "s/y/z", "(1 2 3)")
    assert "s { x 1; y { z (1 2 3); } }" in t
    # a change of kind: value -> sub-dictionary and back
    t = dictedit.set_entry(text, "div(phi,U)", "{ type linear; }")
    assert "div(phi,U)  { type linear; } // a keyword" in t
    t = dictedit.set_entry(t, "div(phi,U)", "upwind")
    assert "div(phi,U)  upwind;" in t
    with pytest.raises(dictedit.DictEditError, match="not a sub-dictionary"):
        dictedit.set_entry(text, "a/b", "1")
    with pytest.raises(dictedit.DictEditError, match="unknown entry 'header'"):
        dictedit.set_entry(text, "header", "1")


def test_remove_entry_keeps_the_rest() -> None:
    text = (
        "a 1;\n"
        "s\n{\n    x 1;    // the x\n    f { type g; }\n    y 2;\n}\n"
        "b 3; c 4;\n"
    )
    t = dictedit.remove_entry(text, "s/f")
    assert t == "a 1;\ns\n{\n    x 1;    // the x\n    y 2;\n}\nb 3; c 4;\n"
    assert dictedit.remove_entry(t, "s/x") == "a 1;\ns\n{\n    y 2;\n}\nb 3; c 4;\n"
    assert dictedit.remove_entry(text, "b") == text.replace("b 3; ", "")
    assert dictedit.remove_entry(text, "c") == text.replace(" c 4;", "")
    with pytest.raises(dictedit.DictEditError, match="unknown entry 's/z'"):
        dictedit.remove_entry(text, "s/z")


def test_remove_needs_no_included_file(tmp_path: Path) -> None:
    """A function removed from a fresh copy of the tutorial (its #included
    caseParameters not imported yet, as in a clean clone); foamDictionary
    -remove would fail there."""
    case = copy_case(TUTORIALS / "cylinderM3" / "particles", tmp_path / "particles")
    (case / "constant" / "caseParameters").unlink(missing_ok=True)
    edit = dictedit.remove_entries(case, "constant/cloudProperties", ["cloudFunctions/phaseFields"])
    assert "particlePhaseFields" not in edit.after
    assert [ln for ln in edit.diff().splitlines() if ln.startswith("-") and not ln.startswith("---")] == [
        "-    phaseFields     { type particlePhaseFields; averagingStart 0; }"]


def test_foamdictionary_set_would_lose_what_set_keeps(tmp_path: Path) -> None:
    """Why the command exists: v1912's foamDictionary -set drops comments and digits."""
    case = copy_case(TUTORIALS / "cylinderM3" / "particles", tmp_path / "particles")
    name = "constant/cloudParameters"
    ours = tmp_path / "ours"
    shutil.copy(case / name, ours)
    ours.write_text(dictedit.set_entry(ours.read_text(), "sizeDistribution/sigma", "1.000001"))
    run(["foamDictionary", name, "-entry", "sizeDistribution/sigma", "-set", "1.000001"], cwd=case)
    theirs = (case / name).read_text()
    assert "// alpha_p_inf" in ours.read_text() and "// alpha_p_inf" not in theirs
    assert "1.000001" in ours.read_text()
    assert not math.isclose(float(FoamFile(case / name)["sizeDistribution"]["sigma"]), 1.000001,
                            rel_tol=1e-9, abs_tol=0)


def test_unknown_entry_points_to_the_included_file(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "validation" / "homogeneousCooling", tmp_path / "hc")
    proc = set_cli(case, "cloudProperties", "a_pn", "0.7", check=False)
    assert proc.returncode == 1
    assert "#includes $FOAM_CASE/constant/caseParameters" in proc.stderr, proc.stderr


def test_dry_run_shows_the_diff_and_writes_nothing(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "cylinderM3" / "particles", tmp_path / "particles")
    before = (case / "constant" / "cloudParameters").read_text()
    proc = set_cli(case, "cloudParameters", "volumeFraction", "1e-3", "--dry-run")
    assert "-volumeFraction  1e-4;       // alpha_p_inf" in proc.stdout
    assert "+volumeFraction  1e-3;       // alpha_p_inf" in proc.stdout
    assert "not written" in proc.stdout
    assert (case / "constant" / "cloudParameters").read_text() == before
