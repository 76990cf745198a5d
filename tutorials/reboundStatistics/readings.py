#!/usr/bin/env python3
"""The paper's section 3 statements under several readings of a_n.

Runs reboundStatistics of this case on temporary copies, once per reading
(impact speed, a_n exponent n of doc/model-readings.md sect. 1, a constant a_n, friction),
and prints one Markdown table row per reading: the modes of F(alpha2) of the
non-spherical mixture per angle (1 = unimodal), the prisms' most probable
normal rebound velocity over the sphere's at 90 deg, the prisms' fraction of
rebounds with 2-5 contacts (at 30 and 90 deg) and the mean |mean - mode|.

Usage: ./readings.py [-nTrials N]      (default 100000 per angle and shape)
About a minute per reading on two cores at the default N.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from dustyfoam import rebound

CASE = Path(__file__).resolve().parent

# (label, {entry: value}) of each reading; entries of system/reboundStatisticsDict
READINGS: list[tuple[str, dict[str, str]]] = [
    ("n = 0.61 (default), 50 m/s", {"speed": "50"}),
    ("n = 0.61 (default), 100 m/s", {"speed": "100"}),
    ("n = 0.61 (default), 200 m/s", {"speed": "200"}),
    ("n = 0.61 (default), 250 m/s", {"speed": "250"}),
    ("n = 0.61 (default), 300 m/s", {"speed": "300"}),
    ("n = 0.61 (default), 600 m/s", {"speed": "600"}),
    ("n = -0.61 (literal OCR), 100 m/s", {"speed": "100", "rebound/n": "-0.61"}),
    ("n = -0.61 (literal OCR), 600 m/s", {"speed": "600", "rebound/n": "-0.61"}),
    ("a_n = 0.5 constant, 100 m/s", {"speed": "100", "rebound/normalRestitution": "constant", "rebound/an": "0.5"}),
    ("n = 0.61, no friction, 300 m/s", {"speed": "300", "rebound/friction": "none"}),
]


def run_reading(entries: dict[str, str], n_trials: int, work: Path) -> Path:
    case = work / "case"
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(CASE / "system", case / "system")
    env = {**os.environ, "PWD": str(case)}
    settings = {"nTrials": str(n_trials), "indicatrix3D": "false", "binWidth": "0.005", **entries}
    for entry, value in settings.items():
        subprocess.run(["foamDictionary", "-entry", entry, "-set", value, "system/reboundStatisticsDict"],
                       cwd=case, env=env, check=True, capture_output=True)
    subprocess.run(["reboundStatistics"], cwd=case, env=env, check=True, capture_output=True)
    return case / "postProcessing" / "reboundStatistics"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-nTrials", type=int, default=100000)
    args = parser.parse_args()
    print("| reading | modes of F, non-spherical, alpha1 = 10..90 | prism/sphere mode v+ at 90 | prism 2-5 contacts at 30 / 90 | mean contacts prism at 90 | mean |mean - mode| |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for label, entries in READINGS:
            out = run_reading(entries, args.nTrials, Path(tmp))
            c = rebound.statement_checks(out)
            rows = rebound.read_summary(out)
            modes = c["indicatrix_modes"]["nonSpherical"]  # type: ignore[index]
            fr = c["fraction_2_to_5_contacts"]["prism"]  # type: ignore[index]
            diffs = [abs(getattr(r, f"mean_{q}") - getattr(r, f"mode_{q}"))
                     for r in rows if r.shape in rebound.SHAPES[1:] for q in "Vvu"]
            print(f"| {label} | {' '.join(str(m) for m in modes.values())} "
                  f"| {c['prism_over_sphere_mode_v_90']:.2f} "
                  f"| {fr['30']:.2f} / {fr['90']:.2f} "
                  f"| {rebound.row(rows, 90, 'prism').mean_contacts:.2f} "
                  f"| {sum(diffs) / len(diffs):.3f} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
