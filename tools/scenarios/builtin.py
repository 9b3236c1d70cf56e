"""The built-in scenarios of the paper (Sections IV, V-B and VI), registered by name in
:data:`SCENARIOS`.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable

import numpy as np
from stringsense.models.presets import PRESETS, preset
from stringsense.models.spec import (
    BasisSpec,
    LineSpec,
    PathSpec,
    RobotSpec,
)
from stringsense.models.steps import Step
from stringsense.sensing.design import (
    planar_design,  # eq. 36; moved to the design tool, re-exported
)

from .estimators import EstimatorSpec, paper_estimators
from .scenario import DEG, Scenario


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


# ----------------------------------------------------------------------------- two segments
ABOVE_BUCKLING = "above buckling"  # the step-group prefix of the loads past the Euler load


def buckling_load(spec: RobotSpec) -> float:
    """The Euler load of the robot as a fixed-free column (N): P = pi^2 EI / (4 L^2), with L
    the whole length and EI the least bending rigidity of its segments (rod plus added), so a
    robot of unequal segments gets a bound below its true load."""
    EI = min(seg.bending_rigidity for seg in spec.segment_list())
    return math.pi**2 * EI / (4.0 * spec.length**2)


def _segment_directions(spec: RobotSpec, segment: str, level: float) -> list[tuple[str, dict]]:
    """Bending directions of one segment at ``level`` N: each of its tendons alone, then each
    two neighbouring tendons together (the direction between them); [(label, {tendon: N})]."""
    tendons = [ln for ln in spec.lines if ln.role == "tendon" and ln.segment == segment]
    ang = {ln.name: math.degrees(math.atan2(ln.path.ry, ln.path.rx)) % 360 for ln in tendons}
    order = sorted(ang, key=ang.get)
    out = [(f"{ang[n]:.0f} deg", {n: level}) for n in order]
    for a, b in itertools.pairwise([*order, order[0]]):
        mid = (ang[a] + ((ang[b] - ang[a]) % 360) / 2) % 360
        out.append((f"{mid:.0f} deg", {a: level, b: level}))
    return out


def _tensions(spec: RobotSpec, pulls: dict) -> tuple[float, ...]:
    return tuple(float(pulls.get(ln.name, 0.0)) for ln in spec.lines if ln.role == "tendon")


def two_segment_tension_sets(
    spec: RobotSpec, levels: tuple[float, ...] = (2.5, 6.0)
) -> list[tuple[str, tuple[float, ...]]]:
    """The tension sets of :func:`two_segment_loads`: straight; each segment alone bent in its
    6 directions (3 single tendons, 3 neighbouring pairs) at every level; both bent at the
    lowest level, the distal one toward the proximal one's nearest direction (a C) or its
    opposite (an S).  [(label, tensions N per tendon)]."""
    segs = [seg.name for seg in spec.segment_list()]
    if len(segs) != 2:
        raise ValueError(f"spec: two segments needed, {spec.name} has {len(segs)}")
    hi = spec.actuation.max_tension
    if not levels or any(not 0 < x <= hi for x in levels):
        raise ValueError(f"levels: tensions in (0, {hi:g}] N (the tendons' limit), got {levels}")
    sets = [("straight", _tensions(spec, {}))]
    for seg in segs:
        for level in levels:
            for lab, pulls in _segment_directions(spec, seg, level):
                sets.append((f"{seg} {lab} {level:g} N", _tensions(spec, pulls)))
    lo = min(levels)
    prox, dist = (_segment_directions(spec, s, lo) for s in segs)

    def angle(lab: str) -> float:
        return float(lab.split()[0])

    for lab, pulls in prox:
        for shape, turn in (("C", 0.0), ("S", 180.0)):
            want = (angle(lab) + turn) % 360
            lab2, pulls2 = min(dist, key=lambda d: abs(((angle(d[0]) - want) + 180) % 360 - 180))
            sets.append(
                (
                    f"{shape}: {segs[0]} {lab}, {segs[1]} {lab2} {lo:g} N",
                    _tensions(spec, {**pulls, **pulls2}),
                )
            )
    return sets


def two_segment_wrenches(p_cr: float) -> list[tuple[str, tuple, tuple]]:
    """The tip wrenches of :func:`two_segment_loads` below the buckling load ``p_cr`` (N):
    none; +-0.03 N along world x and y (0.19 P_cr, lateral); -0.1 N along z (0.64 P_cr,
    compressive); +-5 mN m about x and y; [(label, force N, moment N m)]."""
    if not 0.1 < p_cr:
        raise ValueError(f"p_cr: the wrenches need a buckling load above 0.1 N, got {p_cr:g} N")
    out = [("unloaded", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))]
    for ax in (0, 1):
        for sign in (1, -1):
            f = [0.0, 0.0, 0.0]
            f[ax] = 0.03 * sign
            out.append((f"{'+-'[sign < 0]}0.03 N {'xyz'[ax]}", tuple(f), (0.0, 0.0, 0.0)))
    out.append(("-0.1 N z", (0.0, 0.0, -0.1), (0.0, 0.0, 0.0)))
    for ax in (0, 1):
        for sign in (1, -1):
            mo = [0.0, 0.0, 0.0]
            mo[ax] = 0.005 * sign
            out.append((f"{'+-'[sign < 0]}5 mN m {'xyz'[ax]}", (0.0, 0.0, 0.0), tuple(mo)))
    return out


#: rigid elements per 20 mm subsegment of the study's virtual robot (the preset has 7): with
#: 7 the chain's links, straight between mid-point joints, leave a residual of up to ~1 sigma
#: of the encoder noise on the tendon channels (all of one sign: the disks sit inside the arc
#: by the links' sagitta, second order in the element size), which skews the chi-square test
#: (KS p 2e-5 on 53 configurations; 14: 0.62, 28: 0.78); what more elements do not remove is
#: the tendons' straight runs between disks (docs/two_segment.md)
TWO_SEGMENT_ELEMENTS = 14


def two_segment_loads(
    levels: tuple[float, ...] = (2.5, 6.0),
    above_buckling: tuple[float, ...] = (1.5, 2.5),
    elements: int = TWO_SEGMENT_ELEMENTS,
) -> Scenario:
    """Two segments (Rao et al. 2021): 37 tension sets x 10 tip wrenches below buckling, 14 above.

    370 configurations below the buckling load, then compressive tip forces of
    ``above_buckling`` x P_cr on 7 tension sets (14 configurations).

    The rod (E = 54 GPa, d = 1.4 mm, I = pi d^4 / 64 = 1.886e-13 m^4, EI = 0.01018 N m^2) is
    a fixed-free column of L = 0.4 m: P_cr = pi^2 EI / (4 L^2) = 0.157 N
    (:func:`buckling_load`).  Tension sets (:func:`two_segment_tension_sets`): straight; each
    segment alone in 6 directions at ``levels`` N (the tendons' limit is 10 N); both segments
    at the lowest level as a C and an S.  Wrenches (:func:`two_segment_wrenches`, at the end
    disk, world frame): none, +-0.03 N x and y, -0.1 N z (0.64 P_cr), +-5 mN m about x and y.
    Above buckling (step group ``"above buckling/..."``, summarised on its own): -1.5 and
    -2.5 P_cr along z on the straight robot and on each single-tendon bend of either segment
    at the lowest level; whether each settles, and with which settle status it did not, is
    in the results (``parts``, ``skipped``).  Primary estimator: the hole-to-hole length
    model (the better one here, see docs/two_segment.md); beside it the same model with the
    lines' span shortening from the commanded tensions (``h2h_span_shortening``); baseline:
    tendons only, piecewise constant curvature (one constant per segment and bending axis).
    The virtual robot is the preset with ``elements`` rigid elements per subsegment
    (:data:`TWO_SEGMENT_ELEMENTS`)."""
    spec = PRESETS["two_segment"](elements)
    p_cr = buckling_load(spec)
    wrenches = two_segment_wrenches(p_cr)
    sets = two_segment_tension_sets(spec, tuple(levels))
    steps = []
    for lab, t in sets:
        for name, f, mo in wrenches:
            steps.append(
                Step(label=f"{lab}, {name}", tensions=t, force=f, moment=mo, group=f"{lab}/{name}")
            )
    lo = min(levels)
    bent = [
        (lab, t)
        for lab, t in sets
        if lab == "straight" or (lab.endswith(f" {lo:g} N") and sum(x > 0 for x in t) == 1)
    ]
    for lab, t in bent:
        for k in above_buckling:
            if not k > 1:
                raise ValueError(f"above_buckling: multiples of P_cr above 1, got {k:g}")
            f = (0.0, 0.0, -k * p_cr)
            steps.append(
                Step(
                    label=f"{lab}, {-k:g} P_cr z ({f[2]:.3g} N)",
                    tensions=t,
                    force=f,
                    group=f"{ABOVE_BUCKLING}/{lab}/{k:g} P_cr",
                )
            )
    ests = paper_estimators(length_model="discrete")
    base = EstimatorSpec(
        "pcc_tendons",
        "tendons only, PCC",
        channels="actuation",
        length_model="discrete",
        basis=BasisSpec("constant", (1, 1, 0)),
        role="baseline",
    )
    exact_h2h = EstimatorSpec(
        "h2h_exact",
        "hole-to-hole model on exact hole-to-hole lengths",
        length_model="discrete",
        data="exact hole-to-hole",
        role="budget",
    )
    # the hole-to-hole model with the lines' beam-column shortening of every span, from the
    # commanded tensions (sensing.beam_column): what the paper's kinematics leaves out, and
    # what skews its chi-square test here (docs/two_segment.md)
    spans = EstimatorSpec(
        "h2h_span_shortening",
        "hole-to-hole + span shortening",
        length_model="discrete",
        span_shortening=True,
    )
    i = next(k for k, e in enumerate(ests) if e.role == "budget")
    ests = [*ests[:i], spans, base, *ests[i:], exact_h2h]
    return Scenario(
        name="two-segment-loads",
        description=two_segment_loads.__doc__.split("\n")[0],
        spec=spec,
        steps=steps,
        intermediate_disk=int(np.flatnonzero(spec.segment_of_disk() == 0)[-1]) + 1,  # disk 10
        estimators=tuple(ests),
        separate={
            ABOVE_BUCKLING: f"compressive tip forces above the Euler load P_cr = {p_cr:.3g} N"
        },
    )


SCENARIOS: dict[str, Callable[..., Scenario]] = {
    "soft-helical-loads": soft_helical_loads,
    "two-segment-loads": two_segment_loads,
    "bellows-sweep": bellows_sweep,
    "planar-wrenches": planar_wrenches,
}
