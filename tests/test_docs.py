"""The documentation in doc/ is complete and refers to what exists.

- Every entry the C++ code reads from a dictionary (a "<name>" literal as
  the key of get, getOrDefault, lookup, readIfPresent, found, subDict,
  subOrEmptyDict or of the project's checked readers, in src/ and
  applications/) and every top-level entry of the scenario files
  (cloudParameters, the caseParameters of the gas and validation cases,
  reboundStatisticsDict) is a row of doc/entries.md; so are the options of
  dustyParcelFoam and of the particle case's Allrun.
- Every row of doc/entries.md names something that exists: an entry the
  code reads, an entry of a dictionary under tutorials/ or applications/,
  or an option of an application or a tutorial script.
- The doc/ files that headers and tests cite exist, and no file of the
  project refers to the engineers' notes or to tracker issue numbers.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "doc"

SCENARIO_FILES = [
    "tutorials/cylinderM3/particles/constant/cloudParameters",
    "tutorials/cylinderM3/gas/constant/caseParameters",
    "tutorials/validation/particleRelaxation/constant/caseParameters",
    "tutorials/validation/homogeneousCooling/constant/caseParameters",
    "tutorials/reboundStatistics/system/reboundStatisticsDict",
]

SOLVER_OPTIONS = ["-cloud", "-newParameters", "-checkInputs", "-resume", "-no-pictures"]

READERS = (
    "get|getOrDefault|lookup|lookupOrDefault|readIfPresent|found|subDict|subOrEmptyDict"
    "|optionalSubDict|isDict|lookupEntry|lookupEntryPtr|findEntry|readEntry"
    "|readChecked|readCheckedOrDefault|readCoeff"
    "|getBaseProperty|getModelProperty"
)
# reader<Type>(["dict",] "name"
CALL = re.compile(
    r"\b(?:" + READERS + r')\s*(?:<[^<>;]*>)?\s*\(\s*(?:[\w.()>-]+\s*,\s*)?"([A-Za-z]\w*)"',
    re.S,
)
# the state dictionary a cloud submodel keeps its properties in (its base name)
BASE_NAME = re.compile(r'\bDustyCloudSubModel<CloudType>\s*\(\s*\w+\s*,\s*\w+\s*,\s*"([A-Za-z]\w*)"')
OPTION = re.compile(r'\badd(?:Bool)?Option\s*\(\s*"([A-Za-z][\w-]*)"')
SHELL_OPTION = re.compile(r'(?:^|\s|\|)(-[a-z][\w-]*)\s*[|)]|"(-[a-z][\w-]*)"', re.M)
ROW = re.compile(r"^\|\s*`([^`]+)`\s*\|", re.M)


def strip_cpp_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def cpp_sources() -> list[Path]:
    files = []
    for top in ("src", "applications"):
        for p in sorted((ROOT / top).rglob("*")):
            if p.suffix in (".C", ".H") and "lnInclude" not in p.parts and "Make" not in p.parts:
                files.append(p)
    return files


def keys_read_by_code() -> dict[str, set[str]]:
    keys: dict[str, set[str]] = {}
    for p in cpp_sources():
        text = strip_cpp_comments(p.read_text(encoding="utf-8"))
        for m in [*CALL.finditer(text), *BASE_NAME.finditer(text)]:
            keys.setdefault(m.group(1), set()).add(str(p.relative_to(ROOT)))
    return keys


def application_options() -> set[str]:
    names = set()
    for p in cpp_sources():
        names.update("-" + m.group(1) for m in OPTION.finditer(p.read_text(encoding="utf-8")))
    return names


def project_files(top: str) -> list[Path]:
    """The files of the project under ``top``: those git tracks (run results in the
    tutorials -- time folders, studies -- are not the project's and may be many)."""
    import subprocess

    proc = subprocess.run(["git", "ls-files", "-z", top], cwd=ROOT, capture_output=True)
    if proc.returncode == 0 and proc.stdout:
        return [ROOT / name for name in proc.stdout.decode().split("\0") if name]
    return [p for p in sorted((ROOT / top).rglob("*")) if p.is_file()]


def script_options() -> set[str]:
    names = set()
    for p in project_files("tutorials"):
        if p.name.startswith("All") and p.is_file():
            for m in SHELL_OPTION.finditer(p.read_text(encoding="utf-8")):
                names.add(m.group(1) or m.group(2))
    return names


def dictionary_text(path: Path) -> str:
    """The file without comments and without its FoamFile header."""
    text = strip_cpp_comments(path.read_text(encoding="utf-8"))
    return re.sub(r"\bFoamFile\s*\{[^}]*\}", "", text)


def top_level_keys(path: Path) -> list[str]:
    """Keywords of the statements at brace depth 0 (directives skipped)."""
    text = dictionary_text(path)
    keys, depth, start = [], 0, True
    for token in re.finditer(r'"[^"]*"|[{};]|[^\s{};"]+', text):
        t = token.group(0)
        if t == "{":
            depth += 1
        elif t == "}":
            depth -= 1
            start = depth == 0
        elif t == ";":
            start = depth == 0
        elif start and depth == 0:
            if not t.startswith("#") and re.fullmatch(r"[A-Za-z]\w*", t):
                keys.append(t)
            start = False
    return keys


def all_dictionary_keys() -> set[str]:
    """Every keyword of every OpenFOAM dictionary under tutorials/ and applications/."""
    names = set()
    for top in ("tutorials", "applications"):
        for p in project_files(top):
            if not p.is_file() or p.suffix in (".py", ".md", ".C", ".H", ".png", ".csv", ".json"):
                continue
            try:
                raw = p.read_text(encoding="utf-8")
            except UnicodeDecodeError:
                continue
            if "FoamFile" not in raw:
                continue
            text = dictionary_text(p)
            names.update(re.findall(r"(?:^|[{;])\s*([A-Za-z]\w*)(?=[\s{(])", text, flags=re.M))
    return names


def documented() -> set[str]:
    return set(ROW.findall((DOC / "entries.md").read_text(encoding="utf-8")))


def is_documented(name: str, doc: set[str]) -> bool:
    return name in doc or "-" + name in doc


def test_doc_files_exist() -> None:
    for name in ("model-readings.md", "derivations.md", "entries.md"):
        assert (DOC / name).is_file(), name


def test_code_entries_are_documented() -> None:
    doc = documented()
    keys = keys_read_by_code()
    assert len(keys) > 100, "the grep of the C++ readers found too little"
    missing = {k: sorted(v) for k, v in keys.items() if not is_documented(k, doc)}
    assert not missing, f"entries read by the code, not in doc/entries.md: {missing}"


@pytest.mark.parametrize("scenario", SCENARIO_FILES)
def test_scenario_entries_are_documented(scenario: str) -> None:
    doc = documented()
    keys = top_level_keys(ROOT / scenario)
    assert len(keys) >= 5, keys
    missing = [k for k in keys if k not in doc]
    assert not missing, f"{scenario}: entries not in doc/entries.md: {missing}"


def test_options_are_documented() -> None:
    doc = documented()
    missing = [o for o in SOLVER_OPTIONS if o not in doc]
    assert not missing, missing
    assert set(SOLVER_OPTIONS) <= application_options() | script_options()


def test_documented_entries_exist() -> None:
    known = set(keys_read_by_code()) | all_dictionary_keys()
    options = application_options() | script_options()
    unknown = sorted(
        name for name in documented() if (name not in options if name.startswith("-") else name not in known)
    )
    assert not unknown, f"doc/entries.md lists entries that exist nowhere: {unknown}"


def test_cited_doc_sections_exist() -> None:
    """`doc/<file>.md sect. N` citations point at a numbered section of that file."""
    cite = re.compile(r"doc/([\w-]+\.md)(?:,)?\s*(?:sects?\.|section|§)?\s*(\d+)?")
    sections: dict[str, set[str]] = {}
    for p in DOC.glob("*.md"):
        sections[p.name] = set(re.findall(r"^#+\s+(\d+)\.", p.read_text(encoding="utf-8"), flags=re.M))
    bad = []
    for top in ("src", "applications", "python", "tests", "tutorials", "benchmarks"):
        for p in project_files(top):
            if not p.is_file() or "lnInclude" in p.parts or "__pycache__" in p.parts:
                continue
            try:
                text = p.read_text(encoding="utf-8")
            except UnicodeDecodeError:
                continue
            for m in cite.finditer(text):
                name, number = m.group(1), m.group(2)
                if name not in sections or (number and number not in sections[name]):
                    bad.append(f"{p.relative_to(ROOT)}: {m.group(0)}")
    assert not bad, bad


def test_no_references_outside_the_repository() -> None:
    notes = re.compile(r"DESIGN")
    issue = re.compile(r"\bissue ?#?[0-9]", re.I)
    bad = []
    places = ["src", "applications", "python", "tests", "tutorials", "benchmarks", "bin", "etc", "doc"]
    files = [ROOT / "README.md", ROOT / "CHANGELOG.md"]
    for top in places:
        files += project_files(top)
    for p in files:
        if not p.is_file() or "lnInclude" in p.parts or "__pycache__" in p.parts or p == Path(__file__):
            continue
        if any(part.startswith("linux64") for part in p.parts):
            continue
        try:
            text = p.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if notes.search(line) or issue.search(line):
                bad.append(f"{p.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not bad, "\n".join(bad)
