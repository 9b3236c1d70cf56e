"""Scenarios, the runner, its outputs and the rerun recording."""

import dataclasses
import json

import numpy as np
import pytest
from rerun.chunk import RrdReader

from models.fileio import default_mode
from sensing.design import planar_design
from tools.cli import main
from tools.scenarios import (
    SCENARIOS,
    bellows_sweep,
    get_scenario,
    quintic,
    soft_helical_loads,
)
from tools.scenarios.runner import budget_table, error_table, run_scenario, write_outputs


def test_scenario_definitions_follow_the_paper():
    sc = soft_helical_loads()
    assert len(sc.steps) == 480  # 8 directions x 12 wrenches x 5 increments
    assert {s.tensions for s in sc.steps[:60]} == {sc.steps[0].tensions}
    assert max(max(s.tensions) for s in sc.steps) == pytest.approx(325.0)
    assert min(min(s.tensions) for s in sc.steps) == pytest.approx(25.0)
    forces = np.array([s.force for s in sc.steps])
    moments = np.array([s.moment for s in sc.steps])
    assert np.abs(forces).max() == pytest.approx(20.0) and np.abs(moments).max() == pytest.approx(
        4.0
    )
    b = bellows_sweep(samples=4)
    assert len(b.steps) == 2 * 3 * 4 * 4
    assert {s.base_deg for s in b.steps} == {0.0, 45.0, 90.0}
    assert max(abs(x) for s in b.steps for x in s.capstan_deg) == pytest.approx(500.0)
    assert quintic(0.0) == 0 and quintic(1.0) == 1 and quintic(0.5) == pytest.approx(0.5)
    # eq. 36: the 3-string design has the tendon at 0.25 L on the end disk and distinct anchors
    d = planar_design(3)
    assert d[0] == (pytest.approx(0.075), pytest.approx(0.3))
    assert len({a for _, a in d}) == 3


def test_unknown_scenario_lists_valid_names():
    with pytest.raises(ValueError, match=r"bellows-sweep.*planar-wrenches.*soft-helical-loads"):
        get_scenario("moonwalk")
    assert sorted(SCENARIOS) == ["bellows-sweep", "planar-wrenches", "soft-helical-loads"]


def test_runner_tables_outputs_and_budget(tmp_path):
    sc = soft_helical_loads()
    res = run_scenario(sc, limit=20, progress=False, meta={"routing": "end disk"})
    assert res.errors.shape == (20, len(res.estimators), 4) and not res.skipped
    s = res.summary()
    # strings beat the actuation-only baseline; the budget grows from truncation to readings
    assert s["strings"]["p_e(L)"]["max"] < s["actuation_only"]["p_e(L)"]["max"]
    assert (
        s["truncation_only"]["p_e(L)"]["mean"] <= s["plus_hole_to_hole_strings"]["p_e(L)"]["mean"]
    )
    # SI inside, mm and degrees only in the printed tables
    pe = res.errors_of("strings")[:, 0]
    assert 1e-5 < pe.mean() < 1e-2  # metres
    table = error_table(res)
    assert "p_e(s_4) mm" in table and f"{1e3 * pe.mean():.3g} ({1e3 * pe.max():.3g})" in table
    assert "end disk routing" in table.splitlines()[0]  # the table says which routing
    assert "modal truncation" in budget_table(res)
    files = write_outputs(res, tmp_path / "run")
    doc = json.loads(files[1].read_text())
    assert doc["settled"] == 20
    assert doc["errors"]["strings"]["p_e(L)"]["mean"] == pytest.approx(pe.mean(), rel=1e-12)
    assert doc["units"]["p_e"] == "m" and doc["csv"]["sha256"]
    lines = files[0].read_text().splitlines()
    assert len(lines) == 21 and lines[0].startswith("index,label,group")
    assert not list(tmp_path.rglob(".*.tmp"))
    # written atomically, yet with the permissions a plain open() gives (not mkstemp's 0600)
    assert all(f.stat().st_mode & 0o777 == default_mode() for f in files)


