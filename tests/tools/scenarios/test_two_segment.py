"""The two-segment study (issue 29, item 6): its size and structure, the errors at every
segment end (against a hand computation), the tendons-only PCC baseline, scenario files with
baseline jumps, and the loads above the buckling load reported with their outcome."""

from __future__ import annotations

import csv
import dataclasses
import io
import itertools
import json
import math

import numpy as np
import pytest
import tomli_w
from scipy.linalg import expm
from scipy.spatial.transform import Rotation
from stringsense.models.presets import preset
from stringsense.models.spec import BasisSpec
from stringsense.models.statics import SettleStatus
from stringsense.tools.scenarios import load_scenario_file, two_segment_loads
from stringsense.tools.scenarios.builtin import (
    ABOVE_BUCKLING,
    buckling_load,
    two_segment_tension_sets,
)
from stringsense.tools.scenarios.estimators import EstimatorSpec
from stringsense.tools.scenarios.runner import run_scenario
from stringsense.tools.scenarios.tables import error_table, part_tables


@pytest.fixture(scope="module")
def study():
    return two_segment_loads()


def test_study_size_and_structure(study):
    spec = study.spec
    # the Euler load of the fixed-free 0.4 m column, by hand from the rod
    d, E, L = 1.4e-3, 54e9, 0.4
    p_cr = math.pi**2 * E * (math.pi * d**4 / 64) / (4 * L**2)
    assert buckling_load(spec) == pytest.approx(p_cr, rel=1e-9)
    assert p_cr == pytest.approx(0.157, abs=5e-4)
    sets = two_segment_tension_sets(spec)
    # straight + 2 segments x 6 directions x 2 levels + 6 C and 6 S shapes
    assert len(sets) == 1 + 2 * 6 * 2 + 12 == 37
    below = [s for s in study.steps if not s.group.startswith(ABOVE_BUCKLING)]
    above = [s for s in study.steps if s.group.startswith(ABOVE_BUCKLING)]
    assert len(below) == 37 * 10 and len(above) == 7 * 2 and len(study.steps) == 384
    T = np.array([s.tensions for s in study.steps])
    assert T.min() >= 0 and T.max() <= spec.actuation.max_tension
    # every segment is bent alone in 6 directions: 3 single tendons and 3 neighbouring pairs
    for seg, cols in (("proximal", slice(0, 3)), ("distal", slice(3, 6))):
        alone = [t for lab, t in sets if lab.startswith(seg)]
        assert len(alone) == 12
        assert all(not any(np.delete(t, range(6)[cols])) for t in alone)
        assert sorted({sum(x > 0 for x in t[cols]) for t in alone}) == [1, 2]
    F = np.array([s.force for s in below])
    M = np.array([s.moment for s in below])
    assert np.linalg.norm(F, axis=1).max() < p_cr and np.abs(M).max() == pytest.approx(0.005)
    fz = np.array([s.force[2] for s in above])
    assert np.all(-fz > p_cr) and set(np.round(-fz / p_cr, 6)) == {1.5, 2.5}
    assert study.separate.keys() == {ABOVE_BUCKLING}
    # hole-to-hole primary; the tendons-only PCC baseline is the constant basis per segment
    keys = {e.key: e for e in study.estimators}
    prim = next(e for e in study.estimators if e.role == "primary")
    assert prim.key == "strings_hole_to_hole" and prim.length_model == "discrete"
    base = keys["pcc_tendons"]
    assert base.channels == "actuation" and base.role == "baseline"
    b = base.build(spec).basis
    assert b.kind == "constant" and b.segments == (0.2,) and b.m == 4
    twin = keys["h2h_span_shortening"]  # the primary with the lines' span shortening
    assert twin.span_shortening and twin.length_model == "discrete" and twin.role == "estimate"
    assert study.intermediate_disk == 10


class _Capture:
    """A recorder stand-in keeping what the runner logs per configuration."""

    def __init__(self):
        self.rows = []

    def static(self, robot, model):
        pass

    def log_configuration(self, i, step, robot, ests, estimates, y, errors, names, **kw):
        self.rows.append(
            {
                "disks": robot.disk_poses().copy(),
                "models": {e.spec.key: e.model for e in ests},
                "c": {k: r.c.copy() for k, r in estimates.items()},
                "kw": kw,
            }
        )


