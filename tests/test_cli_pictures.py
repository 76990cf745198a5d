"""The pictures' scenario caption (``python -m dustyfoam pictures``).

The caption line of the Mach picture and of the energy-loss figure names
the scenario from the case's own ``constant/cloudParameters``: shapes,
sizes, alpha_p_inf, collisions, wall model and the gas mesh; a change made
with ``python -m dustyfoam set`` shows in it.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

from dustyfoam import pictures
from dustyfoam.foamrun import PROJECT_DIR, copy_case

PARTICLES = PROJECT_DIR / "tutorials" / "cylinderM3" / "particles"


def test_caption_of_the_tutorial_scenario(tmp_path: Path) -> None:
    case = copy_case(PARTICLES, tmp_path / "particles")
    s = pictures.scenario(case)
    assert s.shapes == "spheres" and s.sizes == "d = 10 μm" and s.alpha == "1e-4"
    assert s.collisions == "no collisions" and s.wall == "nonSphericalRebound"
    assert "α_p∞ = 1e-4" in s.caption()


def test_caption_follows_set(tmp_path: Path) -> None:
    case = copy_case(PARTICLES, tmp_path / "particles")
    subprocess.run(
        ["python", "-m", "dustyfoam", "set", str(case), "cloudParameters",
         "shapeFractions", "{ sphere 1; prism 3; }", "sizeDistribution/type", "lognormal",
         "sizeDistribution/sigma", "1.728", "volumeFraction", "1e-3", "collisionModel", "dsmc"],
        check=True, capture_output=True,
    )
    s = pictures.scenario(case)
    assert s.shapes == "sphere + prism (1:3)"
    assert s.sizes == "lognormal sizes, d_pm = 10 μm, σ = 1.728"
    assert s.alpha == "1e-3" and s.collisions == "dsmc collisions (a_pn 0.5, a_pt 0.9)"


def test_gas_level_from_the_mesh_log(tmp_path: Path) -> None:
    gas = tmp_path / "gas"
    gas.mkdir()
    assert pictures.describe_gas(gas, 7560) == "mesh of 7 560 cells"
    (gas / "log.dustyfoam-mesh").write_text("dustyfoam-mesh: level medium: 30240 cells, M = 3.178\n")
    assert pictures.describe_gas(gas, 30240) == "medium mesh (30 240 cells)"
