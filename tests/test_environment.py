"""The environment of etc/bashrc (OpenFOAM found, parallel Pstream first, build folders) and the set-up's check of the Python venv."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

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


# --------------------------------------------------------------------------- #
# The set-up's venv check (bin/dustyfoam-setup -venv-status): a .venv copied
# or moved with the clone, or made by another Python, is made anew
# --------------------------------------------------------------------------- #


def _fake_clone(root: Path) -> Path:
    """A clone's skeleton: the set-up script, etc/versions, python/dustyfoam."""
    (root / "bin").mkdir(parents=True)
    (root / "etc").mkdir()
    (root / "python" / "dustyfoam").mkdir(parents=True)
    shutil.copy(PROJECT_DIR / "bin" / "dustyfoam-setup", root / "bin")
    shutil.copy(PROJECT_DIR / "etc" / "versions", root / "etc")
    (root / "python" / "dustyfoam" / "__init__.py").write_text("")
    return root


def _host_python() -> str:
    """The interpreter the project's venv was made from (not the venv's own)."""
    return getattr(sys, "_base_executable", None) or sys.executable


def _make_venv(clone: Path, python: str | None = None) -> Path:
    """A small venv in clone/.venv as the set-up leaves it: the editable path, a script, the stamp."""
    venv = clone / ".venv"
    subprocess.run([python or _host_python(), "-m", "venv", "--without-pip", str(venv)], check=True)
    site = next((venv / "lib").glob("python*/site-packages"))
    (site / "__editable__.dustyfoam-0.1.0.pth").write_text(f"{clone / 'python'}\n")
    pip = venv / "bin" / "pip"
    pip.write_text(f"#!{venv}/bin/python\nimport sys\n")
    pip.chmod(0o755)
    (venv / ".dustyfoam-000000000000").touch()
    return venv


def _venv_status(clone: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(clone / "bin" / "dustyfoam-setup"), "-venv-status"],
                          capture_output=True, text=True, cwd=clone)


def test_project_venv_is_usable_here() -> None:
    proc = _venv_status(PROJECT_DIR)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    cfg = (PROJECT_DIR / ".venv" / "pyvenv.cfg").read_text()
    assert "version" in cfg
    import dustyfoam

    assert Path(dustyfoam.__file__).resolve().parent == PROJECT_DIR / "python" / "dustyfoam"


def test_copied_clone_venv_is_made_anew(tmp_path: Path) -> None:
    a = _fake_clone(tmp_path.resolve() / "a")
    _make_venv(a)
    assert _venv_status(a).returncode == 0, _venv_status(a).stdout
    # the whole clone copied: the venv's scripts and package still point at a
    b = tmp_path.resolve() / "b"
    shutil.copytree(a, b, symlinks=True)
    proc = _venv_status(b)
    assert proc.returncode == 1 and "made for another folder" in proc.stdout, proc.stdout
    assert f"{a}/.venv/bin/python" in proc.stdout
    # the scripts mended by hand: the editable install still names a's package
    (b / ".venv" / "bin" / "pip").write_text(f"#!{b}/.venv/bin/python\n")
    proc = _venv_status(b)
    assert proc.returncode == 1 and f"its dustyfoam package is {a}/python" in proc.stdout, proc.stdout


def test_moved_clone_venv_is_made_anew(tmp_path: Path) -> None:
    a = _fake_clone(tmp_path.resolve() / "a")
    _make_venv(a)
    b = tmp_path.resolve() / "moved"
    a.rename(b)
    proc = _venv_status(b)
    assert proc.returncode == 1 and "another folder" in proc.stdout, proc.stdout


def test_venv_of_a_vanished_python_is_made_anew(tmp_path: Path) -> None:
    a = _fake_clone(tmp_path.resolve() / "a")
    venv = _make_venv(a)
    for name in ("python", "python3"):
        (venv / "bin" / name).unlink()
        (venv / "bin" / name).symlink_to(tmp_path / "gone" / "python3")
    proc = _venv_status(a)
    assert proc.returncode == 1 and "does not run" in proc.stdout, proc.stdout


def test_venv_of_another_python_is_made_anew(tmp_path: Path) -> None:
    host = subprocess.run([_host_python(), "-c", "import sys; print(sys.base_prefix)"],
                          capture_output=True, text=True, check=True).stdout.strip()
    candidates = ["/usr/bin/python3", "/usr/local/bin/python3",
                  *map(str, sorted(Path.home().glob(".pyenv/versions/*/bin/python3")))]
    others = [p for p in candidates if Path(p).exists()]
    other = next((p for p in others if subprocess.run(
        [p, "-c", "import sys, venv; print(sys.base_prefix)"], capture_output=True, text=True
    ).stdout.strip() not in ("", host)), None)
    assert other is not None, f"no second Python besides {host} here to make the venv with"
    a = _fake_clone(tmp_path.resolve() / "a")
    try:
        _make_venv(a, other)
    except subprocess.CalledProcessError:
        pytest.fail(f"{other} cannot make a venv (Debian's python3-venv is a set-up package)")
    proc = _venv_status(a)
    assert proc.returncode == 1 and "made by another Python" in proc.stdout, proc.stdout