def _angle(Ra, Rb):
    """The geodesic angle between two rotations (rad), by scipy's rotation vector."""
    return float(Rotation.from_matrix(Ra @ Rb.T).magnitude())


def test_segment_end_errors_match_a_hand_computation(study, tmp_path):
    steps = [study.steps[i] for i in (11, 25)]  # two bent, loaded configurations
    sub = dataclasses.replace(study, steps=steps, separate={})
    cap = _Capture()
    res = run_scenario(sub, progress=False, recorder=cap)
    assert res.segments == (("proximal", 10), ("distal", 20))
    assert res.segment_errors.shape == (2, len(res.estimators), 2, 2)
    for k, row in enumerate(cap.rows):
        for e, key in enumerate(res.keys):
            model, c = row["models"][key], row["c"][key]
            for g, disk in enumerate((10, 20)):
                T_true = row["disks"][disk - 1]
                T_est = model.frames(c, np.array([0.02 * disk]))[0]
                pe = np.linalg.norm(T_true[:3, 3] - T_est[:3, 3])
                th = _angle(T_true[:3, :3], T_est[:3, :3])
                assert res.segment_errors[k, e, g, 0] == pytest.approx(pe, rel=1e-9, abs=1e-12)
                assert res.segment_errors[k, e, g, 1] == pytest.approx(th, rel=1e-6, abs=1e-9)
        assert row["kw"]["segments"] == res.segments
        assert np.array_equal(row["kw"]["segment_errors"], res.segment_errors[k])
    # disk 20 is the tip and disk 10 the intermediate disk: the same numbers as p_e(L), p_e(s_k)
    assert np.allclose(res.segment_errors[:, :, 1, 0], res.errors[:, :, 0])
    assert np.allclose(res.segment_errors[:, :, 0, 0], res.errors[:, :, 1])
    # the summary, the result document, the CSV and the printed table carry them
    seg = res.segment_summary()[res.primary]
    pe = res.segment_errors[:, res.col(res.primary), :, 0]
    assert [s["disk"] for s in seg] == [10, 20]
    assert seg[0]["p_e"]["mean"] == pytest.approx(pe[:, 0].mean())
    assert seg[1]["p_e"]["max"] == pytest.approx(pe[:, 1].max())
    assert seg[1]["p_e/L"]["mean"] == pytest.approx(pe[:, 1].mean() / 0.4)
    doc = json.loads(json.dumps(res.to_doc()))
    assert doc["segments"] == [
        {"name": "proximal", "end_disk": 10},
        {"name": "distal", "end_disk": 20},
    ]
    assert doc["segment_ends"][res.primary][0]["p_e"]["mean"] == pytest.approx(pe[:, 0].mean())
    header, first, *_ = csv.reader(io.StringIO(res.to_csv()))
    col = header.index(f"{res.primary}|p_e(disk 10 proximal end) [m]")
    assert float(first[col]) == pytest.approx(pe[0, 0])
    text = error_table(res)
    cell = f"{1e3 * pe[:, 0].mean():.3g} ({1e3 * pe[:, 0].max():.3g})"
    line = next(ln for ln in text.splitlines() if ln.startswith("p_e(disk 10, proximal end) mm"))
    assert cell in line


def test_one_segment_results_have_no_segment_columns():
    from stringsense.tools.scenarios import soft_helical_loads

    sc = soft_helical_loads()
    res = run_scenario(dataclasses.replace(sc, steps=sc.steps[:1]), progress=False)
    assert res.segments == () and res.segment_errors.shape == (1, len(res.estimators), 0, 2)
    assert "segment_ends" not in res.to_doc() and "parts" not in res.to_doc()
    assert "end]" not in res.to_csv().splitlines()[0]
    assert "proximal end" not in error_table(res)


def _arc(u: np.ndarray, s: float) -> np.ndarray:
    """The frame after arc length s of constant body curvature u (3,): expm of the twist."""
    X = np.zeros((4, 4))
    X[:3, :3] = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    X[2, 3] = 1.0
    return expm(X * s)


