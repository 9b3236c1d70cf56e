"""``stringsense design PRESET|ROBOT.toml``: the paper's string-routing design tool (eq. 27).

Enumerates the string routings of a robot (anchor disks per string, pitch radii, twist rate
and helical sense), scores each on noise amplification (aleph_g(J_lc), aleph_g(J_lxi(s)) at
target disks over sampled admissible configurations, eq. 27-33) and on aliasing (the pose
error from exact continuous-routing lengths of shapes the virtual robot settles into under the
preset's load set), drops the singular designs (aleph_g(J_lc) < epsilon), prints the best in
the paper's form (Tables III and V), a Pareto table of noise against aliasing, and writes
every design's scores as Parquet and CSV.  ``--apply N`` writes design N back as a RobotSpec
TOML; ``--validate`` runs the matching scenario with the best, the worst non-singular and a
reference routing and prints the measured errors beside the scores.  The planar preset also
gets Section IV's study: Table I and II peaks and the Fig. 8 landscapes.

It is the command and its outputs (tables, Parquet and CSV, figures, the validation runs);
the math is :mod:`sensing.design`.  At its length it is the next candidate for a split
(figures and validation into their own modules) when the tool grows.
"""

from __future__ import annotations

import argparse
import dataclasses
import io
import itertools
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from models.fileio import atomic_write
from models.presets import PRESETS
from models.robot import SettleError, VirtualRobot
from models.spec import BasisSpec, LineSpec, PathSpec, RobotSpec
from sensing import AdmissibleWorkspace, ChebyshevBasis, disk_collision_radius
from sensing.design import (
    AliasBank,
    DesignSpace,
    NoiseScores,
    RoutingFamily,
    alias_bank,
    check_epsilon,
    pareto_front,
    planar_aleph,
    planar_design,
    planar_jacobian,
    planar_landscape,
    refine_peaks,
    score_aliasing,
    score_noise,
)
from sensing.model import Channel, SensingModel
from tools.scenarios.estimators import without_comparison
from tools.scenarios.runner import apply_step

from .distributed import executor
from .output import emit, format_table, to_json

# The paper's numbers beside ours.  Table III (Section V) and Table V (Section VI): designs
# optimised for a disk (columns) and their aleph_g(J_lxi(s)) at each disk (rows).
PAPER_TABLES = {
    "bellows": {
        "targets": (6, 3),
        "anchors": {6: (4, 4, 2, 2), 3: (1, 1, 3, 3)},
        "values": {6: {6: 8.69e-3, 3: 5.08e-5}, 3: {6: 6.94e-3, 3: 5.79e-5}},
        "singular": 225,
    },
    "soft_helical": {
        "targets": (10, 6, 4),
        "anchors": {},
        "values": {
            10: {10: 3.47e-3, 6: 5.24e-4, 4: 7.91e-5},
            6: {10: 3.50e-3, 6: 5.40e-4, 4: 8.27e-5},
            4: {10: 3.35e-4, 6: 2.27e-4, 4: 8.85e-5},
        },
    },
}
# Table I / II (Section IV, L = 1): r1/L, r2/L, s_a1/L, s_a2/L, value (aleph or aleph_g)
TABLE_I = [
    (0.10, -0.10, 0.204, 0.772, 1.03e-3),
    (0.10, -0.10, 0.772, 0.204, 1.03e-3),
    (0.10, -0.20, 0.269, 0.841, 1.32e-3),
    (0.10, -0.20, 0.714, 0.128, 1.50e-3),
    (0.20, -0.10, 0.128, 0.714, 1.50e-3),
    (0.20, -0.10, 0.841, 0.269, 1.32e-3),
    (0.20, -0.20, 0.200, 0.749, 3.29e-3),
    (0.20, -0.20, 0.749, 0.200, 3.29e-3),
]
TABLE_II = [
    (0.10, -0.10, 0.573, 0.428, 0.159),
    (0.10, -0.10, 0.428, 0.573, 0.159),
    (0.10, -0.20, 0.343, 0.534, 0.181),
    (0.10, -0.20, 0.660, 0.468, 0.181),
    (0.20, -0.10, 0.468, 0.660, 0.181),
    (0.20, -0.10, 0.534, 0.343, 0.181),
    (0.20, -0.20, 0.573, 0.431, 0.228),
    (0.20, -0.20, 0.431, 0.573, 0.228),
]
# per preset: the paper's configuration count, default targets, the scenario whose steps
# load the robot for the aliasing score and --validate, the number of shapes, and a
# "reasonable-looking" routing to validate against (Section V-B: disks 2, 4, 3, 5)
PRESET_DEFAULTS = {
    "planar": dict(samples=67, targets=None, scenario="planar-wrenches", shapes=50),
    "bellows": dict(
        samples=320, targets=(6, 3), scenario="bellows-sweep", shapes=48, reasonable=(2, 4, 3, 5)
    ),
    "soft_helical": dict(samples=32, targets=(10, 6, 4), scenario="soft-helical-loads", shapes=96),
}
PAPER_BASIS = {"soft_helical": BasisSpec("chebyshev", (3, 3, 2))}  # eq. 52


# ----------------------------------------------------------------------------- the problem
@dataclass
class DesignProblem:
    """A robot, its candidate routings, the configurations and the targets to score them on."""

    spec: RobotSpec
    preset: str | None
    space: DesignSpace
    basis_spec: BasisSpec
    configs: np.ndarray  # (j, m) admissible configurations, 1/m
    targets: tuple[int, ...]  # disk numbers
    epsilon: float
    workspace: str  # how the admissible set was defined (for the report)
    anchor_disks: tuple[tuple[int, ...], ...]  # candidate disk numbers per slot
    strings: list[LineSpec] = field(default_factory=list)

    @property
    def s(self) -> np.ndarray:
        return np.array([self.spec.disks[k - 1] for k in self.targets])


def _string_geometry(ln: LineSpec) -> tuple[float, float, float]:
    """(angle at s = 0 rad, pitch radius m, twist rate rad/m) of a string's path."""
    p = ln.path
    if p.kind == "constant":
        return math.atan2(p.ry, p.rx), math.hypot(p.rx, p.ry), 0.0
    return p.phase, p.radius, p.twist_rate


def _fixed_channels(spec: RobotSpec) -> tuple[list, list[Channel]]:
    """The tendons (every non-string line) and the actuation channels, re-indexed onto them."""
    lines = spec.sensing_lines()
    fixed = [i for i, ln in enumerate(lines) if ln.role != "string"]
    pos = {i: k for k, i in enumerate(fixed)}
    chans = []
    for ch in spec.channels(use_strings=True):
        idx = [i for i, _ in ch.weights]
        if all(lines[i].role == "string" for i in idx):
            continue
        chans.append(
            Channel(tuple((pos[i], w) for i, w in ch.weights), relative=ch.relative, name=ch.name)
        )
    return [lines[i] for i in fixed], chans


