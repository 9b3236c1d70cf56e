"""Steps and the one loop that runs them on a robot: apply a step's commands and loads, settle,
read the sensors and the true disk poses, or report why the step was skipped.

Every caller that drives the virtual robot through configurations uses :class:`StepRunner`:
the scenario runner, the mismatch run, the design tool's aliasing shapes, calibration's
simulated data sets and the envs' fidelity check.  A :class:`Step` is checked on construction
(types, finite, signs) and against a robot by :func:`check_step` (counts, limits, disks).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field

import numpy as np

from .robot import Reading, VirtualRobot
from .spec import RobotSpec, q, qi, validate_fields
from .statics import SettleError, SettleResult

__all__ = [
    "FAILURE_POLICIES",
    "Step",
    "StepOutcome",
    "StepRunner",
    "apply_step",
    "check_load_disk",
    "check_step",
]


_FINITE = {"elem": {}}  # tuple elements: any finite number


@dataclass(frozen=True)
class Step:
    """One configuration: commands and loads (world frame, at ``load_disk``, default the end
    disk).  Checked on construction (types, finite, signs; a ValueError naming the field);
    :func:`check_step` checks it against a robot (counts, limits, disk numbers)."""

    label: str
    # N per tendon, every tendon of the robot in order (tension mode)
    tensions: tuple[float, ...] | None = field(
        default=None,
        metadata={"what": "tensions (N)", "elem": q("force", 0, 1e6, lo_open=False, unit="N")},
    )
    # deg per capstan (capstan mode)
    capstan_deg: tuple[float, ...] | None = field(
        default=None, metadata={"what": "capstan angles (deg)", **_FINITE}
    )
    base_deg: float | None = field(
        default=None, metadata=q("angle", -180, 180, lo_open=False, unit="deg")
    )
    force: tuple[float, float, float] = field(
        default=(0.0, 0.0, 0.0), metadata={"what": "force components (N)", **_FINITE}
    )
    moment: tuple[float, float, float] = field(
        default=(0.0, 0.0, 0.0), metadata={"what": "moment components (N m)", **_FINITE}
    )
    load_disk: int | None = field(default=None, metadata=qi(1))  # 1..n; None: the end disk
    weight: float = field(  # kg hanging from the end disk
        default=0.0, metadata=q("mass", 0, 1e4, lo_open=False, unit="kg")
    )
    group: str = ""

    def __post_init__(self) -> None:
        validate_fields(self)


def check_load_disk(label: str, k, n: int) -> None:
    if not 1 <= k <= n:
        raise ValueError(
            f"{label}: must be a disk in [1, {n}] ({n} is the end disk; leave load_disk out "
            f"for the end disk), got {k}"
        )


def check_step(step: Step, spec: RobotSpec, where: str = "step") -> None:
    """A ValueError naming ``where`` and the field if ``step`` cannot run on ``spec``: a
    tension for every tendon within [preload, max_tension], an angle for every capstan
    within its range, a base angle only with a base joint, load_disk in [1, n]."""
    act = spec.actuation
    n = len(spec.disks)
    if step.tensions is not None:
        if act.mode != "tension":
            raise ValueError(f"{where}.tensions: {spec.name} is capstan-driven; use capstan_deg")
        tendons = [ln for ln in spec.lines if ln.role == "tendon"]
        if len(step.tensions) != len(tendons):
            raise ValueError(
                f"{where}.tensions: {spec.name} has {len(tendons)} tendons "
                f"{[ln.name for ln in tendons]}: give a tension for each, got "
                f"{len(step.tensions)} {list(step.tensions)}"
            )
        for i, (ln, t) in enumerate(zip(tendons, step.tensions, strict=True)):
            if not ln.preload <= t <= act.max_tension:
                raise ValueError(
                    f"{where}.tensions[{i}]: {ln.name} must be in [{ln.preload:g} (its preload), "
                    f"{act.max_tension:g}] N, got {t:g} N"
                )
    if step.capstan_deg is not None:
        if act.mode != "capstan":
            raise ValueError(f"{where}.capstan_deg: {spec.name} is tension-driven; use tensions")
        caps = act.capstans
        if len(step.capstan_deg) != len(caps):
            raise ValueError(
                f"{where}.capstan_deg: {spec.name} has {len(caps)} capstans "
                f"{[c.name for c in caps]}: give an angle for each, got {len(step.capstan_deg)}"
            )
        for i, (cap, a) in enumerate(zip(caps, step.capstan_deg, strict=True)):
            hi = math.degrees(cap.max_angle)
            if abs(a) > hi:
                raise ValueError(
                    f"{where}.capstan_deg[{i}]: {cap.name} must be in [-{hi:g}, {hi:g}] deg, "
                    f"got {a:g}"
                )
    if step.base_deg is not None and not act.base_joint:
        raise ValueError(f"{where}.base_deg: {spec.name} has no base joint (actuation.base_joint)")
    if step.load_disk is not None:
        check_load_disk(f"{where}.load_disk", step.load_disk, n)
    loaded = any(step.force) or any(step.moment) or step.weight
    if loaded and n == 0:
        raise ValueError(f"{where}: {spec.name} has no disks to carry the load")


def apply_step(robot: VirtualRobot, step: Step) -> None:
    """Set the step's commands and loads on ``robot`` (loads replace the previous ones)."""
    spec = robot.spec
    robot.clear_loads()
    n = len(spec.disks)
    if step.tensions is not None:
        # one tension per tendon, always (check_step checks it; never pad with 0 N, which
        # would drop a tendon below its preload)
        if len(step.tensions) != len(robot.tendon_names):
            raise ValueError(
                f"tensions: {len(step.tensions)} given, the robot has "
                f"{len(robot.tendon_names)} tendons {robot.tendon_names}"
            )
        robot.actuate(tensions=np.asarray(step.tensions, dtype=float))
    if step.capstan_deg is not None:
        robot.actuate(capstan_angles=np.radians(step.capstan_deg))
    if step.base_deg is not None:
        robot.actuate(base_angle=np.radians(step.base_deg))
    if any(step.force) or any(step.moment):
        robot.apply_load(step.force, step.moment, disk=step.load_disk or n, name="wrench")
    if step.weight:
        robot.hang_weight(step.weight, disk=n)


