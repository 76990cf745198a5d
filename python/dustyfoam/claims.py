"""The paper's conclusions as a table of numbers: ``studies/claims.json`` and ``claims.md``.

``python -m dustyfoam.claims [--gas DIR] [--out DIR] [--seeds K] [--jobs J]
[--readings NAME ...] [--parcels-scale F] [--parcels STUDY=N ...] [--trials N]`` (run by
``tutorials/cylinderM3/Allrun-figures``).

Every statement of the paper's sections 3 and 7 is one row: the measures
that decide it, the value of each for every configuration with its standard
error over K independent seeds (the random streams of the injection, the
collisions and the rebound study; mean of the seeds' values, standard error
= their standard deviation / sqrt(K)), the paper's statement and figure, the
rule that gives the verdict (written in the row) and the verdict:
``reproduced``, ``partly`` or ``not reproduced``.

Runs:

- the rebound study of Figs. 4-7 (``reboundStatistics`` on copies of
  ``tutorials/reboundStatistics``): the validation mixture, ``--trials``
  rebounds per angle and shape and seed;
- the cylinder case (copies of ``tutorials/cylinderM3/particles`` on the
  frozen gas of ``--gas``): four shapes without/with DSMC collisions at
  alpha_p_inf = 1e-3 (Figs. 9, 10), spheres and prisms with collisions at
  1e-4, polydisperse prisms (sigma = 1.728, Fig. 12).

Readings (``--readings``; see doc/paper-claims.md): ``default`` (a_n with
A = 0.1, n = 0.61, the rebound study at 100 m/s), ``A0.03`` (A = 0.03, every
row), ``speed250`` and ``speed580`` (the rebound study at 250 and 580 m/s:
only the rows that use it).

Pattern measures of a cylinder run (from the parcels of the written times,
every 20 us): the upstream reach of each rebounded parcel (its largest
distance ahead of the cylinder's front, x = -R), its 90th and 95th
percentiles, and its largest distance from the wall (r - R, the
"flight" distance), its 50th and 95th percentiles; the rebounded layer on the stagnation line, in the strip
|y| <= 3 mm, averaged over the written times while the cloud passes (its
head at the front + 30 % of its passage to its tail at the front): the mass
density of rebounded particles within 1 mm of the front, relative to the
free-stream cloud's, and the layer's thickness, the mean distance of the
rebounded parcels in the strip ahead of the front (a first moment: steadier
than a percentile of the few parcels of a thin collisional layer). Wall measures: the fraction
of the incoming energy the wall takes over theta <= 30 deg
(``dustyfoam.particles.energy_loss_per_incoming``), the mean contacts per
rebound, and the mean spin |omega| of the rebounded parcels in flight.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import subprocess
import threading
import time
from collections.abc import Callable, Iterable
from concurrent.futures import Future, ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from dustyfoam.foamrun import PROJECT_DIR

REBOUND_CASE = PROJECT_DIR / "tutorials" / "reboundStatistics"
CYLINDER = PROJECT_DIR / "tutorials" / "cylinderM3"

REPRODUCED, PARTLY, NOT_REPRODUCED = "reproduced", "partly", "not reproduced"

RSE_TARGET = 0.05
"""Relative standard error every measure should reach (the parcels and trials are chosen for it)."""

STRIP_HALF_WIDTH = 3e-3
"""Half-width of the strip about the stagnation line of the layer measures [m]."""
LAYER_DEPTH = 1e-3
"""Depth ahead of the front over which the layer's density is taken [m]."""
WRITE_INTERVAL = 2e-5
"""Written times of the cylinder runs [s] (the parcels' snapshots)."""


# --------------------------------------------------------------------------- #
# Readings and configurations
# --------------------------------------------------------------------------- #


@dataclass(frozen=True)
class Reading:
    """One reading of the rebound model: its cloud entries and the rebound study's speed."""

    name: str
    text: str
    rebound: dict[str, str]
    """Entries of the ``rebound`` sub-dictionary (cloudParameters, reboundStatisticsDict)."""
    speed: float
    """Impact speed of the rebound study (Figs. 4-7) [m/s]."""
    cylinder: bool
    """Whether the cylinder runs differ from the default reading's."""
    configs: tuple[str, ...] | None = None
    """The cylinder configurations run under this reading (None: all); rows
    needing others are left out for it."""


READINGS: dict[str, Reading] = {
    "default": Reading("default", "a_n with A = 0.1, n = 0.61; rebound study at 100 m/s", {}, 100.0, True),
    "A0.03": Reading("A0.03", "a_n with A = 0.03 (Tabakoff-like at 300-580 m/s); rebound study at 100 m/s; "
                     "cylinder: spheres and prisms without collisions and with them at 1e-3 and 1e-4",
                     {"A": "0.03"}, 100.0, True,
                     tuple(f"{s}_{c}" for s in ("sphere", "prism") for c in ("none_1e-3", "dsmc_1e-3", "dsmc_1e-4"))),
    "speed250": Reading("speed250", "default a_n; rebound study at 250 m/s", {}, 250.0, False),
    "speed580": Reading("speed580", "default a_n; rebound study at 580 m/s (the cylinder's near-normal impacts)",
                        {}, 580.0, False),
}

SHAPES = ("sphere", "ellipsoid", "cutPrism", "prism")
LOGNORMAL = "{ type lognormal; mostProbable 10e-6; sigma 1.728; minD 1e-7; maxD 1e-4; }"


@dataclass(frozen=True)
class Config:
    """One cylinder configuration (without the reading and the seed)."""

    shape: str
    collisions: bool
    alpha: str = "1e-3"
    sizes: str = "mono"

    @property
    def name(self) -> str:
        size = "" if self.sizes == "mono" else f"_{self.sizes}"
        return f"{self.shape}{size}_{'dsmc' if self.collisions else 'none'}_{self.alpha}"

    def entries(self, reading: Reading) -> dict[str, str]:
        e = {"shapeFractions": f"{{ {self.shape} 1; }}", "volumeFraction": self.alpha,
             "collisionModel": "dsmc" if self.collisions else "none"}
        if self.sizes == "sigma1.728":
            e["sizeDistribution"] = LOGNORMAL
        e.update({f"rebound/{k}": v for k, v in reading.rebound.items()})
        return e