def build_problem(
    spec: RobotSpec,
    preset: str | None = None,
    targets: tuple[int, ...] | None = None,
    samples: int | None = None,
    epsilon: float = 1e-7,
    basis: str = "paper",
    anchor_disks: tuple[int, ...] | None = None,
    radii: tuple[float, ...] | None = None,
    twist_rates: tuple[float, ...] | None = None,
    seed: int = 0,
) -> DesignProblem:
    """The design problem of a robot: its strings' candidate routings (anchor disks, the
    spec's pitch radii or ``radii``, the spec's twist rate or ``twist_rates`` in both helical
    senses), its tendons fixed, the admissible workspace of its preset (or strain and disk
    collision limits for any other robot), and the target disks."""
    epsilon = check_epsilon(epsilon)
    n = len(spec.disks)
    L = spec.length
    strings = [ln for ln in spec.lines if ln.role == "string"]
    if not strings:
        raise ValueError("robot: has no string lines to route (no candidates)")
    defaults = PRESET_DEFAULTS.get(preset or "", {})
    if targets is None:
        targets = defaults.get("targets") or (n,)
    targets = tuple(int(k) for k in targets)
    for k in targets:
        if not 1 <= k <= n:
            raise ValueError(f"--target-disk: disk {k} is off the segment (disks 1..{n})")
    if samples is None:
        samples = defaults.get("samples", 64)
    if not (isinstance(samples, int) and samples >= 1):
        raise ValueError(f"--samples: must be an integer >= 1, got {samples!r}")
    mounts = {ln.mount for ln in strings}
    if len(mounts) != 1:
        raise ValueError("robot: the design tool needs every string mounted the same way")
    mount = mounts.pop()
    allowed = tuple(range(1, n + 1)) if mount == "base" else tuple(range(1, n))
    if anchor_disks is not None:
        if len(anchor_disks) == 0:
            raise ValueError("--anchor-disks: no candidates given")
        bad = [d for d in anchor_disks if d not in allowed]
        if bad:
            raise ValueError(
                f"--anchor-disks: {bad} off the segment for {mount}-mounted strings "
                f"(allowed {allowed[0]}..{allowed[-1]})"
            )
        allowed = tuple(sorted(set(int(d) for d in anchor_disks)))
    geo = [_string_geometry(ln) for ln in strings]
    twists = {abs(g[2]) for g in geo}
    if len(twists) != 1:
        raise ValueError("robot: the design tool needs all strings to share one twist rate")
    w = twists.pop()
    if twist_rates is not None:
        if len(twist_rates) == 0:
            raise ValueError("--twist-rates: no candidates given")
        tw = tuple(abs(float(t)) for t in twist_rates)
    else:
        tw = (w,)
    senses = (1, -1) if any(t != 0 for t in tw) else (1,)
    if radii is not None:
        if len(radii) == 0 or any(not r > 0 for r in radii):
            raise ValueError(f"--radii: give pitch radii > 0 m, got {radii}")
        rad = tuple(float(r) for r in radii)
    else:
        rad = tuple((g[1],) for g in geo)
    family = RoutingFamily(
        angles=tuple(g[0] for g in geo),
        anchors=tuple(spec.disks[d - 1] for d in allowed),
        radii=rad,
        twist_rates=tw,
        senses=senses,
        mount=mount,
    )
    if basis == "paper":
        bspec = PAPER_BASIS.get(preset or "", spec.basis)
    elif basis == "spec":
        bspec = spec.basis
    else:
        raise ValueError(f"--basis: must be 'paper' or 'spec', got {basis!r}")
    fixed, chans = _fixed_channels(spec)
    space = DesignSpace(bspec.make(L), family, fixed, chans)
    configs, how = sample_workspace(spec, preset, space, samples, seed)
    return DesignProblem(
        spec=spec,
        preset=preset,
        space=space,
        basis_spec=bspec,
        configs=configs,
        targets=targets,
        epsilon=epsilon,
        workspace=how,
        anchor_disks=tuple(allowed for _ in strings),
        strings=strings,
    )


def sample_workspace(
    spec: RobotSpec, preset: str | None, space: DesignSpace, samples: int, seed: int
) -> tuple[np.ndarray, str]:
    """Admissible configurations (eq. 29) for the robot, and a sentence saying how."""
    model = space.bank_model()
    m = space.basis.m
    nz = space.basis.orders[2]
    rng = np.random.default_rng(seed)
    Ls = spec.length / len(spec.disks)
    if preset == "soft_helical":
        bend, twist = np.deg2rad(10.0), np.deg2rad(7.5)
        ws = AdmissibleWorkspace(
            model,
            disks=np.asarray(spec.disks),
            subsegment_bend=bend,
            subsegment_twist=twist,
        )
        box = np.r_[[bend / Ls] * (m - nz), [twist / Ls] * nz]
        how = "Section VI: <= 10 deg bend and <= 7.5 deg twist per subsegment"
    elif preset == "planar":
        ws = AdmissibleWorkspace(model, max_strain=0.05, backbone_diameter=spec.rod.diameter)
        box = 0.05 / (spec.rod.diameter / 2)
        how = f"Section IV: <= 5 % strain on the {spec.rod.diameter * 1e3:g} mm rod (eq. 30)"
    else:
        try:
            rho = disk_collision_radius(Ls, spec.disk.thickness, spec.disk.radius)
        except ValueError:
            rho = None
        lim = 0.05 / (spec.rod.diameter / 2)
        ws = AdmissibleWorkspace(
            model, max_strain=0.05, backbone_diameter=spec.rod.diameter, collision_radius=rho
        )
        box = min(lim, 1 / rho) if rho else lim
        how = f"<= 5 % strain on the {spec.rod.diameter * 1e3:g} mm rod (eq. 30)" + (
            f" and no disk collision, rho* = {rho * 1e3:.1f} mm (eq. 32-33)" if rho else ""
        )
    return ws.sample(samples, rng, box=box), f"{how}; {samples} configurations, seed {seed}"


# ----------------------------------------------------------------------------- shapes
@dataclass
class Shapes:
    """Settled shapes: element boundaries (E + 1,) m, curvature (B, E, 3) 1/m, the target
    disks' poses (B, k, 4, 4) in T(0), step labels, and the steps that did not settle."""

    boundaries: np.ndarray
    u: np.ndarray
    truth: np.ndarray
    labels: list[str]
    skipped: list[str]


def pick_steps(steps: list, n: int) -> list:
    """n of the steps, evenly spread and ending each stride (so a 5-increment load group with
    n = groups gives every group's full load)."""
    if n >= len(steps):
        return list(steps)
    idx = sorted({int((i + 1) * len(steps) / n) - 1 for i in range(n)})
    return [steps[i] for i in idx]


