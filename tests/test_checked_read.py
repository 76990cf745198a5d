"""The one range-checked reader of the library (libdustyCore's checkedRead).

Every range-checked entry of the project goes through it, so its message is
checked once here, through entries of the rebound study's dictionary that
cover every kind of interval: open and closed ends, an end at infinity, a
label and a scalar entry, an entry of a list, a bound set by another entry
(ratioMax > ratioMin), a value exactly on an open end and one on a closed
end (allowed). The expected texts are
written by hand from the interval each entry documents in doc/entries.md.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

DICT = "system/reboundStatisticsDict"


def _set(case: Path, entry: str, value: str) -> None:
    subprocess.run(["foamDictionary", "-entry", entry, "-set", value, DICT], cwd=case,
                   env={**os.environ, "PWD": str(case)}, check=True, capture_output=True, text=True)


def _run(case: Path) -> subprocess.CompletedProcess[str]:
    exe = Path(os.environ["FOAM_USER_APPBIN"]) / "reboundStatistics"
    return subprocess.run([str(exe)], cwd=case, env={**os.environ, "PWD": str(case)},
                          capture_output=True, text=True, timeout=120)


@pytest.fixture
def case(case_copy) -> Path:  # type: ignore[no-untyped-def]
    path: Path = case_copy("reboundStatistics")
    _set(path, "nTrials", "200")
    _set(path, "alpha1", "(30)")
    _set(path, "blockSize", "100")
    return path


REFUSED = [
    # entry, value, the texts the message must hold
    ("speed", "-100", ["entry 'speed' = -100", "out of range (0, inf)", "allowed speed > 0"]),
    ("speed", "0", ["entry 'speed' = 0", "(0, inf)"]),  # on the open end
    ("nTrials", "0", ["entry 'nTrials' = 0", "out of range [1, inf)", "allowed nTrials >= 1"]),
    ("alpha1", "(30 95)", ["entry 'alpha1' = 95", "out of range (0, 90]", "allowed 0 < alpha1 <= 90"]),
    ("alpha1", "(0)", ["entry 'alpha1' = 0", "(0, 90]"]),
    ("density", "-2650", ["entry 'density' = -2650", "allowed density > 0"]),
    ("population/ratioMin", "0", ["entry 'ratioMin' = 0", "out of range (0, 1]"]),
    ("population/ratioMax", "0.5", ["entry 'ratioMax' = 0.5", "out of range (0.5, 1]"]),
    ("population/fractions/prism", "-1", ["entry 'prism' = -1", "out of range [0, inf)",
                                          "allowed prism >= 0"]),
    ("rebound/an", "1.5", ["entry 'an' = 1.5", "out of range [0, 1]", "allowed 0 <= an <= 1"]),
    ("rebound/n", "-11", ["entry 'n' = -11", "out of range [-10, 10]"]),
    ("rebound/tolerance", "1", ["entry 'tolerance' = 1", "out of range (0, 0.001]"]),
    ("rebound/maxContacts", "0", ["entry 'maxContacts' = 0", "out of range [1, inf)"]),
    ("rebound/A", "-0.1", ["entry 'A' = -0.1", "allowed A > 0"]),
]


@pytest.mark.parametrize("entry,value,texts", REFUSED, ids=[f"{e}={v}" for e, v, _ in REFUSED])
def test_refused_with_entry_value_and_range(case: Path, entry: str, value: str, texts: list[str]) -> None:
    _set(case, entry, value)
    proc = _run(case)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out[-2000:]
    assert "FOAM FATAL IO ERROR" in out, out[-2000:]
    for text in texts:
        assert text in out, (text, out[-2000:])
    # the dictionary's file is named (by the FatalIOError and the message)
    assert "reboundStatisticsDict" in out


ALLOWED = [
    ("alpha1", "(90)"),  # the closed end
    ("rebound/an", "0"),
    ("rebound/n", "10"),
    ("population/fractions/prism", "0"),
]


@pytest.mark.parametrize("entry,value", ALLOWED, ids=[f"{e}={v}" for e, v in ALLOWED])
def test_allowed_on_a_closed_end(case: Path, entry: str, value: str) -> None:
    _set(case, entry, value)
    proc = _run(case)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-2000:]
