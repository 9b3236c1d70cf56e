"""The hardware path's acceptance runs (issue 18), through the real commands (the
measurements of ``bench hardware``, :mod:`.hardware`):

- :func:`roundtrip`: a perturbed "true" robot (radius +0.3 mm, phase +2 deg, encoder bias
  +-100 um, seeded, as the calibration acceptance test) writes a calibration bag and a test
  bag (``scenario --bag``); ``calibrate`` from the bag; ``estimate`` on the test bag with the
  calibrated file alone, beside the exact (true) and the nominal robot on the same samples;
- :func:`offline_speed`: ``estimate`` on a 60 s bag at 150 Hz (9,000 samples), end to end
  (read, estimate, write), against the one-solve-per-sample loop in the same process;
- :func:`live_run`: ``stream`` into a live ``estimate`` (both as their own processes) on
  loopback with rerun logging: samples lost beyond the sender's drops, latency, CPU share;
  with faults (drops, duplicates, reordering, a stuck channel on a redundant robot);
- :func:`single_sample`: one live sample's full estimate, numpy against compiled
  (``sensing.kernel``), and :func:`kernel_compile_times`: the kernels' compile and cached load.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import tomli_w
from stringsense.models.perturbation import Mismatch, calibrated_spec
from stringsense.models.presets import preset
from stringsense.models.spec import RobotSpec
from stringsense.sensing.streaming import StreamEstimator, one_by_one
from stringsense.tools.hardware.bag import TRACKER_TOPIC, write_bag
from stringsense.tools.hardware.output import read_table
from stringsense.tools.hardware.pipeline import estimate_recording, stream_estimator
from stringsense.tools.hardware.simulate import play, random_steps, redundant_spec
from stringsense.tools.hardware.sources import read_bag

PERTURBATION = """
seed = 1
radius = { offset = "0.3 mm" }
phase = { offset = "2 deg" }
bias = { offset = "100 um", random_sign = true }
"""
CLI = "import sys; from stringsense.tools.cli import main; sys.exit(main(sys.argv[1:]))"


def _cli(argv: list[str]) -> dict:
    """Run one command in this process; its --json document (ValueError on a failure)."""
    from stringsense.tools.cli import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        code = main([*argv, "--json"])
    if code != 0:
        raise RuntimeError(f"{' '.join(argv)}: exit {code}")
    return json.loads(buf.getvalue())


def _calibrate_as_advised(name: str, work: Path, params: str | None) -> tuple[dict, list[str]]:
    """``calibrate`` from ``work/calbag`` as a user would run it: where it refuses parameters
    the data cannot determine, run it again without them, as its message advises (at most
    twice).  Where it refuses the fit as poor (exit 3: the model does not fit the data), the
    refusal is a result: it is kept (``poor_fit``: calibrate's words and reduced chi-square)
    and the fit is written with ``--accept-poor-fit``, so that the round trip still measures
    what the accepted fit would give, said as such.  Returns calibrate's --json document and
    the parameters left out."""
    from stringsense.tools.cli import main

    base = "default" if params is None else params
    left: list[str] = []
    for _ in range(3):
        sel = ",".join([base, *(f"-{n}" for n in left)])
        argv = ["calibrate", name, str(work / "calbag"), "--out", str(work / "CAL.toml")]
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(io.StringIO()):
            code = main([*argv, f"--params={sel}", "--json"])
        doc = json.loads(buf.getvalue()) if buf.getvalue().strip() else {}
        if code == 0:
            return doc, left
        if code == 3:  # a poor fit: nothing written; write it as accepted, the refusal kept
            refused = {"error": doc.get("error", ""), "chi2_reduced": doc.get("chi2_reduced")}
            acc = _cli([*argv, f"--params={sel}", "--accept-poor-fit"])
            if not acc.get("accepted_poor_fit"):
                raise RuntimeError(f"calibrate {name}: refused as poor, then accepted as fine")
            acc["poor_fit"] = refused
            return acc, left
        if code != 2 or not doc.get("undetermined"):
            raise RuntimeError(f"{' '.join(argv)} --params={sel}: exit {code} {doc}")
        left += [n for n in doc["undetermined"] if n not in left]
    raise RuntimeError(f"calibrate {name}: still refused after leaving out {left}")


def scenario_file(path: Path, robot_file: str, steps, name: str) -> Path:
    """A scenario TOML of ``steps`` on ``robot_file`` (relative to the scenario)."""
    out = []
    for st in steps:
        d = {"label": st.label, "force": list(st.force), "moment": list(st.moment)}
        if st.tensions is not None:
            d["tensions"] = list(st.tensions)
        if st.capstan_deg is not None:
            d["capstan_deg"] = list(st.capstan_deg)
        if st.base_deg is not None:
            d["base_deg"] = st.base_deg
        if st.weight:
            d["weight"] = st.weight
        out.append(d)
    doc = {"name": name, "robot": robot_file, "intermediate_disk": 1, "steps": out}
    path.write_text(tomli_w.dumps(doc))
    return path


def _end_errors(table: dict) -> tuple[np.ndarray, np.ndarray]:
    """(p_err m, ok) per sample of an estimate table with ground truth."""
    pe = np.asarray(table["p_err"], dtype=float)
    return pe, np.isfinite(pe) & np.asarray(table["converged"], dtype=bool)


def roundtrip(
    name: str = "soft_helical",
    work: Path | None = None,
    *,
    n_cal: int = 20,
    n_test: int = 30,
    hold: float = 0.5,
    seed: int = 0,
    params: str | None = None,
) -> dict:
    """The calibrate -> estimate round trip through bags (see the module docstring);
    ``params``: calibrate's --params (bellows: its capstans cannot observe the tendons'
    holes, so 'default,-tendon*')."""
    tmp = None
    if work is None:
        tmp = work = Path(tempfile.mkdtemp(prefix="stringsense-roundtrip-"))
    work.mkdir(parents=True, exist_ok=True)
    try:
        nominal = preset(name)
        truth = Mismatch.from_toml(PERTURBATION, "acceptance").offsets(nominal)
        truth = {k: v for k, v in truth.items() if not k.endswith(".anchor")}
        true_spec = calibrated_spec(nominal, truth).replace(name=f"{name}-true")
        true_spec.save(work / "true.toml")
        cal_steps = random_steps(nominal, n_cal, seed=seed + 1)
        test_steps = random_steps(nominal, n_test, seed=seed + 2)
        scenario_file(work / "cal.toml", "true.toml", cal_steps, "calibration")
        scenario_file(work / "test.toml", "true.toml", test_steps, "test")
        t0 = time.perf_counter()
        _cli(
            [
                "scenario",
                str(work / "cal.toml"),
                "--bag",
                str(work / "calbag"),
                "--hold",
                str(hold),
                "--quiet",
            ]
        )
        _cli(
            [
                "scenario",
                str(work / "test.toml"),
                "--bag",
                str(work / "testbag"),
                "--hold",
                str(hold),
                "--tracker-sigma",
                "0",
                "--tracker-angle-sigma",
                "0",
                "--quiet",
            ]
        )
        bags_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        fit, left_out = _calibrate_as_advised(name, work, params)
        fit_s = time.perf_counter() - t0
        cal = RobotSpec.load(work / "CAL.toml")
        fitted = {p.name: p for p in cal.calibration.parameters}
        z = {n: (p.offset - truth.get(n, 0.0)) / p.std for n, p in fitted.items() if p.std > 0}
        out: dict = {
            "robot": name,
            "calibration_configurations": fit.get("configurations"),
            "test_configurations": n_test,
            "bags_s": bags_s,
            "fit_s": fit_s,
            "left_out": left_out,
            "max_abs_z": float(max(abs(v) for v in z.values())),
            "chi2_reduced": cal.calibration.chi2_reduced,
            # calibrate refused the fit as poor (its words); the figures below are then the
            # accepted poor fit's
            "poor_fit": fit.get("poor_fit"),
            "length_model": {},
        }
        for routing in ("continuous", "discrete"):  # the length model
            errs = {}
            for label, robot in (
                ("calibrated", str(work / "CAL.toml")),
                ("exact", str(work / "true.toml")),
                ("nominal", name),
            ):
                table = work / f"{label}_{routing}.parquet"
                _cli(
                    [
                        "estimate",
                        robot,
                        str(work / "testbag"),
                        "--tracker-topic",
                        TRACKER_TOPIC,
                        "--length-model",
                        routing,
                        "--no-covariance",
                        "--out",
                        str(table),
                    ]
                )
                errs[label] = _end_errors(read_table(table))
            ok = np.logical_and.reduce([v[1] for v in errs.values()])
            mm = {
                k: {"mean": float(1e3 * v[0][ok].mean()), "max": float(1e3 * v[0][ok].max())}
                for k, v in errs.items()
            }
            out["length_model"][routing] = {
                "samples": int(ok.sum()),
                "end_disk_mm": mm,
                "calibrated_over_exact": mm["calibrated"]["mean"] / mm["exact"]["mean"],
                "nominal_over_exact": mm["nominal"]["mean"] / mm["exact"]["mean"],
            }
        return out
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)


def offline_speed(
    work: Path | None = None,
    *,
    seconds: float = 60.0,
    rate: float = 150.0,
    hold: float = 1.0,
    repeats: int = 3,
) -> dict:
    """``estimate`` end to end on a ``seconds`` s bag at ``rate`` Hz, against the
    one-solve-per-sample loop in the same process, the two alternating in each of
    ``repeats`` repeats: best of the repeats each, and the medians of the rates and of the
    per-repeat ratios."""
    from threadpoolctl import threadpool_limits

    tmp = None
    if work is None:
        tmp = work = Path(tempfile.mkdtemp(prefix="stringsense-speed-"))
    try:
        spec = preset("soft_helical")
        n_conf = max(1, round(seconds / hold))
        pb = play(spec, random_steps(spec, n_conf, seed=7), hold=hold, encoder_rate=rate)
        bag = write_bag(work / "speed", pb)
        est = stream_estimator(spec)
        Y = read_bag(bag, est.names).Y
        runs, base = [], []
        for i in range(repeats):  # paired: each repeat times both, so load drifts cancel
            out = work / f"est{i}.parquet"
            t0 = time.perf_counter()
            doc = _cli(
                [
                    "estimate",
                    "soft_helical",
                    str(bag),
                    "--tracker-topic",
                    TRACKER_TOPIC,
                    "--out",
                    str(out),
                ]
            )
            runs.append((time.perf_counter() - t0, doc))
            with threadpool_limits(1):
                t0 = time.perf_counter()
                one_by_one(est, Y)
                base.append(time.perf_counter() - t0)
        wall, doc = min(runs, key=lambda r: r[0])
        walls = np.array([r[0] for r in runs])
        t0 = time.perf_counter()
        estimate_recording(est, Y)
        est_only = time.perf_counter() - t0
        n = len(pb)
        return {
            "samples": n,
            "repeats": repeats,
            "end_to_end_per_s": n / wall,
            "end_to_end_per_s_median": float(np.median(n / walls)),
            "timing": doc["timing"],
            "estimate_only_per_s": n / est_only,
            "one_by_one_per_s": n / min(base),
            "one_by_one_per_s_median": float(np.median(n / np.array(base))),
            "ratio_to_one_by_one": min(base) / wall,
            "ratio_median": float(np.median(np.array(base) / walls)),
            "converged": doc["converged"],
        }
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def live_run(
    rate: float,
    seconds: float = 10.0,
    *,
    robot: str = "soft_helical",
    rerun: bool = True,
    covariance: bool = True,
    faults: dict | None = None,
    stuck: str | None = None,
    work: Path | None = None,
    single_process: bool = False,
    busy_poll: bool = False,
) -> dict:
    """``stream random`` at ``rate`` Hz for about ``seconds`` s into a live ``estimate``
    (separate processes, loopback), with rerun logging to a file; ``faults``: the stream's
    --drop / --duplicate / --reorder; ``stuck``: NAME@T; ``single_process``: estimate
    without the receiver process; ``busy_poll``: ``--busy-poll``.  The receiver's summary
    beside the sender's."""
    tmp = None
    if work is None:
        tmp = work = Path(tempfile.mkdtemp(prefix="stringsense-live-"))
    try:
        if robot == "redundant":
            redundant_spec(preset("soft_helical")).replace(name="soft_helical_5").save(
                work / "redundant.toml"
            )
            robot = str(work / "redundant.toml")
        port = _free_port()
        rx = [
            sys.executable,
            "-c",
            CLI,
            "estimate",
            robot,
            f"udp://127.0.0.1:{port}",
            "--out",
            str(work / "live.parquet"),
            "--idle",
            "3",
            "--json",
        ]
        if rerun:
            rx += ["--save", str(work / "live.rrd")]
        if not covariance:
            rx += ["--no-covariance"]
        if single_process:
            rx += ["--single-process"]
        if busy_poll:
            rx += ["--busy-poll"]
        proc = subprocess.Popen(rx, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            line = proc.stderr.readline()
            if not line.startswith("listening"):
                raise RuntimeError(f"estimate did not start: {line}{proc.stderr.read()}")
            hold = 1.0
            configs = max(1, math.ceil(seconds / hold))
            tx = [
                sys.executable,
                "-c",
                CLI,
                "stream",
                "random",
                "--robot",
                robot,
                "--configs",
                str(configs),
                "--hold",
                str(hold),
                "--rate",
                str(rate),
                "--udp",
                f"127.0.0.1:{port}",
                "--seed",
                "3",
                "--json",
            ]
            for k, v in (faults or {}).items():
                tx += [f"--{k}", str(v)]
            if stuck:
                tx += ["--stuck", stuck]
            sent = json.loads(subprocess.run(tx, capture_output=True, text=True, check=True).stdout)
            stdout, stderr = proc.communicate(timeout=120)
        finally:
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
                proc.wait(30)
        if proc.returncode != 0:
            raise RuntimeError(f"estimate exit {proc.returncode}: {stderr}")
        got = json.loads(stdout)
        table = read_table(work / "live.parquet")
        out = {
            "rate": rate,
            "sent": sent,
            "received": got["stream"],
            "samples": got["samples"],
            "lost_beyond_drops": sent["samples"] - sent["dropped"] - got["samples"],
            "latency_ms": got.get("latency_ms"),
            "cpu_share": got["cpu_share"],
            "cpu_share_by_process": got.get("cpu_share_by_process"),
            "not_converged": got["not_converged"],
        }
        if stuck:
            t0 = float(stuck.partition("@")[2])
            t = np.asarray(table["t"])
            bad = ~np.asarray(table["converged"], dtype=bool)
            after = t >= t0 + 1.0  # the next configuration on: the reading has left the truth
            out["flagged_after_stuck"] = float(bad[after].mean()) if after.any() else math.nan
            out["flagged_before_stuck"] = float(bad[t < t0].mean()) if (t < t0).any() else 0.0
            st = np.asarray(table["status"])[after & bad]
            out["stuck_statuses"] = {s: int((st == s).sum()) for s in sorted(set(st))}
        if rerun:
            out["rrd_bytes"] = os.path.getsize(work / "live.rrd")
        return out
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)


