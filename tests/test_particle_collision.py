"""roughSphereCollision (librigidParticle): the rough-sphere collision kernel (eqs. 13-15).

Runs ``Test-particleCollision`` (tests/unit/Test-particleCollision): its own
self-checks on random unequal pairs must pass, and the pairs it writes must
agree with ``dustyfoam.kinetic.rough_sphere_collision``, which solves the
paper's equations as a 12x12 linear system instead of using the kernel's
closed-form impulse.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from dustyfoam import kinetic


def _exe() -> Path:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-particleCollision"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    return exe


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(_exe()), *args], capture_output=True, text=True, timeout=300, check=False
    )


@pytest.fixture(scope="module")
def pairs(tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, Any]]:
    out = tmp_path_factory.mktemp("particleCollision") / "pairs.json"
    proc = _run("-pairs", str(out))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return json.loads(out.read_text())


def test_self_checks_pass() -> None:
    proc = _run()
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "all checks passed" in proc.stdout
    assert "FAIL" not in proc.stdout
    # eight coefficient pairs of 10^4 random unequal spheres each
    assert proc.stdout.count("10000 random pairs") == 8


def _a(x: list[float]) -> np.ndarray:
    return np.asarray(x, dtype=float)


def test_against_linear_system(pairs: list[dict[str, Any]]) -> None:
    assert len(pairs) == 200
    for p in pairs:
        vi, wi, vj, wj = kinetic.rough_sphere_collision(
            p["mi"], p["ri"], p["Ii"], p["vi0"], p["wi0"],
            p["mj"], p["rj"], p["Ij"], p["vj0"], p["wj0"],
            p["n"], p["apn"], p["apt"],
        )
        v_scale = np.linalg.norm(p["vi0"]) + np.linalg.norm(p["vj0"])
        w_scale = np.linalg.norm(p["wi0"]) + np.linalg.norm(p["wj0"])
        np.testing.assert_allclose(p["vi1"], vi, rtol=0, atol=1e-11 * v_scale)
        np.testing.assert_allclose(p["vj1"], vj, rtol=0, atol=1e-11 * v_scale)
        np.testing.assert_allclose(p["wi1"], wi, rtol=0, atol=1e-11 * w_scale)
        np.testing.assert_allclose(p["wj1"], wj, rtol=0, atol=1e-11 * w_scale)


def _energy(p: dict[str, Any], s: str) -> float:
    return 0.5 * (
        p["mi"] * np.dot(_a(p["vi" + s]), _a(p["vi" + s]))
        + p["mj"] * np.dot(_a(p["vj" + s]), _a(p["vj" + s]))
        + p["Ii"] * np.dot(_a(p["wi" + s]), _a(p["wi" + s]))
        + p["Ij"] * np.dot(_a(p["wj" + s]), _a(p["wj" + s]))
    )


def test_conservation_and_energy(pairs: list[dict[str, Any]]) -> None:
    for p in pairs:
        n = _a(p["n"])
        # momentum
        p0 = p["mi"] * _a(p["vi0"]) + p["mj"] * _a(p["vj0"])
        p1 = p["mi"] * _a(p["vi1"]) + p["mj"] * _a(p["vj1"])
        scale = p["mi"] * np.linalg.norm(p["vi0"]) + p["mj"] * np.linalg.norm(p["vj0"])
        assert np.linalg.norm(p1 - p0) <= 1e-14 * scale
        # angular momentum about the contact point (origin there)
        xi, xj = -p["ri"] * n, p["rj"] * n

        def ang(s: str) -> np.ndarray:
            return (
                p["mi"] * np.cross(xi, _a(p["vi" + s]))
                + p["mj"] * np.cross(xj, _a(p["vj" + s]))
                + p["Ii"] * _a(p["wi" + s])
                + p["Ij"] * _a(p["wj" + s])
            )

        l_scale = (
            p["mi"] * p["ri"] * np.linalg.norm(p["vi0"])
            + p["mj"] * p["rj"] * np.linalg.norm(p["vj0"])
            + p["Ii"] * np.linalg.norm(p["wi0"])
            + p["Ij"] * np.linalg.norm(p["wj0"])
        )
        assert np.linalg.norm(ang("1") - ang("0")) <= 1e-14 * l_scale
        # energy: the kernel's analytic value, the Python one, and the actual change
        e0, e1 = _energy(p, "0"), _energy(p, "1")
        u = _a(p["vj0"]) - _a(p["vi0"]) - np.cross(
            p["ri"] * _a(p["wi0"]) + p["rj"] * _a(p["wj0"]), n
        )
        de = kinetic.collision_energy_change(
            p["mi"], p["ri"], p["Ii"], p["mj"], p["rj"], p["Ij"], u, n, p["apn"], p["apt"]
        )
        assert e1 - e0 == pytest.approx(de, rel=1e-9, abs=1e-14 * e0)
        assert p["dE"] == pytest.approx(de, rel=1e-12, abs=1e-15 * e0)
        assert de <= 0.0
        if p["apn"] == 1.0 and abs(p["apt"]) == 1.0:
            assert abs(e1 - e0) <= 1e-13 * e0


def test_python_reference_is_the_closed_form() -> None:
    """The linear-system solution has the closed-form impulse's energy loss."""
    rng = np.random.default_rng(7)
    for _ in range(500):
        mi, mj = rng.uniform(0.1, 10, 2)
        ri, rj = rng.uniform(0.1, 3, 2)
        ii, ij = rng.uniform(0.2, 0.7) * mi * ri**2, rng.uniform(0.2, 0.7) * mj * rj**2
        vi, vj, wi, wj = (rng.normal(size=3) for _ in range(4))
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        if np.dot(vj - vi, n) > 0:
            n = -n
        apn, apt = rng.uniform(0, 1), rng.uniform(-1, 1)
        vi1, wi1, vj1, wj1 = kinetic.rough_sphere_collision(
            mi, ri, ii, vi, wi, mj, rj, ij, vj, wj, n, apn, apt
        )
        u = vj - vi - np.cross(ri * wi + rj * wj, n)
        de = kinetic.collision_energy_change(mi, ri, ii, mj, rj, ij, u, n, apn, apt)
        e0 = 0.5 * (mi * vi @ vi + mj * vj @ vj + ii * wi @ wi + ij * wj @ wj)
        e1 = 0.5 * (mi * vi1 @ vi1 + mj * vj1 @ vj1 + ii * wi1 @ wi1 + ij * wj1 @ wj1)
        assert e1 - e0 == pytest.approx(de, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize(
    ("text", "entry"),
    [("apn 1.5;", "'apn'"), ("apn -0.1;", "'apn'"), ("apt 1.01;", "'apt'"),
     ("apt -2;", "'apt'"), ("apn 0.5; apt -1.5;", "'apt'")],
)
def test_bad_input(text: str, entry: str) -> None:
    proc = _run("-dict", text)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out
    assert "FOAM FATAL IO ERROR" in out
    assert entry in out and "out of range" in out, out


def test_dictionary_defaults() -> None:
    proc = _run("-dict", "apt 0.9;")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "apn 0.5 apt 0.9" in proc.stdout
    proc = _run("-dict", "apn 1; apt -1;")
    assert proc.returncode == 0 and "apn 1 apt -1" in proc.stdout
