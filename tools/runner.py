"""Run a scenario: settle every configuration on the virtual robot, read its encoders, estimate
the shape from the readings alone, and compare with the simulated disks (paper Tables IV, VI).

Estimators (each warm-started from its previous estimate):
- ``strings``: the paper's model (strings + actuation, continuous routing, the spec's basis);
- ``strings, hole-to-hole``: the same channels with the discrete-routing length model;
- ``actuation only``: the baseline the paper compares against (tendons or capstans only).

Error budget (continuous model, the strings' channels): from the exact continuous-routing
lengths on the simulated shape (modal truncation alone), from the true hole-to-hole lengths
(adds the straight string segments), and from the encoder readings (adds quantisation, noise
and, for capstans, the tendon stretch the motor encoder cannot see).
"""

from __future__ import annotations

import csv
import io
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from models.fileio import atomic_write
from models.robot import SettleError, VirtualRobot
from sensing import SensingModel, angle_error, make_basis, position_error

from .output import format_table, to_json
from .scenarios import Scenario, Step

METRICS = ("p_e(L)", "p_e(s_k)", "theta_e(L)", "theta_e(s_k)")


@dataclass
class Estimator:
    name: str
    model: SensingModel
    channels: slice | np.ndarray  # which measured channels it uses
    c: np.ndarray | None = None  # warm start


@dataclass
class RunResult:
    scenario: str
    spec: str
    length: float
    intermediate_disk: int
    estimators: list[str]
    budget: list[str]
    rows: list[dict] = field(default_factory=list)
    skipped: list[dict] = field(default_factory=list)
    solve_ms: list[float] = field(default_factory=list)
    seed: int | None = 0  # encoder noise seed used; None: fresh noise, not repeatable
    noise_repeatable: bool = True

    def errors(self, name: str) -> np.ndarray:
        """(k, 4) p_e(L) mm, p_e(s_k) mm, theta_e(L) deg, theta_e(s_k) deg for one estimator."""
        return np.array([r["errors"][name] for r in self.rows]).reshape(-1, 4)

    def summary(self) -> dict:
        out = {}
        for name in self.estimators + self.budget:
            E = self.errors(name)
            if E.size == 0:
                continue
            out[name] = {
                m: {"mean": float(E[:, j].mean()), "max": float(E[:, j].max())}
                for j, m in enumerate(METRICS)
            }
            out[name]["p_e(L) %L"] = {
                "mean": float(E[:, 0].mean() / 10 / self.length),
                "max": float(E[:, 0].max() / 10 / self.length),
            }
        return out

    def to_doc(self) -> dict:
        return {
            "scenario": self.scenario,
            "robot": self.spec,
            "length_m": self.length,
            "intermediate_disk": self.intermediate_disk,
            "configurations": len(self.rows) + len(self.skipped),
            "settled": len(self.rows),
            "skipped": self.skipped,
            "units": {"p_e": "mm", "theta_e": "deg"},
            "estimation_ms_mean": float(np.mean(self.solve_ms)) if self.solve_ms else None,
            "not_converged": {
                n: int(sum(not r["converged"][n] for r in self.rows)) for n in self.estimators
            },
            "errors": self.summary(),
            "seed": self.seed,
            "noise_repeatable": self.noise_repeatable,
        }


def _strings_estimators(model: SensingModel, disks, suffix: str = "") -> list[Estimator]:
    """The strings estimate with ``model`` and with its hole-to-hole twin (discrete routing
    through the holes at ``disks``)."""
    h2h = SensingModel(
        model.basis, model.lines, channels=model.channels, routing="discrete", holes=disks
    )
    return [
        Estimator(f"strings{suffix}", model, slice(None)),
        Estimator(f"strings, hole-to-hole{suffix}", h2h, slice(None)),
    ]


