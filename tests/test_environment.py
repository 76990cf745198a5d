"""The environment of etc/bashrc: OpenFOAM found, parallel Pstream first, build folders."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

from dustyfoam.foamrun import PROJECT_DIR


def test_openfoam_source_matches_installed_libraries() -> None:
    versions = dict(
        line.split("=", 1)
        for line in (PROJECT_DIR / "etc" / "versions").read_text().splitlines()
        if line and not line.startswith("#")
    )
    installed = subprocess.run(
        ["dpkg-query", "-W", "-f=${Version}", "libopenfoam"],
        capture_output=True, text=True, check=True,
    ).stdout
    assert installed.split("+b")[0] == versions["OPENFOAM_DEBIAN_VERSION"]
    assert Path(os.environ["WM_PROJECT_DIR"], "src", "OpenFOAM", "lnInclude", "fvCFD.H").exists() or \
        Path(os.environ["WM_PROJECT_DIR"], "src", "finiteVolume", "lnInclude", "fvCFD.H").exists()


def test_parallel_pstream_precedes_dummy() -> None:
    paths = os.environ["LD_LIBRARY_PATH"].split(":")
    assert paths[0] == "/usr/lib/openmpi-system"
    assert os.environ["FOAM_USER_APPBIN"].startswith(str(PROJECT_DIR))
    assert os.environ["FOAM_USER_LIBBIN"].startswith(str(PROJECT_DIR))
