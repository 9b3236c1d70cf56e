"""Scenarios: a preset (or any RobotSpec), a sequence of actuation and load steps, and the
list of estimators (:class:`tools.estimators.EstimatorSpec`) the runner runs on each.

Registered by name in :data:`SCENARIOS`; a user scenario is a TOML file (see
:func:`load_scenario_file`), whose ``baseline_orders``, ``baseline_kind`` and
``[compare_basis]`` keys become that list when the file is loaded.  Each step is settled
from the previous equilibrium, as the paper's simulations apply their loads incrementally.

Its length is the three built-in scenarios and the scenario-file checks, which share
:class:`Step` and :class:`Scenario`.
"""

from __future__ import annotations

import math
import typing
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from models.fileio import parse_toml
from models.presets import PRESETS, preset
from models.spec import (
    BasisSpec,
    LineSpec,
    PathSpec,
    RobotSpec,
    check_value,
    qi,
)
from models.steps import Step, check_load_disk, check_step
from models.units import parse_quantity
from sensing.design import planar_design  # eq. 36; moved to the design tool, re-exported

from .estimators import EstimatorSpec, check_estimators, paper_estimators

DEG = math.pi / 180


@dataclass
class Scenario:
    """A robot and the steps to settle it through, and the estimators to run on every
    configuration (default :func:`tools.estimators.paper_estimators`: the paper's model, its
    hole-to-hole twin and the error budget).  Checked on construction; call :meth:`validate`
    again after replacing ``spec``."""

    name: str
    description: str
    spec: RobotSpec
    steps: list[Step]
    intermediate_disk: int  # the paper's s_k (1-based disk number)
    estimators: tuple[EstimatorSpec, ...] = field(default_factory=lambda: tuple(paper_estimators()))
    variants: list[Scenario] = field(default_factory=list)  # e.g. the other routing
    # where it came from: {"scenario_file": path, "robot_file": path} for a user scenario, and
    # "file_keys": {estimator key: the scenario-file key it was made from}
    source: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> None:
        """Check the whole scenario against its spec before anything runs (ValueError naming
        ``steps[i].field`` or ``estimators[i]``); call again after replacing ``spec``."""
        if not isinstance(self.spec, RobotSpec):
            raise ValueError(f"spec: expected a RobotSpec, got {type(self.spec).__name__}")
        n = len(self.spec.disks)
        k = check_value("intermediate_disk", self.intermediate_disk, int, qi(1))
        if not 1 <= k <= n:
            raise ValueError(f"intermediate_disk: must be in [1, {n}], got {k}")
        if not self.steps:
            raise ValueError("steps: a scenario needs at least one step")
        for i, st in enumerate(self.steps):
            if not isinstance(st, Step):
                raise ValueError(f"steps[{i}]: expected a Step, got {type(st).__name__}")
            check_step(st, self.spec, f"steps[{i}]")
        first = self.steps[0]
        tendons = [ln for ln in self.spec.lines if ln.role == "tendon"]
        if (
            self.spec.actuation.mode == "tension"
            and first.tensions is None
            and any(ln.preload > 0 for ln in tendons)
        ):
            raise ValueError(
                "steps[0].tensions: the first step must set the tendon tensions (the motors "
                "start at 0 N, below the tendons' preloads "
                f"{[ln.preload for ln in tendons]} N)"
            )
        self.estimators = check_estimators(self.estimators, self.spec, self.source.get("file_keys"))


def quintic(t: np.ndarray) -> np.ndarray:
    """Fifth-order rest-to-rest profile 10 t^3 - 15 t^4 + 6 t^5 on t in [0, 1]."""
    t = np.asarray(t, dtype=float)
    return t**3 * (10 - 15 * t + 6 * t * t)


# ----------------------------------------------------------------------------- Section VI
def _direction_tensions(k: int, extra: float, preload: float = 25.0) -> tuple[float, ...]:
    """Tendon tensions that bend toward direction k * 45 deg: the extra tension is split over
    the two tendons nearest the direction by cos of the angle to each (0, 90, 180, 270 deg)."""
    a = k * 45 * DEG
    w = np.maximum(0.0, np.cos(a - np.array([0, 90, 180, 270]) * DEG))
    w /= w.max()
    return tuple(float(x) for x in preload + extra * w)


PAPER_BASIS_LABEL = "eq. 52 basis"


