"""The relative L2 distance of Delta E/E(theta) between two wall statistics
(``dustyfoam.particles.l2_difference``), against values computed by hand.

Two bins of a reference b (ΔE/E 0.8 and 0.2, 99 and 1 impacts) and a run a
that differs by 0.1 in the sparse second bin only:

- every bin alike: sqrt(0.1² / (0.8² + 0.2²)) = 0.1/sqrt(0.68);
- by the reference's impacts: sqrt(1·0.1² / (99·0.8² + 1·0.2²)) = 0.1/sqrt(63.4).

Bins beyond theta_max or without an impact in either run are left out, and an
unknown weighting is refused.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from dustyfoam.particles import WallBins, l2_difference


def bins(theta: list[float], parcels: list[float], dE: list[float]) -> WallBins:
    n = len(theta)
    zeros = np.zeros(n)
    return WallBins(
        theta_deg=np.array(theta), parcels=np.array(parcels, dtype=float), particles=np.array(parcels, dtype=float),
        mean_dE_over_E=np.array(dE), stderr_dE_over_E=zeros, mean_impact_angle_deg=zeros,
        mean_impact_speed_m_s=zeros, mean_contacts=zeros, energy_lost_J=zeros,
    )


def test_bins_alike_and_by_impacts() -> None:
    ref = bins([2.5, 87.5], [99, 1], [0.8, 0.2])
    run = bins([2.5, 87.5], [10, 1], [0.8, 0.3])
    assert l2_difference(run, ref) == pytest.approx(0.1 / math.sqrt(0.68), rel=1e-12)
    assert l2_difference(run, ref, weighting="impacts") == pytest.approx(0.1 / math.sqrt(63.4), rel=1e-12)


def test_bins_left_out() -> None:
    # the third bin is beyond theta_max, the fourth has no impact in the run
    ref = bins([2.5, 7.5, 92.5, 12.5], [4, 4, 4, 4], [0.5, 0.5, 0.1, 0.5])
    run = bins([2.5, 7.5, 92.5, 12.5], [1, 1, 1, 0], [0.5, 0.6, 0.9, 0.0])
    expected = math.sqrt(0.1**2 / (2 * 0.5**2))
    assert l2_difference(run, ref, theta_max=90.0) == pytest.approx(expected, rel=1e-12)
    assert l2_difference(run, ref, theta_max=90.0, weighting="impacts") == pytest.approx(expected, rel=1e-12)
    assert l2_difference(run, ref, theta_max=1.0) == math.inf


def test_unknown_weighting_refused() -> None:
    ref = bins([2.5], [1], [0.5])
    with pytest.raises(ValueError, match="weighting 'parcels'"):
        l2_difference(ref, ref, weighting="parcels")
