"""Converged gas cases, computed once and shared (tests, particle cases, benchmarks).

``ensure_gas_case(level)`` copies the gas tutorial (``tutorials/cylinderM3/gas``
or another case folder) into ``build/test-cache/gas-<level>[-cold][-parallel]-<hash>/``
and runs its ``Allrun`` there, unless a converged run for the same inputs is
already there. The hash covers every input file of the case (dictionaries,
scripts), the Python modules that make the mesh and the fields, and the
build of ``dustyCentralFoam`` and its libraries, so any change -- a rebuilt
solver too -- reruns the case. A file lock (``fcntl.flock``) makes concurrent
callers -- pytest-xdist workers, several sessions -- wait for the one that is
running it instead of running it twice.

Grid sequencing: ``medium`` starts from the converged ``coarse`` solution,
``fine`` and ``paper`` from ``medium``, ``xfine`` from ``fine`` (``SEQUENCE``), each taken from this cache (run
first if missing; a converged entry of either the serial or the parallel
flavour serves); ``cold=True`` starts from Billig's shock instead. The case's
``Allrun.pre`` asks for its source with ``python -m dustyfoam.gascase path``.

Safety of the cache:

- a run happens in a scratch folder beside its entry and is moved into place
  only once it has converged: a failed or unconverged run never replaces or
  touches a converged entry (it is kept as ``<entry>.failed`` to look at);
- an entry is used only if its record ``cacheEntry.json`` names the same
  level, start, flavour, input hash and caseParameters as asked for;
  otherwise ``GasCacheError`` names the entry and the differing parameter;
- unknown level names are refused with the list of known ones.

Usage::

    from dustyfoam.gascase import ensure_gas_case
    case = ensure_gas_case("coarse")      # folder with the steady gas field
    summary = json.loads((case / "postProcessing" / "gasSummary.json").read_text())

    python -m dustyfoam.gascase path -level coarse [-case DIR] [-parallel] [-cold]
"""

from __future__ import annotations

import argparse
import fcntl
import hashlib
import json
import os
import shutil
import subprocess
import sys
from dataclasses import asdict
from pathlib import Path

from dustyfoam.foamrun import PROJECT_DIR, check_environment, copy_case
from dustyfoam.freestream import CaseParameterError, read_free_stream
from dustyfoam.mesh import LEVELS

GAS_TUTORIAL = PROJECT_DIR / "tutorials" / "cylinderM3" / "gas"
CACHE_DIR = Path(os.environ.get("DUSTYFOAM_GAS_CACHE") or PROJECT_DIR / "build" / "test-cache")
"""The cache; ``DUSTYFOAM_GAS_CACHE`` names another (the solvers' own calls of this module inherit it)."""
_MODULES = ("mesh.py", "gas.py", "freestream.py")
_DONE = "gasSummary.json"
_RECORD = "cacheEntry.json"
_SOLVER_FILES = (("FOAM_USER_APPBIN", "dustyCentralFoam"), ("FOAM_USER_LIBBIN", "libconstantPrSutherlandThermo.so"),
                 ("FOAM_USER_LIBBIN", "libdustyFunctionObjects.so"), ("FOAM_USER_LIBBIN", "libdustyCore.so"))
"""The gas solver and the project's libraries it loads (controlDict's libs and what they link): a
rebuilt solver is another input."""

SEQUENCE: dict[str, str] = {"medium": "coarse", "fine": "medium", "xfine": "fine", "paper": "medium"}
"""Level -> the coarser level whose converged solution starts it (others start from Billig's shock)."""


class GasCacheError(RuntimeError):
    """A cache entry or a level that cannot be used (named in the message)."""