def soft_helical_loads(routing: str = "end disk", increments: int = 5) -> Scenario:
    """Section VI: 25 N preload on all tendons, 300 N more to bend in 8 directions, then each
    of 12 tip wrenches (+-20 N, +-4 N m about the world axes) in 5 increments from unloaded:
    8 x 12 x 5 = 480 configurations; 3.3 N on every string (the preset's preload)."""
    spec = preset("soft_helical") if routing == "end disk" else PRESETS["soft_helical"](routing)
    wrenches = []
    for ax in range(3):
        for sign in (1, -1):
            f = [0.0, 0.0, 0.0]
            f[ax] = 20.0 * sign
            wrenches.append((f"{'+-'[sign < 0]}20 N {'xyz'[ax]}", tuple(f), (0.0, 0.0, 0.0)))
    for ax in range(3):
        for sign in (1, -1):
            mo = [0.0, 0.0, 0.0]
            mo[ax] = 4.0 * sign
            wrenches.append((f"{'+-'[sign < 0]}4 N m {'xyz'[ax]}", (0.0, 0.0, 0.0), tuple(mo)))
    steps = []
    for k in range(8):
        t = _direction_tensions(k, 300.0)
        for name, f, mo in wrenches:
            for i in range(1, increments + 1):
                a = i / increments
                steps.append(
                    Step(
                        label=f"dir {k * 45} deg, {name} x {a:.1f}",
                        tensions=t,
                        force=tuple(a * x for x in f),
                        moment=tuple(a * x for x in mo),
                        group=f"dir{k}/{name}",
                    )
                )
    return Scenario(
        name="soft-helical-loads",
        description=soft_helical_loads.__doc__.split("\n")[0],
        spec=spec,
        steps=steps,
        intermediate_disk=4,
        estimators=tuple(
            paper_estimators(
                compare_basis=(PAPER_BASIS_LABEL, BasisSpec("chebyshev", (3, 3, 2))),
                baseline=BasisSpec("chebyshev", (2, 2, 0)),
            )
        ),
    )


# ----------------------------------------------------------------------------- Section V
def bellows_sweep(routing: str = "end disk", samples: int = 10, weight: float = 0.5) -> Scenario:
    """Section V-B: base at 0, 45, 90 deg; capstans from home to [0, 500], [0, -500],
    [500, 0], [-500, 0] deg on a quintic profile (``samples`` points per move); with and
    without a weight on the end disk (0.5 kg, assumed: the paper does not give it)."""
    spec = PRESETS["bellows"](routing)
    steps = []
    targets = [(0.0, 500.0), (0.0, -500.0), (500.0, 0.0), (-500.0, 0.0)]
    t = quintic(np.linspace(0, 1, samples + 1)[1:])
    for w in (0.0, weight):
        for base in (0.0, 45.0, 90.0):
            for tgt in targets:
                for x in t:
                    steps.append(
                        Step(
                            label=f"base {base:g} deg, capstans -> {tgt}, {x:.2f}, weight {w:g} kg",
                            capstan_deg=(x * tgt[0], x * tgt[1]),
                            base_deg=base,
                            weight=w,
                            group=f"w{w:g}/base{base:g}/{tgt}",
                        )
                    )
    return Scenario(
        name="bellows-sweep",
        description=bellows_sweep.__doc__.split("\n")[0],
        spec=spec,
        steps=steps,
        intermediate_disk=3,
        estimators=tuple(paper_estimators(baseline=BasisSpec("constant", (1, 1, 0)))),
    )


# ----------------------------------------------------------------------------- Section IV


def planar_spec(p: int) -> RobotSpec:
    """The planar preset re-routed with the eq. 36 design for p lines on 30 disks."""
    base = preset("planar")
    n = 30
    L = base.length
    lines = []
    for i, (r, a) in enumerate(planar_design(p, L, n)):
        lines.append(
            LineSpec(
                name="tendon" if i == 0 else f"string{i}",
                path=PathSpec("constant", rx=r),
                anchor_disk=round(a / (L / n)),
                role="tendon" if i == 0 else "string",
                preload=0.0 if i == 0 else 3.3,
            )
        )
    return base.replace(
        name=f"planar_p{p}",
        disks=tuple(L * k / n for k in range(1, n + 1)),
        disk=base.disk.__class__(radius=0.08, thickness=0.001, density=base.disk.density),
        elements=2,
        lines=tuple(lines),
        basis=base.basis.__class__("chebyshev", (0, p, 0)),
    )


