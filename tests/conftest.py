"""Shared pytest fixtures: the OpenFOAM environment and clean case copies."""

from __future__ import annotations

from pathlib import Path

import pytest

from dustyfoam.foamrun import PROJECT_DIR, check_environment, copy_case


def pytest_sessionstart(session: pytest.Session) -> None:
    # A missing environment is a failure of the whole run, never a skip.
    check_environment()


@pytest.fixture
def project_dir() -> Path:
    return PROJECT_DIR


@pytest.fixture
def case_copy(tmp_path: Path):
    """Return a function copying a tutorial (path relative to tutorials/) to tmp."""

    def _copy(relative: str) -> Path:
        return copy_case(PROJECT_DIR / "tutorials" / relative, tmp_path / Path(relative).name)

    return _copy


@pytest.fixture(scope="session")
def coarse_gas_case() -> Path:
    """Folder of the converged coarse gas case (run once, shared by all workers and sessions).

    Read-only: copy what you need to change. See dustyfoam.gascase.ensure_gas_case.
    ``DUSTYFOAM_TEST_GAS_CASE`` names a finished gas case to use instead (while
    the gas tutorial itself is being changed).
    """
    import os

    from dustyfoam.gascase import ensure_gas_case

    given = os.environ.get("DUSTYFOAM_TEST_GAS_CASE")
    if given:
        return Path(given)

    return ensure_gas_case("coarse")