def simulate_shapes(
    spec: RobotSpec, steps: list, targets: tuple[int, ...], progress=None, strict: bool = True
) -> Shapes:
    """Settle the robot under each step in turn (each from the previous equilibrium)."""
    robot = VirtualRobot(spec)
    us, truth, labels, skipped = [], [], [], []
    idx = [k - 1 for k in targets]
    for st in steps:
        apply_step(robot, st)
        try:
            robot.settle()
        except SettleError as exc:
            skipped.append(f"{st.label}: {exc}")
        else:
            us.append(robot.element_curvature())
            truth.append(robot.disk_poses()[idx])
            labels.append(st.label)
        if progress is not None:
            progress()
    if not us and strict:
        raise RuntimeError("aliasing: no load step settled; no shapes to score on")
    k = len(targets)
    E = len(robot.info.boundaries) - 1
    return Shapes(
        np.asarray(robot.info.boundaries),
        np.array(us).reshape(-1, E, 3),
        np.array(truth).reshape(-1, k, 4, 4),
        labels,
        skipped,
    )


# ----------------------------------------------------------------------------- the sweep
@dataclass
class DesignResult:
    problem: DesignProblem
    noise: NoiseScores
    columns: dict[str, np.ndarray]
    aliased: np.ndarray | None = None  # design numbers with an aliasing score
    shapes: Shapes | None = None
    primary: str = ""

    def col(self, name: str) -> np.ndarray:
        return self.columns[name]


def _bar(total: int, desc: str, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, file=sys.stderr, disable=not enabled, leave=False)


def noise_col(k: int) -> str:
    return f"aleph_g_Jlxi_disk{k}"


def alias_col(k: int, what: str = "p_mean") -> str:
    unit = "mm" if what.startswith("p") else "deg"
    return f"alias_{what}_disk{k}_{unit}"


def run_sweep(
    problem: DesignProblem,
    score: str = "both",
    map_fn=None,
    chunk_size: int = 500,
    alias_top: int = 2000,
    shapes: int | None = None,
    loads: str | None = None,
    progress: bool = True,
) -> DesignResult:
    """Score every design on noise; with ``score`` aliasing/both also on aliasing, for the
    ``alias_top`` best non-singular designs by noise (0: all), the spec's own routing and
    the reference routing always included."""
    if score not in ("noise", "aliasing", "both"):
        raise ValueError(f"--score: must be noise, aliasing or both, got {score!r}")
    from .distributed import serial_map

    base_map = map_fn or serial_map
    sp = problem.space
    n_chunks = math.ceil(sp.n_designs / chunk_size)
    bar = _bar(n_chunks, "noise", progress)
    noise = score_noise(
        sp,
        problem.configs,
        problem.s,
        problem.spec.char_length,
        problem.epsilon,
        chunk_size=chunk_size,
        map_fn=lambda fn, items: base_map(fn, items, bar.update),
    )
    bar.close()
    cols = design_columns(problem, noise)
    res = DesignResult(problem, noise, cols, primary=noise_col(problem.targets[0]))
    if score == "noise":
        return res
    ok = np.flatnonzero(~noise.singular)
    if ok.size == 0:
        raise ValueError("--epsilon: every design is singular; there is nothing to score")
    order = ok[np.argsort(-np.nan_to_num(noise.aleph_g_Jlxi[ok, 0], nan=-1), kind="stable")]
    chosen = order if alias_top <= 0 else order[:alias_top]
    extra = [d for d in reference_designs(problem).values() if d is not None]
    for j in range(len(problem.targets)):  # the best design for every target disk
        v = np.where(noise.singular, -np.inf, np.nan_to_num(noise.aleph_g_Jlxi[:, j], nan=-1))
        extra.append(int(np.argmax(v)))
    chosen = np.unique(np.r_[chosen, [d for d in extra if not noise.singular[d]]]).astype(int)
    sh = load_shapes(problem, shapes, loads, progress, map_fn)
    bank = alias_bank(sp, sh.boundaries, sh.u, sh.truth, problem.s)
    n_chunks = math.ceil(chosen.size / 100)
    bar = _bar(n_chunks, "aliasing", progress)
    al = score_aliasing(
        sp, bank, chosen, chunk_size=100, map_fn=lambda fn, items: base_map(fn, items, bar.update)
    )
    bar.close()
    D = sp.n_designs
    for j, k in enumerate(problem.targets):
        for what in ("p_mean", "p_max", "theta_mean", "theta_max"):
            v = np.full(D, np.nan)
            v[chosen] = al[what][:, j]
            cols[alias_col(k, what)] = v
    conv = np.zeros(D, dtype=bool)
    conv[chosen] = al["converged"]
    cols["alias_converged"] = conv
    res.aliased, res.shapes = chosen, sh
    if score == "aliasing":
        res.primary = alias_col(problem.targets[0])
    return res


def alias_bank_for(problem: DesignProblem, shapes: Shapes) -> AliasBank:
    return alias_bank(problem.space, shapes.boundaries, shapes.u, shapes.truth, problem.s)


def load_shapes(
    problem: DesignProblem,
    shapes: int | None,
    loads: str | None,
    progress: bool,
    map_fn=None,
) -> Shapes:
    from .scenarios import get_scenario

    name = loads or PRESET_DEFAULTS.get(problem.preset or "", {}).get("scenario")
    if name is None:
        raise ValueError(
            "--loads: give a scenario (a name or a .toml file) whose steps load this robot "
            "for the aliasing score"
        )
    sc = get_scenario(name)
    n = shapes or PRESET_DEFAULTS.get(problem.preset or "", {}).get("shapes", 48)
    if not (isinstance(n, int) and n >= 1):
        raise ValueError(f"--shapes: must be an integer >= 1, got {n!r}")
    steps = pick_steps(sc.steps, n)
    return settle_chunks(problem.spec, steps, problem.targets, map_fn, progress=progress)


SHAPE_CHUNKS = 4  # fixed, so that serial and parallel runs settle the same chunks


class _ShapeTask:
    """Picklable: settles one chunk of steps on a fresh robot."""

    def __init__(self, spec: RobotSpec, targets: tuple[int, ...]):
        self.spec, self.targets = spec, targets

    def __call__(self, steps: list) -> Shapes:
        return simulate_shapes(self.spec, steps, self.targets, strict=False)


def settle_chunks(
    spec: RobotSpec,
    steps: list,
    targets: tuple[int, ...],
    map_fn=None,
    chunks: int = SHAPE_CHUNKS,
    progress: bool = True,
) -> Shapes:
    """The shapes of ``steps`` settled in ``chunks`` independent runs (each from the unloaded
    robot, steps in order within a chunk), merged in order: identical serially or mapped."""
    from .distributed import serial_map

    k = max(1, min(chunks, len(steps)))
    bounds = [round(i * len(steps) / k) for i in range(k + 1)]
    parts = [steps[a:b] for a, b in itertools.pairwise(bounds) if b > a]
    bar = _bar(len(parts), "settling shapes", progress)
    res = (map_fn or serial_map)(_ShapeTask(spec, targets), parts, bar.update)
    bar.close()
    ok = [r for r in res if r.labels]
    if not ok:
        raise RuntimeError("aliasing: no load step settled; no shapes to score on")
    return Shapes(
        ok[0].boundaries,
        np.concatenate([r.u for r in ok]),
        np.concatenate([r.truth for r in ok]),
        [lb for r in ok for lb in r.labels],
        [s for r in res for s in r.skipped],
    )