def test_pcc_baseline_is_exact_on_constant_curvature_per_segment():
    spec = preset("two_segment")
    est = EstimatorSpec(
        "pcc",
        "pcc",
        channels="actuation",
        length_model="discrete",
        basis=BasisSpec("constant", (1, 1, 0)),
        role="baseline",
    )
    model = est.build(spec)
    u1, u2 = np.array([2.0, -3.0, 0.0]), np.array([-4.0, 1.5, 0.0])
    # every disk's frame by hand: arcs of constant curvature, composed at s = 0.2 m
    disks = spec.disk_positions
    T = [np.eye(4)]
    for s in disks:
        T.append(_arc(u1, s) if s <= 0.2 + 1e-12 else _arc(u1, 0.2) @ _arc(u2, s - 0.2))
    knots = np.concatenate([[0.0], disks])
    lengths = []
    for ln in spec.lines:  # every line from the base plate to its anchor, hole to hole
        last = int(np.flatnonzero(np.isclose(knots, spec.anchor_arc(ln)))[0])
        path = spec.line_path(ln)
        r = [np.asarray(path.r(np.array(knots[k])), dtype=float) for k in range(last + 1)]
        w = [T[k][:3, 3] + T[k][:3, :3] @ r[k] for k in range(last + 1)]
        lengths.append(sum(np.linalg.norm(b - a) for a, b in itertools.pairwise(w)))
    tendons = [ln.name for ln in spec.lines if ln.role == "tendon"]
    assert [ch.name for ch in model.channels] == tendons
    y = model.channels_from_lengths(np.array(lengths))
    r = model.solve(y)
    assert r.converged
    # c per axis: segment 1 then segment 2
    assert np.allclose(r.c, [u1[0], u2[0], u1[1], u2[1]], atol=1e-8)
    tip = model.frames(r.c, np.array([0.4]))[0]
    assert np.linalg.norm(tip[:3, 3] - T[-1][:3, 3]) < 1e-9
    assert _angle(tip[:3, :3], T[-1][:3, :3]) < 1e-8


def _scenario_file(tmp_path, **top):
    data = {
        "name": "ts",
        "preset": "two_segment",
        "intermediate_disk": 10,
        **top,
        "steps": [{"tensions": [2, 0, 0, 0, 0, 0]}],
    }
    f = tmp_path / "ts.toml"
    f.write_text(tomli_w.dumps(data))
    return f


def test_scenario_file_baseline_with_jumps(tmp_path):
    sc = load_scenario_file(
        _scenario_file(
            tmp_path,
            baseline_orders=[1, 1, 0],
            baseline_kind="constant",
            baseline_jumps=["100 mm"],
        )
    )
    base = next(e for e in sc.estimators if e.role == "baseline")
    assert base.basis.jumps == (0.1,) and base.basis.per_segment
    b = base.build(sc.spec).basis
    assert b.segments == (0.2,) and b.breaks == (0.1, 0.2) and b.m == 2 * (2 + 1)
    # one family over the whole robot with the boundary as a jump: PCC the other way round
    sc = load_scenario_file(
        _scenario_file(
            tmp_path,
            baseline_orders=[1, 1, 0],
            baseline_kind="constant",
            baseline_jumps=[0.2],
            baseline_per_segment=False,
        )
    )
    b = next(e for e in sc.estimators if e.role == "baseline").build(sc.spec).basis
    assert b.segments == () and b.jumps == (0.2,) and b.m == 4


@pytest.mark.parametrize(
    "top, match",
    [
        (
            {"baseline_jumps": [0.5]},
            r"baseline_jumps\[0\]: must lie strictly inside \(0, L = 0.4\) m",
        ),
        ({"baseline_jumps": [0.1, "0 mm"]}, r"baseline_jumps\[1\]: .*\(0, L = 0.4\) m, got 0 m"),
        ({"baseline_jumps": [0.2]}, r"baseline_jumps\[0\]: 0.2 m is a segment boundary"),
        ({"baseline_jumps": [0.1, "100 mm"]}, r"baseline_jumps\[1\]: 0.1 m is listed twice"),
        ({"baseline_jumps": ["10 N"]}, r"baseline_jumps\[0\]"),
        ({"baseline_jumps": 0.1}, r"baseline_jumps: expected a list"),
        ({"baseline_per_segment": "yes"}, r"baseline_per_segment"),
        ({"baseline_jumps": [0.1, 0.3]}, r"baseline_orders: 8 modes but two_segment has only 6"),
    ],
)
def test_scenario_file_refuses_bad_baseline_jumps(tmp_path, top, match):
    with pytest.raises(ValueError, match=match) as err:
        load_scenario_file(_scenario_file(tmp_path, baseline_orders=[1, 1, 0], **top))
    assert "ts.toml" in str(err.value)


