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
import shutil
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


# The distributions before the speed-up of NonSphericalRebound (the separation
# test by the largest reachable |Omega| and the sine bound on the lowest
# point's sink): 8 runs of 200 000 trials per shape (seeds 101-108, the tutorial's
# dictionary at 30, 60, 90 deg) of the previous kernel, pooled by
# dustyfoam.rebound.reference_statistics; "sd" is one run's standard error.
REFERENCE_BEFORE_SPEEDUP: dict[str, dict[str, object]] = {
    "30/sphere": {"N": 1600000, "N_run": 200000, "means": [0.600037, 0.297554, 0.521062, 7.61344e-21, 0.657543, 0.862407, 1.0], "sd": [1.18688e-16, 0.0, 0.0, 2.69215e-19, 0.0, 1.18688e-16, 0.0], "contacts": [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], "alpha2": [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "30/ellipsoid": {"N": 1600000, "N_run": 200000, "means": [0.618478, 0.294668, 0.515385, -3.13844e-05, 0.631361, 0.937652, 1.17371], "sd": [8.25543e-05, 0.000222575, 0.000204817, 0.000164468, 0.000186268, 0.000288931, 0.000488978], "contacts": [0.826314, 0.17366, 2.5e-05, 6.25e-07, 0.0, 0.0], "alpha2": [0.0686769, 0.192873, 0.285714, 0.188499, 0.138816, 0.0889269, 0.0324544, 0.00399125, 4.8125e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "30/prism": {"N": 1600000, "N_run": 200000, "means": [0.621973, 0.312536, 0.476317, -7.25832e-05, 0.525751, 0.490836, 1.64408], "sd": [0.000189003, 0.000300715, 0.00036796, 0.000345071, 0.000393177, 0.000497366, 0.00132766], "contacts": [0.499053, 0.368958, 0.120852, 0.0111281, 9.375e-06, 0.0], "alpha2": [0.0591269, 0.123674, 0.229615, 0.274242, 0.125522, 0.0669631, 0.0517031, 0.0379644, 0.02397, 0.00721875, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "30/cutPrism": {"N": 1600000, "N_run": 200000, "means": [0.639328, 0.316052, 0.504851, -7.51433e-05, 0.595732, 0.616427, 1.43338], "sd": [0.00021349, 0.000356818, 0.000392755, 0.000507639, 0.000319134, 0.000400201, 0.00149262], "contacts": [0.629438, 0.314681, 0.0492775, 0.00628, 0.000318125, 5.625e-06], "alpha2": [0.0702406, 0.149885, 0.234305, 0.236129, 0.137734, 0.0798325, 0.0493144, 0.0273794, 0.012265, 0.00291563, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "60/sphere": {"N": 1600000, "N_run": 200000, "means": [0.370039, 0.258689, 0.264593, -1.09086e-19, 0.27547, 0.588518, 1.0], "sd": [5.93439e-17, 0.0, 0.0, 2.07044e-19, 5.93439e-17, 1.18688e-16, 0.0], "contacts": [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], "alpha2": [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "60/ellipsoid": {"N": 1600000, "N_run": 200000, "means": [0.400132, 0.23146, 0.267971, 0.000183689, 0.287323, 0.636916, 1.19869], "sd": [0.000234955, 0.000215722, 0.000361209, 0.000390511, 0.000208644, 0.000388578, 0.00115848], "contacts": [0.801644, 0.198021, 0.00033375, 1.25e-06, 0.0, 0.0], "alpha2": [0.0246319, 0.0986769, 0.197986, 0.210538, 0.111629, 0.102036, 0.0976356, 0.0784088, 0.0467925, 0.0228131, 0.00733937, 0.00135, 0.00014875, 1.4375e-05, 0.0, 0.0, 0.0, 0.0]},
    "60/prism": {"N": 1600000, "N_run": 200000, "means": [0.409723, 0.201849, 0.237298, -8.68146e-05, 0.236599, 0.318956, 1.98193], "sd": [0.000203707, 0.000215422, 0.000494345, 0.000439077, 0.000213552, 0.000353056, 0.00215614], "contacts": [0.392107, 0.347989, 0.165591, 0.076555, 0.0157106, 0.0020475], "alpha2": [0.03489, 0.102259, 0.189589, 0.193236, 0.110039, 0.0741762, 0.0546, 0.04402, 0.0379713, 0.0331531, 0.0288206, 0.0254669, 0.0242075, 0.0243537, 0.0152044, 0.00668812, 0.00132562, 6.25e-07]},
    "60/cutPrism": {"N": 1600000, "N_run": 200000, "means": [0.427289, 0.226557, 0.258833, -2.43422e-06, 0.275738, 0.40353, 1.5891], "sd": [0.000129904, 0.000201465, 0.000490137, 0.000258457, 0.000232971, 0.000487845, 0.00152781], "contacts": [0.568854, 0.315036, 0.0857406, 0.0206181, 0.00804125, 0.00171], "alpha2": [0.0369631, 0.0903544, 0.177911, 0.207835, 0.116698, 0.0864856, 0.069605, 0.0564325, 0.0438669, 0.0336356, 0.0253625, 0.018315, 0.014655, 0.0129606, 0.0068625, 0.00197437, 8.375e-05, 0.0]},
    "90/sphere": {"N": 1600000, "N_run": 200000, "means": [0.190218, 0.190218, 4.10075e-17, 1.58683e-19, 0.0361827, 1.82865e-16, 1.0], "sd": [2.9672e-17, 2.9672e-17, 4.67707e-19, 5.34776e-19, 0.0, 1.98959e-19, 0.0], "contacts": [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], "alpha2": [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.570166, 0.429834, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "90/ellipsoid": {"N": 1600000, "N_run": 200000, "means": [0.227254, 0.135319, -0.000168737, 4.60178e-05, 0.0810075, 0.296338, 1.18422], "sd": [6.92634e-05, 8.27554e-05, 0.000280504, 0.00023174, 5.939e-05, 0.000294492, 0.000573397], "contacts": [0.815827, 0.18413, 4.3125e-05, 0.0, 0.0, 0.0], "alpha2": [0.00214812, 0.0212681, 0.0428663, 0.0848931, 0.0794894, 0.0738863, 0.0683362, 0.0645638, 0.0622731, 0.0619675, 0.0639969, 0.0685237, 0.0741669, 0.0798481, 0.0849513, 0.0433031, 0.0214175, 0.00210062]},
    "90/prism": {"N": 1600000, "N_run": 200000, "means": [0.282262, 0.139861, 5.12431e-05, 8.88014e-05, 0.103355, 0.195179, 2.39304], "sd": [0.000113253, 0.000133974, 0.000375081, 0.000324074, 9.04886e-05, 0.00024539, 0.00303929], "contacts": [0.252521, 0.373568, 0.18282, 0.130405, 0.0412806, 0.019405], "alpha2": [0.0116375, 0.0370287, 0.0695644, 0.102437, 0.0898225, 0.0605938, 0.0476425, 0.04215, 0.0393912, 0.0392031, 0.04193, 0.0476769, 0.0603525, 0.0898262, 0.102472, 0.0693737, 0.0371519, 0.0117456]},
    "90/cutPrism": {"N": 1600000, "N_run": 200000, "means": [0.276137, 0.147678, -0.000291739, 8.7574e-05, 0.106645, 0.227803, 1.83699], "sd": [0.000148583, 0.000102485, 0.000595305, 0.000337135, 9.02159e-05, 0.000210481, 0.00187803], "contacts": [0.459484, 0.355931, 0.117021, 0.0344019, 0.0238125, 0.00934937], "alpha2": [0.00959, 0.0284387, 0.0586, 0.100894, 0.0836106, 0.0661481, 0.055025, 0.0496813, 0.0473013, 0.047505, 0.0495906, 0.0553737, 0.0660831, 0.0838231, 0.101828, 0.058475, 0.028315, 0.0097175]},
}


# The distributions of the kernel before the third-order gap bound, the
# dense-output touch location and the Newton contact solve (commit 20e9733,
# benchmarks/README.md, section Rebound): 8 runs of 200 000 trials per shape
# (seeds 101-108, as above), pooled the same way.
REFERENCE_BEFORE_GAP_BOUND: dict[str, dict[str, object]] = {
    "30/sphere": {"N": 1600000, "N_run": 200000, "means": [0.600037, 0.297554, 0.521062, 0.0, 0.657543, 0.862407, 1.0], "sd": [1.18688e-16, 0.0, 0.0, 0.0, 0.0, 1.18688e-16, 0.0], "contacts": [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], "alpha2": [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "30/ellipsoid": {"N": 1600000, "N_run": 200000, "means": [0.618494, 0.294714, 0.51532, -6.70377e-05, 0.631343, 0.937623, 1.17341], "sd": [0.000197809, 0.000167888, 0.000345127, 0.000128529, 0.000211037, 0.000208789, 0.00106119], "contacts": [0.826613, 0.173364, 2.3125e-05, 0.0, 0.0, 0.0], "alpha2": [0.0690031, 0.193153, 0.285419, 0.187423, 0.139311, 0.0889844, 0.0326, 0.00405938, 4.875e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "30/prism": {"N": 1600000, "N_run": 200000, "means": [0.621878, 0.312554, 0.476158, 6.48e-05, 0.525514, 0.490532, 1.64482], "sd": [0.000211525, 0.000238818, 0.000320896, 0.000381101, 0.000227854, 0.000316327, 0.00180003], "contacts": [0.498736, 0.368939, 0.121106, 0.0112075, 1.125e-05, 0.0], "alpha2": [0.0587944, 0.123643, 0.229692, 0.274259, 0.125517, 0.06745, 0.0514812, 0.0379406, 0.0239744, 0.00724813, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "30/cutPrism": {"N": 1600000, "N_run": 200000, "means": [0.6394, 0.316273, 0.504854, -1.72102e-05, 0.595734, 0.616443, 1.43336], "sd": [0.000205669, 0.000230444, 0.000363028, 0.000364886, 0.000275654, 0.000311264, 0.00143599], "contacts": [0.629371, 0.314887, 0.0490975, 0.00631187, 0.0003225, 1.0625e-05], "alpha2": [0.0697456, 0.149874, 0.234624, 0.236085, 0.138035, 0.0799969, 0.0492775, 0.0274819, 0.0120275, 0.0028525, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "60/sphere": {"N": 1600000, "N_run": 200000, "means": [0.370039, 0.258689, 0.264593, 0.0, 0.27547, 0.588518, 1.0], "sd": [5.93439e-17, 0.0, 0.0, 0.0, 5.93439e-17, 1.18688e-16, 0.0], "contacts": [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], "alpha2": [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "60/ellipsoid": {"N": 1600000, "N_run": 200000, "means": [0.400114, 0.23153, 0.267917, -2.73183e-05, 0.28726, 0.636865, 1.1988], "sd": [0.000116704, 0.000179911, 0.00020924, 0.000203878, 0.000139604, 0.000463813, 0.000679469], "contacts": [0.801497, 0.198204, 0.000299375, 0.0, 0.0, 0.0], "alpha2": [0.0245319, 0.0984, 0.197886, 0.210815, 0.111375, 0.102235, 0.0980869, 0.0783981, 0.0470756, 0.0224344, 0.00731188, 0.0012925, 0.00014875, 8.125e-06, 6.25e-07, 0.0, 0.0, 0.0]},
    "60/prism": {"N": 1600000, "N_run": 200000, "means": [0.409624, 0.201989, 0.237165, -6.32652e-07, 0.236509, 0.318955, 1.9816], "sd": [0.000187861, 0.000196652, 0.000314643, 0.000254092, 0.000211163, 0.000326039, 0.00221625], "contacts": [0.39291, 0.346851, 0.1657, 0.0768313, 0.0157038, 0.00200437], "alpha2": [0.0350956, 0.101209, 0.19068, 0.192679, 0.10979, 0.0743112, 0.0543856, 0.0445169, 0.0380606, 0.032955, 0.0288888, 0.0257387, 0.0242188, 0.0244306, 0.01518, 0.00650375, 0.00135562, 0.0]},
    "60/cutPrism": {"N": 1600000, "N_run": 200000, "means": [0.427375, 0.226578, 0.259075, -4.57184e-05, 0.275837, 0.403691, 1.58923], "sd": [0.000260191, 0.000247667, 0.000405803, 0.000544134, 0.000219241, 0.000294081, 0.0017128], "contacts": [0.568865, 0.314842, 0.0861056, 0.0203206, 0.00813188, 0.00173438], "alpha2": [0.0368312, 0.0903694, 0.178193, 0.208045, 0.116902, 0.0862944, 0.0700056, 0.056205, 0.0443988, 0.0332225, 0.0249031, 0.0183369, 0.0145088, 0.0128875, 0.00682875, 0.00198875, 7.9375e-05, 0.0]},
    "90/sphere": {"N": 1600000, "N_run": 200000, "means": [0.190218, 0.190218, 3.14947e-17, 0.0, 0.0361827, 7.43441e-17, 1.0], "sd": [2.9672e-17, 2.9672e-17, 0.0, 0.0, 0.0, 1.3177e-32, 0.0], "contacts": [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], "alpha2": [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]},
    "90/ellipsoid": {"N": 1600000, "N_run": 200000, "means": [0.227357, 0.135355, 0.000112348, 3.1622e-05, 0.0810606, 0.296496, 1.18506], "sd": [0.000178794, 0.000122245, 0.000180927, 0.000342729, 0.000108952, 0.000289925, 0.00135022], "contacts": [0.814996, 0.184953, 5.125e-05, 0.0, 0.0, 0.0], "alpha2": [0.00208625, 0.021435, 0.0433281, 0.0848725, 0.0798919, 0.0741244, 0.0682413, 0.0643112, 0.0622863, 0.0620119, 0.0638231, 0.0682831, 0.0740069, 0.0798556, 0.08501, 0.0432094, 0.0211975, 0.00202563]},
    "90/prism": {"N": 1600000, "N_run": 200000, "means": [0.282326, 0.139892, -1.79313e-05, 4.38922e-05, 0.103373, 0.195109, 2.39253], "sd": [0.000112085, 5.93835e-05, 0.000456947, 0.000421444, 8.2405e-05, 0.000231674, 0.00269386], "contacts": [0.252119, 0.374546, 0.182465, 0.130284, 0.0412213, 0.0193637], "alpha2": [0.0115656, 0.0370506, 0.0698362, 0.102535, 0.0899369, 0.0601987, 0.0473906, 0.0419269, 0.039455, 0.0393913, 0.0418162, 0.0476931, 0.0601938, 0.0899063, 0.102684, 0.069985, 0.0369144, 0.01152]},
    "90/cutPrism": {"N": 1600000, "N_run": 200000, "means": [0.276098, 0.147641, -0.000101953, 5.94538e-05, 0.106612, 0.227795, 1.83568], "sd": [0.000122122, 0.000124785, 0.000401855, 0.000348036, 8.89475e-05, 0.000209925, 0.00176797], "contacts": [0.459867, 0.35636, 0.116323, 0.0342562, 0.0238538, 0.00934], "alpha2": [0.00965, 0.0285156, 0.0583956, 0.101055, 0.0840619, 0.0659825, 0.0551481, 0.0494888, 0.0476844, 0.0475856, 0.0496194, 0.0549075, 0.0654481, 0.0841788, 0.10147, 0.0586625, 0.0284937, 0.0096525]},
}


def _merge_sphere_normal_bins(stats: dict[str, dict[str, object]]) -> dict[str, dict[str, object]]:
    """The sphere at alpha1 = 90 deg rebounds at alpha2 = 90 deg exactly, on the edge
    between the alpha2 bins 80-90 and 90-100 deg: its split between them is round-off
    (57/43 in the reference, from the random orientations of the general code; all in
    one bin with the closed form the sampler uses for spheres).  Both bins merged."""
    out = dict(stats)
    if "90/sphere" in out:
        row = dict(out["90/sphere"])
        a2 = list(row["alpha2"])  # type: ignore[call-overload]
        a2[8], a2[9] = a2[8] + a2[9], 0.0
        row["alpha2"] = a2
        out["90/sphere"] = row
    return out


def test_statistics_agree_with_the_kernel_before_the_speedup(case: Path) -> None:
    """Means within 5 standard errors, contacts and alpha2 distributions by the
    two-sample chi-square test (p >= 1e-6), at 100 000 trials per shape: against
    the kernel before the speed-up of the separation test and against the kernel
    before the third-order gap bound (the same run)."""
    _set(case, "alpha1", "(30 60 90)")
    _set(case, "indicatrix3D", "false")
    _set(case, "blockSize", "16384")
    _run(case, "-nTrials", "100000", "-seed", "2026")
    this = _merge_sphere_normal_bins(rebound.run_statistics(_out(case)))
    for name, reference in (("before the speed-up", REFERENCE_BEFORE_SPEEDUP),
                            ("before the gap bound", REFERENCE_BEFORE_GAP_BOUND)):
        failures, worst = rebound.compare_statistics(_merge_sphere_normal_bins(reference), this)
        assert not failures, name + ":\n" + "\n".join(failures)
        assert worst["z"] > 0.1 and worst["p"] < 0.9, name  # a real comparison (not identical data)


def _summary_errors(case: Path) -> float:
    """The largest relative standard error of mean V and mean v in summary.csv."""
    with open(_out(case) / "summary.csv") as f:
        rows = list(csv.DictReader(f))
    return max(max(float(r["se_V"]) / abs(float(r["mean_V"])),
                   float(r["se_v"]) / abs(float(r["mean_v"]))) for r in rows)


def test_target_error_continues_the_streams(case: Path, case_copy, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """-targetError doubles the trials until the error is reached; the result is exactly
    that of one run of the final number of trials (the streams are continued), and the
    error it reports is the one in summary.csv."""
    _set(case, "population/fractions", "{ sphere 1; prism 1; }")
    _run(case, "-targetError", "0.003")
    report = json.loads((_out(case) / "targetError.json").read_text())
    n = report["trials_per_angle_and_shape"]
    assert report["reached"] and report["relative_error"] <= 0.003
    assert n > N_TRIALS  # it had to double at least once
    assert _summary_errors(case) == pytest.approx(report["relative_error"], rel=1e-5)

    fixed = tmp_path / "fixed"
    shutil.copytree(case, fixed)
    shutil.rmtree(fixed / "postProcessing")
    _run(fixed, "-nTrials", str(n))
    assert (_out(fixed) / "summary.csv").read_text() == (_out(case) / "summary.csv").read_text()


def test_target_error_cap_is_said(case: Path) -> None:
    proc = _run(case, "-targetError", "1e-6", "-maxTrials", "6000")
    report = json.loads((_out(case) / "targetError.json").read_text())
    assert not report["reached"] and report["trials_per_angle_and_shape"] == 6000
    assert "NOT reached" in proc.stdout + proc.stderr


def test_block_random_draws_are_those_of_foam_random() -> None:
    """The sampler's inline generator (``Foam::blockRandom``) against OpenFOAM's
    own ``Foam::Random``: 10^6 mixed uniform and Gaussian draws per seed, equal
    to the bit (``Test-blockRandom``; seeds as the sampler's streams give them,
    up to 2^31 - 1)."""
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-blockRandom"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    seeds = ("0", "1", "2", "12345", "1073741824", "2147483647")
    proc = subprocess.run([str(exe), "-draws", "1000000", *seeds], capture_output=True, text=True, timeout=300)
    rows = [line.split() for line in proc.stdout.splitlines()]
    assert [r[0] for r in rows] == list(seeds), proc.stdout + proc.stderr
    for seed, draws, mismatches, first in rows:
        assert (int(draws), int(mismatches), int(first)) == (1_000_000, 0, -1), (seed, mismatches, first)
    assert proc.returncode == 0
