"""dustyFoam's Python side: mesh generation, case sweeps and post-processing."""

from pathlib import Path

__all__ = ["__version__"]


def _read_version() -> str:
    """The project's version, from the VERSION file at the repository's top."""
    version_file = Path(__file__).resolve().parents[2] / "VERSION"
    try:
        return version_file.read_text(encoding="utf-8").strip()
    except OSError:
        return "unknown"


__version__ = _read_version()
