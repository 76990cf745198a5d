"""Running OpenFOAM applications and cases from Python (tests, sweeps, benchmarks)."""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

PROJECT_DIR = Path(__file__).resolve().parents[2]
"""The repository's top folder (python/dustyfoam/ is two levels down)."""


class FoamEnvironmentError(RuntimeError):
    """The OpenFOAM/dustyFoam environment of etc/bashrc is not active."""


def check_environment() -> None:
    """Fail loudly unless etc/bashrc has been sourced (never skip silently)."""
    for var in ("WM_PROJECT_DIR", "FOAM_USER_APPBIN", "FOAM_USER_LIBBIN", "DUSTYFOAM_DIR"):
        if not os.environ.get(var):
            raise FoamEnvironmentError(
                f"environment variable {var} is not set: source {PROJECT_DIR}/etc/bashrc "
                "(./Alltest does this)"
            )


@dataclass
class RunResult:
    """What one application run produced."""

    returncode: int
    stdout: str
    stderr: str
    wall_time_s: float


def run(
    args: list[str],
    cwd: Path | str,
    log: str | None = None,
    check: bool = True,
    timeout: float | None = None,
) -> RunResult:
    """Run one application in ``cwd``; write ``log.<name>`` when ``log`` is given.

    With ``check`` a non-zero exit raises ``subprocess.CalledProcessError`` with
    the tail of the output in its message.
    """
    check_environment()
    start = time.perf_counter()
    # OpenFOAM warns when PWD is not the working directory
    env = dict(os.environ, PWD=str(Path(cwd).resolve()))
    proc = subprocess.run(
        args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout, check=False
    )
    wall = time.perf_counter() - start
    if log is not None:
        Path(cwd, f"log.{log}").write_text(proc.stdout + proc.stderr)
    if check and proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-40:])
        raise subprocess.CalledProcessError(
            proc.returncode, args, output=f"{' '.join(args)} failed in {cwd}:\n{tail}"
        )
    return RunResult(proc.returncode, proc.stdout, proc.stderr, wall)


def copy_case(src: Path | str, dst: Path | str) -> Path:
    """Copy a tutorial case to ``dst`` without any results (logs, times, processors)."""
    src, dst = Path(src), Path(dst)

    def ignore(folder: str, names: list[str]) -> list[str]:
        skipped = []
        for n in names:
            if n.startswith(("log.", "processor")) or n in ("postProcessing", "polyMesh"):
                skipped.append(n)
            elif Path(folder) == src and _is_time_name(n):
                skipped.append(n)
        return skipped

    shutil.copytree(src, dst, ignore=ignore, symlinks=True)
    return dst


def _is_time_name(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True


# --------------------------------------------------------------------------- #
# Verification cases (tutorials/validation): the parameters and verdict steps
# --------------------------------------------------------------------------- #


def verdict_line(case: str, error: float, tolerance: float, precision: str = ".3e", note: str = "") -> str:
    """The last line of a verification case's Allrun: PASS or FAIL, the error and the tolerance."""
    passed = error <= tolerance
    line = (f"{'PASS' if passed else 'FAIL'}: {case}: max relative error {error:{precision}}"
            f" {'<=' if passed else '>'} tolerance {tolerance:{precision}}")
    return f"{line} ({note})" if note else line


def add_verification_arguments(parser: argparse.ArgumentParser, case: str, reference: str) -> None:
    """``{parameters,verdict} [CASE]``: the command line of a verification case's steps."""
    parser.add_argument("action", choices=("parameters", "verdict"),
                        help="parameters: write postProcessing/parameters.json (before the run);"
                             f" verdict: compare the run with {reference}, PASS/FAIL")
    parser.add_argument("case", type=Path, nargs="?", default=Path("."),
                        help=f"the {case} case (default: .)")


def run_verification(
    args: argparse.Namespace, write_parameters: Callable[[Path], Path], check: Callable[[Path], bool]
) -> int:
    """Carry out ``parameters`` or ``verdict`` (``check`` prints, True on PASS); 1 on FAIL."""
    if args.action == "parameters":
        print(write_parameters(args.case))
        return 0
    return 0 if check(args.case) else 1