CONFIGS: tuple[Config, ...] = (
    *(Config(s, c) for c in (False, True) for s in SHAPES),
    Config("sphere", True, "1e-4"), Config("prism", True, "1e-4"),
    Config("prism", False, sizes="sigma1.728"),
)
"""Without collisions the volume fraction only scales the parcels' weights:
the ``*_none_1e-3`` runs are also those of 1e-4 (every measure here is a
ratio or a geometric quantity, the same to round-off)."""

PARCELS: dict[str, int] = {"none": 2000, "dsmc_1e-3": 3000, "dsmc_1e-4": 2000, "sigma1.728": 3000}
"""Parcels per cylinder run by study: without collisions, with them at 1e-3
and at 1e-4, polydisperse. From a pilot of 1000 parcels x 4 seeds: the
relative standard errors scale as N^-1/2; the table gives every measure's
error and the parcels that would bring it to RSE_TARGET (the 30-minute
budget of Allrun-figures on 2 cores does not reach it for every measure of
the collisional runs)."""


CONVERGED_PARCELS: dict[str, int] = {"dsmc_1e-3": 48000, "dsmc_1e-4": 12000}
"""Parcels of the collisional studies at which their wall-energy fraction
changes by ~2 % or less with more parcels (doc/paper-claims.md, "Collisions:
time step, parcels and cells": at 1e-3 48 000 -> 96 000 changed it by
-1.3 %; at 1e-4 3000 -> 12 000 by -2 %)."""


def study_of(config: Config) -> str:
    """The key of ``config``'s study in PARCELS."""
    return ("sigma1.728" if config.sizes != "mono" else
            f"dsmc_{config.alpha}" if config.collisions else "none")


def study_parcels(scale: float = 1.0, override: dict[str, int] | None = None) -> dict[str, int]:
    """Parcels per study: ``scale`` x PARCELS, then the studies of ``override`` set."""
    parcels = {k: max(1, int(round(scale * v))) for k, v in PARCELS.items()}
    for k, n in (override or {}).items():
        if k not in PARCELS:
            raise ValueError(f"--parcels {k}={n}: unknown study '{k}'; choose one of: {', '.join(PARCELS)}")
        if n < 1:
            raise ValueError(f"--parcels {k}={n}: at least 1 parcel")
        parcels[k] = n
    return parcels


def parcels_for(config: Config, scale: float = 1.0, override: dict[str, int] | None = None) -> int:
    """The parcels of a configuration's runs (``scale`` x PARCELS of its study, or ``override``'s)."""
    return study_parcels(scale, override)[study_of(config)]


def parse_parcels(text: str) -> tuple[str, int]:
    """``STUDY=N`` of ``--parcels``."""
    study, sep, n = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"'{text}': expected STUDY=N, e.g. dsmc_1e-3=48000")
    try:
        return study, int(n)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': N = '{n}' is not an integer") from None


def convergence_note(parcels: dict[str, int]) -> str:
    """What claims.md says of the collisional runs' parcels."""
    short = {k: n for k, n in CONVERGED_PARCELS.items() if parcels[k] < n}
    if not short:
        return ("The collisional configurations (`*_dsmc_*`) ran with at least the parcels beyond which their "
                f"wall-energy fraction changed by ~2 % or less ({CONVERGED_PARCELS}; doc/paper-claims.md, "
                "\"Collisions: time step, parcels and cells\").")
    return ("The collisional configurations (`*_dsmc_*`) are not converged in the number of parcels "
            f"({', '.join(f'{k}: {parcels[k]} < {n}' for k, n in short.items())}): a parcel "
            "collides as one, and at these N the parcels in the wall cells of the rebounded layer are optically "
            "thick (their runs warn); with more parcels the shielding grows (doc/paper-claims.md, \"Collisions: "
            "time step, parcels and cells\"). Their numbers are those of their N, not predictions; "
            f"`--parcels {' '.join(f'{k}={n}' for k, n in CONVERGED_PARCELS.items())}` gives converged ones "
            "(hours of CPU on medium).")

TRIALS = 50000
"""Rebounds per angle, shape and seed of the rebound study."""


# --------------------------------------------------------------------------- #
# The runs
# --------------------------------------------------------------------------- #


def _set(case: Path, name: str, pairs: dict[str, str]) -> None:
    from dustyfoam import dictedit

    dictedit.set_entries(case, name, list(pairs.items()))


def run_rebound(reading: Reading, seed: int, trials: int, out: Path) -> Path:
    """The rebound study of one reading and seed; its postProcessing/reboundStatistics."""
    case = out / "rebound" / f"{reading.speed:g}ms_{_rebound_tag(reading)}_s{seed}"
    result = case / "postProcessing" / "reboundStatistics"
    inputs = sorted((f.name, f.read_text()) for f in (REBOUND_CASE / "system").iterdir() if f.is_file())
    record = json.dumps({"trials": trials, "seed": seed, "speed": reading.speed, "rebound": reading.rebound,
                         "system": inputs})
    done = case / "done"
    if (result / "summary.csv").is_file() and done.is_file() and done.read_text() == record:
        return result  # run before with the same inputs
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(REBOUND_CASE / "system", case / "system")
    _set(case, "system/reboundStatisticsDict", {
        "speed": f"{reading.speed:g}", "binWidth": "0.005", "indicatrix3D": "false",
        **{f"rebound/{k}": v for k, v in reading.rebound.items()},
    })
    env = {**os.environ, "PWD": str(case)}
    with open(case / "log.reboundStatistics", "w") as log:
        subprocess.run(["reboundStatistics", "-nTrials", str(trials), "-seed", str(seed), "-threads", "1"],
                       cwd=case, env=env, check=True, stdout=log, stderr=subprocess.STDOUT)
    done.write_text(record)
    return result


def _rebound_tag(reading: Reading) -> str:
    return "_".join(f"{k}{v}" for k, v in sorted(reading.rebound.items())) or "default"


def run_cylinder(config: Config, reading: Reading, seed: int, parcels: int, gas: Path, out: Path) -> Path:
    """One cylinder run (a finished case of the same inputs is not run again)."""
    from dustyfoam import studies as S

    tag = "default" if not reading.rebound else _rebound_tag(reading)
    s = S.Scenario(f"{config.name}_{tag}_s{seed}", config.entries(reading), write_interval=WRITE_INTERVAL,
                   delta_t=S.COLLISION_DT if config.collisions else None, properties=S.seed_properties(seed))
    (out / "runs").mkdir(parents=True, exist_ok=True)
    return S.run_scenario(s, gas, out / "runs", parcels)  # reused only if run with the same inputs