def _estimators(sc: Scenario) -> tuple[list[Estimator], SensingModel, int]:
    spec = sc.spec
    n_str = sum(ln.role == "string" for ln in spec.lines)
    full = spec.sensing_model()
    ests = _strings_estimators(full, spec.disks)
    if sc.compare_basis is not None:
        label, bspec = sc.compare_basis
        other = spec.sensing_model(basis=bspec.make(spec.length))
        ests += _strings_estimators(other, spec.disks, f", {label}")
    if sc.baseline_orders is not None:
        basis = make_basis(sc.baseline_kind, spec.length, sc.baseline_orders)
        base = spec.sensing_model(use_strings=False, basis=basis)
        act = spec.channel_layout().indices("tendon", "capstan")
        ests.append(Estimator("actuation only", base, act))
    return ests, full, n_str


def _apply_step(robot: VirtualRobot, step: Step) -> None:
    spec = robot.spec
    robot.clear_loads()
    n = len(spec.disks)
    if step.tensions is not None:
        t = np.zeros(len(robot.tendon_names))
        t[: len(step.tensions)] = step.tensions
        robot.actuate(tensions=t)
    if step.capstan_deg is not None:
        robot.actuate(capstan_angles=np.radians(step.capstan_deg))
    if step.base_deg is not None:
        robot.actuate(base_angle=np.radians(step.base_deg))
    if any(step.force) or any(step.moment):
        robot.apply_load(step.force, step.moment, disk=step.load_disk or n, name="wrench")
    if step.weight:
        robot.hang_weight(step.weight, disk=n)


def _errors(model: SensingModel, c: np.ndarray, truth: np.ndarray, s: np.ndarray) -> list[float]:
    T = model.frames(c, s)
    pe = 1e3 * position_error(truth[:, :3, 3], T[:, :3, 3])
    th = np.degrees(angle_error(truth[:, :3, :3], T[:, :3, :3]))
    return [float(pe[1]), float(pe[0]), float(th[1]), float(th[0])]


class Progress:
    """A one-line progress bar on stderr (a line per 10 % when not a terminal)."""

    def __init__(self, total: int, label: str, enabled: bool = True):
        self.total, self.label, self.enabled = total, label, enabled
        self.tty = sys.stderr.isatty()
        self.t0 = time.perf_counter()
        self._last = -1

    def update(self, i: int, skipped: int) -> None:
        if not self.enabled:
            return
        frac = (i + 1) / self.total
        decile = int(frac * 10)
        if not self.tty and decile == self._last and i + 1 < self.total:
            return
        self._last = decile
        bar = "#" * int(30 * frac)
        el = time.perf_counter() - self.t0
        msg = f"{self.label} [{bar:<30}] {i + 1}/{self.total} skipped {skipped} {el:.0f} s"
        sys.stderr.write(("\r" if self.tty else "") + msg + ("" if self.tty else "\n"))
        if self.tty and i + 1 == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def run_scenario(
    sc: Scenario,
    *,
    noise: bool = True,
    noise_std: float | None = None,
    seed: int | None = 0,
    limit: int | None = None,
    progress: bool = True,
    recorder=None,
) -> RunResult:
    """Run every step of ``sc`` (or the first ``limit``) and collect the errors."""
    spec = sc.spec
    if noise_std is not None:
        if not noise_std >= 0:
            raise ValueError(f"noise: encoder noise must be >= 0 m, got {noise_std}")
        spec = spec.replace(
            encoder=spec.encoder.__class__(**{**spec.encoder.to_dict(), "noise": float(noise_std)})
        )
    robot = VirtualRobot(spec, seed=seed)
    ests, full, _ = _estimators(sc)
    k = sc.intermediate_disk
    s = np.array([spec.disks[k - 1], spec.length])
    idx = [k - 1, len(spec.disks) - 1]
    budget = ["truncation only", "+ hole-to-hole strings"]
    res = RunResult(sc.name, spec.name, spec.length, k, [e.name for e in ests], budget)
    res.seed = spec.encoder.seed if seed is None else seed  # what VirtualRobot uses
    res.noise_repeatable = res.seed is not None or not noise or spec.encoder.noise == 0
    steps = sc.steps[:limit] if limit else sc.steps
    bar = Progress(len(steps), sc.name, progress)
    warm_budget = [None, None]
    if recorder is not None:
        recorder.static(robot, ests[0].model)
    for i, step in enumerate(steps):
        _apply_step(robot, step)
        try:
            robot.settle()
        except SettleError as exc:
            res.skipped.append({"index": i, "label": step.label, "reason": str(exc)})
            bar.update(i, len(res.skipped))
            continue
        truth = robot.disk_poses()[idx]
        reading = robot.read(noise=noise)
        y = reading.channels
        row = {
            "index": i,
            "label": step.label,
            "group": step.group,
            "errors": {},
            "converged": {},
            "measured": y.tolist(),
        }
        estimates = {}
        for e in ests:
            t0 = time.perf_counter()
            r = e.model.solve(y[e.channels], c0=e.c)
            if e.name == "strings":
                res.solve_ms.append(1e3 * (time.perf_counter() - t0))
            if r.converged:
                e.c = r.c
            row["errors"][e.name] = _errors(e.model, r.c, truth, s)
            row["converged"][e.name] = bool(r.converged)
            estimates[e.name] = r
        cont = robot.continuous_lengths()
        y_cont = full.channels_from_lengths(np.array([cont[ln.name] for ln in full.lines]))
        for j, (name, yy) in enumerate(zip(budget, (y_cont, robot.true_channels()), strict=True)):
            r = full.solve(yy, c0=warm_budget[j])
            warm_budget[j] = r.c if r.converged else None
            row["errors"][name] = _errors(full, r.c, truth, s)
            row["converged"][name] = bool(r.converged)
        res.rows.append(row)
        if recorder is not None:
            recorder.log(i, step, robot, ests, estimates, y, row, reading.names)
        bar.update(i, len(res.skipped))
    return res


