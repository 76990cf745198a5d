"""The reboundStatistics utility and dustyfoam.rebound (Figs. 4-7).

Each test runs the tutorial ``tutorials/reboundStatistics`` on a clean copy with
few trials. The sphere rows are checked against a closed form of eqs. (1)-(5)
written here from the paper and doc/model-readings.md (not from the C++ code).
"""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from dustyfoam import rebound

SPEED = 100.0
ANGLES = (30, 70, 90)
N_TRIALS = 3000


def _exe() -> str:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "reboundStatistics"
    assert exe.is_file(), f"{exe} is not built (applications/Allwmake)"
    return str(exe)


def _set(case: Path, entry: str, value: str) -> None:
    subprocess.run(
        ["foamDictionary", "-entry", entry, "-set", value, "system/reboundStatisticsDict"],
        cwd=case, env={**os.environ, "PWD": str(case)}, check=True, capture_output=True, text=True,
    )


def _run(case: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess[str]:
    # PWD of the case, or OpenFOAM warns that PWD is not the cwd (on stdout)
    env = {**os.environ, "PWD": str(case)}
    proc = subprocess.run([_exe(), *args], cwd=case, env=env, capture_output=True, text=True, timeout=300)
    if check:
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


@pytest.fixture
def case(case_copy) -> Path:  # type: ignore[no-untyped-def]
    path: Path = case_copy("reboundStatistics")
    _set(path, "nTrials", str(N_TRIALS))
    _set(path, "alpha1", "(" + " ".join(str(a) for a in ANGLES) + ")")
    _set(path, "blockSize", "1000")
    return path


def _out(case: Path) -> Path:
    return case / "postProcessing" / "reboundStatistics"


def sphere_closed_form(speed: float, alpha1_deg: float, A: float = 0.1, n: float = 0.61) -> tuple[float, float]:
    """(u+, v+)/|V-| of a non-rotating sphere: eqs. (1)-(5) by hand.

    Contact point below the centre: V_c = V_p, |v_c|/|V_c| = sin(alpha1);
    a_n of doc/model-readings.md sect. 1; C_f = exp(r_c.V_p/(|r_c||V_p|)) = exp(sin alpha1);
    dv = (1 + a_n) v-; the tangential velocity change of the contact point is
    7/2 that of the centre (J = 2/5 m r^2), so eq. (5) gives
    du = -lambda (u- + 7/4 du), lambda = C_f dv/|V_c|.
    """
    s = math.sin(math.radians(alpha1_deg))
    c = math.cos(math.radians(alpha1_deg))
    a_n = 1 - (1 - math.exp(-A * speed**n)) * s
    dv = (1 + a_n) * s
    lam = math.exp(s) * dv
    u = c - lam * c / (1 + 1.75 * lam)
    return u, a_n * s


def test_summary_columns_and_sphere_closed_form(case: Path) -> None:
    _run(case)
    rows = rebound.read_summary(_out(case))
    with open(_out(case) / "summary.csv") as f:
        header = f.readline().strip().split(",")
    assert tuple(header[: len(rebound.SUMMARY_COLUMNS)]) == rebound.SUMMARY_COLUMNS
    assert {r.shape for r in rows} == {*rebound.SHAPES, "mixture"}
    assert len(rows) == len(ANGLES) * 5
    for a in ANGLES:
        s = rebound.row(rows, a, "sphere")
        u, v = sphere_closed_form(SPEED, a)
        assert s.N == N_TRIALS
        assert s.mean_v == pytest.approx(v, rel=1e-7)
        assert s.mean_u == pytest.approx(u, rel=1e-7, abs=1e-12)
        assert s.mean_V == pytest.approx(math.hypot(u, v), rel=1e-7)
        assert s.mean_contacts == 1
        assert abs(s.mode_v - v) <= 0.01
        for r in rows:
            if math.isclose(r.alpha1_deg, a):
                assert r.extra["n_unconverged"] == 0
                assert r.extra["mean_energy_ratio"] <= 1 + 1e-12
                assert r.extra["n_unseparated"] <= N_TRIALS // 100
    # Mixture = equal parts of the shapes
    for a in ANGLES:
        mix = rebound.row(rows, a, "mixture")
        parts = [rebound.row(rows, a, s) for s in rebound.SHAPES]
        assert mix.mean_v == pytest.approx(np.mean([p.mean_v for p in parts]), rel=1e-6)
        assert mix.mean_contacts == pytest.approx(np.mean([p.mean_contacts for p in parts]), rel=1e-6)


def test_indicatrices_normalised(case: Path) -> None:
    _run(case)
    d = math.radians(1.0)
    for a in ANGLES:
        ind = rebound.read_indicatrix2d(_out(case), a)
        for shape, (a2, F) in ind.items():
            assert len(a2) == 180 and a2[0] == 0.5 and a2[-1] == 179.5
            assert float(np.sum(F) * d) == pytest.approx(1.0, abs=0.01), shape
        with open(_out(case) / f"indicatrix3D_{a}.csv") as f:
            total: dict[str, float] = {}
            for r in csv.DictReader(f):
                total[r["shape"]] = total.get(r["shape"], 0.0) + float(r["I"]) * math.cos(
                    math.radians(float(r["beta2_deg"]))) * d * d
        for shape, t in total.items():
            assert t == pytest.approx(1.0, abs=0.01), shape
    contacts = rebound.read_contacts(_out(case))
    for (a, shape), dist in contacts.items():
        assert sum(dist.values()) == pytest.approx(1.0, abs=1e-6)
        if shape == "sphere":
            assert dist == {1: 1.0}


def test_independent_of_threads_reproducible_per_seed(case: Path, tmp_path: Path) -> None:
    _set(case, "indicatrix3D", "false")
    outputs = []
    for args in (("-threads", "1"), ("-threads", "2"), ("-threads", "2", "-seed", "7")):
        _run(case, *args)
        outputs.append({p.name: p.read_text() for p in sorted(_out(case).glob("*.csv"))})
    assert outputs[0] == outputs[1]
    assert outputs[0]["summary.csv"] != outputs[2]["summary.csv"]


def test_single_json(case: Path) -> None:
    proc = _run(case, "-single", "-shape", "sphere", "-halfAxes", "(5e-6 5e-6 5e-6)", "-U", "(0 -100 0)")
    assert len(proc.stdout.strip().splitlines()) == 1, proc.stdout + proc.stderr
    result = json.loads(proc.stdout)
    a_n = math.exp(-0.1 * 100**0.61)
    assert result["contacts"] == 1 and result["converged"] and result["separated"]
    assert result["U"] == pytest.approx([0, 100 * a_n, 0], abs=1e-9)
    assert result["omega"] == pytest.approx([0, 0, 0], abs=1e-9)
    proc = _run(case, "-single", "-shape", "prism", "-halfAxes", "(5e-6 4e-6 3e-6)",
                "-orientation", "(0.9 (0.3 0.2 0.1))", "-U", "(50 -80 0)")
    assert len(proc.stdout.strip().splitlines()) == 1, proc.stdout + proc.stderr
    result = json.loads(proc.stdout.strip())
    assert result["contacts"] >= 1 and result["separated"]
    assert result["U"][1] > 0
    assert result["kineticEnergyAfter"] < result["kineticEnergyBefore"]
    q = result["orientation"]
    assert math.fsum(x * x for x in q) == pytest.approx(1.0, rel=1e-12)


def test_bad_entry_names_it(case: Path) -> None:
    _set(case, "population/ratioMin", "0")
    proc = _run(case, check=False)
    assert proc.returncode != 0
    assert "ratioMin" in proc.stdout + proc.stderr


def test_plots_and_statement_checks(case: Path) -> None:
    _run(case)
    pngs = rebound.plot_all(_out(case))
    assert [p.name for p in pngs] == ["means.png", "modes.png", "indicatrix2D.png"]
    for p in pngs:
        assert p.stat().st_size > 10_000
    checks = rebound.statement_checks(_out(case))
    assert set(checks) >= {"max_abs_mean_minus_mode", "indicatrix_modes",
                           "prism_over_sphere_mode_v_90", "fraction_2_to_5_contacts"}
    assert checks["max_abs_mean_minus_mode"]["prism"] > 0.05  # type: ignore[index]


def test_count_modes() -> None:
    a = np.arange(180) + 0.5
    one = np.exp(-0.5 * ((a - 60) / 10) ** 2)
    two = one + np.exp(-0.5 * ((a - 120) / 10) ** 2)
    spike = one.copy()
    spike[100] += 0.02
    assert rebound.count_modes(a, one) == 1
    assert rebound.count_modes(a, two) == 2
    assert rebound.count_modes(a, spike) == 1