def test_unsettled_configuration_is_reported_and_skipped(monkeypatch):
    from models.robot import SettleError, SettleResult, VirtualRobot

    sc = soft_helical_loads()
    sc.steps = sc.steps[:3]
    orig = VirtualRobot.settle
    calls = {"n": 0}

    def settle(self, *a, **k):
        calls["n"] += 1
        if calls["n"] == 2:  # the robot's own failure path, forced for one configuration
            raise SettleError("settle: Newton failed", SettleResult(False, float("nan"), 9, 9))
        return orig(self, *a, **k)

    monkeypatch.setattr(VirtualRobot, "settle", settle)
    res = run_scenario(sc, progress=False)
    assert [s["index"] for s in res.skipped] == [1]
    assert "settle" in res.skipped[0]["reason"] and list(res.index) == [0, 2]


def test_recording_has_the_entities_and_counts(tmp_path):
    path = tmp_path / "run.rrd"
    assert (
        main(
            [
                "scenario",
                "soft-helical-loads",
                "--limit",
                "6",
                "--routing",
                "end disk",
                "--save",
                str(path),
                "--out",
                str(tmp_path / "res"),
                "--quiet",
                "--json",
            ]
        )
        == 0
    )
    assert path.exists() and not list(tmp_path.glob(".*.tmp"))
    assert path.stat().st_mode & 0o777 == default_mode()
    rows, static, chunks = {}, {}, {}
    for ch in RrdReader(str(path)).store().stream().to_chunks():
        p = str(ch.entity_path)
        d = static if ch.is_static else rows
        d[p] = d.get(p, 0) + ch.num_rows
        if not ch.is_static:
            chunks[p] = chunks.get(p, 0) + 1
    # logged as columns: one chunk per entity for the 6 configurations, not one per row
    assert max(chunks.values()) == 1, max(chunks.items(), key=lambda kv: kv[1])
    for ent in (
        "/world/true/disks/disk1",
        "/world/true/disks/disk10",
        "/world/true/backbone",
        "/world/true/lines",
        "/world/estimate/strings/disks/disk4",
        "/world/estimate/strings/backbone",
        "/world/estimate/actuation_only/backbone",
        "/world/estimate/strings_hole_to_hole/backbone",
        "/world/estimate/strings_eq_52_basis/backbone",
        "/world/estimate/strings_hole_to_hole_eq_52_basis/backbone",
        "/world/estimate/uncertainty",
        "/world/loads",
        "/errors/position/strings/end_disk",
        "/errors/angle/strings/disk_k",
        "/lengths/measured/string1",
        "/lengths/predicted/tendon4",
        "/lengths/residual/string4",
    ):
        assert rows.get(ent) == 6, (ent, rows.get(ent))
    assert "/world/base_plate" in static and "/world/true/disks/disk10" in static


def test_interrupted_run_leaves_no_files(tmp_path, monkeypatch):
    import tools.scenarios.runner as runner

    calls = {"n": 0}
    orig = runner._errors

    def boom(*a, **k):
        calls["n"] += 1
        if calls["n"] > 10:
            raise KeyboardInterrupt
        return orig(*a, **k)

    monkeypatch.setattr(runner, "_errors", boom)
    with pytest.raises(KeyboardInterrupt):
        main(
            [
                "scenario",
                "soft-helical-loads",
                "--limit",
                "20",
                "--save",
                str(tmp_path / "x.rrd"),
                "--out",
                str(tmp_path / "x"),
                "--quiet",
            ]
        )
    assert list(tmp_path.iterdir()) == []


def test_planar_sweep_falls_with_strings(tmp_path, capsys):
    assert (
        main(
            [
                "scenario",
                "planar-wrenches",
                "--limit",
                "12",
                "--quiet",
                "--json",
                "--out",
                str(tmp_path / "p"),
                "--no-noise",
            ]
        )
        == 0
    )
    doc = json.loads(capsys.readouterr().out)
    means = [doc["fig7"][str(p)]["testbed_pct"] for p in (1, 2, 3, 4)]
    assert means[0] > 5 * means[1] > 0 and means[1] > means[2] > means[3]