def error_table(res: RunResult) -> str:
    """The paper's Table IV / VI: mean (max) per metric and estimator."""
    summ = res.summary()
    k = res.intermediate_disk
    names = [n for n in res.estimators if n in summ]
    rows = []
    for m in METRICS:
        label = m.replace("s_k", f"s_{k}") + (" mm" if m.startswith("p") else " deg")
        rows.append(
            [label] + [f"{summ[n][m]['mean']:.3g} ({summ[n][m]['max']:.3g})" for n in names]
        )
    rows.append(
        ["p_e(L) % of L"]
        + [f"{summ[n]['p_e(L) %L']['mean']:.3g} ({summ[n]['p_e(L) %L']['max']:.3g})" for n in names]
    )
    return format_table(
        ["mean (max)", *names],
        rows,
        title=f"{res.scenario} on {res.spec}: {len(res.rows)} configurations, "
        f"{len(res.skipped)} skipped",
    )


def budget_table(res: RunResult) -> str:
    summ = res.summary()
    order = [
        ("truncation only", "modal truncation (exact continuous-routing lengths)"),
        ("+ hole-to-hole strings", "+ straight hole-to-hole string segments (MuJoCo)"),
        ("strings", "+ encoder quantisation and noise (what the robot reports)"),
        ("strings, hole-to-hole", "same readings, hole-to-hole length model"),
    ]
    rows = []
    for key, label in order:
        if key in summ:
            rows.append(
                [label]
                + [
                    f"{summ[key][m]['mean']:.3g} ({summ[key][m]['max']:.3g})"
                    for m in ("p_e(L)", "theta_e(L)")
                ]
            )
    return format_table(["error budget, end disk", "p_e(L) mm", "theta_e(L) deg"], rows)


def write_outputs(res: RunResult, out: Path) -> list[Path]:
    """``<out>.json`` (summary) and ``<out>.csv`` (one row per configuration), atomically."""
    out = Path(out)
    doc = res.to_doc()
    buf = io.StringIO()
    w = csv.writer(buf)
    names = res.estimators + res.budget
    w.writerow(
        ["index", "label", "group"]
        + [f"{n}|{m}" for n in names for m in METRICS]
        + [f"{n}|converged" for n in names]
    )
    for r in res.rows:
        w.writerow(
            [r["index"], r["label"], r["group"]]
            + [f"{x:.6g}" for n in names for x in r["errors"][n]]
            + [int(r["converged"][n]) for n in names]
        )
    return [
        atomic_write(out.with_suffix(".json"), to_json(doc)),
        atomic_write(out.with_suffix(".csv"), buf.getvalue()),
    ]
