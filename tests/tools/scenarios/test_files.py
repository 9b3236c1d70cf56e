"""Scenario files: a robot file given where a scenario is expected says so, and the
scenario file its message shows runs."""

import re
import shutil
from pathlib import Path

import pytest

from tools.cli import main

ROOT = Path(__file__).resolve().parents[3]


@pytest.mark.parametrize("preset", ["soft_helical", "bellows", "planar"])
def test_a_robot_file_as_scenario_shows_the_scenario_that_runs_it(preset, tmp_path, capsys):
    robot = tmp_path / "robot.toml"
    shutil.copy(ROOT / "models" / preset / "robot.toml", robot)
    assert main(["scenario", str(robot), "--limit", "1"]) == 2
    err = capsys.readouterr().err
    assert "this is a robot file, not a scenario file" in err and "unknown key" not in err
    body = re.search(r"my_run\.toml:\n((?:  .*\n)+)", err).group(1)
    (tmp_path / "my_run.toml").write_text("\n".join(ln[2:] for ln in body.splitlines()) + "\n")
    assert main(["scenario", str(tmp_path / "my_run.toml"), "--out", str(tmp_path / "o")]) == 0
    assert (tmp_path / "o" / "manifest.json").is_file()
    capsys.readouterr()
