"""The benchmark goal framework, headless rendering, export of a user's robot, and the
MuJoCo log file kept out of the working tree."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tools.bench import SUITES, Goal, Suite, suite
from tools.cli import main

ROOT = Path(__file__).resolve().parents[2]


def _fake(value: float, op: str = ">=") -> Suite:
    return Suite(lambda repeats, quick: {"goals": [Goal("fake ratio", value, 2.0, op, "x")]})


def test_a_missed_goal_fails_the_benchmark(monkeypatch, capsys):
    monkeypatch.setitem(SUITES, "fake", _fake(1.5))
    assert main(["bench", "fake"]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out and "goals: 0 of 1 met" in out and "cores" in out and "load" in out
    assert main(["bench", "fake", "--no-fail"]) == 0  # reports, does not fail
    assert "FAIL" in capsys.readouterr().out
    monkeypatch.setitem(SUITES, "fake", _fake(2.5))
    assert main(["bench", "fake", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["passed"] and doc["goals"][0]["passed"] and doc["machine"]["before"]["nproc"]
    monkeypatch.setitem(SUITES, "fake", _fake(float("nan")))
    assert main(["bench", "fake"]) == 1  # NaN never passes
    capsys.readouterr()
    monkeypatch.setitem(SUITES, "fake", _fake(2.5, "<="))
    assert main(["bench", "fake"]) == 1
    monkeypatch.setitem(SUITES, "fake", Suite(lambda repeats, quick: {}))
    assert main(["bench", "fake"]) == 2  # a suite must state its goals
    assert "no goals" in capsys.readouterr().err
    assert main(["bench", "nosuch"]) == 2
    with pytest.raises(ValueError, match="op"):
        Goal("x", 1.0, 2.0, "=>")


def test_registering_a_suite_is_one_line(monkeypatch, capsys):
    monkeypatch.setattr("tools.bench.SUITES", dict(SUITES))

    @suite("mine", text=lambda doc: "my table")
    def bench_mine(repeats, quick):
        return {"goals": [Goal("fast", 3.0, 1.0)]}

    import tools.bench

    assert "mine" in tools.bench.SUITES
    assert main(["bench", "mine"]) == 0
    assert "my table" in capsys.readouterr().out


def _robot_toml(tmp_path: Path) -> Path:
    """A user's robot: the planar preset's exported TOML under another name."""
    text = (ROOT / "models" / "planar" / "robot.toml").read_text()
    assert text.startswith('name = "planar"\n')
    f = tmp_path / "mine.toml"
    f.write_text(text.replace('name = "planar"', 'name = "my_rod"', 1))
    return f


def test_export_a_users_robot(tmp_path, capsys):
    import mujoco

    f = _robot_toml(tmp_path)
    assert main(["export-models", "--robot", str(f), "--json"]) == 0
    written = json.loads(capsys.readouterr().out)["written"]
    folder = tmp_path / "my_rod"
    assert sorted(Path(p).name for p in written) == [
        "README.md",
        "robot.toml",
        "robot.xml",
        "scene.xml",
    ]
    m = mujoco.MjModel.from_xml_path(str(folder / "scene.xml"))
    text = (folder / "README.md").read_text()
    assert m.nbody > 2 and "mine.toml" in text
    # the README speaks of this robot: what it is, and its values credited to its file
    assert "no description" not in text and "| paper" not in text and "assumed" not in text
    assert "A segment of L = " in text and "| robot file |" in text
    assert main(["export-models", "--robot", str(f), "--check"]) == 0
    (folder / "robot.xml").write_text("<mujoco/>")
    assert main(["export-models", "--robot", str(f), "--check"]) == 1
    capsys.readouterr()
    assert main(["export-models", "--robot", str(tmp_path / "nope.toml")]) == 2
    assert "--robot" in capsys.readouterr().err


def test_render_a_users_robot_headless(tmp_path):
    from PIL import Image

    f = _robot_toml(tmp_path)
    png = tmp_path / "x.png"
    exe = os.path.join(os.path.dirname(sys.executable), "stringsense")
    env = {k: v for k, v in os.environ.items() if k != "MUJOCO_GL"}
    r = subprocess.run(
        [exe, "render", str(f), "--out", str(png), "--width", "160", "--height", "120"],
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    img = np.asarray(Image.open(png).convert("RGB"), dtype=float)
    assert img.shape == (120, 160, 3)
    # not blank: the robot covers part of the picture and the background the rest
    robot = np.abs(img - img[0, 0]).sum(axis=2) > 30
    assert 0.005 < robot.mean() < 0.9, robot.mean()


def test_render_refuses_bad_arguments_by_name(tmp_path, capsys):
    f = _robot_toml(tmp_path)
    assert main(["render", str(f), "--out", str(tmp_path / "x.jpg")]) == 2
    assert "--out" in capsys.readouterr().err
    assert main(["render", str(tmp_path / "none.toml")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert main(["render", "nosuchpreset"]) == 2
    assert "preset" in capsys.readouterr().err


def test_mujoco_warnings_do_not_leave_a_log_in_the_working_tree():
    import mujoco

    m = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><freejoint/><geom size=".1"/></body></worldbody></mujoco>'
    )
    d = mujoco.MjData(m)
    before = (Path.cwd() / "MUJOCO_LOG.TXT").exists()
    d.qpos[0] = np.nan
    mujoco.mj_step(m, d)  # MuJoCo warns: bad qpos
    log = Path(mujoco.MjLogConfig.get().logfile)
    assert log.is_absolute() and "Nan" in log.read_text()
    assert (Path.cwd() / "MUJOCO_LOG.TXT").exists() == before
    assert not (ROOT / "MUJOCO_LOG.TXT").exists()


def test_bench_runner_quick_states_its_goals(capsys):
    assert main(["bench", "runner", "--quick", "--repeats", "1", "--json", "--no-fail"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["configurations"] == 20 and doc["in_run_ms_median"] > 0
    assert [g["kind"] for g in doc["goals"]] == ["ratio", "absolute"]
