"""The collisional runs' convergence study (dustyfoam.dsmcconvergence) and the
gas-level study's collisional configurations: their inputs, checked by hand."""

from __future__ import annotations

import argparse

import pytest

from dustyfoam import dsmcconvergence as D
from dustyfoam import gaslevels as G
from dustyfoam.gascase import GasCacheError


def test_run_is_level_time_step_and_courant_bound() -> None:
    assert D.parse_run("medium:2.5e-8") == ("medium", 2.5e-8, None)
    assert D.parse_run("coarse:1e-7:0") == ("coarse", 1e-7, 0.0)
    assert D.run_name("coarse", 1e-7, 0.0) == "coarse_dt1e-07_co0"


@pytest.mark.parametrize("text, message", [
    ("medium:0", "must be > 0"), ("medium:-1e-7", "must be > 0"), ("medium:fast", "expected level:deltaT"),
    ("medium", "expected level:deltaT"), ("medium:1e-7:-1", "maxCourant = -1 must be >= 0"),
    ("medium:1e-7:often", "expected level:deltaT"),
])
def test_bad_run_is_refused_by_name(text: str, message: str) -> None:
    with pytest.raises(argparse.ArgumentTypeError, match=message):
        D.parse_run(text)


def test_unknown_level_is_refused() -> None:
    with pytest.raises(GasCacheError, match="unknown gas level 'huge'"):
        D.parse_run("huge:1e-7")


def test_markdown_row_holds_every_measure() -> None:
    row = {"level": "medium", "deltaT": 5e-8, "maxCourant": 0.0, "cells": 30240,
           **{k: (0.5, 0.01) for k in D.MEASURES}}
    text = D.markdown({"shape": "sphere", "seeds": 4, "parcels": 3000, "rows": [row]})
    line = text.splitlines()[-1]
    assert line.startswith("| medium (30240) | 0.05 | 0 |") and line.count("0.5 ± 0.01") == len(D.MEASURES)


def test_collisional_gas_level_configurations() -> None:
    c = G.KNOWN["prism_10um_dsmc_1e-3"]
    assert c.collisions and c.entries()["collisionModel"] == "dsmc" and c.entries()["volumeFraction"] == "1e-3"
    assert all(not x.collisions for x in G.CONFIGURATIONS)  # the default comparison stays collision-free
