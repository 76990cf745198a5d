"""A converged gas case, computed once and shared (tests, particle cases, benchmarks).

``ensure_gas_case(level)`` copies ``tutorials/cylinderM3/gas`` into
``build/test-cache/gas-<level>-<hash>/`` and runs its ``Allrun`` there, unless a
finished run for the same inputs is already there. The hash covers every input
file of the tutorial (dictionaries, scripts) and the Python modules that make
the mesh and the fields, so any change reruns the case. A file lock
(``fcntl.flock``) makes concurrent callers -- pytest-xdist workers, several
sessions -- wait for the one that is running it instead of running it twice.

Usage::

    from dustyfoam.gascase import ensure_gas_case
    case = ensure_gas_case("coarse")      # folder with the steady gas field
    summary = json.loads((case / "postProcessing" / "gasSummary.json").read_text())
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import shutil
import subprocess
from pathlib import Path

from dustyfoam.foamrun import PROJECT_DIR, check_environment, copy_case

GAS_TUTORIAL = PROJECT_DIR / "tutorials" / "cylinderM3" / "gas"
CACHE_DIR = PROJECT_DIR / "build" / "test-cache"
_MODULES = ("mesh.py", "gas.py", "freestream.py")
_DONE = "gasSummary.json"


def input_hash(tutorial: Path = GAS_TUTORIAL) -> str:
    """Hash of the tutorial's input files and of the Python modules it runs."""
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
    return h.hexdigest()[:12]


def _is_input(rel: Path) -> bool:
    top = rel.parts[0]
    if top in ("system", "constant", "0.orig"):
        return "polyMesh" not in rel.parts
    return top.startswith("All")  # a README change does not change the run


def ensure_gas_case(level: str = "coarse", parallel: bool = False, timeout: float = 3600) -> Path:
    """Folder of a finished gas run of ``level`` (runs it once if needed, under a lock)."""
    check_environment()
    CACHE_DIR.mkdir(parents=True, exist_ok=True)
    name = f"gas-{level}{'-parallel' if parallel else ''}-{input_hash()}"
    case = CACHE_DIR / name
    with open(CACHE_DIR / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if (case / "postProcessing" / _DONE).is_file():
                return case
            if case.exists():
                shutil.rmtree(case)
            copy_case(GAS_TUTORIAL, case)
            script = "./Allrun-parallel" if parallel else "./Allrun"
            proc = subprocess.run(
                [script, "-level", level],
                cwd=case,
                capture_output=True,
                text=True,
                timeout=timeout,
                env=os.environ.copy(),
                check=False,
            )
            if proc.returncode != 0 or not (case / "postProcessing" / _DONE).is_file():
                tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-30:])
                raise RuntimeError(f"gas case {level} failed in {case}:\n{tail}")
            return case
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