# --------------------------------------------------------------------------- #
# Measures of one run
# --------------------------------------------------------------------------- #


def rebound_measures(directory: Path) -> dict[str, float]:
    """The rebound study's measures of one seed (velocities in units of |V_p^-|)."""
    from dustyfoam import rebound as R

    rows = R.read_summary(directory)
    m: dict[str, float] = {"trials": float(rows[0].N)}
    for shape in R.SHAPES[1:]:
        d = [abs(getattr(r, f"mean_{q}") - getattr(r, f"mode_{q}")) for r in rows if r.shape == shape for q in "Vvu"]
        m[f"mean_abs_mean_minus_mode/{shape}"] = float(np.mean(d))
    for a in R.angles(rows):
        ind = R.read_indicatrix2d(directory, a)
        m[f"modes_F/alpha1={a:g}"] = float(R.count_modes(*R.combine(ind, tuple(s for s in R.SHAPES[1:] if s in ind))))
    m["prism_mode_v_over_sphere_v_90"] = R.row(rows, 90, "prism").mode_v / R.row(rows, 90, "sphere").mean_v
    contacts = R.read_contacts(directory)
    for a in (30.0, 90.0):
        m[f"prism_fraction_2_5_contacts/alpha1={a:g}"] = sum(
            f for c, f in contacts.get((a, "prism"), {}).items() if 2 <= c <= 5)
    m["prism_mean_contacts/alpha1=90"] = R.row(rows, 90, "prism").mean_contacts
    for shape in ("sphere", "prism"):
        m[f"mean_spin/{shape}"] = float(np.mean([r.extra["mean_spin"] for r in rows if r.shape == shape]))
    return m


def _case_number(case: Path, name: str, entry: str) -> float:
    from dustyfoam import dictedit

    return float(dictedit.get_entry((case / "constant" / name).read_text(), entry))


def cylinder_measures(case: Path) -> dict[str, float]:
    """The pattern and wall measures of one cylinder run (cached in ``postProcessing/claims.json``)."""
    cached = case / "postProcessing" / "claims.json"
    if cached.is_file():
        return dict(json.loads(cached.read_text()))
    from dustyfoam.studies import energy_loss_incoming, written_clouds

    radius = 0.5 * _case_number(case, "caseParameters", "D")
    v_inf = _case_number(case, "caseParameters", "Uinf")
    length = _case_number(case, "cloudParameters", "cloudLength")
    width = _case_number(case, "cloudParameters", "cloudWidth")
    summary = json.loads((case / "postProcessing" / "particleSummary.json").read_text())
    # the cloud's head reaches the front after (1.5 D ahead of it to the inlet) / V
    t_head = (1.5 * 2 * radius + 2 * radius - radius) / v_inf
    t_tail = t_head + length / v_inf
    t_from = t_head + 0.3 * (t_tail - t_head)

    reach: dict[tuple[int, int], float] = {}
    flight: dict[tuple[int, int], float] = {}
    spins: list[float] = []
    layer_mass: list[float] = []
    depths: list[float] = []
    for t, cloud in written_clouds(case):
        pd = cloud.point_data
        hit = np.asarray(pd["nImpacts"]) > 0
        x = np.asarray(cloud.points)
        d = -radius - x[:, 0]
        gap = np.hypot(x[:, 0], x[:, 1]) - radius
        ids = zip(np.asarray(pd["origProcId"])[hit], np.asarray(pd["origId"])[hit], d[hit], gap[hit])
        for p, i, di, gi in ids:
            key = (int(p), int(i))
            reach[key] = max(reach.get(key, 0.0), float(di))
            flight[key] = max(flight.get(key, 0.0), float(gi))
        spins.extend(np.linalg.norm(np.asarray(pd["omega"])[hit], axis=1).tolist())
        if t_from - 1e-12 <= t <= t_tail + 1e-12:
            strip = hit & (np.abs(x[:, 1]) <= STRIP_HALF_WIDTH) & (d >= 0)
            mass = np.asarray(pd["nParticle"]) * np.asarray(pd["rho"]) * (4 / 3) * math.pi * np.asarray(pd["rEq"]) ** 3
            layer_mass.append(float(mass[strip & (d <= LAYER_DEPTH)].sum()))
            depths.extend(d[strip].tolist())
    r = np.array(list(reach.values())) if reach else np.zeros(1)
    g = np.array(list(flight.values())) if flight else np.zeros(1)
    free_stream_density = float(summary["injected_mass_kg"]) / (length * width)
    box = 2 * STRIP_HALF_WIDTH * LAYER_DEPTH
    m = {
        "parcels": float(summary["injected"]),
        "rebounded_parcels": float(len(reach)),
        "reach_p90_mm": 1e3 * float(np.percentile(r, 90)),
        "reach_p95_mm": 1e3 * float(np.percentile(r, 95)),
        "flight_p50_mm": 1e3 * float(np.percentile(g, 50)),
        "flight_p95_mm": 1e3 * float(np.percentile(g, 95)),
        "layer_density": (float(np.mean(layer_mass)) / box / free_stream_density) if layer_mass else 0.0,
        "layer_thickness_mm": 1e3 * float(np.mean(depths)) if depths else 0.0,
        "wall_energy_fraction": energy_loss_incoming(case),
        "mean_contacts": float(summary["mean_contacts"]),
        "spin_rebounded_rad_s": float(np.mean(spins)) if spins else 0.0,
        "wall_time_s": float((case / "postProcessing" / "wallTime.txt").read_text()),
    }
    cached.write_text(json.dumps(m, indent=1) + "\n")
    return m


PATTERN = ("reach_p95_mm", "layer_density", "layer_thickness_mm")
"""The pattern measures of Fig. 9's statements."""


# --------------------------------------------------------------------------- #
# Statistics over the seeds
# --------------------------------------------------------------------------- #


@dataclass
class Value:
    """A measure's mean over the seeds and its standard error."""

    value: float
    stderr: float
    n: int

    @property
    def rse(self) -> float:
        return self.stderr / abs(self.value) if self.value != 0 else (0.0 if self.stderr == 0 else math.inf)


def pool(samples: Iterable[float]) -> Value:
    """Mean of independent samples and its standard error (sd / sqrt(n), ddof 1)."""
    a = np.asarray(list(samples), dtype=float)
    se = float(a.std(ddof=1) / math.sqrt(len(a))) if len(a) > 1 else math.inf
    return Value(float(a.mean()), se, len(a))