def test_baseline_jumps_need_baseline_orders(tmp_path):
    with pytest.raises(ValueError, match="baseline_jumps: a baseline needs baseline_orders"):
        load_scenario_file(_scenario_file(tmp_path, baseline_jumps=[0.1]))


def test_above_buckling_outcome_is_reported(study):
    above = [s for s in study.steps if s.group.startswith(ABOVE_BUCKLING)]
    steps = [study.steps[0], above[1]]  # straight; straight at -2.5 P_cr
    sub = dataclasses.replace(study, steps=steps)
    res = run_scenario(sub, progress=False)
    doc = res.to_doc()["parts"][ABOVE_BUCKLING]
    assert doc["configurations"] == 1 and doc["settled"] + doc["skipped"] == 1
    assert "0.157 N" in doc["description"]
    # the main figures leave it out and say so
    assert res.summary() and res.in_part(None).sum() == (0 if res.skipped else 1)
    text = "\n".join(part_tables(res))
    assert "above buckling" in text and f"{doc['settled']} settled" in text
    if doc["skipped"]:
        assert set(doc["skipped_statuses"]) <= {s.name for s in SettleStatus}
        assert "not settled" in text
    else:
        assert doc["errors"][res.primary]["p_e(L)"]["max"] >= 0
    assert "not counting above buckling" in error_table(res)


def test_a_settle_failure_is_reported_with_its_status(study, monkeypatch):
    from stringsense.models.robot import SettleError, SettleResult, VirtualRobot

    orig = VirtualRobot.settle
    calls = {"n": 0}

    def settle(self, *a, **k):
        calls["n"] += 1
        if calls["n"] == 2:
            res = SettleResult(False, math.nan, 3, 3, status=SettleStatus.UNSTABLE)
            raise SettleError("settle: unstable equilibrium (test)", res)
        return orig(self, *a, **k)

    monkeypatch.setattr(VirtualRobot, "settle", settle)
    above = [s for s in study.steps if s.group.startswith(ABOVE_BUCKLING)]
    res = run_scenario(dataclasses.replace(study, steps=[study.steps[0], above[0]]), progress=False)
    assert res.skipped == [
        {
            "index": 1,
            "label": above[0].label,
            "group": above[0].group,
            "status": "UNSTABLE",
            "reason": "settle: unstable equilibrium (test)",
        }
    ]
    doc = res.part_doc(ABOVE_BUCKLING)
    assert doc["skipped_statuses"] == {"UNSTABLE": 1} and doc["settled"] == 0
    assert "1 UNSTABLE" in part_tables(res)[0]


