"""The live loop: datagrams from a :class:`~.sources.UdpSource`, estimated in the batches
they arrive in (each warm-started from the last converged estimate), logged to rerun, kept
for the output table.  Ends after ``duration`` s, ``samples`` samples, ``idle`` s without a
datagram (after the first), or when ``stop()`` says so (the command's SIGINT / SIGTERM handler).
"""

from __future__ import annotations

import gc
import os
import time
from dataclasses import dataclass, field

import numpy as np
from threadpoolctl import threadpool_limits

from .pipeline import Estimates, SampleEstimator
from .udp import StreamCounts, UdpSource


@dataclass
class LiveResult:
    """Samples in arrival order: t (N,) sender time s, seq (N,), est, latency (N,) s from
    arrival to estimate; counts (the receiver's); cpu_share: process CPU time over wall time
    (1.0 = one core busy); wall (s)."""

    t: np.ndarray
    seq: np.ndarray
    est: Estimates
    latency: np.ndarray
    counts: StreamCounts
    cpu_share: float
    wall: float
    stopped_by: str = ""
    batches: list[int] = field(default_factory=list)

    def sorted(self) -> LiveResult:
        """The same samples ordered by sequence number (reordered datagrams in place)."""
        o = np.argsort(self.seq, kind="stable")
        e = Estimates(*(getattr(self.est, f)[o] for f in Estimates.__dataclass_fields__))
        return LiveResult(
            self.t[o],
            self.seq[o],
            e,
            self.latency[o],
            self.counts,
            self.cpu_share,
            self.wall,
            self.stopped_by,
            self.batches,
        )


FULL_GC_EVERY = 30.0  # s: at most this long between full collections on a busy stream


def _collect_young(source: UdpSource) -> None:
    """The young generations' collections, as the collector would have run them, but only
    while no datagram waits (each costs 0.1-2 ms)."""
    n0, n1, _ = gc.get_count()
    t0, t1, _ = gc.get_threshold()
    if n0 >= t0 and not source.waiting():
        gc.collect(1 if n1 >= t1 else 0)


def run_live(
    source: UdpSource,
    est: SampleEstimator,
    *,
    recorder=None,
    duration: float | None = None,
    samples: int | None = None,
    idle: float | None = None,
    stop=None,
    on_batch=None,
) -> LiveResult:
    """Run the live loop (see the module docstring) until one of its ends."""
    T, S, E, LAT, sizes = [], [], [], [], []
    c_last = None
    n_done = 0
    t0 = time.perf_counter()
    cpu0 = os.times()
    last_rx = t0
    why = ""
    limits = threadpool_limits(1)  # one BLAS thread: threaded BLAS on 8 x 8 only contends
    # the garbage collector runs only between datagrams (a full collection over the kept
    # estimates took 20 ms, the youngest ones up to 2 ms: samples queued behind them)
    gc_was_on = gc.isenabled()
    gc.disable()
    if recorder is not None:
        recorder.deferred = True
    last_full = t0
    try:
        while True:
            now = time.perf_counter()
            if stop is not None and stop():
                why = "signal"
                break
            if duration is not None and now - t0 >= duration:
                why = "duration"
                break
            if samples is not None and n_done >= samples:
                why = "samples"
                break
            if idle is not None and n_done and now - last_rx >= idle:
                why = "idle"
                break
            got = source.poll(0.02)
            if not got:  # 20 ms without a datagram: time for the slow chores
                if recorder is not None and recorder.pending:
                    recorder.send_piece()
                else:
                    _collect_young(source)
                continue
            last_rx = time.perf_counter()
            Y = np.stack([p.values for _, p in got])
            arrival = np.array([a for a, _ in got], dtype=np.int64)
            e = est.estimate(Y, c0=c_last)
            done = time.perf_counter_ns()
            ok = np.flatnonzero(e.converged)
            if ok.size:
                c_last = e.C[ok[-1]].copy()
            T.append(np.array([p.t for _, p in got]))
            S.append(np.array([p.seq for _, p in got], dtype=np.int64))
            E.append(e)
            LAT.append((done - arrival) * 1e-9)
            sizes.append(len(got))
            n_done += len(got)
            if recorder is not None:
                recorder.log(T[-1], e)
                # a due rerun flush goes out in pieces, each only while no datagram waits, so a
                # sample never queues behind a whole flush (3-5 ms)
                while recorder.pending and not source.waiting():
                    recorder.send_piece()
            _collect_young(source)
            if time.perf_counter() - last_full > FULL_GC_EVERY and not source.waiting():
                gc.collect()  # a stream that never pauses still gets a full collection
                last_full = time.perf_counter()
            if on_batch is not None:
                on_batch(n_done)
    finally:
        limits.restore_original_limits()
        if gc_was_on:
            gc.enable()
    wall = time.perf_counter() - t0
    cpu1 = os.times()
    cpu = (cpu1.user - cpu0.user) + (cpu1.system - cpu0.system)
    if E:
        est_all = Estimates.concat(E)
        t, s, lat = np.concatenate(T), np.concatenate(S), np.concatenate(LAT)
    else:
        est_all = est.estimate(np.zeros((0, est.n)))
        t, s, lat = np.zeros(0), np.zeros(0, dtype=np.int64), np.zeros(0)
    return LiveResult(
        t, s, est_all, lat, source.counts, cpu / wall if wall > 0 else 0.0, wall, why, sizes
    )
