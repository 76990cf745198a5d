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
