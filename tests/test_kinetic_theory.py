"""Kinetic-theory references (dustyfoam.kinetic) and their link to the C++ kernel.

- hand-derived limits of the collision frequency and of the
  homogeneous-cooling ODEs (Haff's law, elastic limits, the asymptotic
  T_rot/T_tr of the homogeneous cooling state);
- the independent link between kernel and theory: Monte Carlo averages of
  the C++ collision kernel over collision-weighted Maxwellian pairs
  (``Test-particleCollision -sample``) against the per-collision energy
  changes that the ODEs are built from.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy import integrate

from dustyfoam.kinetic import (
    CoolingCase,
    RoughSpheres,
    collision_frequency,
    collision_frequency_per_mass,
    mean_relative_speed,
)

# --------------------------------------------------------------------------- #
# Collision frequency
# --------------------------------------------------------------------------- #


def test_mean_relative_speed_by_quadrature() -> None:
    kT, m = 3.7e-15, 2.1e-12
    s2 = 2 * kT / m  # variance of one component of g = v_j - v_i

    def pdf(g: float) -> float:
        return 4 * math.pi * g**2 * (2 * math.pi * s2) ** -1.5 * math.exp(-g * g / (2 * s2))

    scale = math.sqrt(s2)
    norm, _ = integrate.quad(pdf, 0, 40 * scale)
    mean, _ = integrate.quad(lambda g: g * pdf(g), 0, 40 * scale)
    assert norm == pytest.approx(1.0, rel=1e-10)
    assert mean == pytest.approx(mean_relative_speed(kT, m), rel=1e-10)


def test_collision_frequency() -> None:
    n, d, kT, m = 4e12, 1e-5, 3.7e-15, 2.1e-12
    # n pi d^2 <g>
    assert collision_frequency(n, d, kT, m) == pytest.approx(
        n * math.pi * d * d * mean_relative_speed(kT, m), rel=1e-14
    )
    assert collision_frequency_per_mass(n, d, kT / m) == pytest.approx(
        collision_frequency(n, d, kT, m), rel=1e-14
    )
    # scaling: linear in n, quadratic in d, sqrt in T/m
    assert collision_frequency(2 * n, d, kT, m) == pytest.approx(2 * collision_frequency(n, d, kT, m))
    assert collision_frequency(n, 3 * d, 4 * kT, m) == pytest.approx(
        18 * collision_frequency(n, d, kT, m)
    )


def test_mean_relative_speed_by_sampling() -> None:
    rng = np.random.default_rng(11)
    kT, m = 1.0, 1.0
    v = rng.normal(scale=math.sqrt(kT / m), size=(2, 400_000, 3))
    g = np.linalg.norm(v[1] - v[0], axis=1)
    assert g.mean() == pytest.approx(mean_relative_speed(kT, m), rel=4e-3)


# --------------------------------------------------------------------------- #
# Coefficients and ODE limits
# --------------------------------------------------------------------------- #


def test_sign_convention() -> None:
    s = RoughSpheres(0.5, 0.9)
    assert s.e_n == 0.5 and s.beta == -0.9
    assert s.eta == pytest.approx(0.4 * 0.1 / 2.8)
    # smooth: a_pt = 1 <=> beta = -1 <=> eta = 0
    assert RoughSpheres(0.5, 1.0).eta == 0.0
    # perfectly rough: a_pt = -1 <=> beta = 1 <=> eta = q/(1+q)
    assert RoughSpheres(1.0, -1.0).eta == pytest.approx(0.4 / 1.4)


@pytest.mark.parametrize(("a_pn", "a_pt"), [(-0.1, 0.5), (1.1, 0.5), (0.5, 1.2), (0.5, -1.01)])
def test_bad_coefficients(a_pn: float, a_pt: float) -> None:
    with pytest.raises(ValueError):
        RoughSpheres(a_pn, a_pt)


def _case(a_pn: float, a_pt: float, q: float = 0.4) -> CoolingCase:
    # 10 um quartz at alpha_p = 1e-3
    d = 1e-5
    m = 2650 * math.pi / 6 * d**3
    n = 1e-3 / (math.pi / 6 * d**3)
    return CoolingCase(RoughSpheres(a_pn, a_pt, q), n=n, d=d, m=m)


def test_haff_law() -> None:
    """Smooth inelastic spheres: T_tr = T0/(1 + t/t0)^2, T_rot untouched."""
    case = _case(0.5, 1.0)
    T0 = 1e-12
    t0 = 2 / (case.G * case.spheres.A * math.sqrt(T0))
    t = np.linspace(0, 50 * t0, 101)
    T_tr, T_rot = case.solve(t, T0, 0.3 * T0)
    np.testing.assert_allclose(T_tr, case.haff(t, T0), rtol=1e-7)
    np.testing.assert_allclose(T_rot, 0.3 * T0, rtol=1e-12)
    # the initial rate is -(4/3) omega_c A T
    omega = collision_frequency(case.n, case.d, T0, case.m)
    assert case.rates(T0, 0.0)[0] == pytest.approx(-4 / 3 * omega * case.spheres.A * T0, rel=1e-12)


def test_elastic_smooth_constant() -> None:
    case = _case(1.0, 1.0)
    assert case.rates(2.0e-12, 0.5e-12) == (0.0, 0.0)


def test_elastic_rough_equipartition() -> None:
    """a_pn = 1, a_pt = -1: energy conserved, T_tr and T_rot relax to their mean."""
    case = _case(1.0, -1.0)
    T0 = 1e-12
    tau = 1 / collision_frequency(case.n, case.d, T0, case.m)
    t = np.linspace(0, 40 * tau, 81)
    T_tr, T_rot = case.solve(t, T0, 0.0)
    np.testing.assert_allclose(T_tr + T_rot, T0, rtol=1e-8)
    assert T_tr[-1] == pytest.approx(0.5 * T0, rel=1e-6)
    assert T_rot[-1] == pytest.approx(0.5 * T0, rel=1e-6)
    s = case.spheres
    assert s.A == pytest.approx(s.B) and s.B == pytest.approx(s.C)


@pytest.mark.parametrize(("a_pn", "a_pt"), [(0.5, 0.9), (0.7, -0.5), (0.9, 0.0), (0.5, -1.0)])
def test_homogeneous_cooling_state(a_pn: float, a_pt: float) -> None:
    """The ratio T_rot/T_tr tends to the root R of B + (A - C) R - B R^2 = 0;
    in that state T_tr^(-1/2) grows linearly at the rate G (A - B R)/2
    (Haff's law with an effective coefficient)."""
    case = _case(a_pn, a_pt)
    s = case.spheres
    R = s.asymptotic_ratio()
    assert s.B + (s.A - s.C) * R - s.B * R * R == pytest.approx(0.0, abs=1e-12)
    T0 = 1e-12
    tau = 1 / collision_frequency(case.n, case.d, T0, case.m)
    t = np.geomspace(tau * 1e-3, 1e6 * tau, 400)
    t = np.concatenate([[0.0], t])
    T_tr, T_rot = case.solve(t, T0, 0.0, rtol=1e-11)
    assert T_rot[-1] / T_tr[-1] == pytest.approx(R, rel=1e-4)
    growth = (T_tr[-1] ** -0.5 - T_tr[-20] ** -0.5) / (t[-1] - t[-20])
    assert growth == pytest.approx(0.5 * case.G * (s.A - s.B * R), rel=1e-3)


def test_rates_are_collision_frequency_times_energy_changes() -> None:
    case = _case(0.5, 0.9)
    T_tr, T_rot = 2e-12, 0.7e-12
    omega = collision_frequency(case.n, case.d, T_tr, case.m)
    de_tr, de_rot = case.spheres.energy_change_per_collision(T_tr, T_rot)
    rates = case.rates(T_tr, T_rot)
    # per particle: omega/2 collisions of pairs ... x 2 particles, 3/2 T each
    assert rates[0] == pytest.approx(omega / 3 * de_tr, rel=1e-12)
    assert rates[1] == pytest.approx(omega / 3 * de_rot, rel=1e-12)


# --------------------------------------------------------------------------- #
# Monte Carlo of the C++ kernel against the theory
# --------------------------------------------------------------------------- #

MC_SAMPLES = 1_000_000
MC_CASES = [
    # (a_pn, a_pt, T_rot/T_tr, q)
    (0.5, 0.9, 0.0, 0.4),
    (0.5, 0.9, 1.0, 0.4),
    (0.5, 0.9, 3.0, 0.4),
    (0.7, -0.5, 0.0, 0.4),
    (0.7, -0.5, 1.0, 0.4),
    (1.0, -1.0, 0.0, 0.4),
    (0.9, 0.0, 0.5, 0.4),
    (0.3, 0.2, 2.0, 0.25),
]


def _sample(a_pn: float, a_pt: float, t_rot: float, q: float, seed: int) -> dict[str, Any]:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-particleCollision"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    proc = subprocess.run(
        [str(exe), "-sample", str(MC_SAMPLES), "-dict", f"apn {a_pn}; apt {a_pt};",
         "-Trot", str(t_rot), "-q", str(q), "-seed", str(seed)],
        capture_output=True, text=True, timeout=300, check=False,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def mc_results() -> list[dict[str, Any]]:
    with ThreadPoolExecutor(max_workers=2) as pool:
        futures = [pool.submit(_sample, *c, 100 + i) for i, c in enumerate(MC_CASES)]
        return [f.result() for f in futures]


def test_monte_carlo_energy_changes(mc_results: list[dict[str, Any]]) -> None:
    """<dE_tr>, <dE_rot> per collision of the C++ kernel = theory within 1%.

    Tolerance: 4 standard errors and at most 1% of the larger of the two
    theoretical changes (or of 0.1 (T_tr + T_rot) where both vanish).
    """
    for r in mc_results:
        s = RoughSpheres(r["apn"], r["apt"], r["q"])
        th_tr, th_rot = s.energy_change_per_collision(r["T_tr"], r["T_rot"])
        scale = max(abs(th_tr), abs(th_rot), 0.1 * (r["T_tr"] + r["T_rot"]))
        for key, th in (("dE_tr", th_tr), ("dE_rot", th_rot)):
            mc, se = r[key], r[key + "_se"]
            diff = abs(mc - th)
            assert diff <= 4 * se + 1e-15, (r, key, th)
            assert diff <= 0.01 * scale, (r, key, th)
            if abs(th) > 0.1 * scale:
                assert diff <= 0.01 * abs(th), (r, key, th)
        assert r["collided"] == r["N"]
        assert r["max_energy_error"] < 1e-12


def test_monte_carlo_cooling_rates(mc_results: list[dict[str, Any]]) -> None:
    """The ODE's dT/dt equals omega_c/3 times the kernel's mean energy changes."""
    for r in mc_results:
        s = RoughSpheres(r["apn"], r["apt"], r["q"])
        case = CoolingCase(s, n=1.0e3, d=r["d"], m=r["m"])
        omega = collision_frequency(case.n, case.d, r["T_tr"], case.m)
        rate_tr, rate_rot = case.rates(r["T_tr"], r["T_rot"])
        scale = max(abs(rate_tr), abs(rate_rot), 0.1 * omega / 3 * (r["T_tr"] + r["T_rot"]))
        assert abs(omega / 3 * r["dE_tr"] - rate_tr) <= 0.01 * scale, r
        assert abs(omega / 3 * r["dE_rot"] - rate_rot) <= 0.01 * scale, r
        # total energy-loss rate
        total = rate_tr + rate_rot
        total_mc = omega / 3 * (r["dE_tr"] + r["dE_rot"])
        if abs(total) > 0.05 * scale:
            assert total_mc == pytest.approx(total, rel=0.01), r
