"""The exact oblique-shock relation against hand-computed and tabulated (NACA 1135) values."""

from __future__ import annotations

import math

import pytest

from dustyfoam.oblique import (
    ObliqueShock,
    band_entry,
    ObliqueShockError,
    deflection,
    detachment_angle,
    max_deflection_angle,
    shock_angle,
    wedge_pressure_ratio,
)


def test_hand_computed_m2_wedge_10deg() -> None:
    """M = 2, theta = 10 deg: beta = 39.31 deg, p2/p1 = 1.7066, M2 = 1.6405.

    By hand at beta = 39.3139 deg: sin(beta) = 0.63354, Mn = 1.26708, Mn^2 = 1.60549;
    tan(theta) = 2 cot(beta) (Mn^2 - 1)/(M^2 (1.4 + cos 2 beta) + 2)
               = 2 (1.22116)(0.60549)/(4 (1.4 + 0.19718) + 2) = 1.47880/8.38873 = 0.17628,
    theta = atan(0.17628) = 9.997 deg; p2/p1 = 1 + (2.8/2.4)(0.60549) = 1.7064.
    """
    shock = ObliqueShock(2.0, math.radians(10.0))
    assert math.degrees(shock.beta) == pytest.approx(39.3139, abs=2e-3)
    assert shock.pressure_ratio == pytest.approx(1.7066, abs=5e-4)
    assert shock.mach_behind == pytest.approx(1.6405, abs=5e-4)


@pytest.mark.parametrize(
    "mach, theta_deg, beta_deg, p_ratio",
    [
        (3.0, 20.0, 37.76, 3.771),  # NACA 1135 chart 2 and the oblique-shock tables
        (3.0, 10.0, 27.38, 2.054),
        (2.0, 20.0, 53.42, 2.843),
    ],
)
def test_tabulated_values(mach: float, theta_deg: float, beta_deg: float, p_ratio: float) -> None:
    beta = shock_angle(mach, math.radians(theta_deg))
    assert math.degrees(beta) == pytest.approx(beta_deg, abs=0.02)
    assert wedge_pressure_ratio(mach, math.radians(theta_deg)) == pytest.approx(p_ratio, rel=2e-3)


def test_detachment_angles() -> None:
    """Largest deflections: 22.97 deg at M = 2 (beta 64.67 deg), 34.07 deg at M = 3."""
    assert math.degrees(detachment_angle(2.0)) == pytest.approx(22.974, abs=2e-3)
    assert math.degrees(max_deflection_angle(2.0)) == pytest.approx(64.67, abs=0.01)
    assert math.degrees(detachment_angle(3.0)) == pytest.approx(34.07, abs=0.01)


def test_weak_and_strong_solutions_deflect_alike() -> None:
    theta = math.radians(15.0)
    weak, strong = shock_angle(3.178, theta), shock_angle(3.178, theta, strong=True)
    assert weak < strong
    for beta in (weak, strong):
        assert deflection(3.178, beta) == pytest.approx(theta, abs=1e-12)


def test_vanishing_deflection_is_the_mach_wave() -> None:
    assert shock_angle(3.0, 0.0) == pytest.approx(math.asin(1 / 3))
    assert wedge_pressure_ratio(3.0, math.radians(1e-6)) == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("mach, theta_deg", [(0.8, 5.0), (2.0, 25.0)])
def test_no_attached_shock_is_refused(mach: float, theta_deg: float) -> None:
    with pytest.raises(ObliqueShockError):
        shock_angle(mach, math.radians(theta_deg))


def test_band_entry_is_where_the_profile_stays_in_the_band() -> None:
    """A profile that dips into the band and leaves it again enters it for good only later."""
    profile = {1.0: 1.05, 2.0: 1.015, 3.0: 1.03, 4.0: 1.019, 5.0: 1.01, 6.0: 0.99}
    assert band_entry(profile, 0.02) == 4.0
    assert band_entry(profile, 0.06) == 1.0
    assert band_entry({1.0: 1.01, 2.0: 1.03}, 0.02) is None
    assert band_entry({}, 0.02) is None
