"""Shared pytest fixtures: the OpenFOAM environment and clean case copies."""

from __future__ import annotations

from pathlib import Path

import pytest

from dustyfoam.foamrun import PROJECT_DIR, check_environment, copy_case


def pytest_sessionstart(session: pytest.Session) -> None:
    # A missing environment is a failure of the whole run, never a skip.
    check_environment()


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Tests on gas levels finer than coarse cost tens of CPU minutes each (over
    the suite's 30-minute budget on 2 cores): they run with
    DUSTYFOAM_TEST_FINE_GAS=1 (e.g. ``DUSTYFOAM_TEST_FINE_GAS=1 ./Alltest -m finegas``)
    and are reported as skipped, with that reason, otherwise."""
    import os

    if os.environ.get("DUSTYFOAM_TEST_FINE_GAS") == "1":
        return
    skip = pytest.mark.skip(reason="finer gas level: DUSTYFOAM_TEST_FINE_GAS=1 runs it (tens of CPU minutes)")
    for item in items:
        if "finegas" in item.keywords:
            item.add_marker(skip)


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