def ratio(a: Value, b: Value) -> Value:
    """a / b with the first-order propagated standard error (independent a, b)."""
    r = a.value / b.value
    return Value(r, abs(r) * math.hypot(a.rse, b.rse), min(a.n, b.n))


def difference(a: Value, b: Value) -> Value:
    return Value(a.value - b.value, math.hypot(a.stderr, b.stderr), min(a.n, b.n))


def significant(d: Value, z: float = 3.0) -> bool:
    """|d| beyond z standard errors."""
    return abs(d.value) > z * d.stderr


def relative_change(new: Value, old: Value) -> Value:
    """(new - old) / old."""
    r = ratio(new, old)
    return Value(r.value - 1.0, r.stderr, r.n)


class Table:
    """The pooled measures: ``get(configuration, measure)``."""

    def __init__(self, samples: dict[str, dict[str, list[float]]]) -> None:
        self.samples = samples
        self.values = {c: {k: pool(v) for k, v in m.items()} for c, m in samples.items()}

    def get(self, configuration: str, measure: str) -> Value:
        return self.values[configuration][measure]


# --------------------------------------------------------------------------- #
# The rows: measures, rule, verdict
# --------------------------------------------------------------------------- #


@dataclass
class Row:
    """One statement of the paper, settled by a written rule."""

    claim: str
    paper: str
    rule: str
    verdict: str
    measures: list[dict[str, object]]
    derived: list[dict[str, object]] = field(default_factory=list)
    reading: str = "default"
    why: str = ""


def _m(table: Table, configuration: str, measure: str, label: str | None = None) -> dict[str, object]:
    v = table.get(configuration, measure)
    n = table.values[configuration].get("parcels", table.values[configuration].get("trials"))
    size = int(n.value) if n is not None else None
    need = (int(math.ceil(size * (v.rse / RSE_TARGET) ** 2)) if size and math.isfinite(v.rse) else None)
    return {"name": label or measure, "configuration": configuration, "value": v.value, "stderr": v.stderr,
            "rse": v.rse, "seeds": v.n, "N": size, "N_for_target": need}


def _d(name: str, configuration: str, v: Value) -> dict[str, object]:
    return {"name": name, "configuration": configuration, "value": v.value, "stderr": v.stderr}


def row_mean_vs_mode(t: Table, rb: str) -> Row:
    ms = [_m(t, rb, f"mean_abs_mean_minus_mode/{s}") for s in ("ellipsoid", "prism", "cutPrism")]
    vals = [t.get(rb, f"mean_abs_mean_minus_mode/{s}") for s in ("ellipsoid", "prism", "cutPrism")]
    big = [v.value >= 0.05 and significant(v) for v in vals]
    some = [v.value >= 0.02 and significant(v) for v in vals]
    verdict = REPRODUCED if all(big) else PARTLY if any(some) else NOT_REPRODUCED
    return Row("mean and most probable rebound velocities differ",
               "Figs. 4-5: the mean and most probable values of V+, v+, u+ differ noticeably", (
                   "measure: |mean - most probable| of V+/V-, v+/V-, u+/V-, averaged over alpha1 = 10..90 deg, per "
                   "non-spherical shape. reproduced: >= 0.05 for every non-spherical shape (beyond 3 s.e.); "
                   "partly: >= 0.02 for at least one; otherwise not reproduced"), verdict, ms)


def row_indicatrix(t: Table, rb: str) -> Row:
    angles = sorted(float(k.split("=")[1]) for k in t.values[rb] if k.startswith("modes_F/"))
    ms = [_m(t, rb, f"modes_F/alpha1={a:g}") for a in angles]
    modes = {a: t.get(rb, f"modes_F/alpha1={a:g}").value for a in angles}
    low_uni = all(modes[a] < 1.5 for a in angles if a <= 60)
    high = [modes[a] >= 1.5 for a in angles if a >= 80]
    verdict = (REPRODUCED if low_uni and all(high) else PARTLY if low_uni and any(high) else NOT_REPRODUCED)
    return Row("F(alpha2) unimodal below ~70 deg, bimodal above",
               "Fig. 7: the indicatrix is one-modal for 0 <= alpha1 <~ 70 deg and bimodal for alpha1 >~ 70 deg", (
                   "measure: number of maxima of F(alpha2) of the non-spherical mixture (3 deg Gaussian smoothing, "
                   "prominence 5 % of the maximum), per alpha1, mean over the seeds. reproduced: < 1.5 at every "
                   "alpha1 <= 60 deg and >= 1.5 at 80 and 90 deg (70 deg is the boundary, free); partly: unimodal "
                   "<= 60 deg and bimodal at one of 80, 90 deg; otherwise not reproduced"), verdict, ms)


def row_prism_twice(t: Table, rb: str) -> Row:
    v = t.get(rb, "prism_mode_v_over_sphere_v_90")
    verdict = (REPRODUCED if 1.5 <= v.value <= 2.5 else
               PARTLY if v.value > 1.2 and significant(difference(v, Value(1.0, 0.0, v.n))) else NOT_REPRODUCED)
    return Row("prisms' most probable v+ about twice the sphere's at 90 deg",
               "Fig. 5 and sect. 7: the most probable normal rebound velocity of prisms is two times higher than "
               "that of spheres at alpha1 = 90 deg", (
                   "measure: most probable v+/V- of prisms (bins of 0.005) over the sphere's exact v+/V- = a_n "
                   "(deterministic for Omega- = 0). reproduced: 1.5 <= ratio <= 2.5; partly: ratio > 1.2 beyond "
                   "3 s.e. of 1 (higher, not twice); otherwise not reproduced"), verdict,
               [_m(t, rb, "prism_mode_v_over_sphere_v_90")])