def input_hash(tutorial: Path = GAS_TUTORIAL) -> str:
    """Hash of the tutorial's input files, of the Python modules it runs and of the solver's build."""
    h = hashlib.sha256()
    files = sorted(
        p
        for p in tutorial.rglob("*")
        if p.is_file() and _is_input(p.relative_to(tutorial))
    )
    files += [Path(__file__).parent / m for m in _MODULES]
    for f in files:
        h.update(str(f.name if f.parent.name == "dustyfoam" else f.relative_to(tutorial)).encode())
        h.update(f.read_bytes())
    for var, name in _SOLVER_FILES:
        binary = Path(os.environ.get(var, "")) / name
        h.update(name.encode())
        h.update(binary.read_bytes() if binary.is_file() else b"missing")
    return h.hexdigest()[:12]


def _is_input(rel: Path) -> bool:
    top = rel.parts[0]
    if top in ("system", "constant", "0.orig"):
        return "polyMesh" not in rel.parts
    return top.startswith("All")  # a README change does not change the run


def check_level(level: str) -> None:
    if level not in LEVELS:
        raise GasCacheError(f"unknown gas level '{level}'; choose one of: {', '.join(LEVELS)}")


def entry_name(level: str, parallel: bool, cold: bool, tutorial: Path = GAS_TUTORIAL) -> str:
    """Cache folder name of a run: level, start (cold only where it differs), flavour, input hash."""
    check_level(level)
    start = "-cold" if cold and level in SEQUENCE else ""
    return f"gas-{level}{start}{'-parallel' if parallel else ''}-{input_hash(tutorial)}"


def _record(level: str, parallel: bool, cold: bool, tutorial: Path) -> dict:
    fs = read_free_stream(tutorial / "constant" / "caseParameters")
    return {
        "level": level,
        "start": "billig" if cold or level not in SEQUENCE else SEQUENCE[level],
        "parallel": parallel,
        "inputs": input_hash(tutorial),
        "caseParameters": asdict(fs),
    }


def check_entry(case: Path, expected: dict) -> None:
    """Refuse a cache entry whose record differs from ``expected`` (naming entry and parameter)."""
    path = case / _RECORD
    if not path.is_file():
        raise GasCacheError(f"cache entry {case.name}: no {_RECORD}; not made by dustyfoam.gascase")
    found = json.loads(path.read_text())
    for key, value in expected.items():
        if key == "caseParameters":
            for name, v in value.items():
                other = found.get(key, {}).get(name)
                if other != v:
                    raise GasCacheError(
                        f"cache entry {case.name}: caseParameters entry '{name}' = {other}, asked for {v}"
                    )
        elif found.get(key) != value:
            raise GasCacheError(f"cache entry {case.name}: '{key}' = {found.get(key)!r}, asked for {value!r}")


def _converged(case: Path) -> bool:
    summary = case / "postProcessing" / _DONE
    return summary.is_file() and bool(json.loads(summary.read_text()).get("converged"))


def cached_case(level: str, parallel: bool = False, cold: bool = False, tutorial: Path = GAS_TUTORIAL) -> Path | None:
    """The converged cache entry of this run if there is one (checked against its record)."""
    case = CACHE_DIR / entry_name(level, parallel, cold, tutorial)
    if not _converged(case):
        return None
    check_entry(case, _record(level, parallel, cold, tutorial))
    return case


