"""The cloud library beside OpenFOAM's own Lagrangian libraries.

``Test-linkBeside`` (tests/unit/Test-linkBeside) includes, in one translation
unit, the headers of intermediate, DSMC and dustyCloud and links the three
libraries; every run-time selection table must hold its library's models
(a class of one library hiding another's would drop or mix them).
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path


def test_three_libraries_in_one_executable() -> None:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "Test-linkBeside"
    assert exe.is_file(), f"{exe} is not built (tests/unit/Allwmake)"
    proc = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    tables = {m.group(1): set(m.group(2).split()) for m in
              re.finditer(r"^(.+?): \d+\((.*)\)$", proc.stdout, flags=re.M)}
    assert {"manualInjection", "patchInjection"} <= tables["intermediate InjectionModel"]
    assert {"standardWallInteraction", "rebound"} <= tables["intermediate PatchInteractionModel"]
    assert {"MaxwellianThermal", "SpecularReflection"} <= tables["DSMC WallInteractionModel"]
    assert tables["dustyCloud DustyInjectionModel"] == {"cloudBlock", "maxwellianBox", "none", "patchInflow"}
    assert tables["dustyCloud DustyCollisionModel"] == {"dsmc", "none"}
    assert tables["dustyCloud DustyWallInteractionModel"] == {
        "nonSphericalRebound", "none", "restitution", "specular", "sphereRebound", "stick"}
    assert tables["dustyCloud CloudFunction"] == {
        "erosion", "parcelHistory", "particlePhaseFields", "particleSummary", "targetError",
        "wallFaceStatistics", "wallStatistics"}