def planar_wrenches(strings: int = 3, grid: int = 10) -> Scenario:
    """Section IV / Fig. 7: tip forces along world x and moments about world y on the planar
    rod, ``grid`` values each between -+60 N and -+6 N m (100 wrenches); ``strings`` lines
    (1..4, the first the tendon) routed by eq. 36."""
    if not 1 <= strings <= 4:
        raise ValueError(f"strings: must be in [1, 4], got {strings}")
    spec = planar_spec(strings)
    steps = []
    n = len(spec.disks)
    for F in np.linspace(-60, 60, grid):
        for M in np.linspace(-6, 6, grid):
            steps.append(
                Step(
                    label=f"F {F:+.1f} N, M {M:+.2f} N m",
                    tensions=(0.0,),
                    force=(float(F), 0.0, 0.0),
                    moment=(0.0, float(M), 0.0),
                    load_disk=n,
                    group=f"F{F:+.1f}",
                )
            )
    return Scenario(
        name="planar-wrenches",
        description=planar_wrenches.__doc__.split("\n")[0],
        spec=spec,
        steps=steps,
        intermediate_disk=n // 2,
        estimators=tuple(paper_estimators()),
    )


SCENARIOS: dict[str, Callable[..., Scenario]] = {
    "soft-helical-loads": soft_helical_loads,
    "bellows-sweep": bellows_sweep,
    "planar-wrenches": planar_wrenches,
}


def get_scenario(name: str, **kwargs) -> Scenario:
    """A registered scenario, or a path to a scenario TOML file."""
    if name in SCENARIOS:
        return SCENARIOS[name](**kwargs)
    p = Path(name)
    if p.suffix == ".toml":
        if not p.exists():
            raise ValueError(f"scenario file {p} does not exist")
        return load_scenario_file(p)
    raise ValueError(f"scenario: unknown {name!r}; valid: {sorted(SCENARIOS)} or a .toml file")


# scenario-file step keys -> (dimension of a unit string, SI -> the Step's unit factor);
# bare numbers are the Step's own units (N, deg, N m, kg), a string carries its unit
STEP_UNITS = {
    "tensions": ("force", 1.0),
    "capstan_deg": ("angle", 180 / math.pi),
    "base_deg": ("angle", 180 / math.pi),
    "force": ("force", 1.0),
    "moment": ("moment", 1.0),
    "weight": ("mass", 1.0),
}
STEP_KEYS = {*STEP_UNITS, "label", "load_disk", "group", "repeat"}
MAX_REPEAT = 100_000
FILE_KEYS = {
    "name",
    "description",
    "preset",
    "robot",
    "intermediate_disk",
    "baseline_orders",
    "baseline_kind",
    "compare_basis",
    "steps",
}


def _quantity(label: str, value, dim: str, factor: float) -> float:
    if isinstance(value, str):
        return parse_quantity(label, value, dim) * factor
    return check_value(label, value, float)  # a bare number in the Step's unit


def _file_step(i: int, table, spec: RobotSpec) -> tuple[Step, int]:
    """``steps[i]`` of a scenario file: (Step, repeat), checked against ``spec``."""
    where = f"steps[{i}]"
    if not isinstance(table, dict):
        raise ValueError(f"{where}: expected a table ([[steps]]), got {type(table).__name__}")
    bad = sorted(set(table) - STEP_KEYS)
    if bad:
        raise ValueError(f"{where}: unknown key(s) {bad}; allowed: {sorted(STEP_KEYS)}")
    kw = {}
    for key, value in table.items():
        label = f"{where}.{key}"
        if key in STEP_UNITS:
            dim, factor = STEP_UNITS[key]
            if key in ("base_deg", "weight"):
                kw[key] = _quantity(label, value, dim, factor)
            else:
                if not isinstance(value, list):
                    raise ValueError(f"{label}: expected a list, got {value!r}")
                kw[key] = tuple(
                    _quantity(f"{label}[{k}]", v, dim, factor) for k, v in enumerate(value)
                )
        elif key == "load_disk":
            kw[key] = check_value(label, value, int)
            check_load_disk(label, kw[key], len(spec.disks))
        elif key != "repeat":
            kw[key] = value
    rep = table.get("repeat", 1)
    rep = check_value(f"{where}.repeat", rep, int, qi(1, MAX_REPEAT))
    kw.setdefault("label", f"step {i}")
    try:
        step = Step(**kw)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None
    check_step(step, spec, where)
    return step, rep


