"""Run a scenario: settle every configuration on the virtual robot, read its encoders, estimate
the shape from the readings alone, and compare with the simulated disks (paper Tables IV, VI;
errors eq. 37 and 49).

What is estimated is a list of :class:`.estimators.EstimatorSpec` (by default the
paper's model, its hole-to-hole twin, optionally a second basis and the actuation-only
baseline, and the error budget).  Results are SI arrays indexed by (configuration, estimator,
metric): metres and radians, turned into mm and degrees only when printed (:mod:`.tables`).

Error budget (continuous model, the strings' channels): from the exact continuous-routing
lengths on the simulated shape (modal truncation alone), from the true hole-to-hole lengths
(adds the straight string segments), and from the encoder readings (adds quantisation, noise
and, for capstans, the tendon stretch the motor encoder cannot see).

Past 400 lines because it is one thing: one configuration loop and the tables and files of
its :class:`RunResult`; estimator specs live in :mod:`tools.scenarios.estimators`.
"""

from __future__ import annotations

import csv
import hashlib
import io
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from stringsense.models.robot import VirtualRobot
from stringsense.models.statics import SettleError
from stringsense.models.steps import StepRunner, apply_step  # noqa: F401  (apply_step: re-exported)
from stringsense.models.units import format_quantity
from stringsense.sensing import SensingModel
from stringsense.sensing.beam_column import SpanShortening
from stringsense.sensing.metrics import (
    METRIC_UNITS,
    POSE_METRICS,
    angle_error,
    pose_errors,
    position_error,
)
from tqdm import tqdm

from .convergence import convergence_doc
from .estimators import EstimatorSpec, check_estimators, span_shortening
from .scenario import Scenario

# per configuration and estimator (sensing.metrics, SI; shown in models.units' display units)
METRICS, SI_UNITS = POSE_METRICS, METRIC_UNITS