def test_user_scenario_file(tmp_path, capsys):
    f = tmp_path / "mine.toml"
    f.write_text(
        'name = "mine"\npreset = "soft_helical"\nintermediate_disk = 5\n'
        "baseline_orders = [2, 2, 0]\n"
        "[[steps]]\ntensions = [125, 25, 25, 25]\nrepeat = 2\n"
        "[[steps]]\ntensions = [25, 125, 25, 25]\nforce = [0, 5, 0]\n"
    )
    assert main(["scenario", str(f), "--quiet", "--json", "--out", str(tmp_path / "o")]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["settled"] == 3 and doc["intermediate_disk"] == 5
    assert "strings_eq_52_basis" not in doc["errors"]
    assert doc["robot_source"]["scenario_file"]["sha256"]
    # a second basis for the strings estimate, reported beside the spec's
    f.write_text(
        f.read_text().replace(
            "[[steps]]", '[compare_basis]\nlabel = "plain"\norders = [3, 3, 2]\n[[steps]]', 1
        )
    )
    assert main(["scenario", str(f), "--quiet", "--json", "--out", str(tmp_path / "o")]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert {"strings_plain", "strings_hole_to_hole_plain"} <= set(doc["errors"])
    f.write_text('preset = "soft_helical"\n[compare_basis]\norders = [3, 3, 2]\njumps = [0.5]\n')
    assert main(["scenario", str(f)]) == 2
    assert "compare_basis.jumps" in capsys.readouterr().err
    f.write_text('preset = "soft_helical"\nwobble = 3\n')
    assert main(["scenario", str(f)]) == 2
    assert "unknown key" in capsys.readouterr().err
    assert main(["scenario", "soft-helical-loads", "--save", str(tmp_path / "x.txt")]) == 2


def test_soft_helical_accuracy_on_a_spread_subset():
    """Issue #5 acceptance on every 8th configuration (all 8 bend directions, all 12 wrenches):
    with the hole-to-hole model the end disk is within the paper's Table VI (1.29 (3.39) mm,
    1.17 (3.04) deg); the jump basis beats the paper's eq. 52 basis; the actuation-only max
    position error is at least 4x ours."""
    sc = soft_helical_loads()
    sub = dataclasses.replace(sc, steps=sc.steps[::8])
    res = run_scenario(sub, progress=False)
    assert len(res.index) == 60 and not res.skipped
    s = res.summary()
    h2h = s["strings_hole_to_hole"]
    deg = np.pi / 180
    assert h2h["p_e(L)"]["mean"] < 1.29e-3 and h2h["p_e(L)"]["max"] < 3.39e-3
    assert h2h["theta_e(L)"]["mean"] < 1.17 * deg and h2h["theta_e(L)"]["max"] < 3.04 * deg
    paper_basis = s["strings_hole_to_hole_eq_52_basis"]
    assert h2h["p_e(L)"]["mean"] < 0.5 * paper_basis["p_e(L)"]["mean"]
    assert s["actuation_only"]["p_e(L)"]["max"] > 4 * s["strings"]["p_e(L)"]["max"]
    # the budget: with exact continuous lengths the jump basis leaves well under a millimetre
    assert s["truncation_only"]["p_e(L)"]["mean"] < 0.5e-3


def test_estimators_are_specs_and_labels_are_only_text():
    """Logic keys on the spec's fields: a misleading label changes nothing, channels are
    picked by name, and the hole-to-hole twin keeps the original's quadrature."""
    from models.spec import BasisSpec
    from tools.scenarios.estimators import EstimatorSpec

    sc = soft_helical_loads()
    sub = dataclasses.replace(sc, steps=sc.steps[:3])
    ref = run_scenario(sub, progress=False)
    ests = [
        EstimatorSpec("a", "actuation only", role="primary"),
        EstimatorSpec("b", "strings", length_model="discrete"),
        EstimatorSpec(
            "c", "strings", channels="actuation", basis=BasisSpec("chebyshev", (2, 2, 0))
        ),
    ]
    res = run_scenario(sub, progress=False, estimators=ests)
    assert res.errors.shape == (3, 3, 4)
    np.testing.assert_array_equal(res.errors_of("a"), ref.errors_of("strings"))
    np.testing.assert_array_equal(res.errors_of("b"), ref.errors_of("strings_hole_to_hole"))
    np.testing.assert_array_equal(res.errors_of("c"), ref.errors_of("actuation_only"))
    assert "actuation only" in error_table(res).splitlines()[1]  # the label is only a header
    spec = sc.spec
    twin = spec.sensing_model(length_model="discrete", nodes=6, magnus_order=6)
    assert (twin.routing, twin.nodes, twin.magnus_order) == ("discrete", 6, 6)
    assert list(twin.holes) == list(spec.disks)
    with pytest.raises(ValueError, match="length_model"):
        EstimatorSpec("x", "x", length_model="polyline")
    with pytest.raises(ValueError, match="primary"):
        run_scenario(sub, progress=False, estimators=ests[1:])
