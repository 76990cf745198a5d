"""``python -m dustyfoam``: one command line for every step.

- the top-level help lists every command; ``<command> --help`` works for
  each, and every option and argument has a help text;
- one option style (``--case``), the older single-dash spellings still
  understood, the console scripts ``dustyfoam-mesh``/``dustyfoam-gas``
  aliases of ``mesh``/``gas``;
- the study names and what each shows are in ``studies --help``;
- ``verdict`` tells the two validation cases apart; ``get`` prints an
  entry; a failing command exits non-zero with its message.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
from pathlib import Path

import pytest

from dustyfoam import __main__ as cli
from dustyfoam.foamrun import PROJECT_DIR, copy_case
from dustyfoam.studies import STUDIES

TUTORIALS = PROJECT_DIR / "tutorials"


def dustyfoam(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["python", "-m", "dustyfoam", *args], capture_output=True, text=True, cwd=cwd)


def test_top_level_help_lists_every_command() -> None:
    proc = dustyfoam("--help")
    assert proc.returncode == 0
    for name, cmd in cli.COMMANDS.items():
        assert f"  {name}" in proc.stdout and cmd.summary in proc.stdout, name
    # no command: the help, and a non-zero status
    assert dustyfoam().returncode == 2


@pytest.mark.parametrize("name", list(cli.COMMANDS))
def test_every_command_has_help_for_every_option(name: str) -> None:
    parser = cli.command_parser(name)
    parsers = [parser] + [
        sub for a in parser._actions if isinstance(a, argparse._SubParsersAction)
        for sub in a.choices.values()
    ]
    for p in parsers:
        for action in p._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            assert action.help and len(action.help) > 10, (p.prog, action.dest)
            for option in action.option_strings:
                # one style: GNU long options (and single letters)
                assert option.startswith("--") or len(option) == 2, (p.prog, option)
    proc = dustyfoam(name, "--help")
    assert proc.returncode == 0 and f"python -m dustyfoam {name}" in proc.stdout


def test_study_names_in_help() -> None:
    out = dustyfoam("studies", "--help").stdout
    for name, text in STUDIES.items():
        assert name in out and text[:30] in out
    proc = dustyfoam("studies", "fig99")
    assert proc.returncode == 2 and "fig9 " in proc.stdout


def test_old_single_dash_spellings_still_work() -> None:
    parser = cli.command_parser("mesh")
    assert cli.gnu_spelling(["-case", "x", "-level", "fine", "-first-cell=0.5", "-o", "m.msh", "-1e-3"],
                            parser) == ["--case", "x", "--level", "fine", "--first-cell=0.5", "-o",
                                        "m.msh", "-1e-3"]


@pytest.mark.parametrize("argv", [
    ["python", "-m", "dustyfoam", "mesh", "--case", "{case}", "--level", "bogus"],
    ["python", "-m", "dustyfoam", "mesh", "-case", "{case}", "-level", "bogus"],
    ["dustyfoam-mesh", "--case", "{case}", "--level", "bogus"],
    ["dustyfoam-mesh", "-case", "{case}", "-level", "bogus"],
], ids=["gnu", "old", "alias-gnu", "alias-old"])
def test_mesh_spellings_reach_the_mesh_generator(tmp_path: Path, argv: list[str]) -> None:
    (tmp_path / "constant").mkdir()
    shutil.copy(TUTORIALS / "cylinderM3" / "gas" / "constant" / "caseParameters", tmp_path / "constant")
    proc = subprocess.run([a.format(case=tmp_path) for a in argv], capture_output=True, text=True)
    assert proc.returncode != 0
    assert "unknown mesh level 'bogus'" in proc.stderr, proc.stderr


def test_gas_check_through_cli_and_alias(tmp_path: Path) -> None:
    case = copy_case(TUTORIALS / "cylinderM3" / "gas", tmp_path / "gas")
    for argv in (["python", "-m", "dustyfoam", "gas", "check", "--case", str(case)],
                 ["dustyfoam-gas", "check", "-case", str(case)]):
        proc = subprocess.run(argv, capture_output=True, text=True)
        # no mesh yet: the check names what is missing, never passes silently
        assert proc.returncode != 0 or "M = 3.17" in proc.stdout, proc.stdout + proc.stderr
        assert "M = 3.17" in proc.stdout or "mesh" in (proc.stdout + proc.stderr).lower()


def test_get_prints_the_entry_text() -> None:
    case = TUTORIALS / "cylinderM3" / "particles"
    assert dustyfoam("get", str(case), "cloudParameters", "shapeFractions").stdout.strip() == "{ sphere 1; }"
    assert dustyfoam("get", str(case), "cloudParameters", "sizeDistribution/sigma").stdout.strip() == "1.2"
    proc = dustyfoam("get", str(case), "cloudParameters", "nParcel")
    assert proc.returncode == 1 and "did you mean 'nParcels'" in proc.stderr
    # the console script is the same command line
    proc = subprocess.run(["dustyfoam", "get", str(case), "cloudParameters", "nParcels"],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.strip() == "4000"


def test_verdict_tells_the_validation_cases_apart() -> None:
    assert cli.validation_kind(TUTORIALS / "validation" / "particleRelaxation") == "relaxation"
    assert cli.validation_kind(TUTORIALS / "validation" / "homogeneousCooling") == "cooling"
    with pytest.raises(SystemExit, match="neither"):
        cli.validation_kind(TUTORIALS / "cylinderM3" / "gas")


def test_module_entry_points_still_run(tmp_path: Path) -> None:
    # the tutorials' older spellings: python -m dustyfoam.<module>
    case = copy_case(TUTORIALS / "validation" / "homogeneousCooling", tmp_path / "hc")
    proc = subprocess.run(["python", "-m", "dustyfoam.cooling", "parameters", "."],
                          capture_output=True, text=True, cwd=case)
    assert proc.returncode == 0 and (case / "postProcessing" / "parameters.json").exists()
    proc = dustyfoam("cooling", "parameters", str(case))
    assert proc.returncode == 0
    proc = dustyfoam("rebound", "check", str(tmp_path / "nothing"))
    assert proc.returncode != 0