def row_contacts(t: Table, rb: str, cyl: str) -> Row:
    frac = t.get(rb, "prism_fraction_2_5_contacts/alpha1=90")
    mean = t.get(f"{cyl}:prism_none_1e-3", "mean_contacts")
    a, b = frac.value >= 0.5, 2.0 <= mean.value <= 5.0
    verdict = REPRODUCED if a and b else PARTLY if a or b else NOT_REPRODUCED
    return Row("prisms make 2-5 contacts per rebound",
               "sect. 7: prismatic particles experience as a rule from 2 to 5 collisions during one rebound", (
                   "measures: fraction of prism rebounds with 2-5 contacts at alpha1 = 90 deg (rebound study), mean "
                   "contacts per rebound of prisms on the cylinder. reproduced: fraction >= 0.5 and mean contacts "
                   "in [2, 5]; partly: one of the two; otherwise not reproduced"), verdict, [
                   _m(t, rb, "prism_fraction_2_5_contacts/alpha1=90"), _m(t, rb, "prism_fraction_2_5_contacts/alpha1=30"),
                   _m(t, rb, "prism_mean_contacts/alpha1=90"),
                   *(_m(t, f"{cyl}:{s}_none_1e-3", "mean_contacts") for s in _run_shapes(t, cyl, "none_1e-3"))])


def row_reach(t: Table, cyl: str) -> Row:
    ms = [_m(t, f"{cyl}:{s}_none_1e-3", k) for s in SHAPES
          for k in ("reach_p90_mm", "reach_p95_mm", "flight_p50_mm", "flight_p95_mm")]
    sphere = t.get(f"{cyl}:sphere_none_1e-3", "reach_p95_mm")
    ratios = {s: ratio(t.get(f"{cyl}:{s}_none_1e-3", "reach_p95_mm"), sphere) for s in SHAPES[1:]}
    derived = [_d("reach_p95 / sphere's", f"{cyl}:{s}_none_1e-3", r) for s, r in ratios.items()]
    far = [ratios[s].value >= 2 and significant(difference(ratios[s], Value(1, 0, 4))) for s in ("prism", "cutPrism")]
    farther = [ratios[s].value > 1 and significant(difference(ratios[s], Value(1, 0, 4))) for s in ("prism", "cutPrism")]
    verdict = REPRODUCED if all(far) else PARTLY if any(farther) else NOT_REPRODUCED
    return Row("non-spheres fly off much farther than spheres",
               "Fig. 9 top row: prisms and cut prisms fly off from the cylinder after rebound much farther than "
               "spheres (and ellipsoids) of the same size", (
                   "measure: 95th percentile of the upstream reach of rebounded parcels, without collisions. "
                   "reproduced: prisms' and cut prisms' >= 2 x the spheres' (ratio beyond 3 s.e. of 1); partly: "
                   "larger beyond 3 s.e. for at least one of them; otherwise not reproduced (ellipsoids reported)"),
               verdict, ms, derived)


def row_twist(t: Table, rb: str, cyl: str) -> Row:
    r1 = ratio(t.get(rb, "mean_spin/prism"), t.get(rb, "mean_spin/sphere"))
    r2 = ratio(t.get(f"{cyl}:prism_none_1e-3", "spin_rebounded_rad_s"),
               t.get(f"{cyl}:sphere_none_1e-3", "spin_rebounded_rad_s"))
    strong = [r.value >= 2 and significant(difference(r, Value(1, 0, 4))) for r in (r1, r2)]
    more = [r.value > 1 and significant(difference(r, Value(1, 0, 4))) for r in (r1, r2)]
    verdict = REPRODUCED if all(strong) else PARTLY if any(more) else NOT_REPRODUCED
    return Row("prisms are much more strongly twisted than spheres",
               "sect. 7 and conclusion: prisms are much stronger twisted in particle-wall collisions than spheres", (
                   "measures: mean spin after rebound (rebound study, averaged over alpha1, the utility's mean_spin) "
                   "and mean |omega| of the rebounded parcels in flight on the cylinder, prisms over spheres. "
                   "reproduced: both ratios >= 2 (beyond 3 s.e. of 1); partly: at least one ratio > 1 beyond 3 s.e.; "
                   "otherwise not reproduced"), verdict,
               [_m(t, rb, "mean_spin/prism"), _m(t, rb, "mean_spin/sphere"),
                _m(t, f"{cyl}:prism_none_1e-3", "spin_rebounded_rad_s"),
                _m(t, f"{cyl}:sphere_none_1e-3", "spin_rebounded_rad_s")],
               [_d("spin ratio prism/sphere, rebound study", rb, r1),
                _d("spin ratio prism/sphere, cylinder", cyl, r2)])


def _changes(t: Table, cyl: str, shapes: Iterable[str], alpha: str,
             measures: Iterable[str]) -> tuple[list[dict[str, object]], list[dict[str, object]], dict[str, dict[str, Value]]]:
    ms, derived, ch = [], [], {}
    for s in shapes:
        ch[s] = {}
        for k in measures:
            off, on = f"{cyl}:{s}_none_1e-3", f"{cyl}:{s}_dsmc_{alpha}"
            ms += [_m(t, off, k), _m(t, on, k)]
            c = relative_change(t.get(on, k), t.get(off, k))
            ch[s][k] = c
            derived.append(_d(f"relative change of {k} with collisions", on, c))
    return ms, derived, ch


def _run_shapes(t: Table, cyl: str, suffix: str) -> list[str]:
    """The shapes run with this suffix (``none_1e-3``, ``dsmc_1e-3``) under a reading."""
    return [s for s in SHAPES if f"{cyl}:{s}_{suffix}" in t.values]


def row_collisions_1e3(t: Table, cyl: str) -> Row:
    shapes = [s for s in _run_shapes(t, cyl, "dsmc_1e-3") if s in _run_shapes(t, cyl, "none_1e-3")]
    if not shapes:
        raise KeyError(f"{cyl}: no collisional runs at 1e-3")
    ms, derived, ch = _changes(t, cyl, shapes, "1e-3", (*PATTERN, "wall_energy_fraction"))
    changed = {s: any(abs(ch[s][k].value) >= 0.2 and significant(ch[s][k]) for k in PATTERN) for s in shapes}
    verdict = REPRODUCED if all(changed.values()) else PARTLY if any(changed.values()) else NOT_REPRODUCED
    return Row("collisions change the pattern at alpha_p_inf = 1e-3",
               "Fig. 9 bottom row: particle-particle collisions distinctly affect the particle flow pattern at "
               "alpha_p_inf = 1e-3", (
                   "measures: the pattern measures (reach p95, layer density, layer thickness) and the wall-energy "
                   "fraction, without and with DSMC collisions, each shape run. reproduced: for every shape a pattern "
                   "measure changes by >= 20 % (beyond 3 s.e.); partly: for some shapes; otherwise not reproduced"),
               verdict, ms, derived)