def load_scenario_file(path: Path) -> Scenario:
    """A user scenario, checked whole (every step, against the robot) before anything runs::

    name = "my-run"
    preset = "soft_helical"          # or robot = "my_segment.toml" (beside this file)
    intermediate_disk = 4
    baseline_orders = [2, 2, 0]      # optional
    [compare_basis]                  # optional: a second basis for the strings estimate
    label = "plain Chebyshev"
    orders = [3, 3, 2]               # kind and jumps as in [basis] of a RobotSpec
    [[steps]]
    tensions = [125, "25 N", 25, 25] # one per tendon, N (or a unit string)
    force = [0, 5, 0]                # N at load_disk (default the end disk), world frame
    repeat = 2

    ``baseline_orders``/``baseline_kind`` and ``[compare_basis]`` become the scenario's
    ``estimators`` (:func:`tools.estimators.paper_estimators`).  Errors are ValueErrors that
    start with the file and name the key (``steps[21].load_disk``).
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ValueError(f"scenario file {path}: cannot read it ({exc.strerror or exc})") from None
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not valid TOML: {exc}") from None
    data = parse_toml(text, str(path))
    try:
        return _scenario_from_dict(data, path)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


def _scenario_from_dict(data: dict, path: Path) -> Scenario:
    unknown = sorted(set(data) - FILE_KEYS)
    if unknown:
        raise ValueError(f"unknown key(s) {unknown}; allowed: {sorted(FILE_KEYS)}")
    if ("preset" in data) == ("robot" in data):
        raise ValueError("give exactly one of preset = ... or robot = ...")
    for key in ("name", "description", "preset", "robot"):
        if key in data:
            check_value(key, data[key], str)
    source = {"scenario_file": str(path)}
    if "preset" in data:
        spec = preset(data["preset"])
    else:
        robot = path.parent / data["robot"]
        source["robot_file"] = str(robot)
        if not robot.is_file():
            raise ValueError(f"robot: file {robot} does not exist (relative to the scenario file)")
        spec = RobotSpec.load(robot)
    estimators, file_keys = _file_estimators(data, spec)
    source["file_keys"] = file_keys
    k = data.get("intermediate_disk", max(1, len(spec.disks) // 2))
    k = check_value("intermediate_disk", k, int, qi(1, len(spec.disks)))
    steps_data = data.get("steps", [])
    if not isinstance(steps_data, list) or not steps_data:
        raise ValueError("steps: a scenario needs at least one [[steps]] table")
    steps = []
    for i, st in enumerate(steps_data):
        step, rep = _file_step(i, st, spec)
        steps += [step] * rep
    return Scenario(
        name=data.get("name", Path(path).stem),
        description=data.get("description", ""),
        spec=spec,
        steps=steps,
        intermediate_disk=k,
        estimators=estimators,
        source=source,
    )


def _file_estimators(
    data: dict, spec: RobotSpec
) -> tuple[tuple[EstimatorSpec, ...], dict[str, str]]:
    """The estimator list a scenario file's ``baseline_orders``, ``baseline_kind`` and
    ``[compare_basis]`` keys stand for (:func:`tools.estimators.paper_estimators`), checked
    against ``spec``, and {estimator key: file key} for the error messages."""
    orders = data.get("baseline_orders")
    if orders is not None:
        orders = check_value("baseline_orders", orders, tuple[int, int, int], {"elem": qi(0, 50)})
    kind = data.get("baseline_kind", "chebyshev")
    check_value("baseline_kind", kind, typing.get_type_hints(BasisSpec)["kind"])
    compare = None
    if "compare_basis" in data:
        table = data["compare_basis"]
        if not isinstance(table, dict):
            raise ValueError(f"compare_basis: expected a table, got {type(table).__name__}")
        table = dict(table)
        label = check_value("compare_basis.label", table.pop("label", "compare basis"), str)
        compare = (label, BasisSpec.from_dict(table, "compare_basis"))
    baseline = None
    if orders is not None:
        baseline = BasisSpec.from_dict({"kind": kind, "orders": list(orders)}, "baseline")
    ests = paper_estimators(compare, baseline)
    default = {e.key for e in paper_estimators()}
    file_keys = {
        e.key: "compare_basis" if e.channels == "all" else "baseline_orders"
        for e in ests
        if e.key not in default
    }
    return check_estimators(ests, spec, file_keys), file_keys