def test_command_writes_segment_errors_and_recording(tmp_path, capsys):
    from rerun.chunk import RrdReader
    from stringsense.tools.cli import main

    rec = tmp_path / "two.rrd"
    args = ["scenario", "two-segment-loads", "--limit", "2", "--quiet", "--json"]
    assert main([*args, "--save", str(rec), "--out", str(tmp_path / "out")]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [s["end_disk"] for s in doc["segments"]] == [10, 20]
    ends = doc["segment_ends"]["strings_hole_to_hole"]
    assert ends[1]["p_e"]["mean"] == pytest.approx(
        doc["errors"]["strings_hole_to_hole"]["p_e(L)"]["mean"]
    )
    assert doc["parts"][ABOVE_BUCKLING]["configurations"] == 0
    saved = json.loads((tmp_path / "out" / "results.json").read_text())
    assert saved["segment_ends"] == doc["segment_ends"]
    rows = {}
    for ch in RrdReader(str(rec)).store().stream().to_chunks():
        if not ch.is_static:
            rows[str(ch.entity_path)] = rows.get(str(ch.entity_path), 0) + ch.num_rows
    for ent in (
        "/world/true/segment_ends",
        "/world/estimate/strings_hole_to_hole/segment_ends",
        "/errors/position/strings_hole_to_hole/segment_proximal",
        "/errors/angle/pcc_tendons/segment_distal",
        "/errors/position/strings_hole_to_hole/end_disk",
    ):
        assert rows.get(ent) == 2, (ent, rows.get(ent))


def test_targets_of_a_tiny_run(study):
    from stringsense.models.robot import VirtualRobot
    from stringsense.models.steps import apply_step
    from stringsense.tools.scenarios import soft_helical_loads
    from stringsense.tools.scenarios.targets import (
        accuracy_targets,
        commanded_line_tensions,
        paired_solve_ms,
        span_shortening_solve_ms,
        timing_target,
    )

    steps = [study.steps[i] for i in (0, 1, 10, 11)]  # unloaded, loaded, unloaded, loaded
    sub = dataclasses.replace(study, steps=steps)
    res = run_scenario(sub, progress=False)
    t = accuracy_targets(res)
    e, b = res.col(res.primary), res.col("pcc_tendons")
    assert t["n"] == {"all": 4, "unloaded": 2, "loaded": 2}
    assert t["tip_mean_of_L"]["value"] == pytest.approx(res.errors[:, e, 0].mean() / 0.4)
    assert t["tip_max_of_L"]["value"] == pytest.approx(res.errors[:, e, 0].max() / 0.4)
    assert t["segment1_end_mean_of_L"]["value"] == pytest.approx(res.errors[:, e, 1].mean() / 0.4)
    ratio = res.errors[:, b, 0].mean() / res.errors[:, e, 0].mean()
    assert t["baseline_ratio"]["value"] == pytest.approx(ratio)
    assert t["baseline_ratio"]["pass"] == (ratio >= 5)
    assert 0 <= t["ks_pvalue_unloaded"]["value"] <= 1 and t["inconsistent"]["op"] == "<="
    k = res.col("h2h_span_shortening")  # its twin's block: the same figures of its column
    tw = t["h2h_span_shortening"]
    assert tw["tip_mean_of_L"]["value"] == pytest.approx(res.errors[:, k, 0].mean() / 0.4)
    assert set(tw) == {"tip_mean_of_L", "tip_max_of_L", "segment1_end_mean_of_L",
                       "baseline_ratio", "ks_pvalue_unloaded", "ks_pvalue_loaded",
                       "inconsistent"}  # fmt: skip
    assert tw["segment1_end_mean_of_L"]["value"] == pytest.approx(res.errors[:, k, 1].mean() / 0.4)
    # the fixed point solves the readings with their shortening added back: a different
    # answer from the primary's on the bent configurations, all converged
    assert res.converged[:, k].all()
    assert not np.allclose(res.errors[2:, k, 0], res.errors[2:, e, 0], rtol=0, atol=1e-9)
    # the timing's tensions are what the robot's actuators apply
    model = study.estimators[k].build(study.spec)
    robot = VirtualRobot(study.spec)
    apply_step(robot, steps[2])
    robot.settle()
    ten = robot.tensions()
    np.testing.assert_array_equal(
        commanded_line_tensions(sub, model, 2), [ten[ln.name] for ln in model.lines]
    )
    tw_ms = span_shortening_solve_ms(sub, res, repeats=1)
    assert tw_ms["primary"] > 0 and tw_ms["ratio"] == pytest.approx(
        tw_ms["span_shortening"] / tw_ms["primary"]
    )
    sh = soft_helical_loads()
    one = run_scenario(dataclasses.replace(sh, steps=sh.steps[:2]), progress=False)
    with pytest.raises(ValueError, match="several segments"):
        accuracy_targets(one)
    shsub = dataclasses.replace(sh, steps=sh.steps[:2])
    paired = paired_solve_ms([(sub, res), (shsub, one)], repeats=1)
    assert [p["solves"] for p in paired] == [2, 2] and all(p["median"] > 0 for p in paired)
    tt = timing_target(paired)
    assert tt["ratio_to_soft-helical-loads"] == pytest.approx(
        paired[0]["median"] / paired[1]["median"]
    )
    with pytest.raises(ValueError, match="repeats"):
        paired_solve_ms([(sub, res)], repeats=0)