def row_collisions_1e4(t: Table, cyl: str) -> Row:
    ms, derived, ch = _changes(t, cyl, ("sphere", "prism"), "1e-4", (*PATTERN, "wall_energy_fraction"))

    def same(c: Value) -> bool:
        return abs(c.value) < 0.1 or not significant(c)

    pattern = all(same(ch[s][k]) for s in ch for k in PATTERN)
    energy = all(same(ch[s]["wall_energy_fraction"]) for s in ch)
    verdict = REPRODUCED if pattern and energy else PARTLY if pattern or energy else NOT_REPRODUCED
    return Row("at alpha_p_inf = 1e-4 collisions play no role",
               "sect. 7: at alpha_p_inf = 1e-4 collisions between particles play no role", (
                   "measures: the pattern measures and the wall-energy fraction of spheres and prisms without and "
                   "with collisions at 1e-4 (the runs without collisions are those of 1e-3: the volume fraction only "
                   "scales the weights). reproduced: every measure changes by < 10 % (or within 3 s.e.); partly: the "
                   "pattern measures or the wall-energy fraction do, not both; otherwise not reproduced"),
               verdict, ms, derived)


def row_shielding(t: Table, cyl: str) -> Row:
    ms = [_m(t, f"{cyl}:{s}_{c}_1e-3", "wall_energy_fraction") for s in ("sphere", "prism") for c in ("none", "dsmc")]
    shield = {}
    for s in ("sphere", "prism"):
        r = ratio(t.get(f"{cyl}:{s}_dsmc_1e-3", "wall_energy_fraction"), t.get(f"{cyl}:{s}_none_1e-3", "wall_energy_fraction"))
        shield[s] = Value(1 - r.value, r.stderr, r.n)
    more = difference(shield["prism"], shield["sphere"])
    shields = all(v.value >= 0.2 and significant(v) for v in shield.values())
    verdict = REPRODUCED if shields and more.value > 0 and significant(more) else PARTLY if shields else NOT_REPRODUCED
    return Row("the rebounded layer shields the wall, more for prisms",
               "Fig. 10 (alpha_p_inf = 1e-3): the shielding effect is pronounced for spheres and prisms, stronger "
               "for prisms", (
                   "measure: wall-energy fraction over theta <= 30 deg; shielding S = 1 - (with collisions)/(without). "
                   "reproduced: S >= 0.2 (beyond 3 s.e.) for both shapes and S(prism) - S(sphere) > 0 beyond 3 s.e.; "
                   "partly: S >= 0.2 for both, not more for prisms; otherwise not reproduced"), verdict, ms,
               [_d("shielding S", f"{cyl}:{s}_1e-3", v) for s, v in shield.items()]
               + [_d("S(prism) - S(sphere)", f"{cyl}:1e-3", more)])


def row_size(t: Table, cyl: str) -> Row:
    mono, poly = f"{cyl}:prism_none_1e-3", f"{cyl}:prism_sigma1.728_none_1e-3"
    sphere, coll = f"{cyl}:sphere_none_1e-3", f"{cyl}:prism_dsmc_1e-3"
    keys = (*PATTERN, "wall_energy_fraction")
    ms = [_m(t, c, k) for k in keys for c in (poly, mono, sphere, coll)]
    derived: list[dict[str, object]] = []
    effect: dict[str, list[Value]] = {"size": [], "shape": [], "collisions": []}
    for k in keys:
        for name, other in (("size", poly), ("shape", sphere), ("collisions", coll)):
            c = relative_change(t.get(other, k), t.get(mono, k))
            derived.append(_d(f"{k}: {name} effect, relative to monosized prisms without collisions", other, c))
            if k in PATTERN:
                effect[name].append(c)
    largest = {n: max(v, key=lambda c: abs(c.value)) for n, v in effect.items()}
    for n, c in largest.items():
        derived.append(_d(f"{n} effect on the pattern (largest |relative change| of the pattern measures)", cyl,
                          Value(abs(c.value), c.stderr, c.n)))
    size, other = abs(largest["size"].value), min(abs(largest["shape"].value), abs(largest["collisions"].value))
    verdict = REPRODUCED if size <= 0.5 * other else PARTLY if size < other else NOT_REPRODUCED
    return Row("size dispersion acts much more weakly than shape and collisions",
               "Fig. 12: the effect of the size dispersion (sigma = 1.728) on the pattern is very weak, much weaker "
               "than the effects of shape and collisions", (
                   "measures: the pattern measures and the wall-energy fraction of monosized and polydisperse "
                   "(lognormal, sigma 1.728) prisms without collisions, spheres without and prisms with collisions "
                   "(1e-3). An effect on the pattern is the largest |relative change| from the monosized prisms "
                   "without collisions over the pattern measures (reach p95, layer density, layer thickness). "
                   "reproduced: size effect <= half the smaller of the shape and collision effects; partly: smaller "
                   "than both; otherwise not reproduced"), verdict, ms, derived)


def build_rows(t: Table, reading: Reading) -> list[Row]:
    """The rows of one reading: all of them, or only those its runs allow
    (the rebound-study readings leave the cylinder's rows to the default)."""
    rb = f"rebound:{reading.speed:g}ms:{_rebound_tag(reading)}"
    cyl = f"cylinder:{'default' if not reading.cylinder else reading.name}"
    makers: list[Callable[[], Row]] = [
        lambda: row_mean_vs_mode(t, rb), lambda: row_indicatrix(t, rb), lambda: row_prism_twice(t, rb),
        lambda: row_contacts(t, rb, cyl), lambda: row_reach(t, cyl), lambda: row_twist(t, rb, cyl),
    ]
    if reading.cylinder:
        makers += [lambda: row_collisions_1e3(t, cyl), lambda: row_collisions_1e4(t, cyl),
                   lambda: row_shielding(t, cyl), lambda: row_size(t, cyl)]
    rows = []
    for make in makers:
        try:
            row = make()
        except KeyError:  # a configuration this reading does not run
            continue
        if not reading.cylinder and row.claim == "non-spheres fly off much farther than spheres":
            continue  # the cylinder alone: the default reading's row
        row.reading = reading.name
        rows.append(row)
    return rows


# --------------------------------------------------------------------------- #
# Running everything
# --------------------------------------------------------------------------- #


