"""Every command that writes checks its output paths before any work, with one message shape
(render's): ``--out: cannot write PATH: FOLDER takes no new file (why)``, exit 2, no traceback,
nothing written.  /proc and /sys take no new file even for root, whose os.access says yes."""

from __future__ import annotations

import pytest

from tests.tools.cli_helpers import refused

BAD = "/proc/stringsense-nope"

CASES = [
    (["demo", "--out", f"{BAD}/demo"], "--out"),
    (["scenario", "soft-helical-loads", "--out", f"{BAD}/s"], "--out"),
    (["scenario", "soft-helical-loads", "--save", f"{BAD}/s.rrd"], "--save"),
    (["design", "bellows", "--samples", "4", "--no-progress", "--out", f"{BAD}/d"], "--out"),
    (["control", "--episodes", "1", "--no-progress", "--save", f"{BAD}/c.rrd"], "--save"),
    (["calibrate", "--simulate", "planar", "--configs", "3", "--out", f"{BAD}/x.csv"], "--out"),
    (["render", "planar", "--out", f"{BAD}/p.png"], "--out"),
    (["export-models", "--preset", "planar", "--out", f"{BAD}/m"], "--out"),
    (["scenario", "soft-helical-loads", "--limit", "1", "--bag", f"{BAD}/bag"], "--bag"),
    (["estimate", "planar", "udp://127.0.0.1:5999", "--out", f"{BAD}/e.parquet"], "--out"),
    (["baselines", "--report-only", "--out", f"{BAD}/b"], "--out"),
]


@pytest.mark.parametrize(("argv", "flag"), CASES, ids=[f"{c[0][0]} {c[1]}" for c in CASES])
def test_an_uncreatable_output_is_refused_by_name_before_any_work(argv, flag, capsys):
    err = refused(argv, capsys, flag, "cannot write", "/proc")
    assert "takes no new file" in err or "not a directory" in err, err


def test_the_sys_tree_too(capsys):
    refused(["render", "planar", "--out", "/sys/stringsense.png"], capsys, "--out", "/sys")