def design_columns(problem: DesignProblem, noise: NoiseScores) -> dict[str, np.ndarray]:
    sp = problem.space
    tab = sp.table()
    disk_of = {round(a, 12): k + 1 for k, a in enumerate(problem.spec.disks)}
    cols: dict[str, np.ndarray] = {"design": tab["design"], "twist_rate": tab["twist_rate"]}
    for i in range(sp.n_slots):
        cols[f"anchor_disk{i + 1}"] = np.array(
            [disk_of[round(a, 12)] for a in tab[f"anchor{i + 1}"]]
        )
    for i in range(sp.n_slots):
        cols[f"radius{i + 1}"] = tab[f"radius{i + 1}"]
    cols["aleph_g_Jlc"] = noise.aleph_g_Jlc
    cols["aleph_min_Jlc"] = noise.aleph_min_Jlc
    cols["singular"] = noise.singular
    for j, k in enumerate(problem.targets):
        v = np.where(noise.singular, np.nan, noise.aleph_g_Jlxi[:, j])
        cols[noise_col(k)] = v
    return cols


def design_of(problem: DesignProblem, anchors: tuple[int, ...], twist_sign: int = 1) -> int | None:
    """The design number of given anchor disks (spec's radii, the first twist rate)."""
    sp = problem.space
    if len(anchors) != sp.n_slots:
        return None
    allowed = problem.anchor_disks
    if any(a not in allowed[i] for i, a in enumerate(anchors)):
        return None
    fam = sp.family
    if any(len(r) != 1 for r in fam.radii):
        return None
    g = fam.shared.index(fam.twist_rates[0] * twist_sign) if fam.shared[0] else 0
    idx = 0
    for i, a in enumerate(anchors):
        idx = idx * len(allowed[i]) + allowed[i].index(a)
    return g * int(np.prod([len(a) for a in allowed])) + idx


def reference_designs(problem: DesignProblem) -> dict[str, int | None]:
    """The robot's own routing and the preset's 'reasonable-looking' one, as design numbers."""
    own = tuple(ln.anchor_disk for ln in problem.strings)
    sign = 1
    geo = [_string_geometry(ln) for ln in problem.strings]
    if geo and geo[0][2] < 0:
        sign = -1
    out = {"robot's routing": design_of(problem, own, sign)}
    rs = PRESET_DEFAULTS.get(problem.preset or "", {}).get("reasonable")
    if rs:
        out["reasonable-looking " + ",".join(map(str, rs))] = design_of(problem, rs, sign)
    return out


def ranked(res: DesignResult, column: str | None = None) -> np.ndarray:
    """Non-singular design numbers, best first, by ``column`` (aleph: high; alias: low)."""
    column = column or res.primary
    v = res.columns[column]
    ok = np.flatnonzero(~res.noise.singular & np.isfinite(v))
    key = v[ok] if column.startswith("alias") else -v[ok]
    return ok[np.argsort(key, kind="stable")]


def ties(res: DesignResult, column: str, d: int, rtol: float = 1e-9) -> list[int]:
    """Designs whose score in ``column`` equals design d's to rtol (mirror-image routings)."""
    v = res.columns[column]
    ok = ~res.noise.singular & np.isfinite(v)
    return [int(x) for x in np.flatnonzero(ok & np.isclose(v, v[d], rtol=rtol, atol=0))]


# ----------------------------------------------------------------------------- tables
def routing_text(res: DesignResult, d: int) -> str:
    c = res.columns
    S = res.problem.space.n_slots
    a = ",".join(str(int(c[f"anchor_disk{i + 1}"][d])) for i in range(S))
    w = c["twist_rate"][d]
    return a + (f" w={w:+.3g}" if w else "")


_TABLE_NAME = {"bellows": "III", "soft_helical": "V"}


def paper_table(res: DesignResult) -> tuple[str, dict]:
    """Tables III / V: for each target disk the design that maximises aleph_g(J_lxi(s_k)),
    and that design's aleph_g(J_lxi) at every target (the paper's beside ours)."""
    p = res.problem
    n = len(p.spec.disks)
    label = {k: ("end" if k == n else f"disk {k}") for k in p.targets}
    best = {k: int(ranked(res, noise_col(k))[0]) for k in p.targets}
    paper = PAPER_TABLES.get(p.preset or "", {})
    rows = [["anchors (strings 1..)"] + [routing_text(res, best[k]) for k in p.targets]]
    rows.append(
        ["tied (mirror) designs"] + [str(len(ties(res, noise_col(k), best[k]))) for k in p.targets]
    )
    for r in p.targets:
        rows.append(
            [f"aleph_g(J_lxi(s_{r}))"]
            + [f"{res.columns[noise_col(r)][best[k]]:.3g}" for k in p.targets]
        )
        pv = paper.get("values", {})
        if pv:
            rows.append(
                ["  paper"] + [f"{pv.get(k, {}).get(r, float('nan')):.3g}" for k in p.targets]
            )
    if paper.get("anchors"):
        rows.append(
            ["paper's anchors"]
            + [",".join(map(str, paper["anchors"].get(k, ()))) or "-" for k in p.targets]
        )
    if alias_col(p.targets[0]) in res.columns:
        for r in p.targets:
            rows.append(
                [f"aliasing p_e(s_{r}) mm"]
                + [f"{res.columns[alias_col(r)][best[k]]:.3g}" for k in p.targets]
            )
    text = format_table(
        ["disk used for routing optimisation"] + [label[k] for k in p.targets],
        rows,
        title=f"{p.spec.name}: noise amplification of the optimised routings "
        f"(Table {_TABLE_NAME.get(p.preset or '', 'III/V')} form; "
        f"c_l = {p.spec.char_length * 1e3:g} mm)",
    )
    doc = {
        str(k): {
            "design": best[k],
            "routing": routing_text(res, best[k]),
            "tied_designs": ties(res, noise_col(k), best[k]),
            "aleph_g_Jlxi": {str(r): float(res.columns[noise_col(r)][best[k]]) for r in p.targets},
        }
        for k in p.targets
    }
    return text, doc


def top_table(res: DesignResult, k: int) -> str:
    p = res.problem
    order = ranked(res)[:k]
    heads = ["rank", "design", "routing", "aleph_g(J_lc)"]
    heads += [f"aleph_g(J_lxi(s_{t}))" for t in p.targets]
    has_alias = alias_col(p.targets[0]) in res.columns
    if has_alias:
        heads += [f"alias p_e(s_{t}) mm mean (max)" for t in p.targets]
    rows = []
    for i, d in enumerate(order):
        r = [i + 1, int(d), routing_text(res, d), f"{res.columns['aleph_g_Jlc'][d]:.3g}"]
        r += [f"{res.columns[noise_col(t)][d]:.3g}" for t in p.targets]
        if has_alias:
            r += [
                f"{res.columns[alias_col(t)][d]:.3g} ({res.columns[alias_col(t, 'p_max')][d]:.3g})"
                for t in p.targets
            ]
        rows.append(r)
    return format_table(heads, rows, title=f"top {len(order)} designs by {res.primary}")