@dataclass
class Plan:
    gas: Path
    out: Path
    seeds: list[int]
    readings: list[Reading]
    parcels_scale: float = 1.0
    trials: int = TRIALS
    jobs: int = 2
    parcels_override: dict[str, int] = field(default_factory=dict)


def _rebound_task(args: tuple[Reading, int, int, Path]) -> tuple[str, dict[str, float], str]:
    reading, seed, trials, out = args
    d = run_rebound(reading, seed, trials, out)
    return f"rebound:{reading.speed:g}ms:{_rebound_tag(reading)}", rebound_measures(d), str(d)


def _cylinder_task(args: tuple[Config, Reading, int, int, Path, Path]) -> tuple[str, dict[str, float], str]:
    config, reading, seed, parcels, gas, out = args
    case = run_cylinder(config, reading, seed, parcels, gas, out)
    return f"cylinder:{reading.name}:{config.name}", cylinder_measures(case), str(case)


def run_all(plan: Plan) -> tuple[Table, dict[str, list[str]]]:
    """Every run of the plan (at most ``plan.jobs`` solvers at a time); the pooled table and the cases."""
    rebound_readings = {(r.speed, _rebound_tag(r)): r for r in plan.readings}
    tasks_rb = [(r, s, plan.trials, plan.out) for r in rebound_readings.values() for s in plan.seeds]
    cyl_readings = [r for r in plan.readings if r.cylinder]
    if any(not r.cylinder for r in plan.readings) and READINGS["default"] not in cyl_readings:
        cyl_readings.insert(0, READINGS["default"])
    # dsmc runs first: the longest, so the two workers end together
    configs = sorted(CONFIGS, key=lambda c: not c.collisions)
    tasks_cyl = [(c, r, s, parcels_for(c, plan.parcels_scale, plan.parcels_override), plan.gas, plan.out)
                 for r in cyl_readings for c in configs if c.name in _wanted(r)
                 for s in plan.seeds]
    samples: dict[str, dict[str, list[float]]] = {}
    cases: dict[str, list[str]] = {}
    finished = [0]
    lock = threading.Lock()
    start = time.perf_counter()

    def report(f: Future[tuple[str, dict[str, float], str]]) -> None:
        """A progress line per finished run (the callbacks run in the pool's thread)."""
        if f.exception() is None:
            with lock:
                finished[0] += 1
                where = Path(f.result()[2])
                name = str(where.relative_to(plan.out)) if where.is_relative_to(plan.out) else where.name
                print(progress_line(finished[0], len(futures), name, time.perf_counter() - start), flush=True)

    with ProcessPoolExecutor(max_workers=plan.jobs) as pool_:
        futures = [pool_.submit(_cylinder_task, a) for a in tasks_cyl] + [pool_.submit(_rebound_task, a) for a in tasks_rb]
        for f in futures:
            f.add_done_callback(report)
        for f in futures:
            key, m, where = f.result()
            for k, v in m.items():
                samples.setdefault(key, {}).setdefault(k, []).append(v)
            cases.setdefault(key, []).append(where)
    return Table(samples), cases


def progress_line(done: int, total: int, name: str, elapsed_s: float) -> str:
    """The line printed as each run of the plan finishes (a reused one at once)."""
    return f"claims: [{done}/{total}] {name} done ({total - done} to go, {elapsed_s / 60:.1f} min since the start)"


def _wanted(r: Reading) -> tuple[str, ...]:
    return tuple(r.configs) if r.configs is not None else tuple(c.name for c in CONFIGS)


def gas_level(gas: Path) -> dict[str, object]:
    from dustyfoam.gascase import STUDIES_LEVEL

    summary = gas / "postProcessing" / "gasSummary.json"
    data = json.loads(summary.read_text()) if summary.is_file() else {}
    level = data.get("level", "unknown")
    return {"level": level, "cells": data.get("cells"),
            "note": "" if level == STUDIES_LEVEL else
            f"not the studies' level ({STUDIES_LEVEL}, chosen by python -m dustyfoam.gaslevels)"}


def write_table(rows: list[Row], meta: dict[str, object], out: Path, pictures: dict[str, str]) -> None:
    """claims.json and claims.md in ``out``."""
    level = meta["gas_level"]
    records = []
    for r in rows:
        d = asdict(r)
        d.update(seeds=meta["seeds"], gas_level=level,
                 parcels={m["configuration"]: m["N"] for m in r.measures if str(m["configuration"]).startswith("cyl")},
                 trials={m["configuration"]: m["N"] for m in r.measures if str(m["configuration"]).startswith("reb")})
        records.append(d)
    (out / "claims.json").write_text(json.dumps({"meta": meta, "rows": records}, indent=1, default=float) + "\n")
    (out / "claims.md").write_text(markdown(records, meta, pictures))


def _cell(text: object) -> str:
    """Text for a Markdown table cell (its pipes escaped)."""
    return str(text).replace("|", "\\|")


def _short(configuration: object) -> str:
    parts = str(configuration).split(":")
    return f"rebound study, {parts[1]}" if parts[0] == "rebound" else parts[-1]


def key_numbers(record: dict[str, object]) -> str:
    """The row's deciding numbers in a few words: its derived values, else its first measures."""
    items = record["derived"] or record["measures"]
    assert isinstance(items, list)
    if record["claim"] == "size dispersion acts much more weakly than shape and collisions":
        items = [m for m in items if "on the pattern" in str(m["name"])]
    elif record["claim"].startswith("collisions change") or record["claim"].startswith("at alpha"):  # type: ignore[union-attr]
        items = [m for m in items if "reach_p95" in str(m["name"]) or "wall_energy" in str(m["name"])
                 or "thickness" in str(m["name"])]
    text = "; ".join(f"{str(m['name']).replace('relative change of ', 'Δrel ').replace(' with collisions', '')} "
                     f"({_short(m['configuration'])}) {_fmt(float(m['value']))} ± {_fmt(float(m['stderr']))}"
                     for m in items[:10])
    return text


def _fmt(v: float) -> str:
    return "inf" if not math.isfinite(v) else f"{v:.3g}"