FAILURE_POLICIES = ("skip", "reset", "raise")


@dataclass(frozen=True)
class StepOutcome:
    """What one step gave.  ``settled`` False: ``reason`` says why (the settle error) and the
    robot is back at its previous state (or reset, by the runner's policy); the read-outs are
    None.  ``reading``: the sensors after settling (None when the runner does not read);
    ``disks``: every disk's pose (n, 4, 4) in the base frame T(0), m."""

    index: int
    step: Step
    settled: bool
    reason: str = ""
    settle: SettleResult | None = None
    reading: Reading | None = None
    disks: np.ndarray | None = None


class StepRunner:
    """Drives one robot through steps, each settled from the previous equilibrium.

    noise: read the sensors with the encoder model (True), without (False), or not at all
    (None).  on_failure: "skip" (report the step and go on from the previous equilibrium),
    "reset" (report it and restart from the straight robot, :meth:`VirtualRobot.reset`) or
    "raise" (the :class:`SettleError` propagates).
    """

    def __init__(
        self, robot: VirtualRobot, *, noise: bool | None = True, on_failure: str = "skip"
    ) -> None:
        if not isinstance(robot, VirtualRobot):
            raise ValueError(f"robot: expected a VirtualRobot, got {type(robot).__name__}")
        if noise is not None and not isinstance(noise, bool | np.bool_):
            raise ValueError(f"noise: must be True, False or None (no reading), got {noise!r}")
        if on_failure not in FAILURE_POLICIES:
            raise ValueError(f"on_failure: one of {FAILURE_POLICIES}, got {on_failure!r}")
        self.robot = robot
        self.noise = noise
        self.on_failure = on_failure

    def run(self, step: Step, index: int = 0) -> StepOutcome:
        """Apply ``step``, settle and read (see the class docstring)."""
        robot = self.robot
        apply_step(robot, step)
        try:
            res = robot.settle()
        except SettleError as exc:
            if self.on_failure == "raise":
                raise
            if self.on_failure == "reset":
                robot.reset()
            return StepOutcome(index, step, False, reason=str(exc))
        reading = None if self.noise is None else robot.read(noise=bool(self.noise))
        return StepOutcome(index, step, True, settle=res, reading=reading, disks=robot.disk_poses())

    def run_all(
        self,
        steps: Iterable[Step],
        indices: Iterable[int] | None = None,
        progress: Callable[[StepOutcome], None] | None = None,
    ) -> Iterator[StepOutcome]:
        """:meth:`run` on every step in order (``indices``: their numbers in the caller's
        list, default 0, 1, ...); ``progress`` is called with each outcome."""
        steps = list(steps)
        idx = range(len(steps)) if indices is None else list(indices)
        for i, st in zip(idx, steps, strict=True):
            out = self.run(st, i)
            if progress is not None:
                progress(out)
            yield out
