"""RobotSpec: a continuum segment described once, for MuJoCo (``models.build``) and for the
estimator (``RobotSpec.sensing_model``).  Frozen dataclasses, validated on construction, with a
strict TOML round trip (unknown keys and wrong units are errors that name the field).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import tomllib
import typing
from dataclasses import dataclass, field
from pathlib import Path as FsPath
from typing import Any, Literal

import numpy as np
import tomli_w

from sensing import (
    ChannelLayout,
    ConstantPitch,
    Helical,
    ModalBasis,
    SensingModel,
    String,
    make_basis,
)

from .fileio import atomic_write
from .units import parse_quantity

INF = math.inf


def q(dim: str, lo: float = -INF, hi: float = INF, *, lo_open=True, hi_open=False, unit=""):
    """Field metadata: physical dimension, allowed range (open/closed ends) and display unit."""
    return {"dim": dim, "range": (lo, hi, lo_open, hi_open), "unit": unit}


def _range_text(lo, hi, lo_open, hi_open, unit):
    a = "(" if lo_open else "["
    b = ")" if hi_open else "]"
    return f"{a}{lo:g}, {hi:g}{b} {unit}".rstrip()


class _Spec:
    """Shared validation, dict/TOML conversion for the spec dataclasses."""

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            meta = f.metadata
            if "range" not in meta:
                continue
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int | float | np.floating | np.integer):
                raise ValueError(f"{self._label(f.name)}: expected a number, got {v!r}")
            lo, hi, lo_open, hi_open = meta["range"]
            v = float(v)
            bad = not math.isfinite(v)
            bad = bad or (v <= lo if lo_open else v < lo) or (v >= hi if hi_open else v > hi)
            if bad:
                rng = _range_text(lo, hi, lo_open, hi_open, meta["unit"])
                raise ValueError(f"{self._label(f.name)}: must be in {rng}, got {v:g}")

    def _label(self, name: str) -> str:
        return f"{type(self).__name__}.{name}"

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if v is None:
                continue
            if isinstance(v, _Spec):
                out[f.name] = v.to_dict()
            elif isinstance(v, tuple) and v and isinstance(v[0], _Spec):
                out[f.name] = [x.to_dict() for x in v]
            elif isinstance(v, tuple):
                out[f.name] = list(v)
            else:
                out[f.name] = v
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = ""):
        where = where or cls.__name__
        if not isinstance(data, dict):
            raise ValueError(f"{where}: expected a table, got {type(data).__name__}")
        fields = {f.name: f for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - set(fields))
        if unknown:
            raise ValueError(f"{where}: unknown key(s) {unknown}; allowed: {sorted(fields)}")
        hints = typing.get_type_hints(cls)
        kwargs = {}
        for name, value in data.items():
            f = fields[name]
            label = f"{where}.{name}"
            sub = _spec_type(hints[name])
            if sub is not None and isinstance(value, list):
                kwargs[name] = tuple(sub.from_dict(v, f"{label}[{i}]") for i, v in enumerate(value))
            elif sub is not None:
                kwargs[name] = sub.from_dict(value, label)
            elif "dim" in f.metadata:
                kwargs[name] = parse_quantity(label, value, f.metadata["dim"])
            elif "seq_dim" in f.metadata:
                if not isinstance(value, list):
                    raise ValueError(f"{label}: expected a list")
                kwargs[name] = tuple(
                    parse_quantity(f"{label}[{i}]", v, f.metadata["seq_dim"])
                    for i, v in enumerate(value)
                )
            elif isinstance(value, list):
                kwargs[name] = tuple(value)
            else:
                kwargs[name] = value
        try:
            return cls(**kwargs)
        except TypeError as exc:
            raise ValueError(f"{where}: {exc}") from None


def _spec_type(hint) -> type | None:
    """The _Spec class inside a type hint (X, X | None, tuple[X, ...]) or None."""
    args = typing.get_args(hint)
    for t in (hint, *args):
        if isinstance(t, type) and issubclass(t, _Spec):
            return t
        for a in typing.get_args(t):
            if isinstance(a, type) and issubclass(a, _Spec):
                return a
    return None


@dataclass(frozen=True)
class RodSpec(_Spec):
    """Elastic backbone rod (solid circular section)."""

    diameter: float = field(metadata=q("length", 0, 0.2, unit="m"))
    youngs_modulus: float = field(metadata=q("pressure", 1e3, 1e13, unit="Pa"))
    poisson: float = field(default=0.33, metadata=q("dimensionless", -1, 0.5, unit=""))
    density: float = field(default=6450.0, metadata=q("density", 1, 3e4, unit="kg/m^3"))

    @property
    def area(self) -> float:
        return math.pi * self.diameter**2 / 4

    @property
    def second_moment(self) -> float:
        """I = pi d^4 / 64, m^4."""
        return math.pi * self.diameter**4 / 64

    @property
    def shear_modulus(self) -> float:
        return self.youngs_modulus / (2 * (1 + self.poisson))

    @property
    def bending_rigidity(self) -> float:
        """EI, N m^2."""
        return self.youngs_modulus * self.second_moment

    @property
    def torsional_rigidity(self) -> float:
        """GJ with J = 2 I, N m^2."""
        return self.shear_modulus * 2 * self.second_moment


@dataclass(frozen=True)
class DiskSpec(_Spec):
    """Spacer disks (cylinders centred on their arc position)."""

    radius: float = field(metadata=q("length", 0, 1, unit="m"))
    thickness: float = field(metadata=q("length", 0, 0.2, unit="m"))
    density: float = field(
        default=2700.0, metadata=q("density", 0, 3e4, lo_open=False, unit="kg/m^3")
    )

    @property
    def mass(self) -> float:
        return self.density * math.pi * self.radius**2 * self.thickness


@dataclass(frozen=True)
class StiffnessSpec(_Spec):
    """Stiffness added to the rod's by a bellows or a silicone cover, as rigidities (N m^2).

    A subsegment of length L_s with rotational stiffness k (N m/rad) has rigidity k L_s.
    """

    bending: float = field(default=0.0, metadata=q("rigidity", 0, 1e6, lo_open=False, unit="N*m^2"))
    torsion: float = field(default=0.0, metadata=q("rigidity", 0, 1e9, lo_open=False, unit="N*m^2"))


@dataclass(frozen=True)
class PathSpec(_Spec):
    """A routing path r(s): ``constant`` (rx, ry) or ``helical`` (radius, twist_rate, phase)."""

    kind: Literal["constant", "helical"] = "constant"
    rx: float = field(default=0.0, metadata=q("length", -1, 1, unit="m"))
    ry: float = field(default=0.0, metadata=q("length", -1, 1, unit="m"))
    radius: float = field(default=0.0, metadata=q("length", 0, 1, lo_open=False, unit="m"))
    twist_rate: float = field(default=0.0, metadata=q("twist_rate", -1e3, 1e3, unit="rad/m"))
    phase: float = field(default=0.0, metadata=q("angle", -100, 100, unit="rad"))

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.kind not in ("constant", "helical"):
            raise ValueError(f"PathSpec.kind: must be 'constant' or 'helical', got {self.kind!r}")
        self.to_path()  # raises on a zero pitch radius

    def to_path(self):
        try:
            if self.kind == "constant":
                return ConstantPitch(self.rx, self.ry)
            return Helical(self.radius, self.twist_rate, self.phase)
        except ValueError as exc:
            raise ValueError(f"PathSpec: {exc}") from None

    @classmethod
    def polar(cls, radius: float, angle: float) -> PathSpec:
        return cls("constant", rx=radius * math.cos(angle), ry=radius * math.sin(angle))


@dataclass(frozen=True)
class LineSpec(_Spec):
    """A routed line.  ``anchor_disk`` counts disks from 1 (0 is the base plate).

    Base-mounted lines run from the base plate to their anchor disk; end-mounted lines (encoder
    in the end plate) from their anchor disk to the end disk.  ``preload`` (N) is the string's
    constant spring force or the tendon's minimum tension.
    """

    name: str
    path: PathSpec
    anchor_disk: int
    role: Literal["tendon", "string"] = "string"
    mount: Literal["base", "end"] = "base"
    preload: float = field(default=0.0, metadata=q("force", 0, 1e4, lo_open=False, unit="N"))

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.name or not isinstance(self.name, str):
            raise ValueError("LineSpec.name: must be a non-empty string")
        if self.role not in ("tendon", "string"):
            raise ValueError(f"LineSpec.role: must be 'tendon' or 'string', got {self.role!r}")
        if self.mount not in ("base", "end"):
            raise ValueError(f"LineSpec.mount: must be 'base' or 'end', got {self.mount!r}")
        if isinstance(self.anchor_disk, bool) or not isinstance(self.anchor_disk, int):
            raise ValueError(f"LineSpec.anchor_disk: must be an integer, got {self.anchor_disk!r}")


@dataclass(frozen=True)
class LoopSpec(_Spec):
    """A tendon over an idler pulley in the end plate: up column ``up``, down column ``down``.

    Both columns are lines anchored at the end disk; the loop is one MuJoCo tendon whose
    length is the sum of both (eq. 45).
    """

    name: str
    up: str
    down: str


@dataclass(frozen=True)
class CapstanSpec(_Spec):
    """A capstan that hauls in ``haul`` loops and pays out ``payout`` loops (eq. 45, 46)."""

    name: str
    haul: tuple[str, ...]
    payout: tuple[str, ...]
    radius: float = field(default=0.01, metadata=q("length", 0, 1, unit="m"))
    lead: float = field(default=0.0, metadata=q("length", 0, 1, lo_open=False, unit="m"))
    max_angle: float = field(default=4 * math.pi, metadata=q("angle", 0, 1e3, unit="rad"))
    stiffness: float = field(default=2e5, metadata=q("lin_stiffness", 0, 1e9, unit="N/m"))
    max_tension: float = field(default=2000.0, metadata=q("force", 0, 1e6, unit="N"))
    pretension: float = field(default=20.0, metadata=q("force", 0, 1e6, lo_open=False, unit="N"))

    def displacement(self, angle):
        """Tendon displacement of eq. 46 for capstan angle(s) (rad): theta / 2 pi * sqrt(...)."""
        return np.asarray(angle) / (2 * math.pi) * math.hypot(2 * math.pi * self.radius, self.lead)


@dataclass(frozen=True)
class ActuationSpec(_Spec):
    """``tension``: a pull-only motor per tendon line; ``capstan``: displacement-controlled
    capstans driving tendon loops.  ``base_joint``: a revolute joint about the world x axis that
    tilts the whole segment (Section V-B turns it to 0, 45 and 90 deg)."""

    mode: Literal["tension", "capstan"] = "tension"
    max_tension: float = field(default=400.0, metadata=q("force", 0, 1e6, unit="N"))
    loops: tuple[LoopSpec, ...] = ()
    capstans: tuple[CapstanSpec, ...] = ()
    base_joint: bool = False

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.mode not in ("tension", "capstan"):
            raise ValueError(f"ActuationSpec.mode: must be 'tension' or 'capstan', got {self.mode}")
        if self.mode == "capstan" and not self.capstans:
            raise ValueError("ActuationSpec.capstans: capstan mode needs at least one capstan")


@dataclass(frozen=True)
class EncoderSpec(_Spec):
    """Length encoders: a magnetic encoder of ``counts`` per turn on a capstan of ``radius``
    (resolution 2 pi r / counts), Gaussian ``noise`` and a constant ``bias`` (m), seeded."""

    counts: int = 4096
    radius: float = field(default=0.006, metadata=q("length", 0, 1, unit="m"))
    noise: float = field(default=0.0, metadata=q("length", 0, 1, lo_open=False, unit="m"))
    bias: float = field(default=0.0, metadata=q("length", -1, 1, unit="m"))
    motor_counts: int = 4096  # capstan motor encoder counts per capstan turn
    seed: int = 0

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("counts", "motor_counts"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise ValueError(f"EncoderSpec.{name}: must be an integer >= 0 (0: ideal), got {v}")

    @property
    def resolution(self) -> float:
        """Length per count (m); 0 for an ideal encoder."""
        return 2 * math.pi * self.radius / self.counts if self.counts else 0.0


@dataclass(frozen=True)
class BasisSpec(_Spec):
    """The estimator's modal basis: polynomial terms per axis (x, y, z), plus a step mode on
    each bending axis at every arc length in ``jumps`` (m), e.g. where a tendon ends."""

    kind: Literal["chebyshev", "legendre", "monomial", "constant"] = "chebyshev"
    orders: tuple[int, int, int] = (3, 3, 2)
    jumps: tuple[float, ...] = field(default=(), metadata={"seq_dim": "length"})

    def make(self, length: float) -> ModalBasis:
        """The sensing basis on [0, length]."""
        return make_basis(self.kind, length, tuple(self.orders), tuple(self.jumps))


@dataclass(frozen=True)
class RobotSpec(_Spec):
    """One continuum segment.  ``disks``: arc positions (m) of the disks, the last one the end
    disk at L (empty for a bare rod); ``elements``: rigid backbone elements per subsegment."""

    name: str
    length: float = field(metadata=q("length", 0, 10, unit="m"))
    rod: RodSpec
    disks: tuple[float, ...] = field(default=(), metadata={"seq_dim": "length"})
    disk: DiskSpec | None = None
    extra: StiffnessSpec = field(default_factory=StiffnessSpec)
    elements: int = 5
    torsion: Literal["compliant", "stiff", "planar"] = "compliant"
    damping_time: float = field(default=0.02, metadata=q("time", 0, 10, unit="s"))
    lines: tuple[LineSpec, ...] = ()
    actuation: ActuationSpec = field(default_factory=ActuationSpec)
    encoder: EncoderSpec = field(default_factory=EncoderSpec)
    basis: BasisSpec = field(default_factory=BasisSpec)
    char_length: float = field(default=0.03, metadata=q("length", 0, 10, unit="m"))
    gravity: bool = True
    description: str = ""

    def __post_init__(self) -> None:
        super().__post_init__()
        L = self.length
        if isinstance(self.elements, bool) or not isinstance(self.elements, int):
            raise ValueError(
                f"RobotSpec.elements: must be an integer in [1, 400], got {self.elements}"
            )
        if not 1 <= self.elements <= 400:
            raise ValueError(f"RobotSpec.elements: must be in [1, 400], got {self.elements}")
        if self.torsion not in ("compliant", "stiff", "planar"):
            raise ValueError(
                "RobotSpec.torsion: must be 'compliant', 'stiff' or 'planar' (bending about the "
                f"local y axis only), got {self.torsion!r}"
            )
        d = np.asarray(self.disks, dtype=float)
        if d.size:
            if not np.all(np.isfinite(d)) or np.any(np.diff(d) <= 0) or d[0] <= 0:
                raise ValueError(
                    "RobotSpec.disks: arc positions must be finite and strictly increasing in "
                    f"(0, L = {L:g}] m, got {list(d)}"
                )
            if abs(d[-1] - L) > 1e-9 * L:
                raise ValueError(
                    f"RobotSpec.disks: the last disk is the end disk and must sit at L = {L:g} m, "
                    f"got {d[-1]:g} m"
                )
            if self.disk is None:
                raise ValueError("RobotSpec.disk: disks are listed but their geometry is missing")
            gap = np.diff(np.concatenate([[0.0], d])).min()
            if self.disk.thickness >= gap:
                raise ValueError(
                    f"DiskSpec.thickness: must be below the smallest disk spacing {gap:g} m, "
                    f"got {self.disk.thickness:g} m"
                )
        n = len(d)
        names = [ln.name for ln in self.lines]
        if len(set(names)) != len(names):
            raise ValueError(f"RobotSpec.lines: names must be unique, got {names}")
        for ln in self.lines:
            lo = 1 if ln.mount == "base" else 0
            hi = n if ln.mount == "base" else n - 1
            if not lo <= ln.anchor_disk <= hi:
                raise ValueError(
                    f"LineSpec.anchor_disk of {ln.name!r}: a {ln.mount}-mounted line needs a disk "
                    f"in [{lo}, {hi}] (this segment has {n} disks), got {ln.anchor_disk}"
                )
            r = ln.path.to_path().max_radius()
            if self.disk is not None and r > self.disk.radius:
                raise ValueError(
                    f"PathSpec of {ln.name!r}: pitch radius {r:g} m lies outside the disks "
                    f"(radius {self.disk.radius:g} m)"
                )
        act = self.actuation
        by_name = {ln.name: ln for ln in self.lines}
        loop_names = set()
        for lp in act.loops:
            for col in (lp.up, lp.down):
                if col not in by_name:
                    raise ValueError(f"LoopSpec {lp.name!r}: unknown line {col!r}")
                ln = by_name[col]
                if ln.role != "tendon" or ln.mount != "base" or ln.anchor_disk != n:
                    raise ValueError(
                        f"LoopSpec {lp.name!r}: column {col!r} must be a base-mounted tendon "
                        "anchored at the end disk"
                    )
            loop_names.add(lp.name)
        for cap in act.capstans:
            for lp in (*cap.haul, *cap.payout):
                if lp not in loop_names:
                    raise ValueError(f"CapstanSpec {cap.name!r}: unknown loop {lp!r}")
        if len(self.basis.orders) != 3:
            raise ValueError("BasisSpec.orders: three term counts (x, y, z)")
        if self.torsion == "stiff" and self.basis.orders[2] != 0:
            raise ValueError(
                "BasisSpec.orders: a torsionally stiff segment has no z curvature terms "
                f"(orders[2] = 0), got {self.basis.orders}"
            )
        if self.torsion == "planar" and (self.basis.orders[0] or self.basis.orders[2]):
            raise ValueError(
                "BasisSpec.orders: a planar segment bends about y only (orders (0, n, 0)), "
                f"got {self.basis.orders}"
            )
        if self.lines:
            try:
                self.basis.make(L)
            except ValueError as exc:
                raise ValueError(f"BasisSpec.{exc}") from None

    # ------------------------------------------------------------------ derived geometry
    @property
    def disk_positions(self) -> np.ndarray:
        return np.asarray(self.disks, dtype=float)

    def anchor_arc(self, line: LineSpec) -> float:
        return 0.0 if line.anchor_disk == 0 else float(self.disks[line.anchor_disk - 1])

    def element_boundaries(self) -> np.ndarray:
        """Arc lengths of the backbone element ends (m): ``elements`` per subsegment."""
        knots = (
            np.concatenate([[0.0], self.disk_positions])
            if self.disks
            else np.array([0, self.length])
        )
        pieces = [np.linspace(a, b, self.elements + 1)[:-1] for a, b in itertools.pairwise(knots)]
        return np.concatenate([*pieces, [self.length]])

    @property
    def bending_rigidity(self) -> float:
        return self.rod.bending_rigidity + self.extra.bending

    @property
    def torsional_rigidity(self) -> float:
        return self.rod.torsional_rigidity + self.extra.torsion

    # ------------------------------------------------------------------ estimator side
    def sensing_lines(self) -> list[String]:
        return [
            String(
                ln.path.to_path(), self.anchor_arc(ln), mount=ln.mount, name=ln.name, role=ln.role
            )
            for ln in self.lines
        ]

    def channel_layout(self, use_strings: bool = True) -> ChannelLayout:
        """The channels this robot reports (``sensing.ChannelLayout``, which owns their order):
        every string, then each tendon (tension mode) or each capstan, measuring the columns
        of the loops it hauls minus those it pays out (eq. 45)."""
        caps = None
        if self.actuation.mode == "capstan":
            loops = {lp.name: lp for lp in self.actuation.loops}

            def columns(names):
                return tuple(c for lp in names for c in (loops[lp].up, loops[lp].down))

            caps = [(c.name, columns(c.haul), columns(c.payout)) for c in self.actuation.capstans]
        return ChannelLayout.build([(ln.name, ln.role) for ln in self.lines], caps, use_strings)

    def channels(self, use_strings: bool = True):
        """The layout's channels as sensing Channels over ``sensing_lines()`` (an alias of
        ``channel_layout(use_strings).sensing_channels``)."""
        return self.channel_layout(use_strings).sensing_channels([ln.name for ln in self.lines])

    def sensing_model(self, use_strings: bool = True, basis=None, **kwargs) -> SensingModel:
        """The estimator's model of this robot (continuous routing, the spec's modal basis)."""
        if basis is None:
            basis = self.basis.make(self.length)
        return SensingModel(
            basis, self.sensing_lines(), channels=self.channels(use_strings), **kwargs
        )

    # ------------------------------------------------------------------ files
    def to_toml(self) -> str:
        return tomli_w.dumps(self.to_dict())

    def save(self, path: str | FsPath) -> FsPath:
        return atomic_write(path, self.to_toml())

    @classmethod
    def from_toml(cls, text: str, where: str = "RobotSpec") -> RobotSpec:
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise ValueError(f"{where}: not valid TOML: {exc}") from None
        return cls.from_dict(data, where)

    @classmethod
    def load(cls, path: str | FsPath) -> RobotSpec:
        p = FsPath(path)
        return cls.from_toml(p.read_text(), where=p.name)

    def replace(self, **changes) -> RobotSpec:
        return dataclasses.replace(self, **changes)