def pareto(res: DesignResult) -> np.ndarray:
    t = res.problem.targets[0]
    a = res.columns[alias_col(t)]
    d = res.aliased
    front = pareto_front(-res.columns[noise_col(t)][d], a[d])
    return d[front]


def pareto_table(res: DesignResult) -> str:
    t = res.problem.targets[0]
    rows = []
    for d in pareto(res):
        rows.append(
            [
                int(d),
                routing_text(res, d),
                f"{res.columns[noise_col(t)][d]:.3g}",
                f"{res.columns[alias_col(t)][d]:.3g} ({res.columns[alias_col(t, 'p_max')][d]:.3g})",
                f"{res.columns[alias_col(t, 'theta_mean')][d]:.3g}",
            ]
        )
    return format_table(
        ["design", "routing", f"aleph_g(J_lxi(s_{t}))", f"alias p_e(s_{t}) mm", "theta deg"],
        rows,
        title=f"Pareto front: noise amplification (higher is better) against aliasing from "
        f"exact lengths on {len(res.shapes.labels)} settled shapes (lower is better)",
    )


def reference_table(res: DesignResult) -> str:
    t = res.problem.targets[0]
    rows = []
    for name, d in reference_designs(res.problem).items():
        if d is None:
            continue
        r = [name, int(d), routing_text(res, d), f"{res.columns[noise_col(t)][d]:.3g}"]
        if alias_col(t) in res.columns:
            r.append(f"{res.columns[alias_col(t)][d]:.3g}")
        rows.append(r)
    heads = ["reference", "design", "routing", f"aleph_g(J_lxi(s_{t}))"]
    if alias_col(t) in res.columns:
        heads.append(f"alias p_e(s_{t}) mm")
    return format_table(heads, rows)


# ----------------------------------------------------------------------------- outputs
def write_tables(res: DesignResult, out: Path) -> list[Path]:
    """designs.parquet and designs.csv (one row per design, every score), atomically."""
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    table = pa.table({k: np.asarray(v) for k, v in res.columns.items()})
    b1 = io.BytesIO()
    pq.write_table(table, b1)
    b2 = io.BytesIO()
    pacsv.write_csv(table, b2)
    return [
        atomic_write(out / "designs.parquet", b1.getvalue()),
        atomic_write(out / "designs.csv", b2.getvalue()),
    ]


def _save_fig(fig, path: Path) -> Path:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return atomic_write(path, buf.getvalue())


def sorted_index_figure(res: DesignResult, path: Path) -> Path:
    """Fig. 11 / 15: aleph_g(J_lxi(s_k)) of every non-singular design, sorted by the first
    target's, one line per target (log scale)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    p = res.problem
    order = ranked(res, noise_col(p.targets[0]))
    fig, ax = plt.subplots(figsize=(7, 4))
    for t in p.targets:
        ax.semilogy(np.arange(order.size), res.columns[noise_col(t)][order], label=f"s_{t}")
        b = int(ranked(res, noise_col(t))[0])
        ax.annotate(
            f"best for disk {t}",
            (int(np.flatnonzero(order == b)[0]), res.columns[noise_col(t)][b]),
            arrowprops=dict(arrowstyle="->"),
            xytext=(10, 20),
            textcoords="offset points",
            fontsize=8,
        )
    ax.set_xlabel(f"design index, sorted by aleph_g(J_lxi(s_{p.targets[0]}))")
    ax.set_ylabel("aleph_g(J_lxi(s))")
    ax.set_title(f"{p.spec.name}: {order.size} non-singular designs")
    ax.legend()
    fig.tight_layout()
    return _save_fig(fig, path)


# ----------------------------------------------------------------------------- planar study
PLANAR_RADII = [(0.1, -0.1), (0.1, -0.2), (0.2, -0.1), (0.2, -0.2)]


def planar_configs(samples: int, seed: int, limit: float = 2.0) -> tuple[np.ndarray, str]:
    """Planar admissible set at L = 1 (eq. 29), sampled by rejection: |u_y(s)| L <= limit.

    The paper's constraints allow more: 5 % strain of the 4 mm rod on L = 0.3 m is |u| L <=
    7.5 (eq. 30), and the tendon at r = 0.25 L has no cusp (eq. 14) while |u| L < 4.  Neither
    reproduces Table II; |u| L <= 2, the default, puts its maxima at the paper's anchors
    (not its values), so this is the convention chosen (see the README).
    """
    basis = ChebyshevBasis(1.0, (0, 3, 0))
    rng = np.random.default_rng(seed)
    P = basis.phi(np.linspace(0, 1, 129))[:, 1, :]  # (k, 3) u_y modes
    out, total = [], 0
    while total < samples:
        c = rng.uniform(-limit, limit, size=(4 * samples, 3))
        ok = c[np.abs(c @ P.T).max(axis=1) <= limit]
        out.append(ok)
        total += len(ok)
    C = np.concatenate(out)[:samples]
    return C, (
        f"|u| L <= {limit:g} (the convention that puts Table II's maxima at the paper's "
        f"anchors; eq. 14's no-cusp bound is 4, eq. 30's 5 % strain 7.5); {samples} samples, "
        f"seed {seed}"
    )


def planar_jxi(C: np.ndarray) -> np.ndarray:
    """J_xi(L) (j, 6, 3) of the planar segment at L = 1 (design-independent)."""
    from sensing import ConstantPitch, String

    m = SensingModel(ChebyshevBasis(1.0, (0, 3, 0)), [String(ConstantPitch(0.25, 0.0), 1.0)])
    return m.frames_and_jacobian(C, np.array([1.0]))[1][:, 0]


def planar_global(
    radii: np.ndarray, anchors: np.ndarray, Jxi: np.ndarray, char_length: float
) -> np.ndarray:
    """aleph_g(J_lxi(L)) for planar designs (..., 3) over the configurations' J_xi (j, 6, 3):
    the mean of sigma_min(A) / sigma_max(A)^2, A = Jx J_lc^-1 (see sensing.design)."""
    J = planar_jacobian(radii, anchors)  # (..., 3, 3)
    Jx = Jxi * np.array([char_length] * 3 + [1.0] * 3)[:, None]
    Jinv = np.linalg.pinv(J)  # the grid's edges and diagonal are singular: pinv, masked later
    A = np.einsum("jam,...mn->...jan", Jx, Jinv)
    sv = np.linalg.svd(A, compute_uv=False)
    sv = sv[..., :3]  # J_xi has rank 3 (omega_y, v_x, v_z)
    return (sv[..., -1] / sv[..., 0] ** 2).mean(axis=-1)


def planar_study(
    grid: int = 101, samples: int = 67, seed: int = 0, char_length: float = 0.25, limit=2.0
) -> dict:
    """Table I and II and the Fig. 8 landscapes (L = 1); c_l = 0.25 L, the tendon's radius."""
    C, how = planar_configs(samples, seed, limit)
    Jxi = planar_jxi(C)
    out = {"workspace": how, "char_length_L": char_length, "table_I": [], "table_II": []}
    land = {}
    for r1, r2 in PLANAR_RADII:
        t, Z = planar_landscape(r1, r2, grid)
        S1, S2 = np.meshgrid(t, t, indexing="ij")
        anchors = np.stack([S1, S2, np.ones_like(S1)], -1)
        radii = np.broadcast_to(np.array([r1, r2, 0.25]), anchors.shape)
        with np.errstate(all="ignore"):
            Zg = np.where(Z > 1e-12, planar_global(radii, anchors, Jxi, char_length), 0.0)
        rr = np.array([r1, r2, 0.25])

        def f1(x, rr=rr):
            return float(planar_aleph(rr, np.array([x[0], x[1], 1.0])))

        def f2(x, rr=rr):
            a = np.array([x[0], x[1], 1.0])
            if f1(x) < 1e-9:
                return 0.0
            return float(planar_global(rr, a, Jxi, char_length))

        p1 = refine_peaks(f1, t, Z)[:2]
        p2 = refine_peaks(f2, t, Zg)[:2]
        land[(r1, r2)] = (t, Z, Zg, p1, p2)
        for tab, peaks, paper in (("table_I", p1, TABLE_I), ("table_II", p2, TABLE_II)):
            for s1, s2, v in peaks:
                ref = [row for row in paper if row[:2] == (r1, r2)]
                near = min(ref, key=lambda row: abs(row[2] - s1) + abs(row[3] - s2))
                out[tab].append(
                    {
                        "r1/L": r1,
                        "r2/L": r2,
                        "s_a1/L": s1,
                        "s_a2/L": s2,
                        "value": v,
                        "paper": {"s_a1/L": near[2], "s_a2/L": near[3], "value": near[4]},
                    }
                )
    out["_landscapes"] = land
    return out