def ensure_gas_case(
    level: str = "coarse",
    parallel: bool = False,
    timeout: float | None = None,
    cold: bool = False,
    tutorial: Path = GAS_TUTORIAL,
) -> Path:
    """Folder of a converged gas run of ``level`` (runs it, and its sequence, once if needed)."""
    check_environment()
    check_level(level)
    tutorial = Path(tutorial).resolve()
    CACHE_DIR.mkdir(parents=True, exist_ok=True)
    name = entry_name(level, parallel, cold, tutorial)
    case = CACHE_DIR / name
    with open(CACHE_DIR / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            found = cached_case(level, parallel, cold, tutorial)
            if found is not None:
                return found
            return _run_entry(level, parallel, cold, tutorial, case, timeout)
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


STUDIES_LEVEL = "medium"
"""The gas level of the particle studies (``Allrun-figures``, ``python -m
dustyfoam studies``): the coarsest level whose particle results agree with
the finest level's within their statistical error or 2 %
(``python -m dustyfoam.gaslevels``; gas README, "The particles on each level")."""


def converged_case(level: str, tutorial: Path = GAS_TUTORIAL) -> Path:
    """A converged cache entry of ``level``, serial or parallel; run if there is
    neither (the paper level on 2 ranks)."""
    for parallel in (False, True):
        found = cached_case(level, parallel, False, tutorial)
        if found is not None:
            return found
    return ensure_gas_case(level, parallel=level == "paper", tutorial=tutorial)


def sequencing_source(level: str, parallel: bool = False, tutorial: Path = GAS_TUTORIAL) -> Path:
    """Converged case of the level that starts ``level``: a cached one of either flavour, else run."""
    check_level(level)
    if level not in SEQUENCE:
        raise GasCacheError(f"gas level '{level}' starts from Billig's shock (sequenced levels: {', '.join(SEQUENCE)})")
    source = SEQUENCE[level]
    for flavour in (parallel, not parallel):
        found = cached_case(source, flavour, False, tutorial)
        if found is not None:
            return found
    return ensure_gas_case(source, parallel, tutorial=tutorial)


def _run_entry(level: str, parallel: bool, cold: bool, tutorial: Path, case: Path, timeout: float | None) -> Path:
    scratch = case.with_name(f"{case.name}.running-{os.getpid()}")
    if scratch.exists():
        shutil.rmtree(scratch)
    copy_case(tutorial, scratch)
    for stale in ("cylinder.msh", "mesh.json"):
        (scratch / stale).unlink(missing_ok=True)
    (scratch / _RECORD).write_text(json.dumps(_record(level, parallel, cold, tutorial), indent=2) + "\n")
    script = "./Allrun-parallel" if parallel else "./Allrun"
    args = [script, "-level", level] + (["-cold"] if cold else [])
    try:
        proc = subprocess.run(
            args, cwd=scratch, capture_output=True, text=True, timeout=timeout, env=os.environ.copy(), check=False
        )
        output = proc.stdout + proc.stderr
        ok = proc.returncode == 0
    except subprocess.TimeoutExpired as err:
        output, ok = f"timed out after {err.timeout} s", False
    if not ok or not _converged(scratch):
        failed = case.with_name(f"{case.name}.failed")
        if failed.exists():
            shutil.rmtree(failed)
        scratch.rename(failed)
        tail = "\n".join(output.splitlines()[-30:])
        stopped = (scratch / "postProcessing" / "gasSummary.json").is_file()  # summary written: ran to its end
        why = "did not converge (stalled or stopped by the iteration cap)" if ok or stopped else "failed"
        raise RuntimeError(f"gas case {level} {why}; kept in {failed}:\n{tail}")
    if case.exists():  # an unconverged leftover of an older session (never a converged entry)
        shutil.rmtree(case)
    scratch.rename(case)
    return case


# ----------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.gascase", description=__doc__.split("\n")[0])
    parser.add_argument("command", choices=("path", "source"), help="path: the converged case of -level; "
                        "source: the converged case that starts -level (grid sequencing)")
    parser.add_argument("-level", required=True)
    parser.add_argument("-case", default=None, help="case whose inputs to run (default: the tutorial)")
    parser.add_argument("-parallel", action="store_true")
    parser.add_argument("-cold", action="store_true", help="path: start from Billig's shock, not the coarser level")
    args = parser.parse_args(argv)
    tutorial = Path(args.case).resolve() if args.case else GAS_TUTORIAL
    try:
        if args.command == "path":
            case = ensure_gas_case(args.level, args.parallel, cold=args.cold, tutorial=tutorial)
        else:
            case = sequencing_source(args.level, args.parallel, tutorial)
    except (GasCacheError, CaseParameterError, RuntimeError) as err:
        sys.exit(f"dustyfoam.gascase {args.command}: error: {err}")
    print(case)


if __name__ == "__main__":
    main()
