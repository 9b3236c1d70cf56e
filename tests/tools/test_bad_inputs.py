"""Hostile inputs to the command line (issue 10): every bad argument, file or combination is
refused with exit code 2 and a message naming the argument and what is allowed (argparse's own
refusals exit 2 too), no traceback, and nothing is written."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from models import preset
from tests.tools.cli_helpers import files_under, refused
from tools.calibrate import data_csv, simulate
from tools.scenarios.mismatch import Mismatch


@pytest.fixture(scope="module")
def planar_csv(tmp_path_factory) -> Path:
    """A small valid calibration data set of the planar preset (6 settled configurations)."""
    data, _ = simulate(preset("planar"), {}, 6, seed=0)
    p = tmp_path_factory.mktemp("cal") / "data.csv"
    p.write_text(data_csv(data))
    return p


def _edit_csv(src: Path, dst: Path, row: int | None = None, col: str | None = None, value=None):
    lines = src.read_text().splitlines()
    if row is not None:
        header = lines[0].split(",")
        cells = lines[row].split(",")
        cells[header.index(col)] = value
        lines[row] = ",".join(cells)
    dst.write_text("\n".join(lines) + "\n")
    return dst


# ----------------------------------------------------------------------------- calibrate (fit)
CAL_ARGS = [
    ([], ["calibrate: give"]),
    (["planar", "{data}"], ["--out"]),
    (["planar", "{data}", "--out", "{tmp}/x.json"], ["--out", ".toml"]),
    (["nosuch", "{data}", "--out", "{tmp}/x.toml"], ["robot", "nosuch"]),
    (["planar", "{tmp}/missing.csv", "--out", "{tmp}/x.toml"], ["does not exist"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--params", "nosuch"], ["params", "nosuch"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--params", ","], ["params"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--routing", "x"], ["--routing"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--tracker-sigma", "-1 mm"], ["tracker"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--tracker-sigma", "0"], ["tracker"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--tracker-sigma", "abc"], ["tracker"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--tracker-sigma", "1 deg"], ["tracker"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--tracker-sigma", "nan mm"], ["tracker"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--tracker-angle-sigma", "-1 deg"], ["angle"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--tracker-angle-sigma", "1 mm"], ["angle"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--channel-sigma", "0 m"], ["channel"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--channel-sigma", "inf m"], ["channel"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--channel-sigma", "1 N"], ["channel"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--params", "string1.anchor"], ["anchor"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--perturb", "default"], ["--perturb"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--configs", "5"], ["--configs", "--simulate"]),
    (["planar", "{data}", "--out", "{tmp}/x.toml", "--seed", "1"], ["--seed", "--simulate"]),
]


@pytest.mark.parametrize("argv, words", CAL_ARGS)
def test_calibrate_bad_arguments(argv, words, tmp_path, planar_csv, capsys):
    argv = [a.format(data=planar_csv, tmp=tmp_path) for a in argv]
    refused(["calibrate", *argv], capsys, *words)
    assert files_under(tmp_path) == []


BAD_CSV = [
    ("empty", lambda s, d: d.write_text(""), "empty file"),
    ("header only of a stranger", lambda s, d: d.write_text("a,b\n1,2\n"), "missing column"),
    ("nan cell", lambda s, d: _edit_csv(s, d, 1, "string1", "nan"), "not finite"),
    ("inf cell", lambda s, d: _edit_csv(s, d, 2, "tip_x", "inf"), "not finite"),
    ("text cell", lambda s, d: _edit_csv(s, d, 1, "tendon", "1 mm"), "not a number"),
    ("empty cell", lambda s, d: _edit_csv(s, d, 3, "tip_z", ""), "not a number"),
    ("zero quaternion", lambda s, d: _q(s, d, "0,0,0,0"), "unit quaternion"),
    ("long quaternion", lambda s, d: _q(s, d, "2,0,0,0"), "unit quaternion"),
    ("short row", lambda s, d: d.write_text(s.read_text() + "1,2\n"), "cells"),
    ("repeated column", lambda s, d: _dup(s, d), "repeated"),
    ("not utf-8", lambda s, d: d.write_bytes(b"\xff\xfe\x00bad"), "data"),
    ("two rows", lambda s, d: _head(s, d, 3), "configurations"),
]


def _q(src, dst, q):
    lines = src.read_text().splitlines()
    cells = lines[1].split(",")
    cells[-4:] = q.split(",")
    lines[1] = ",".join(cells)
    dst.write_text("\n".join(lines) + "\n")


def _dup(src, dst):
    lines = src.read_text().splitlines()
    lines = [ln + "," + ln.split(",")[0] for ln in lines]
    dst.write_text("\n".join(lines) + "\n")


def _head(src, dst, n):
    dst.write_text("\n".join(src.read_text().splitlines()[:n]) + "\n")


@pytest.mark.parametrize("label, make, word", BAD_CSV, ids=[c[0] for c in BAD_CSV])
def test_calibrate_bad_data_files(label, make, word, tmp_path, planar_csv, capsys):
    data = tmp_path / "in" / "bad.csv"
    data.parent.mkdir()
    make(planar_csv, data)
    out = tmp_path / "out" / "cal.toml"
    refused(["calibrate", "planar", str(data), "--out", str(out)], capsys, word)
    assert not (tmp_path / "out").exists()


def test_calibrate_reads_a_spreadsheet_csv_with_a_byte_order_mark(tmp_path, planar_csv):
    from tools.calibrate import read_data

    names = [ch.name for ch in preset("planar").channels()]
    bom = tmp_path / "bom.csv"
    bom.write_bytes(b"\xef\xbb\xbf" + planar_csv.read_bytes())
    a, b = read_data(planar_csv, names, False), read_data(bom, names, False)
    assert np.array_equal(a.Y, b.Y) and np.array_equal(a.P, b.P)


def test_calibrate_refused_fit_writes_nothing(tmp_path, planar_csv, capsys):
    """Every row the same configuration: the offsets are not determined; nothing is written."""
    lines = planar_csv.read_text().splitlines()
    data = tmp_path / "same.csv"
    data.write_text("\n".join([lines[0]] + [lines[1]] * 6) + "\n")
    out = tmp_path / "out" / "cal.toml"
    refused(["calibrate", "planar", str(data), "--out", str(out)], capsys, "cannot determine")
    assert not (tmp_path / "out").exists()


def test_calibrate_unwritable_out_leaves_nothing(tmp_path, planar_csv, capsys):
    """--out names a directory: refused before the fit, and nothing is left behind."""
    out = tmp_path / "cal.toml"
    out.mkdir()
    refused(["calibrate", "planar", str(planar_csv), "--out", str(out)], capsys, "--out")
    assert files_under(tmp_path) == []
    blocker = tmp_path / "file"
    blocker.write_text("x")
    out = blocker / "cal.toml"  # parent is a file
    refused(["calibrate", "planar", str(planar_csv), "--out", str(out)], capsys, "--out")
    assert files_under(tmp_path) == [blocker]


# ----------------------------------------------------------------------------- calibrate --simulate
SIM_ARGS = [
    (["--simulate", "planar"], ["--out", ".csv"]),
    (["--simulate", "planar", "--out", "{tmp}/x.toml"], ["--out", ".csv"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--configs", "0"], ["--configs", ">= 1"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--configs", "-3"], ["--configs"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--configs", "2.5"], ["--configs"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--seed", "-1"], ["--seed", ">= 0"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--seed", "x"], ["--seed"]),
    (["--simulate", "nosuch", "--out", "{tmp}/x.csv"], ["--simulate", "nosuch"]),
    (["--simulate", "bellows", "--out", "{tmp}/x.csv"], ["--simulate", "capstan"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--perturb", "{tmp}/no.toml"], ["--perturb"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--tracker-sigma", "-1 mm"], ["--tracker"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--tracker-sigma", "nan mm"], ["--tracker"]),
    (
        ["--simulate", "planar", "--out", "{tmp}/x.csv", "--tracker-angle-sigma", "-2 deg"],
        ["angle"],
    ),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--tracker-angle-sigma", "2 m"], ["angle"]),
    (["planar", "--simulate", "planar", "--out", "{tmp}/x.csv"], ["--simulate", "ROBOT"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--routing", "continuous"], ["--routing"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--channel-sigma", "1 um"], ["--channel"]),
    (["--simulate", "planar", "--out", "{tmp}/x.csv", "--params", "bias"], ["--params"]),
]


@pytest.mark.parametrize("argv, words", SIM_ARGS)
def test_simulate_bad_arguments(argv, words, tmp_path, capsys):
    argv = [a.format(tmp=tmp_path) for a in argv]
    refused(["calibrate", *argv], capsys, *words)
    assert files_under(tmp_path) == []


def test_simulate_bad_perturb_file_is_named(tmp_path, capsys):
    bad = tmp_path / "mm.toml"
    bad.write_text("radius = 3\n")
    out = tmp_path / "x.csv"
    refused(
        ["calibrate", "--simulate", "planar", "--out", str(out), "--perturb", str(bad)],
        capsys,
        "mm.toml.radius",
    )
    assert not out.exists()


def test_simulate_unwritable_out(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    out = blocker / "x.csv"
    refused(
        ["calibrate", "--simulate", "planar", "--configs", "1", "--out", str(out)], capsys, "--out"
    )


# ----------------------------------------------------------------------------- mismatch files
BAD_MISMATCH = [
    ("radius = {", "not valid TOML"),
    ("seed = -1", "seed"),
    ("seed = 2.5", "seed"),
    ("seed = 'a'", "seed"),
    ("seed = true", "seed"),
    ("tilt = { offset = 1 }", "unknown key"),
    ("radius = 3", "radius"),
    ("radius = [1, 2]", "radius"),
    ("radius = { offst = 1 }", "offst"),
    ("radius = { offset = '1 deg' }", "radius.offset"),
    ("phase = { offset = '1 mm' }", "phase.offset"),
    ("scale = { offset = '1 mm' }", "scale.offset"),
    ("bias = { offset = 'abc' }", "bias.offset"),
    ("bias = { offset = true }", "bias.offset"),
    ("radius = { sigma = '-1 mm' }", "sigma"),
    ("radius = { sigma = nan }", "sigma"),
    ("radius = { offset = inf }", "offset"),
    ("bias = { offset = 1e-5, random_sign = 'yes' }", "random_sign"),
    ("scale = { offset = -1 }", "scale"),
    ("scale = { offset = -1.5 }", "scale"),
]


@pytest.mark.parametrize("text, word", BAD_MISMATCH)
def test_bad_mismatch_file(text, word):
    with pytest.raises(ValueError, match=word):
        Mismatch.from_toml(text, "mm.toml").offsets(preset("planar"))


def test_mismatch_radius_beyond_the_hole_is_refused_before_running():
    """A helix radius offset that makes the radius negative names the parameter."""
    from tools.scenarios.mismatch import mismatched_estimator

    spec = preset("soft_helical")
    off = Mismatch.from_toml("radius = { offset = '-50 mm' }").offsets(spec)
    with pytest.raises(ValueError, match="radius"):
        mismatched_estimator(spec, off, "continuous")


@pytest.mark.parametrize("limit", [0, -1, 2.5, True])
def test_run_mismatch_limit(limit):
    from tools.scenarios import get_scenario
    from tools.scenarios.mismatch import run_mismatch

    with pytest.raises(ValueError, match="limit"):
        run_mismatch(get_scenario("planar-wrenches", strings=2), Mismatch(), limit=limit)


def test_mismatch_file_not_utf8(tmp_path, capsys):
    bad = tmp_path / "mm.toml"
    bad.write_bytes(b"\xff\xfeseed = 1")
    refused(["scenario", "planar-wrenches", "--strings", "2", "--mismatch", str(bad)], capsys, "mm")


# ----------------------------------------------------------------------------- scenario
SCEN = [
    (["soft-helical-loads", "--every", "0"], ["--every", ">= 1"]),
    (["soft-helical-loads", "--every", "-2"], ["--every"]),
    (["soft-helical-loads", "--every", "1.5"], ["--every"]),
    (["soft-helical-loads", "--limit", "0"], ["--limit", ">= 1"]),
    (["soft-helical-loads", "--limit", "-5"], ["--limit"]),
    (["soft-helical-loads", "--limit", "x"], ["--limit"]),
    (["soft-helical-loads", "--seed", "-1"], ["--seed", ">= 0"]),
    (["soft-helical-loads", "--seed", "0.5"], ["--seed"]),
    (["soft-helical-loads", "--save", "{tmp}/rec.txt"], ["--save", ".rrd"]),
    (["soft-helical-loads", "--noise=-1e-5"], ["noise", ">= 0"]),
    (["soft-helical-loads", "--noise", "nan"], ["noise"]),
    (["soft-helical-loads", "--noise", "inf"], ["noise"]),
    (["soft-helical-loads", "--noise", "1e-5", "--no-noise"], ["--noise", "--no-noise"]),
    (["planar-wrenches", "--strings", "0"], ["strings"]),
    (["planar-wrenches", "--strings", "5"], ["strings"]),
    (["soft-helical-loads", "--strings", "2"], ["does not take"]),
    (["soft-helical-loads", "--routing", "nosuch"], ["routing", "nosuch"]),
    (["soft-helical-loads", "--preset", "nosuch"], ["--preset", "nosuch"]),
    (["soft-helical-loads", "--preset", "bellows"], ["--preset", "actuated"]),
    (["nosuch-scenario"], ["nosuch-scenario"]),
    (["{tmp}/missing.toml"], ["missing.toml"]),
    (["soft-helical-loads", "--mismatch", "{tmp}/none.toml"], ["--mismatch"]),
    (["soft-helical-loads", "--mismatch", "default", "--every", "2"], ["--mismatch", "--every"]),
    (["soft-helical-loads", "--mismatch", "default", "--save"], ["--mismatch", "--save"]),
    (["soft-helical-loads", "--mismatch", "default", "--out", "{tmp}/o"], ["--mismatch", "--out"]),
    (["soft-helical-loads", "--mismatch", "default", "--plot"], ["--mismatch", "--plot"]),
    (["soft-helical-loads", "--out", "{tmp}/file"], ["--out"]),
    (["soft-helical-loads", "--save", "{tmp}/file/rec.rrd"], ["--save"]),
]


@pytest.mark.parametrize("argv, words", SCEN)
def test_scenario_bad_arguments(argv, words, tmp_path, capsys):
    (tmp_path / "file").write_text("x")
    argv = [a.format(tmp=tmp_path) for a in argv]
    if "--out" not in argv and "--mismatch" not in argv:
        argv += ["--out", str(tmp_path / "run")]
    refused(["scenario", *argv, "--quiet"], capsys, *words)
    assert files_under(tmp_path) == [tmp_path / "file"]


# ----------------------------------------------------------------------------- render
RENDER = [
    (["nosuch"], ["robot", "nosuch"]),
    (["{tmp}/missing.toml"], ["robot", "missing.toml"]),
    (["planar", "--out", "{tmp}/x.jpg"], ["--out", ".png"]),
    (["planar", "--width", "0"], ["--width", "[16, 4096]"]),
    (["planar", "--width", "5000"], ["--width"]),
    (["planar", "--height", "8"], ["--height"]),
    (["planar", "--height", "1.5"], ["--height"]),
    (["planar", "--azimuth", "nan"], ["--azimuth"]),
    (["planar", "--azimuth", "inf"], ["--azimuth"]),
    (["planar", "--elevation", "nan"], ["--elevation"]),
    (["planar", "--elevation", "120"], ["--elevation", "[-90, 90]"]),
    (["planar", "--out", "{tmp}/file/x.png"], ["--out"]),
    (["{tmp}/bad.toml"], ["bad.toml"]),
]


@pytest.mark.parametrize("argv, words", RENDER)
def test_render_bad_arguments(argv, words, tmp_path, capsys):
    (tmp_path / "file").write_text("x")
    (tmp_path / "bad.toml").write_text("name = 3\n")
    argv = [a.format(tmp=tmp_path) for a in argv]
    if "--out" not in argv:
        argv += ["--out", str(tmp_path / "out.png")]
    refused(["render", *argv], capsys, *words)
    assert not (tmp_path / "out.png").exists()
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["bad.toml", "file"]


# ----------------------------------------------------------------------------- export-models
def _robot_toml(tmp_path: Path, name: str, stem: str | None = None) -> Path:
    p = tmp_path / f"{stem or name}.toml"
    p.write_text(preset("planar").replace(name=name).to_toml())
    return p


def test_export_bad_arguments(tmp_path, capsys):
    good = _robot_toml(tmp_path, "mine")
    (tmp_path / "file").write_text("x")
    (tmp_path / "bad.toml").write_text("length = -1\n")
    (tmp_path / "robot.txt").write_text("")
    before = files_under(tmp_path)
    cases = [
        (["--robot", str(tmp_path / "robot.txt")], ["--robot", ".toml"]),
        (["--robot", str(tmp_path / "none.toml")], ["--robot"]),
        (["--robot", str(good), "--preset", "planar"], ["--robot", "--preset"]),
        (["--preset", "nosuch"], ["--preset"]),
        (["--robot", str(tmp_path / "bad.toml")], ["bad.toml"]),
        (["--robot", str(good), "--out", str(tmp_path / "file")], ["--out"]),
        (["--preset", "planar", "--out", str(tmp_path / "file")], ["--out"]),
        # a bad second robot: the first one's folder must not be written either
        (["--robot", str(good), "--robot", str(tmp_path / "bad.toml")], ["bad.toml"]),
    ]
    for argv, words in cases:
        if "--out" not in argv:
            argv = [*argv, "--out", str(tmp_path / "o")]
        refused(["export-models", *argv], capsys, *words)
        assert files_under(tmp_path) == before, argv


def test_export_a_file_in_the_way(tmp_path, capsys):
    """<out>/planar is a file, or <out>/<robot>/robot.xml is a folder: named, no traceback."""
    (tmp_path / "o").mkdir()
    (tmp_path / "o" / "planar").write_text("x")
    refused(["export-models", "--preset", "planar", "--out", str(tmp_path / "o")], capsys, "--out")
    good = _robot_toml(tmp_path, "mine")
    (tmp_path / "p" / "mine" / "robot.xml").mkdir(parents=True)
    refused(["export-models", "--robot", str(good), "--out", str(tmp_path / "p")], capsys, "out")
    assert files_under(tmp_path / "p") == []  # robot.toml was not written beside the folder


def test_export_two_robots_of_one_name_refused(tmp_path, capsys):
    a = _robot_toml(tmp_path, "twin", "a")
    b = tmp_path / "b.toml"
    b.write_text(preset("planar").replace(name="twin", description="another").to_toml())
    refused(
        ["export-models", "--robot", str(a), "--robot", str(b), "--out", str(tmp_path / "o")],
        capsys,
        "twin",
    )
    assert not (tmp_path / "o").exists()


# ----------------------------------------------------------------------------- bench
@pytest.mark.parametrize(
    "argv, words",
    [
        (["nosuch"], ["suite", "nosuch"]),
        (["sensing", "--repeats", "0"], ["--repeats", ">= 1"]),
        (["sensing", "--repeats", "-3"], ["--repeats"]),
        (["sensing", "--repeats", "x"], ["--repeats"]),
        (["sensing", "--repeats", "1.5"], ["--repeats"]),
        ([], []),
    ],
)
def test_bench_bad_arguments(argv, words, capsys):
    refused(["bench", *argv], capsys, *words)