def planar_tables(study: dict) -> str:
    parts = []
    for key, name in (("table_I", "aleph(J_lc) x 1e3"), ("table_II", "aleph_g(J_lxi(L))")):
        scale = 1e3 if key == "table_I" else 1.0
        rows = []
        for e in study[key]:
            pp = e["paper"]
            rows.append(
                [
                    f"{e['r1/L']:.2f}",
                    f"{e['r2/L']:.2f}",
                    f"{e['s_a1/L']:.3f} ({pp['s_a1/L']:.3f})",
                    f"{e['s_a2/L']:.3f} ({pp['s_a2/L']:.3f})",
                    f"{e['value'] * scale:.3g} ({pp['value'] * scale:.3g})",
                ]
            )
        parts.append(
            format_table(
                ["r1/L", "r2/L", "s_a1/L (paper)", "s_a2/L (paper)", f"{name} (paper)"],
                rows,
                title=f"{'Table I' if key == 'table_I' else 'Table II'}: local maxima, L = 1"
                + (
                    ""
                    if key == "table_I"
                    else f"; {study['workspace']}, c_l = {study['char_length_L']:g} L"
                ),
            )
        )
    return "\n\n".join(parts)


def planar_figure(study: dict, path: Path) -> Path:
    """Fig. 8: heatmaps of aleph(J_lc) (top) and aleph_g(J_lxi(L)) (bottom) over (s_a1/L,
    s_a2/L) for each radius pair, with the refined peaks marked (*)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    land = study["_landscapes"]
    fig, axes = plt.subplots(2, len(land), figsize=(4 * len(land), 7.5), squeeze=False)
    for j, ((r1, r2), (_, Z, Zg, p1, p2)) in enumerate(land.items()):
        for i, (V, peaks, name) in enumerate(
            ((Z, p1, "aleph(J_lc)"), (Zg, p2, "aleph_g(J_lxi(L))"))
        ):
            ax = axes[i, j]
            im = ax.imshow(V.T, origin="lower", extent=(0, 1, 0, 1), aspect="equal", cmap="viridis")
            fig.colorbar(im, ax=ax, shrink=0.8)
            for s1, s2, _ in peaks:
                ax.plot(s1, s2, "w*", ms=12, mec="k")
            ax.set_title(f"{name}\nr1 = {r1:g} L, r2 = {r2:g} L", fontsize=9)
            ax.set_xlabel("s_a1 / L")
            ax.set_ylabel("s_a2 / L")
    fig.tight_layout()
    return _save_fig(fig, path)


# ----------------------------------------------------------------------------- apply
def apply_design(problem: DesignProblem, d: int) -> RobotSpec:
    """The robot with design d's string routing (and the basis it was scored in)."""
    sp = problem.space
    if not 0 <= d < sp.n_designs:
        raise ValueError(f"--apply: design must be in [0, {sp.n_designs - 1}], got {d}")
    tab = sp.table(np.array([d]))
    w = float(tab["twist_rate"][0])
    disk_of = {round(a, 12): k + 1 for k, a in enumerate(problem.spec.disks)}
    new = {}
    for i, ln in enumerate(problem.strings):
        path = sp.family.path(i, float(tab[f"radius{i + 1}"][0]), w)
        if w == 0.0:
            ps = PathSpec("constant", rx=float(path.rx), ry=float(path.ry))
        else:
            ps = PathSpec("helical", radius=path.radius, twist_rate=w, phase=float(path.phase))
        new[ln.name] = dataclasses.replace(
            ln, path=ps, anchor_disk=disk_of[round(float(tab[f"anchor{i + 1}"][0]), 12)]
        )
    lines = tuple(new.get(ln.name, ln) for ln in problem.spec.lines)
    return problem.spec.replace(
        lines=lines,
        basis=problem.basis_spec,
        name=f"{problem.spec.name}_design{d}",
        description=f"{problem.spec.description}; string routing: design {d} of "
        f"`stringsense design`",
    )


