"""`stringsense design`: the CLI, its files, the aliasing score against the scenario runner,
and the dask scale-out against the serial run."""

import dataclasses
import json
import os
import signal
import threading
import time

import numpy as np
import pyarrow.parquet as pq
import pytest

from models import RobotSpec, VirtualRobot, preset
from sensing.design import piecewise_lengths
from tools.cli import main
from tools.design import (
    apply_design,
    build_problem,
    pick_steps,
    planar_figure,
    planar_study,
    run_sweep,
)
from tools.distributed import executor, run_scenario_chunks
from tools.scenarios import get_scenario
from tools.scenarios.estimators import without_comparison
from tools.scenarios.runner import run_scenario


def _json(capsys):
    return json.loads(capsys.readouterr().out)


def test_bellows_sweep_cli_tables_files_and_apply(capsys, tmp_path):
    out = tmp_path / "bell"
    rc = main(["design", "bellows", "--json", "--no-progress", "--out", str(out), "--apply", "456"])
    assert rc == 0
    doc = _json(capsys)
    assert doc["designs"] == 625 and doc["singular"] == 225
    ties6 = {tuple(r) for r in _routings(out, doc["best"]["6"]["tied_designs"])}
    ties3 = {tuple(r) for r in _routings(out, doc["best"]["3"]["tied_designs"])}
    assert (4, 4, 2, 2) in ties6  # the paper's end-disk routing (and its mirror images)
    assert (1, 1, 3, 3) in ties3  # the paper's third-disk routing
    table = pq.read_table(out / "designs.parquet")
    assert table.num_rows == 625
    assert int(np.sum(table.column("singular").to_numpy())) == 225
    csv = (out / "designs.csv").read_text().splitlines()
    assert len(csv) == 626 and "aleph_g_Jlxi_disk6" in csv[0]
    assert (out / "sorted_indices.png").stat().st_size > 1000
    spec = RobotSpec.load(out / "bellows_design456.toml")
    assert [ln.anchor_disk for ln in spec.lines if ln.role == "string"] == [4, 4, 2, 2]


def _routings(out, designs):
    table = pq.read_table(out / "designs.parquet")
    cols = [table.column(f"anchor_disk{i}").to_numpy() for i in range(1, 5)]
    return [tuple(int(c[d]) for c in cols) for d in designs]


