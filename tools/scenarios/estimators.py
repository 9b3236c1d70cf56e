"""Estimator specs: what the scenario runner estimates, and from which data.

An :class:`EstimatorSpec` names one estimate of the shape: which measured channels it uses
(strings and actuation, or actuation only), which basis (the spec's or another), which
length model (the paper's continuous routing, eq. 12, or the hole-to-hole polyline), and which
data it is fed (the encoder readings, or the exact lengths of the error budget).  Logic keys
on these fields; ``label`` is display text only and ``key`` the stable identifier in files,
JSON documents and recording entity paths.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from stringsense.models.spec import LENGTH_MODELS, BasisSpec, RobotSpec
from stringsense.sensing import SensingModel
from stringsense.sensing.beam_column import SpanShortening

CHANNELS = ("all", "actuation")
DATA = ("reading", "exact continuous", "exact hole-to-hole")
ROLES = ("primary", "estimate", "baseline", "budget")


@dataclass(frozen=True)
class EstimatorSpec:
    """One estimate per configuration (paper eq. 16), warm-started from its previous one.

    key: identifier (letters, digits, ``_``); label: display text; channels: "all" (strings
    then actuation) or "actuation" (tendons or capstans only: the paper's baseline);
    length_model: "continuous" (eq. 12) or "discrete" (straight segments hole to hole);
    basis: None for the spec's own basis; data: "reading" (what the encoders report) or the
    error budget's "exact continuous" / "exact hole-to-hole" lengths on the simulated shape;
    role: "primary" (the paper's model: timed, drawn with its disks and uncertainty),
    "estimate", "baseline" or "budget"; span_shortening: add the lines' beam-column
    shortening of every disk-to-disk span (``sensing.beam_column``) with the tensions the
    robot's actuators apply (tension mode: its commands and the strings' preloads); the
    hole-to-hole model on the readings only.
    """

    key: str
    label: str
    channels: str = "all"
    length_model: str = "continuous"
    basis: BasisSpec | None = None
    data: str = "reading"
    role: str = "estimate"
    span_shortening: bool = False

    def __post_init__(self) -> None:
        if not self.key or not all(ch.isalnum() or ch == "_" for ch in self.key):
            raise ValueError(f"key: letters, digits and '_' only, got {self.key!r}")
        for name, allowed in (
            ("channels", CHANNELS),
            ("length_model", LENGTH_MODELS),
            ("data", DATA),
            ("role", ROLES),
        ):
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name}: one of {allowed}, got {getattr(self, name)!r}")
        if self.data != "reading" and self.channels != "all":
            raise ValueError("data: the error budget's exact lengths need channels = 'all'")
        if not isinstance(self.span_shortening, bool):
            raise ValueError(f"span_shortening: true or false, got {self.span_shortening!r}")
        if self.span_shortening and (self.length_model != "discrete" or self.data != "reading"):
            raise ValueError(
                "span_shortening: the hole-to-hole model (length_model = 'discrete') on the "
                f"readings (data = 'reading'), got {self.length_model!r} on {self.data!r}"
            )

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["basis"] = None if self.basis is None else self.basis.to_dict()
        return d

    def build(self, spec: RobotSpec) -> SensingModel:
        """The SensingModel of this estimator on ``spec``, from the one factory
        (:meth:`models.spec.RobotSpec.sensing_model`): every estimator, hole-to-hole twins
        included, carries the encoders' noise and so its chi-square test."""
        # a basis of the estimator's own still gets a family per segment of a multi-segment
        # robot (where the BasisSpec says per_segment)
        inner = tuple(spec.segment_bounds()[1:-1])
        basis = None if self.basis is None else self.basis.make(spec.length, inner)
        return spec.sensing_model(
            use_strings=self.channels == "all", basis=basis, length_model=self.length_model
        )


def span_shortening(spec: RobotSpec, model: SensingModel) -> SpanShortening:
    """The span shortening of ``model`` on ``spec``: every span's EI its segment's (rod plus
    extra stiffness); refused unless the robot is tension-driven (only then are the tensions
    the estimator needs known: the commands)."""
    if spec.actuation.mode != "tension":
        raise ValueError(
            "span_shortening: needs the line tensions, known in tension mode; "
            f"{spec.name} is {spec.actuation.mode}-driven"
        )
    knots = np.concatenate([[0.0], np.asarray(spec.disks, dtype=float)])
    mids = 0.5 * (knots[:-1] + knots[1:])
    segs = spec.segment_list()
    k = np.searchsorted(spec.segment_bounds()[1:-1], mids, side="right")
    return SpanShortening.of(model, np.array([segs[i].bending_rigidity for i in k]))


def slug(text: str) -> str:
    """An identifier from display text: "eq. 52 basis" -> "eq_52_basis"."""
    out = "".join(ch if ch.isalnum() else "_" for ch in text.replace("+", "plus"))
    return "_".join(p for p in out.split("_") if p).lower()


def reading_pair(length_model: str = "continuous") -> list[EstimatorSpec]:
    """The paper's model (continuous, key "strings") and its hole-to-hole twin (key
    "strings_hole_to_hole"); ``length_model`` says which is the primary (listed first): the
    robot's own (:attr:`models.spec.RobotSpec.length_model`, its calibration's)."""
    if length_model not in LENGTH_MODELS:
        raise ValueError(f"length_model: one of {LENGTH_MODELS}, got {length_model!r}")
    cont_primary = length_model == "continuous"
    cont = EstimatorSpec(
        "strings",
        "strings" if cont_primary else "continuous model",
        role="primary" if cont_primary else "estimate",
    )
    disc = EstimatorSpec(
        "strings_hole_to_hole",
        "hole-to-hole model",
        length_model="discrete",
        role="estimate" if cont_primary else "primary",
    )
    return [cont, disc] if cont_primary else [disc, cont]


def primary_length_model(ests: Sequence[EstimatorSpec]) -> str:
    return next(e.length_model for e in ests if e.role == "primary")


def with_primary_length_model(
    ests: Sequence[EstimatorSpec], length_model: str
) -> tuple[EstimatorSpec, ...]:
    """``ests`` with the primary role on the reading pair's estimator of ``length_model``
    (:func:`reading_pair`); a list without that pair is refused by name."""
    keys = [e.key for e in ests]
    if not {"strings", "strings_hole_to_hole"} <= set(keys):
        raise ValueError(
            "--length-model: this scenario's estimators have no continuous/hole-to-hole pair "
            "to choose the primary from"
        )
    pair = reading_pair(length_model)
    rest = [e for e in ests if e.key not in ("strings", "strings_hole_to_hole")]
    i = min(keys.index("strings"), keys.index("strings_hole_to_hole"))
    return tuple(rest[:i] + pair + rest[i:])


def paper_estimators(
    compare_basis: tuple[str, BasisSpec] | None = None,
    baseline: BasisSpec | None = None,
    length_model: str = "continuous",
) -> list[EstimatorSpec]:
    """The runner's default list: the paper's model and its hole-to-hole twin (the primary
    of the two by ``length_model``, see :func:`reading_pair`), the same pair in a second
    basis when given, the actuation-only baseline when given, and the error budget (the
    paper's model fed exact continuous-routing and exact hole-to-hole lengths)."""
    ests = reading_pair(length_model)
    if compare_basis is not None:
        label, b = compare_basis
        tag = slug(label)
        ests += [
            EstimatorSpec(f"strings_{tag}", label, basis=b),
            EstimatorSpec(
                f"strings_hole_to_hole_{tag}",
                f"hole-to-hole model, {label}",
                length_model="discrete",
                basis=b,
            ),
        ]
    if baseline is not None:
        ests.append(
            EstimatorSpec(
                "actuation_only",
                "actuation only",
                channels="actuation",
                basis=baseline,
                role="baseline",
            )
        )
    ests += [
        EstimatorSpec(
            "truncation_only",
            "modal truncation (exact continuous-routing lengths)",
            data="exact continuous",
            role="budget",
        ),
        EstimatorSpec(
            "plus_hole_to_hole_strings",
            "+ straight hole-to-hole string segments (MuJoCo)",
            data="exact hole-to-hole",
            role="budget",
        ),
    ]
    return ests


def scenario_estimators(sc) -> list[EstimatorSpec]:
    """The estimator list of a :class:`tools.scenarios.Scenario`: ``list(sc.estimators)``
    (kept for callers written before the scenario held its list)."""
    return list(sc.estimators)


def without_comparison(ests: Sequence[EstimatorSpec]) -> tuple[EstimatorSpec, ...]:
    """``ests`` without the comparison-basis estimators: those that use the strings (channels
    "all") in a basis other than the spec's (``basis`` not None), i.e. what
    ``paper_estimators(compare_basis=...)`` adds.  The actuation-only baseline and the error
    budget stay."""
    return tuple(e for e in ests if not (e.channels == "all" and e.basis is not None))


def check_keys(ests: Sequence[EstimatorSpec]) -> None:
    keys = [e.key for e in ests]
    dup = sorted({k for k in keys if keys.count(k) > 1})
    if dup:
        raise ValueError(f"estimators: duplicate key(s) {dup}")
    if sum(e.role == "primary" for e in ests) != 1:
        raise ValueError("estimators: exactly one must have role 'primary'")


def check_estimators(
    ests: Sequence[EstimatorSpec],
    spec: RobotSpec,
    origin: Mapping[str, str] | None = None,
) -> tuple[EstimatorSpec, ...]:
    """``ests`` as a tuple, checked against ``spec``: EstimatorSpecs with unique keys and one
    primary, each basis (its own, else the spec's) built on the segment with no more modes
    than the channels that estimator is fitted to (strings and actuation for channels "all",
    actuation only otherwise).  A ValueError names ``estimators[i].basis`` and the key, or the
    scenario-file key an estimator came from (``origin``: estimator key -> file key)."""
    if isinstance(ests, (str, bytes)) or not isinstance(ests, Sequence):
        raise ValueError(f"estimators: expected a sequence of EstimatorSpec, got {ests!r}")
    ests = tuple(ests)
    for i, e in enumerate(ests):
        if not isinstance(e, EstimatorSpec):
            raise ValueError(f"estimators[{i}]: expected an EstimatorSpec, got {type(e).__name__}")
    check_keys(ests)
    origin = origin or {}
    for i, e in enumerate(ests):
        where = origin.get(e.key, f"estimators[{i}].basis")
        use_strings = e.channels == "all"
        b = spec.basis if e.basis is None else e.basis
        try:
            m = b.make(spec.length, tuple(spec.segment_bounds()[1:-1])).m
        except ValueError as exc:  # exc: "jumps: ..."
            raise ValueError(f"{where}.{exc} (estimator {e.key!r})") from None
        p = len(spec.channels(use_strings=use_strings))
        if m > p:
            what = "measurement channels" if use_strings else "actuation channels"
            raise ValueError(
                f"{where}: {m} modes but {spec.name} has only {p} {what}; estimator {e.key!r} "
                "would be underdetermined"
            )
    return ests