@dataclass
class RunResult:
    """A scenario run.  ``errors[k, e, j]``: configuration k (of the settled ones), estimator
    e (``estimators[e]``), metric j (:data:`METRICS`, SI); ``converged[k, e]``;
    ``measured[k]``: the channels read (m).  ``solve_s`` (s, per settled configuration, the
    primary estimator) is a timing and is kept out of the result files.

    A robot of several segments also has ``segments`` ((name, end disk 1-based) per segment,
    base first) and ``segment_errors[k, e, g]`` = (position m, angle rad) at segment g's end
    disk; one segment: both empty.  ``separate``: step-group prefixes (-> a description)
    whose configurations are summarised on their own (:meth:`summary` ``part``), e.g. the
    loads above the buckling load; skipped steps carry the settle status that stopped them."""

    scenario: str
    robot: str
    length: float
    intermediate_disk: int
    estimators: tuple[EstimatorSpec, ...]
    channel_names: tuple[str, ...]
    index: np.ndarray  # (k,) configuration index in the scenario's step list
    labels: list[str]
    groups: list[str]
    errors: np.ndarray  # (k, E, 4) m, m, rad, rad
    converged: np.ndarray  # (k, E) bool
    measured: np.ndarray  # (k, n) m
    skipped: list[dict] = field(default_factory=list)
    solve_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    meta: dict = field(default_factory=dict)  # routing, noise, seed, ...: what produced it
    status: np.ndarray | None = None  # (k, E) SolveStatus names (None: not recorded)
    pvalue: np.ndarray | None = None  # (k, E) chi-square p-values (NaN: not checkable)
    segments: tuple[tuple[str, int], ...] = ()  # (segment name, its end disk), base first
    segment_errors: np.ndarray | None = None  # (k, E, S, 2) m, rad at each segment's end
    separate: dict = field(default_factory=dict)  # group prefix -> description

    def in_part(self, part: str | None = None) -> np.ndarray:
        """(k,) bool: the settled configurations of ``part`` (a :attr:`separate` prefix), or
        with None those in no separate part."""
        g = np.array(self.groups, dtype=object)
        if part is not None:
            if part not in self.separate:
                raise ValueError(f"part: one of {sorted(self.separate)}, got {part!r}")
            return np.array([str(x).startswith(part) for x in g], dtype=bool)
        out = np.ones(len(g), dtype=bool)
        for pre in self.separate:
            out &= np.array([not str(x).startswith(pre) for x in g], dtype=bool)
        return out

    def skipped_in_part(self, part: str | None = None) -> list[dict]:
        """The skipped steps of ``part`` (as :meth:`in_part`)."""
        if part is not None:
            return [s for s in self.skipped if str(s.get("group", "")).startswith(part)]
        return [
            s
            for s in self.skipped
            if not any(str(s.get("group", "")).startswith(p) for p in self.separate)
        ]

    @property
    def keys(self) -> list[str]:
        return [e.key for e in self.estimators]

    @property
    def primary(self) -> str:
        """The key of the primary estimator (the paper's model)."""
        return next(e.key for e in self.estimators if e.role == "primary")

    def col(self, key: str) -> int:
        return self.keys.index(key)

    def errors_of(self, key: str) -> np.ndarray:
        """(k, 4) SI errors of one estimator."""
        return self.errors[:, self.col(key)]

    def summary(self, part: str | None = None) -> dict:
        """key -> metric -> {"mean", "max"} in SI, and "p_e(L)/L" as a fraction of L; over
        the configurations of ``part`` (:meth:`in_part`: by default all but the separate
        parts)."""
        out = {}
        sel = self.in_part(part) if self.separate else np.ones(len(self.index), dtype=bool)
        if not sel.any():
            return out
        err = self.errors[sel]
        mean, mx = err.mean(axis=0), err.max(axis=0)
        for e, key in enumerate(self.keys):
            out[key] = {
                m: {"mean": float(mean[e, j]), "max": float(mx[e, j])}
                for j, m in enumerate(METRICS)
            }
            out[key]["p_e(L)/L"] = {
                "mean": float(mean[e, 0] / self.length),
                "max": float(mx[e, 0] / self.length),
            }
        return out

    def segment_summary(self, part: str | None = None) -> dict:
        """key -> one entry per segment end (base first): {"segment", "disk", "p_e", "theta_e",
        "p_e/L"} each {"mean", "max"} (m, rad, fraction of L); empty for one segment."""
        if not self.segments or self.segment_errors is None:
            return {}
        sel = self.in_part(part) if self.separate else np.ones(len(self.index), dtype=bool)
        if not sel.any():
            return {}
        err = self.segment_errors[sel]
        mean, mx = err.mean(axis=0), err.max(axis=0)
        out = {}
        for e, key in enumerate(self.keys):
            out[key] = [
                {
                    "segment": name,
                    "disk": disk,
                    "p_e": {"mean": float(mean[e, g, 0]), "max": float(mx[e, g, 0])},
                    "theta_e": {"mean": float(mean[e, g, 1]), "max": float(mx[e, g, 1])},
                    "p_e/L": {
                        "mean": float(mean[e, g, 0] / self.length),
                        "max": float(mx[e, g, 0] / self.length),
                    },
                }
                for g, (name, disk) in enumerate(self.segments)
            ]
        return out

    def part_doc(self, part: str) -> dict:
        """One separate part: its description, how many configurations settled and were
        skipped (by settle status), and its errors."""
        skipped = self.skipped_in_part(part)
        statuses: dict[str, int] = {}
        for s in skipped:
            statuses[s.get("status", "?")] = statuses.get(s.get("status", "?"), 0) + 1
        doc = {
            "description": self.separate[part],
            "configurations": int(self.in_part(part).sum()) + len(skipped),
            "settled": int(self.in_part(part).sum()),
            "skipped": len(skipped),
            "skipped_statuses": statuses,
            "errors": self.summary(part),
        }
        if self.segments:
            doc["segment_ends"] = self.segment_summary(part)
        return doc

    def to_doc(self) -> dict:
        """The result document (SI; no timings, so a re-run is bit-identical)."""
        doc = {
            "scenario": self.scenario,
            "robot": self.robot,
            "length_m": self.length,
            "intermediate_disk": self.intermediate_disk,
            **self.meta,
            "configurations": len(self.index) + len(self.skipped),
            "settled": len(self.index),
            "skipped": self.skipped,
            "units": {"p_e": "m", "theta_e": "rad", "p_e(L)/L": "1"},
            "estimators": [e.to_dict() for e in self.estimators],
            "not_converged": {
                k: int((~self.converged[:, e]).sum()) for e, k in enumerate(self.keys)
            },
            "convergence": convergence_doc(self),
            "errors": self.summary(),
        }
        if self.segments:
            doc["segments"] = [{"name": n, "end_disk": d} for n, d in self.segments]
            doc["segment_ends"] = self.segment_summary()
        if self.separate:
            doc["parts"] = {p: self.part_doc(p) for p in self.separate}
        return doc

    def timings(self) -> dict:
        ms = 1e3 * self.solve_s
        return {
            "primary_estimate_ms_mean": float(ms.mean()) if ms.size else None,
            "primary_estimate_ms_median": float(np.median(ms)) if ms.size else None,
        }

    def to_csv(self) -> str:
        """One row per settled configuration: errors (SI, shortest round-trip repr) and the
        convergence flags of every estimator."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(
            ["index", "label", "group"]
            + [f"{k}|{m} [{u}]" for k in self.keys for m, u in zip(METRICS, SI_UNITS, strict=True)]
            + [f"{k}|converged" for k in self.keys]
            + [
                f"{k}|{m}(disk {d} {name} end) [{u}]"
                for k in self.keys
                for name, d in self.segments
                for m, u in (("p_e", "m"), ("theta_e", "rad"))
            ]
        )
        seg = self.segment_errors if self.segments else None
        for i in range(len(self.index)):
            w.writerow(
                [int(self.index[i]), self.labels[i], self.groups[i]]
                + [repr(float(x)) for x in self.errors[i].ravel()]
                + [int(x) for x in self.converged[i]]
                + ([] if seg is None else [repr(float(x)) for x in seg[i].ravel()])
            )
        return buf.getvalue()


def _errors(model: SensingModel, c: np.ndarray, truth: np.ndarray, s: np.ndarray) -> np.ndarray:
    """(4,) SI errors (:data:`METRICS`) of the estimate ``c`` against ``truth`` (2, 4, 4)
    given at ``s`` = (s_k, L)."""
    return pose_errors(model.frames(c, s), truth)


def segment_end_errors(
    model: SensingModel, c: np.ndarray, truth: np.ndarray, s: np.ndarray
) -> np.ndarray:
    """(S, 2) position (m) and angle (rad) errors of the estimate ``c`` at the segment ends
    ``s`` (S,) m against the true disk frames ``truth`` (S, 4, 4)."""
    if len(s) == 0:
        return np.zeros((0, 2))
    T = model.frames(c, np.asarray(s, dtype=float))
    return np.stack(
        [
            position_error(truth[:, :3, 3], T[:, :3, 3]),
            angle_error(truth[:, :3, :3], T[:, :3, :3]),
        ],
        axis=-1,
    )


def segment_ends(spec) -> tuple[tuple[str, int], ...]:
    """(segment name, its end disk 1-based) per segment of a robot of several segments, base
    first; () for one segment."""
    segs = spec.segment_list()
    if len(segs) < 2:
        return ()
    of = spec.segment_of_disk()
    return tuple((seg.name, int(np.flatnonzero(of == g)[-1]) + 1) for g, seg in enumerate(segs))


@dataclass
class _Live:
    """An estimator during a run: its model, the reading indices it uses, its warm start."""

    spec: EstimatorSpec
    model: SensingModel
    select: np.ndarray | None  # indices into the reading's channels (None: data != reading)
    c: np.ndarray | None = None
    spans: SpanShortening | None = None  # the lines' span shortening (span_shortening)

    # the recorder reads these two
    @property
    def name(self) -> str:
        return self.spec.key


def _build(spec, ests: Sequence[EstimatorSpec], names: Sequence[str]) -> list[_Live]:
    """Models for every estimator, one per (channels, basis, length model): estimators that
    differ only in their data (the error budget) share one model and its cached grids."""
    cache: dict = {}
    live = []
    for e in ests:
        key = (e.channels, e.basis, e.length_model)
        if key not in cache:
            cache[key] = e.build(spec)
        model = cache[key]
        select = None
        if e.data == "reading":
            # channels chosen by name, so no estimator depends on the reading's ordering
            chans = [ch.name for ch in model.channels]
            missing = [c for c in chans if c not in names]
            if missing:
                raise ValueError(f"estimator {e.key}: channels {missing} are not read")
            select = np.array([list(names).index(c) for c in chans], dtype=int)
        spans = span_shortening(spec, model) if e.span_shortening else None
        live.append(_Live(e, model, select, spans=spans))
    return live


def run_scenario(
    sc: Scenario,
    *,
    noise: bool = True,
    noise_std: float | None = None,
    seed: int | None = 0,
    limit: int | None = None,
    every: int = 1,
    progress: bool = True,
    recorder=None,
    estimators: Sequence[EstimatorSpec] | None = None,
    meta: dict | None = None,
) -> RunResult:
    """Run every ``every``-th step of ``sc`` (the first ``limit`` of those) and collect the
    errors of every estimator (default ``sc.estimators``; a list given here is checked against
    the robot as the scenario's own is)."""
    spec = sc.spec
    if noise_std is not None:
        if not noise_std >= 0:
            raise ValueError(
                f"noise: encoder noise must be >= 0 m, got {format_quantity(noise_std, 'length')}"
            )
        spec = spec.replace(
            encoder=spec.encoder.__class__(**{**spec.encoder.to_dict(), "noise": float(noise_std)})
        )
    if not (isinstance(every, int) and every >= 1):
        raise ValueError(f"every: must be an integer >= 1, got {every!r}")
    ests = list(sc.estimators if estimators is None else check_estimators(estimators, spec))
    robot = VirtualRobot(spec, seed=seed)
    names = tuple(robot.read(noise=False).names)
    live = _build(spec, ests, names)
    primary = next(x for x in live if x.spec.role == "primary")
    exact = {e.spec.data for e in live} - {"reading"}
    k = sc.intermediate_disk
    s = np.array([spec.disks[k - 1], spec.length])
    idx = [k - 1, len(spec.disks) - 1]
    order = list(range(len(sc.steps)))[::every]
    if limit:
        order = order[:limit]
    seg_ends = segment_ends(spec)
    seg_idx = [d - 1 for _, d in seg_ends]
    seg_s = np.array([spec.disks[j] for j in seg_idx])
    rows_i, labels, groups, errs, conv, meas, solve_s = [], [], [], [], [], [], []
    stats, pvals, seg_errs = [], [], []
    skipped: list[dict] = []
    if recorder is not None:
        recorder.static(robot, primary.model)
    # tqdm on stderr (also with --json, whose document goes to stdout); into a log file or a
    # pipe it writes an update at most every 5 s instead of 10 a second
    tty = sys.stderr.isatty()
    bar = tqdm(
        total=len(order),
        desc=sc.name,
        unit="config",
        disable=not progress,
        mininterval=0.1 if tty else 5.0,
        file=sys.stderr,
    )
    # "raise": the settle error's status (UNSTABLE, CONTINUATION_FAILED, RESIDUAL) is kept;
    # the robot is back at its previous equilibrium, as the "skip" policy leaves it
    runner = StepRunner(robot, noise=noise, on_failure="raise")
    try:
        for i in order:
            step = sc.steps[i]
            try:
                out = runner.run(step, i)
            except SettleError as exc:
                st = exc.result.status
                skipped.append(
                    {
                        "index": i,
                        "label": step.label,
                        "group": step.group,
                        "status": st.name if st is not None else "?",
                        "reason": str(exc),
                    }
                )
                bar.update()
                bar.set_postfix(skipped=len(skipped))
                continue
            truth = out.disks[idx]
            seg_truth = out.disks[seg_idx]
            reading = out.reading
            y = reading.channels
            data = {}
            if "exact continuous" in exact:
                cont = robot.continuous_lengths()
                data["exact continuous"] = primary.model.channels_from_lengths(
                    np.array([cont[ln.name] for ln in primary.model.lines])
                )
            if "exact hole-to-hole" in exact:
                # exact lengths as the robot's (calibrated) encoders would report them
                data["exact hole-to-hole"] = robot.calibrated(robot.true_channels())
            E = np.empty((len(live), 4))
            C = np.empty(len(live), dtype=bool)
            S, P = [], np.empty(len(live))
            G = np.empty((len(live), len(seg_ends), 2))
            estimates = {}
            for j, x in enumerate(live):
                yy = y[x.select] if x.select is not None else data[x.spec.data]
                t0 = time.perf_counter()
                if x.spans is None:
                    r = x.model.solve(yy, c0=x.c)
                else:  # the tensions the actuators apply (tension mode: the commands)
                    ten = robot.tensions()
                    tension = np.array([ten.get(ln.name, 0.0) for ln in x.model.lines])
                    r = x.spans.solve(yy, tension, c0=x.c)
                if x is primary:
                    solve_s.append(time.perf_counter() - t0)
                x.c = r.c if r.converged else (x.c if x.spec.data == "reading" else None)
                E[j] = _errors(x.model, r.c, truth, s)
                G[j] = segment_end_errors(x.model, r.c, seg_truth, seg_s)
                C[j] = bool(r.converged)
                S.append(r.status.name)
                P[j] = r.chi2_pvalue
                estimates[x.spec.key] = r
            rows_i.append(i)
            labels.append(step.label)
            groups.append(step.group)
            errs.append(E)
            conv.append(C)
            stats.append(S)
            pvals.append(P)
            seg_errs.append(G)
            meas.append(y)
            if recorder is not None:
                recorder.log_configuration(
                    i,
                    step,
                    robot,
                    live,
                    estimates,
                    y,
                    E,
                    reading.names,
                    segment_errors=G if seg_ends else None,
                    segments=seg_ends,
                )
            bar.update()
            bar.set_postfix(skipped=len(skipped), refresh=False)
    finally:
        bar.close()  # before any message about an interrupt
    ne = len(live)
    return RunResult(
        scenario=sc.name,
        robot=spec.name,
        length=spec.length,
        intermediate_disk=k,
        estimators=tuple(ests),
        channel_names=names,
        index=np.array(rows_i, dtype=int),
        labels=labels,
        groups=groups,
        errors=np.array(errs, dtype=float).reshape(-1, ne, 4),
        converged=np.array(conv, dtype=bool).reshape(-1, ne),
        measured=np.array(meas, dtype=float).reshape(len(rows_i), len(names)),
        skipped=skipped,
        solve_s=np.array(solve_s),
        meta=dict(meta or {}),
        status=np.array(stats, dtype=object).reshape(-1, ne),
        pvalue=np.array(pvals, dtype=float).reshape(-1, ne),
        segments=seg_ends,
        segment_errors=np.array(seg_errs, dtype=float).reshape(len(rows_i), ne, len(seg_ends), 2),
        separate=dict(sc.separate),
    )


def write_outputs(res: RunResult, out, stem: str = "results") -> list:
    """``<stem>.csv`` and ``<stem>.json`` into the run directory ``out`` (a
    :class:`tools.output.RunDir` or a plain folder for tests); the JSON carries the CSV's
    sha256 so a reader can tell a pair from different runs apart."""
    from stringsense.tools.output import RunDir, to_json

    text = res.to_csv()
    doc = res.to_doc()
    doc["csv"] = {"file": f"{stem}.csv", "sha256": hashlib.sha256(text.encode()).hexdigest()}
    if isinstance(out, RunDir):
        return [out.write(f"{stem}.csv", text), out.write(f"{stem}.json", to_json(doc))]
    from pathlib import Path

    from stringsense.models.fileio import atomic_write

    out = Path(out)
    return [
        atomic_write(out / f"{stem}.csv", text),
        atomic_write(out / f"{stem}.json", to_json(doc)),
    ]