_COMPILE_PROBE = """
import sys, time
t0 = time.perf_counter()
import numpy as np
from stringsense.models.presets import preset
from stringsense.tools.hardware.pipeline import stream_estimator
est = stream_estimator(preset("soft_helical"))
y = est.model.measure(np.full(est.m, 1.5))[None]
t1 = time.perf_counter()
est.estimate(y)
print(time.perf_counter() - t1, est.compiled_parts)
"""


def kernel_compile_times() -> dict:
    """The compiled kernels' first call in a fresh process with an empty numba cache (the
    compile) and again in a second process from that cache (the load), s."""
    with tempfile.TemporaryDirectory(prefix="stringsense-numba-") as d:
        env = {**os.environ, "NUMBA_CACHE_DIR": d}
        out = []
        for _ in range(2):
            r = subprocess.run(
                [sys.executable, "-c", _COMPILE_PROBE],
                capture_output=True,
                text=True,
                check=True,
                env=env,
            )
            out.append(float(r.stdout.split()[0]))
    return {"compile_s": out[0], "cached_load_s": out[1]}


def single_sample(samples: int = 2000, repeats: int = 5, robot: str = "soft_helical") -> dict:
    """One live sample's full estimate (``StreamEstimator.estimate`` of one reading warm-started
    from the last, then its ``Batch.pack``, as the live receiver does), numpy route against
    the compiled one, alternating per repeat over the same ``samples`` readings (a random walk
    of shapes, encoder noise): the median per-sample time of each (us) and the median of the
    per-repeat ratios."""
    from stringsense.tools.hardware.batch import Batch

    spec = preset(robot)
    fast = stream_estimator(spec)
    ref = StreamEstimator(
        fast.model,
        fast.disks,
        noise=spec.channel_noise(),
        span=fast.span,
        names=fast.names,
        compiled=False,
    )
    rng = np.random.default_rng(5)
    C = np.cumsum(rng.normal(0.0, 0.02, (samples, fast.m)), axis=0) + rng.normal(0, 1.5, fast.m)
    Y = fast.model.measure(C) + rng.normal(0.0, 1e-6, (samples, fast.n))
    ints = np.zeros(1, dtype=np.int64), np.zeros(1, dtype=np.uint64)

    def loop(est) -> np.ndarray:
        ts = np.empty(samples)
        c = None
        for i in range(samples):
            t0 = time.perf_counter_ns()
            e = est.estimate(Y[i : i + 1], c0=c)
            Batch(ints[0], Y[i, :1], ints[1], e, 0, ints[0]).pack()
            ts[i] = time.perf_counter_ns() - t0
            if e.converged[0]:
                c = e.C[0]
        return ts / 1e3

    loop(fast), loop(ref)  # warm both (and load the kernels)
    a, b = [], []
    for _ in range(repeats):
        b.append(float(np.median(loop(ref))))
        a.append(float(np.median(loop(fast))))
    return {
        "robot": robot,
        "compiled_parts": list(fast.compiled_parts),
        "numpy_us": b,
        "compiled_us": a,
        "numpy_us_median": float(np.median(b)),
        "compiled_us_median": float(np.median(a)),
        "numpy_over_compiled": float(np.median(np.array(b) / np.array(a))),
    }