# ----------------------------------------------------------------------------- validate
def validate(
    res: DesignResult,
    map_fn=None,
    limit: int | None = None,
    scenario: str | None = None,
    progress: bool = True,
    configs: int | None = None,
) -> tuple[str, dict]:
    """Run the matching scenario with the best, the worst non-singular and the reference
    routings (and the aliasing-best, when scored); measured pose errors beside the scores."""
    from .distributed import serial_map
    from .scenarios import get_scenario

    p = res.problem
    name = scenario or PRESET_DEFAULTS.get(p.preset or "", {}).get("scenario")
    if name is None or (p.preset == "planar" and scenario is None):
        raise ValueError(
            "--validate: no matching scenario for this robot; give --validate-scenario NAME|FILE"
        )
    sc0 = get_scenario(name)
    order = ranked(res, noise_col(p.targets[0]))
    picks = {"best (noise)": int(order[0]), "worst non-singular": int(order[-1])}
    ac = alias_col(p.targets[0])
    if ac in res.columns:
        picks["best (aliasing)"] = int(ranked(res, ac)[0])
    for k, d in reference_designs(p).items():
        if d is not None:
            picks[k] = d
    t = p.targets[0]
    jobs = []
    for d in picks.values():
        spec = apply_design(p, d)
        sc = dataclasses.replace(
            sc0,
            spec=spec,
            estimators=without_comparison(sc0.estimators),
            variants=[],
            intermediate_disk=t,
        )
        if configs:
            sc = dataclasses.replace(sc, steps=pick_steps(sc.steps, configs))
        if limit:
            sc = dataclasses.replace(sc, steps=sc.steps[:limit])
        jobs.append(sc)
    bar = _bar(len(jobs), "validate", progress)
    runs = (map_fn or serial_map)(_ValidateTask(), jobs, bar.update)
    bar.close()
    rows, doc = [], {}
    for (label, d), r in zip(picks.items(), runs, strict=True):
        summ = _display_units(r.summary())  # the runner's results are SI
        e = summ["strings"]
        tr = summ.get("truncation_only", {})
        rec = {
            "design": d,
            "routing": routing_text(res, d),
            "aleph_g_Jlxi": float(res.columns[noise_col(t)][d]),
            "alias_score_mm": float(res.columns[ac][d]) if ac in res.columns else None,
            "measured": {k: e[k] for k in ("p_e(s_k)", "theta_e(s_k)", "p_e(L)", "theta_e(L)")},
            "truncation_only_p_e(s_k)": tr.get("p_e(s_k)"),
            "configurations": len(r.index),
            "skipped": len(r.skipped),
        }
        doc[label] = rec
        rows.append(
            [
                label,
                rec["routing"],
                f"{rec['aleph_g_Jlxi']:.3g}",
                "-" if rec["alias_score_mm"] is None else f"{rec['alias_score_mm']:.3g}",
                f"{e['p_e(s_k)']['mean']:.3g} ({e['p_e(s_k)']['max']:.3g})",
                f"{e['theta_e(s_k)']['mean']:.3g} ({e['theta_e(s_k)']['max']:.3g})",
                f"{tr['p_e(s_k)']['mean']:.3g}" if tr else "-",
            ]
        )
    text = format_table(
        [
            "routing",
            "anchors",
            f"aleph_g(J_lxi(s_{t}))",
            f"alias score p_e(s_{t}) mm",
            f"measured p_e(s_{t}) mm",
            f"measured theta_e(s_{t}) deg",
            "truncation only mm",
        ],
        rows,
        title=f"--validate: {name} ({len(runs[0].index)} configurations each, noise on) in the "
        f"{p.basis_spec.orders} {p.basis_spec.kind} basis"
        + (f" with jumps {p.basis_spec.jumps}" if p.basis_spec.jumps else ""),
    )
    text += "\n" + agreement(doc, t)
    return text, doc


def _display_units(summary: dict) -> dict:
    """The runner's SI summary (m, rad) in mm and deg, as the validation table prints it."""
    scale = {"p_e(L)": 1e3, "p_e(s_k)": 1e3, "theta_e(L)": 180 / np.pi, "theta_e(s_k)": 180 / np.pi}
    return {
        key: {m: {k: v * scale[m] for k, v in d.items()} for m, d in ms.items() if m in scale}
        for key, ms in summary.items()
    }


def agreement(doc: dict, t: int) -> str:
    """Where the ranking by score and the measured error agree, and where not."""
    lines = []
    items = list(doc.items())
    by_noise = sorted(items, key=lambda kv: -kv[1]["aleph_g_Jlxi"])
    by_meas = sorted(items, key=lambda kv: kv[1]["measured"]["p_e(s_k)"]["mean"])
    lines.append(
        "ranked by aleph_g: "
        + " > ".join(k for k, _ in by_noise)
        + "\nranked by measured p_e: "
        + " < ".join(k for k, _ in by_meas)
    )
    if [k for k, _ in by_noise] == [k for k, _ in by_meas]:
        lines.append(f"the noise ranking predicts the measured order at disk {t}.")
    else:
        lines.append(
            f"the noise ranking does NOT predict the measured order at disk {t}: noise "
            "amplification bounds the encoder term only; aliasing of unmodelled curvature and the "
            "straight hole-to-hole strings are not in it."
        )
    if all(v["alias_score_mm"] is not None for _, v in items):
        by_alias = sorted(items, key=lambda kv: kv[1]["alias_score_mm"])
        same = [k for k, _ in by_alias] == [k for k, _ in by_meas]
        lines.append(
            "ranked by aliasing score: "
            + " < ".join(k for k, _ in by_alias)
            + (" (the measured order)" if same else " (differs from the measured order)")
        )
    return "\n".join(lines)


class _ValidateTask:
    def __call__(self, sc):
        from tools.scenarios.runner import run_scenario

        return run_scenario(sc, progress=False)