@pytest.mark.parametrize(
    "args, match",
    [
        (["bellows", "--epsilon", "0"], "epsilon"),
        (["bellows", "--epsilon", "-1"], "epsilon"),
        (["bellows", "--target-disk", "7"], "--target-disk: disk 7 is off the segment"),
        (["bellows", "--target-disk", "0"], "--target-disk"),
        (["bellows", "--anchor-disks", "6"], "--anchor-disks"),
        (
            ["bellows", "--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "1"],
            "--scheduler: cannot reach",
        ),
        (["bellows", "--workers", "1", "--scheduler", "tcp://x:1"], "--workers, --scheduler"),
        (["nonsense"], "robot: unknown"),
        (["bellows", "--epsilon", "1"], "every design is singular"),
    ],
)
def test_bad_input_names_the_option(args, match, capsys):
    argv = ["design", *args, "--no-progress", "--samples", "4"]
    if "every design" in match:
        argv += ["--score", "both"]
    assert main(argv) == 2
    assert match in capsys.readouterr().err


def test_no_candidates_is_refused(tmp_path, capsys):
    spec = preset("bellows")
    # no strings to route; one mode per remaining (capstan) channel so the spec itself is valid
    spec = spec.replace(
        lines=tuple(ln for ln in spec.lines if ln.role != "string"),
        basis=dataclasses.replace(spec.basis, orders=(1, 1, 0)),
    )
    path = spec.save(tmp_path / "no_strings.toml")
    assert main(["design", str(path), "--no-progress"]) == 2
    assert "no candidates" in capsys.readouterr().err


def test_piecewise_lengths_equal_the_robots_continuous_lengths():
    """The aliasing score's exact lengths on a settled shape are the runner's (independent
    implementation in models.robot)."""
    spec = preset("soft_helical")
    robot = VirtualRobot(spec)
    robot.actuate(tensions=[200.0, 25.0, 25.0, 25.0])
    robot.apply_load(force=(0, 10, 0), moment=(0, 0, 2.0), disk=10)
    robot.settle()
    ref = robot.continuous_lengths()
    lines = spec.sensing_lines()
    got = piecewise_lengths(lines, robot.info.boundaries, robot.element_curvature(), spec.length)
    assert np.allclose(got, [ref[ln.name] for ln in lines], atol=1e-12)


def test_aliasing_score_equals_the_runners_truncation_only_error():
    """In the spec's basis the robot's own routing scores what the scenario runner measures
    as 'truncation only' on the same settled shapes."""
    spec = preset("soft_helical")
    problem = build_problem(spec, "soft_helical", samples=8, basis="spec", anchor_disks=(4, 5, 10))
    res = run_sweep(problem, "both", alias_top=3, shapes=4, progress=False)
    from tools.design import reference_designs

    d = reference_designs(problem)["robot's routing"]
    assert d is not None and d in res.aliased
    sc = get_scenario("soft-helical-loads")
    steps = pick_steps(sc.steps, 4)
    import dataclasses

    run = run_scenario(
        dataclasses.replace(sc, steps=steps, estimators=without_comparison(sc.estimators)),
        noise=False,
        progress=False,
    )
    E = 1e3 * run.errors_of("truncation_only")  # p_e(L), p_e(s_4) in mm (the runner is SI)
    assert np.isclose(res.columns["alias_p_mean_disk10_mm"][d], E[:, 0].mean(), rtol=1e-3)
    assert np.isclose(res.columns["alias_p_mean_disk4_mm"][d], E[:, 1].mean(), rtol=1e-3)
    assert res.columns["alias_converged"][d]


def test_planar_study_and_figure(tmp_path):
    st = planar_study(grid=31)  # the paper's 67 configurations
    assert len(st["table_I"]) == 8 and len(st["table_II"]) == 8
    for e in st["table_I"]:
        assert abs(e["value"] - e["paper"]["value"]) < 0.01 * e["paper"]["value"]
    # the chosen convention (|u| L <= 2) puts Table II's maxima at the paper's anchors; the
    # values are not the paper's (documented), and they are below them
    for e in st["table_II"]:
        assert abs(e["s_a1/L"] - e["paper"]["s_a1/L"]) < 0.003
        assert abs(e["s_a2/L"] - e["paper"]["s_a2/L"]) < 0.003
        assert 0 < e["value"] < e["paper"]["value"]
    p = planar_figure(st, tmp_path / "fig8.png")
    assert p.stat().st_size > 5000


def test_validate_reports_scores_beside_measured_errors(capsys, tmp_path):
    rc = main(
        [
            "design",
            "soft_helical",
            "--samples",
            "8",
            "--anchor-disks",
            "4",
            "5",
            "10",
            "--validate",
            "--limit",
            "2",
            "--no-progress",
            "--json",
            "--out",
            str(tmp_path),
        ]
    )
    assert rc == 0
    doc = _json(capsys)
    v = doc["validate"]
    assert {"best (noise)", "worst non-singular", "robot's routing"} <= set(v)
    for rec in v.values():
        assert rec["configurations"] == 2
        assert rec["measured"]["p_e(s_k)"]["mean"] > 0
    assert v["best (noise)"]["aleph_g_Jlxi"] >= v["worst non-singular"]["aleph_g_Jlxi"]


# ----------------------------------------------------------------------------- dask
def test_local_cluster_equals_serial_and_survives_a_killed_worker():
    """One LocalCluster of 2 processes (``--workers 2``): a sweep and a scenario equal the
    serial run; then a worker is killed mid-sweep and dask's retries still complete the sweep
    with the same results."""
    import dataclasses

    spec = preset("soft_helical")
    problem = build_problem(spec, "soft_helical", samples=8, anchor_disks=(2, 4, 6, 8, 10))
    serial = run_sweep(problem, "noise", chunk_size=50, progress=False)  # 25 chunks
    sc = get_scenario("soft-helical-loads")
    sc = dataclasses.replace(
        sc, steps=sc.steps[:2] + sc.steps[5:7], estimators=without_comparison(sc.estimators)
    )
    ref = run_scenario_chunks(sc, lambda f, xs, cb=None: [f(x) for x in xs], 2, noise=True)
    with executor(workers=2) as map_fn:
        par = run_sweep(problem, "noise", map_fn, chunk_size=50, progress=False)
        got = run_scenario_chunks(sc, map_fn, 2, noise=True)
        for k, v in serial.columns.items():
            assert np.array_equal(v, par.columns[k], equal_nan=True), k
        assert len(got.index) == len(ref.index) == 4
        # The same chunks settle to the same shapes; dask's workers run BLAS single-threaded
        # (OMP_NUM_THREADS=1), which changes LAPACK's summation order: equal to the last bits.
        assert np.array_equal(ref.index, got.index) and ref.labels == got.labels
        assert ref.keys == got.keys
        assert np.allclose(ref.errors, got.errors, rtol=1e-9, atol=1e-15)
        assert np.allclose(ref.measured, got.measured, rtol=0, atol=1e-12)

        # the same cluster reached by address, as --scheduler ADDRESS does
        with executor(scheduler=map_fn.client.scheduler.address) as by_address:
            via = run_sweep(problem, "noise", by_address, chunk_size=50, progress=False)
        assert np.array_equal(serial.noise.aleph_g_Jlxi, via.noise.aleph_g_Jlxi, equal_nan=True)

        pids = map_fn.client.run(os.getpid)

        def slow(fn):
            def run(x):  # a chunk takes 0.2 s, so the kill lands mid-sweep
                time.sleep(0.2)
                return fn(x)

            return run

        killed = []

        def kill_soon():
            time.sleep(1.0)
            victim = sorted(pids.values())[0]
            os.kill(victim, signal.SIGKILL)
            killed.append(victim)

        th = threading.Thread(target=kill_soon)
        th.start()
        t0 = time.perf_counter()
        again = run_sweep(
            problem, "noise", lambda f, xs, cb=None: map_fn(slow(f), xs, cb), 50, progress=False
        )
        th.join()
        assert killed and time.perf_counter() - t0 > 1.0, "the kill did not land mid-sweep"
        assert np.array_equal(serial.noise.aleph_g_Jlxi, again.noise.aleph_g_Jlxi, equal_nan=True)
        assert np.array_equal(serial.noise.singular, again.noise.singular)


def test_apply_design_round_trips_through_toml(tmp_path):
    spec = preset("soft_helical")
    problem = build_problem(spec, "soft_helical", samples=4, anchor_disks=(3, 7))
    new = apply_design(problem, problem.space.n_designs - 1)
    path = new.save(tmp_path / "x.toml")
    back = RobotSpec.load(path)
    s = [ln for ln in back.lines if ln.role == "string"]
    assert [ln.anchor_disk for ln in s] == [7, 7, 7, 7]
    w = problem.space.family.twist_rates[0]
    assert all(ln.path.twist_rate == pytest.approx(-w) for ln in s)  # the second sense
    assert back.basis.orders == (3, 3, 2)
    with pytest.raises(ValueError, match="--apply"):
        apply_design(problem, 10**6)


def test_bench_design_quick_reports_both_rates():
    from tools.bench import get_suite

    fn, text = get_suite("design").fn, get_suite("design").text
    doc = fn(repeats=1, quick=True)
    assert any("SensingModel per design" in g.name for g in doc["goals"])
    assert doc["designs"] == 20000 and doc["configurations"] == 32
    assert doc["fast_designs_per_s"] > 0 and doc["loop_designs_per_s"] > 0
    assert np.isfinite(doc["speedup"]) and doc["speedup"] > 0
    assert "SensingModel per design" in text(doc)