def markdown(records: list[dict[str, object]], meta: dict[str, object], pictures: dict[str, str]) -> str:
    """The table as Markdown, with the pictures embedded."""
    g = meta["gas_level"]
    assert isinstance(g, dict)
    lines = [
        "# The paper's statements as numbers", "",
        f"Gas: **{g['level']}** level ({g['cells']} cells){'; ' + str(g['note']) if g['note'] else ''}. "
        f"Seeds: {len(meta['seeds'])} independent ({', '.join(map(str, meta['seeds']))}: the random streams of the "  # type: ignore[arg-type]
        f"injection, the collisions and the rebound study). Parcels per cylinder run (N): {meta['parcels']}; "
        f"rebounds per angle, shape and seed: {meta['trials']}. Every value is the mean over the seeds ± its standard error "
        f"(s.e., the seeds' standard deviation / √seeds); rse = s.e./|value| (target ≤ {RSE_TARGET:.0%}). "
        f"This invocation of `tutorials/cylinderM3/Allrun-figures`: {meta['wall_time_s']} s wall, "
        f"{meta.get('cpu_time_s', '?')} s CPU of its children, {meta['jobs']} workers (load average {meta['load_before']} "
        f"before, {meta['load_after']} after); finished runs are reused, and the cylinder runs of the table took "
        f"{meta.get('runs_wall_time_s', '?')} s of wall time in all when they were made (each case's "
        f"`postProcessing/wallTime.txt`).", "",
        convergence_note(meta["parcels"]), "",  # type: ignore[arg-type]
        "| reading | claim | paper | key numbers (mean ± s.e. over the seeds) | verdict | rule |",
        "|---|---|---|---|---|---|",
    ]
    for r in records:
        lines.append(f"| {r['reading']} | {_cell(r['claim'])} | {_cell(r['paper'])} | {_cell(key_numbers(r))} "
                     f"| **{r['verdict']}** | {_cell(r['rule'])} |")
    lines += ["", "## Measures", ""]
    over = [m for r in records for m in r["measures"] if float(m["rse"]) > RSE_TARGET]  # type: ignore[union-attr, arg-type]
    lines.append(f"Measures above the {RSE_TARGET:.0%} target: {len(over)} of "
                 f"{sum(len(r['measures']) for r in records)}"  # type: ignore[arg-type]
                 + (": " + "; ".join(f"{m['configuration']} {m['name']} ({float(m['rse']):.1%})" for m in over[:30])
                    if over else "") + ".")
    for r in records:
        lines += ["", f"### {r['claim']} ({r['reading']}): {r['verdict']}", "",
                  f"Paper: {r['paper']}.", "", f"Rule: {r['rule']}.", "", f"Verdict: **{r['verdict']}**.", "",
                  "| configuration | measure | value | s.e. | rse | N per seed | N for 5 % |",
                  "|---|---|---|---|---|---|---|"]
        for m in r["measures"]:  # type: ignore[union-attr]
            lines.append(f"| {m['configuration']} | {_cell(m['name'])} | {_fmt(m['value'])} | {_fmt(m['stderr'])} "
                         f"| {float(m['rse']):.1%} | {m['N']} | {m['N_for_target'] or ''} |")
        for m in r["derived"]:  # type: ignore[union-attr]
            lines.append(f"| {m['configuration']} | *{_cell(m['name'])}* | {_fmt(m['value'])} | {_fmt(m['stderr'])} "
                         f"| | | |")
    lines += ["", "## Pictures", ""]
    for name, caption in pictures.items():
        lines += [f"![{caption}]({name})", "", f"*{caption}*", ""]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustyfoam.claims", description=__doc__.splitlines()[0])
    parser.add_argument("--gas", type=Path, default=None,
                        help="a converged gas case (default: the cache's case of the studies' level, "
                             "dustyfoam.gascase.STUDIES_LEVEL, run there once if missing)")
    parser.add_argument("--out", type=Path, default=CYLINDER / "studies")
    parser.add_argument("--seeds", type=int, default=4, help="independent seeds (default 4)")
    parser.add_argument("--parcels-scale", type=float, default=1.0,
                        help=f"times the parcels of each study (default 1: {PARCELS})")
    parser.add_argument("--parcels", nargs="+", type=parse_parcels, default=[], metavar="STUDY=N",
                        help="the parcels of single studies, after --parcels-scale (e.g. dsmc_1e-3=48000 "
                             "dsmc_1e-4=12000: the collisional runs converged in the parcels)")
    parser.add_argument("--trials", type=int, default=TRIALS)
    parser.add_argument("--jobs", type=int, default=2, help="solver processes at a time (default 2)")
    parser.add_argument("--readings", nargs="*", default=list(READINGS), choices=list(READINGS))
    parser.add_argument("--no-pictures", action="store_true")
    args = parser.parse_args(argv)
    override = dict(args.parcels)
    try:
        parcels = study_parcels(args.parcels_scale, override)
    except ValueError as err:
        parser.error(str(err))
    if args.gas is None:
        from dustyfoam.gascase import STUDIES_LEVEL, converged_case

        args.gas = converged_case(STUDIES_LEVEL)
    start, load0 = time.perf_counter(), os.getloadavg()[0]
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    plan = Plan(args.gas.resolve(), out, list(range(1, args.seeds + 1)), [READINGS[n] for n in args.readings],
                args.parcels_scale, args.trials, args.jobs, override)
    table, cases = run_all(plan)
    rows = [r for reading in plan.readings for r in build_rows(table, reading)]
    pictures: dict[str, str] = {}
    if not args.no_pictures:
        from dustyfoam import pictures as P

        pictures = P.claims_pictures(cases, out, gas_caption(plan.gas))
    meta: dict[str, object] = {
        "gas_level": gas_level(plan.gas), "seeds": plan.seeds,
        "parcels": parcels,
        "trials": plan.trials,
        "jobs": plan.jobs, "wall_time_s": round(time.perf_counter() - start, 1),
        "runs_wall_time_s": round(sum(sum(v) for k, m in table.samples.items() if k.startswith("cylinder:")
                                      for n, v in m.items() if n == "wall_time_s"), 1),
        "load_before": round(load0, 2), "load_after": round(os.getloadavg()[0], 2),
        "readings": {r.name: r.text for r in plan.readings},
        "cpu_time_s": round(sum(os.times()[2:4]), 1),
    }
    write_table(rows, meta, out, pictures)
    for r in rows:
        print(f"{r.reading:9s} {r.verdict:15s} {r.claim}")
    print(f"{out}/claims.md, claims.json ({meta['wall_time_s']} s)")
    return 0


def gas_caption(gas: Path) -> str:
    g = gas_level(gas)
    return f"gas: {g['level']} level ({g['cells']} cells)"


if __name__ == "__main__":
    raise SystemExit(main())