# ----------------------------------------------------------------------------- CLI
def load_robot(name: str) -> tuple[RobotSpec, str | None]:
    if name in PRESETS:
        return PRESETS[name](), name
    p = Path(name)
    if p.suffix == ".toml":
        if not p.exists():
            raise ValueError(f"robot: file {p} does not exist")
        return RobotSpec.load(p), None
    raise ValueError(f"robot: unknown {name!r}; give a preset {sorted(PRESETS)} or a .toml file")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("robot", help="a preset name or a RobotSpec TOML file")
    p.add_argument(
        "--target-disk",
        type=int,
        nargs="+",
        default=None,
        help="disks to score at (default: the paper's)",
    )
    p.add_argument(
        "--samples", type=int, default=None, help="admissible configurations (default: the paper's)"
    )
    p.add_argument(
        "--epsilon", type=float, default=1e-7, help="singular bound on aleph_g(J_lc) (eq. 27)"
    )
    p.add_argument(
        "--score",
        choices=("noise", "aliasing", "both"),
        default="noise",
        help="what to score and rank by",
    )
    p.add_argument("--top", type=int, default=10, help="how many designs to list")
    p.add_argument(
        "--basis",
        choices=("paper", "spec"),
        default="paper",
        help="the paper's basis (eq. 52 for soft_helical) or the spec's",
    )
    p.add_argument(
        "--anchor-disks",
        type=int,
        nargs="+",
        default=None,
        help="candidate anchor disks (default: all)",
    )
    p.add_argument(
        "--radii",
        type=float,
        nargs="+",
        default=None,
        help="candidate pitch radii, m (default: the spec's)",
    )
    p.add_argument(
        "--twist-rates",
        type=float,
        nargs="+",
        default=None,
        help="candidate twist rates, rad/m, both senses (default: the spec's)",
    )
    p.add_argument("--shapes", type=int, default=None, help="settled shapes for the aliasing score")
    p.add_argument("--loads", default=None, help="scenario whose steps load the robot for aliasing")
    p.add_argument(
        "--alias-top",
        type=int,
        default=2000,
        help="aliasing for this many best-noise designs (0: all)",
    )
    p.add_argument("--seed", type=int, default=0, help="workspace sampling seed")
    p.add_argument("--out", type=Path, default=None, help="output folder (default out/design-NAME)")
    p.add_argument(
        "--apply", type=int, default=None, metavar="N", help="write design N as a RobotSpec TOML"
    )
    p.add_argument(
        "--validate", action="store_true", help="run the matching scenario on chosen routings"
    )
    p.add_argument(
        "--validate-scenario", default=None, help="scenario for --validate (default: the preset's)"
    )
    p.add_argument(
        "--limit", type=int, default=None, help="--validate: first N configurations only"
    )
    p.add_argument(
        "--validate-configs",
        type=int,
        default=None,
        help="--validate: N configurations spread over the scenario (ends of each stride)",
    )
    p.add_argument("--workers", type=int, default=None, help="a local dask cluster of N processes")
    p.add_argument("--scheduler", default=None, help="address of a dask.distributed scheduler")
    p.add_argument(
        "--connect-timeout", type=float, default=10.0, help="seconds to reach --scheduler"
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def check_args(args: argparse.Namespace) -> None:
    """Refuse bad or ignored options before any work, naming the option and what is allowed."""
    if args.top < 1:
        raise ValueError(f"--top: must be >= 1, got {args.top}")
    if args.seed < 0:
        raise ValueError(f"--seed: must be an integer >= 0, got {args.seed}")
    for name in ("target_disk", "anchor_disks", "radii", "twist_rates"):
        v = getattr(args, name)
        if v and len(set(v)) != len(v):
            # a repeated candidate repeats designs (ties in every ranking) or table columns
            raise ValueError(f"--{name.replace('_', '-')}: values repeat, got {v}")
    if args.alias_top < 0:
        raise ValueError(f"--alias-top: must be >= 0 (0: all designs), got {args.alias_top}")
    for name in ("shapes", "limit", "validate_configs"):
        v = getattr(args, name)
        if v is not None and v < 1:
            raise ValueError(f"--{name.replace('_', '-')}: must be an integer >= 1, got {v}")
    if args.score == "noise":
        for name in ("shapes", "loads"):
            if getattr(args, name) is not None:
                raise ValueError(
                    f"--{name}: only with --score aliasing or both (the noise score needs no "
                    "shapes)"
                )
    if not args.validate:
        for name in ("validate_scenario", "limit", "validate_configs"):
            if getattr(args, name) is not None:
                raise ValueError(f"--{name.replace('_', '-')}: only with --validate")
    from .scenarios import get_scenario

    for name in ("loads", "validate_scenario"):
        v = getattr(args, name)
        if v is not None:
            try:  # read now: a bad file must not cost a sweep first
                get_scenario(v)
            except ValueError as exc:
                raise ValueError(f"--{name.replace('_', '-')}: {exc}") from None
    out = args.out
    if out is not None:
        # the folder (and its parents) must be creatable before the sweep, not after it
        for q in (out, *out.parents):
            if q.exists():
                if not q.is_dir():
                    raise ValueError(f"--out: {q} is a file; give a folder")
                break


def run(args: argparse.Namespace) -> int:
    spec, preset = load_robot(args.robot)
    check_args(args)
    if args.basis == "paper" and preset is None:
        args.basis = "spec"
    problem = build_problem(
        spec,
        preset,
        targets=tuple(args.target_disk) if args.target_disk else None,
        samples=args.samples,
        epsilon=args.epsilon,
        basis=args.basis,
        anchor_disks=tuple(args.anchor_disks) if args.anchor_disks else None,
        radii=tuple(args.radii) if args.radii else None,
        twist_rates=tuple(args.twist_rates) if args.twist_rates else None,
        seed=args.seed,
    )
    n = problem.space.n_designs
    if args.apply is not None and not 0 <= args.apply < n:
        # before the sweep: a bad --apply must not leave the tables written
        raise ValueError(f"--apply: design must be in [0, {n - 1}], got {args.apply}")
    out = args.out or Path("out") / f"design-{spec.name}"
    progress = not args.no_progress
    with executor(args.workers, args.scheduler, args.connect_timeout) as map_fn:
        res = run_sweep(
            problem,
            args.score,
            map_fn,
            alias_top=args.alias_top,
            shapes=args.shapes,
            loads=args.loads,
            progress=progress,
        )
        val_text, val_doc = ("", None)
        if args.validate:
            val_text, val_doc = validate(
                res,
                map_fn,
                args.limit,
                args.validate_scenario,
                progress=progress,
                configs=args.validate_configs,
            )
    if ranked(res).size == 0:
        raise ValueError(
            f"every one of the {problem.space.n_designs} designs is singular or unscored "
            f"(aleph_g(J_lc) < {problem.epsilon:g}); widen --radii/--twist-rates/--anchor-disks "
            "or lower --epsilon"
        )
    files = write_tables(res, out)
    ptext, pdoc = paper_table(res)
    n_sing = int(res.noise.singular.sum())
    head = (
        f"{spec.name}: {problem.space.n_designs} designs, {n_sing} singular "
        f"(aleph_g(J_lc) < {problem.epsilon:g})"
        + (
            f"; paper: {PAPER_TABLES[preset]['singular']}"
            if preset in PAPER_TABLES and "singular" in PAPER_TABLES[preset]
            else ""
        )
        + f"\nbasis: {problem.basis_spec.kind} {problem.basis_spec.orders}"
        + (f" jumps {problem.basis_spec.jumps}" if problem.basis_spec.jumps else "")
        + f"; workspace: {problem.workspace}; c_l = {spec.char_length * 1e3:g} mm"
    )
    parts = [head, ptext, top_table(res, args.top), reference_table(res)]
    doc = {
        "robot": spec.name,
        "designs": problem.space.n_designs,
        "singular": n_sing,
        "epsilon": problem.epsilon,
        "targets": list(problem.targets),
        "workspace": problem.workspace,
        "basis": problem.basis_spec.to_dict(),
        "best": pdoc,
        "top": [int(d) for d in ranked(res)[: args.top]],
        "references": {k: v for k, v in reference_designs(problem).items()},
    }
    if res.aliased is not None:
        parts.append(pareto_table(res))
        doc["pareto"] = [int(d) for d in pareto(res)]
        doc["aliasing"] = {
            "designs_scored": int(res.aliased.size),
            "shapes": len(res.shapes.labels),
            "skipped_shapes": res.shapes.skipped,
            "best": int(ranked(res, alias_col(problem.targets[0]))[0]),
        }
    try:
        files.append(sorted_index_figure(res, out / "sorted_indices.png"))
    except ImportError:  # matplotlib is the optional [plot] extra
        pass
    if preset == "planar":
        study = planar_study()
        parts.append(planar_tables(study))
        files.append(planar_figure(study, out / "fig8_landscapes.png"))
        doc["planar"] = {k: v for k, v in study.items() if not k.startswith("_")}
        doc["planar"]["eq36_design_p3"] = planar_design(3, spec.length, 30)
    if args.apply is not None:
        new = apply_design(problem, args.apply)
        files.append(new.save(out / f"{new.name}.toml"))
        parts.append(
            f"design {args.apply} ({routing_text(res, args.apply)}) written as a RobotSpec"
        )
        doc["applied"] = args.apply
    if val_doc is not None:
        parts.append(val_text)
        doc["validate"] = val_doc
    files.append(atomic_write(out / "summary.json", to_json(doc)))
    doc["files"] = [str(f) for f in files]
    parts.append("wrote: " + ", ".join(str(f) for f in files))
    emit(doc, "\n\n".join(parts), args.json)
    return 0
