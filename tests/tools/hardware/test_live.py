"""The live path on loopback with real sockets: the sender's faults counted exactly by the
receiver, the ``stream`` command feeding the live loop, and a live ``estimate`` stopped by
SIGTERM leaving a complete table of every sample so far."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from tools.cli import main
from tools.hardware.live import run_live
from tools.hardware.output import read_table
from tools.hardware.pipeline import SampleEstimator
from tools.hardware.sender import Faults, send
from tools.hardware.udp import UdpSource


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_faults_are_counted_and_duplicates_ignored(spec, playback):
    est = SampleEstimator(spec)
    Y, t = playback.Y, playback.t
    N = len(Y)
    faults = Faults(drop=0.05, duplicate=0.03, reorder=0.03, malformed=0.02, seed=4)
    with UdpSource("127.0.0.1", 0, est.n) as src:
        port = src.address[1]
        reports = []
        th = threading.Thread(
            target=lambda: reports.append(send("127.0.0.1", port, t, Y, 1000.0, faults))
        )
        th.start()
        res = run_live(src, est, idle=0.5)
        th.join()
    rep = reports[0]
    assert rep.dropped and rep.duplicated and rep.reordered and rep.malformed  # all exercised
    lost = set(rep.dropped) | set(rep.malformed)
    got = sorted(res.seq.tolist())
    assert got == sorted(set(range(N)) - lost)  # every intact sample once, none twice
    c = res.counts
    assert c.malformed == len(rep.malformed) + len(set(rep.duplicated) & set(rep.malformed))
    assert c.duplicates == len(set(rep.duplicated) - set(rep.malformed))
    inner = {s for s in lost if min(got) < s < max(got)}
    assert c.missing == len(inner)
    assert res.est.converged.mean() > 0.99
    # each sample's estimate is the one its reading gives
    i = int(np.flatnonzero(res.seq == got[10])[0])
    np.testing.assert_allclose(res.est.C[i], est.estimate(Y[got[10]][None]).C[0], atol=1e-8)
    assert np.all(res.latency > 0) and np.percentile(res.latency, 50) < 0.05


def test_stream_command_feeds_the_live_loop(spec):
    est = SampleEstimator(spec)
    with UdpSource("127.0.0.1", 0, est.n) as src:
        argv = [
            "stream",
            "random",
            "--robot",
            "soft_helical",
            "--configs",
            "2",
            "--hold",
            "0.2",
            "--rate",
            "400",
            "--udp",
            f"127.0.0.1:{src.address[1]}",
            "--json",
        ]
        codes = []
        th = threading.Thread(target=lambda: codes.append(main(argv)))
        th.start()
        res = run_live(src, est, idle=60.0, samples=160)  # the stream settles first
        th.join()
    assert codes == [0]
    assert len(res.seq) == 160 and res.counts.missing == 0 and res.est.converged.all()


@pytest.mark.parametrize("sig, code", [(signal.SIGTERM, 128 + signal.SIGTERM), (signal.SIGINT, 0)])
def test_a_signal_leaves_a_complete_table(tmp_path, playback, sig, code):
    """SIGTERM (exit 143) or Ctrl-C (SIGINT, exit 0): every sample so far is written."""
    port = _free_port()
    out = tmp_path / "live.parquet"
    cli = "import sys; from tools.cli import main; sys.exit(main(sys.argv[1:]))"
    cmd = [
        sys.executable,
        "-c",
        cli,
        "estimate",
        "soft_helical",
        f"udp://127.0.0.1:{port}",
        "--out",
        str(out),
        "--json",
    ]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=os.getcwd()
    )
    try:
        line = proc.stderr.readline()  # blocks until it listens (or exits)
        assert line.startswith("listening on udp://127.0.0.1:"), line
        rep = send("127.0.0.1", port, playback.t[:200], playback.Y[:200], 400.0)
        time.sleep(0.5)
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == code, stderr
    doc = json.loads(stdout)
    assert doc["stopped_by"] == "signal" and doc["samples"] == rep.samples == 200
    tab = read_table(out)
    assert list(tab["seq"]) == list(range(200)) and np.all(tab["latency"] > 0)
    assert bool(np.all(tab["converged"]))


def test_the_collector_is_held_during_the_loop_and_restored_after(spec):
    """The live loop runs the garbage collector only between datagrams; after the loop, and
    after an error inside it, the collector is on again as it was."""
    import gc

    est = SampleEstimator(spec)

    class Failing:
        counts = None

        def __init__(self):
            self.polls = 0

        def poll(self, timeout):
            self.polls += 1
            assert not gc.isenabled()  # held while the loop runs
            if self.polls > 3:
                raise OSError("the network went away")
            return []

        def waiting(self):
            return False

    assert gc.isenabled()
    with pytest.raises(OSError, match="went away"):
        run_live(Failing(), est, duration=5.0)
    assert gc.isenabled()
    gc.disable()
    try:  # a caller that had it off keeps it off
        with pytest.raises(OSError):
            run_live(Failing(), est, duration=5.0)
        assert not gc.isenabled()
    finally:
        gc.enable()
