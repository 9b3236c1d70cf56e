"""Model mismatch: the estimator on a perturbed routing geometry while MuJoCo keeps the true one.

A mismatch file (TOML) gives, per parameter kind, how far the estimator's geometry is off:

```toml
seed = 7                                   # seeds every random draw below
radius = { offset = "0.3 mm" }             # every line's pitch radius +0.3 mm
phase  = { offset = "2 deg" }              # every line's angular position +2 deg
bias   = { offset = "100 um", random_sign = true }   # each channel +-100 um, seeded signs
scale  = { sigma = 1e-3 }                  # each channel's gain error ~ N(0, 1e-3)
```

Kinds: ``radius``, ``phase`` (every line: a helix's radius and phase; a constant-pitch line is
moved radially and around the axis by the same amounts), ``rx``, ``ry`` (constant-pitch lines),
``anchor`` (arc offset of every anchor; continuous model only), ``bias`` (encoder zero, m) and
``scale`` (encoder gain error, 1) per channel.  Each kind is a table with ``offset`` (the same
signed value for every line or channel), ``random_sign`` (multiply the offset by a seeded +-1
each) and ``sigma`` (add a seeded Gaussian draw each); quantities carry units ("0.3 mm",
"2 deg", "100 um") or are SI numbers.  Unknown keys are errors that name them.  The offsets are
what the estimator believes minus the truth.

``default`` is a preset of manufacturing-sized tolerances (:data:`DEFAULT_MISMATCH`).

One thing past 400 lines: a mismatch file and what it does to a scenario (parsing, the
perturbed estimator, the side-by-side run, the first-order sensitivity), all from one
parameter layout.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from models.fileio import parse_toml
from models.spec import PathSpec, RobotSpec
from models.units import parse_quantity
from sensing import SensingModel
from sensing.geometry import KINDS, LINE_KINDS, GeometryLayout, all_parameters, tip_sensitivity

#: laser-cut holes to +-0.05 mm (1 sigma) on a 30 mm pitch circle (0.1 deg of phase), encoder
#: zeros to 20 um after homing, capstan/pulley radius to 0.1 % (6 um on 6 mm)
DEFAULT_MISMATCH = """\
# manufacturing-sized tolerances, 1 sigma, seeded
seed = 0
radius = { sigma = "0.05 mm" }
phase = { sigma = "0.1 deg" }
bias = { sigma = "20 um" }
scale = { sigma = 1e-3 }
"""

_DIM = {
    "radius": "length",
    "phase": "angle",
    "rx": "length",
    "ry": "length",
    "anchor": "length",
    "bias": "length",
    "scale": "dimensionless",
}


@dataclass(frozen=True)
class KindMismatch:
    """How one parameter kind is off: offset (SI), random_sign, sigma (SI)."""

    offset: float = 0.0
    random_sign: bool = False
    sigma: float = 0.0


@dataclass(frozen=True)
class Mismatch:
    """A parsed mismatch file: seed and a :class:`KindMismatch` per kind given."""

    seed: int = 0
    kinds: tuple[tuple[str, KindMismatch], ...] = ()
    source: str = ""

    @classmethod
    def from_toml(cls, text: str, where: str = "mismatch") -> Mismatch:
        data = parse_toml(text, where)
        seed = data.pop("seed", 0)
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise ValueError(f"{where}.seed: must be an integer >= 0, got {seed!r}")
        unknown = sorted(set(data) - set(KINDS))
        if unknown:
            raise ValueError(f"{where}: unknown key(s) {unknown}; allowed: seed, {list(KINDS)}")
        kinds = []
        for kind in KINDS:
            if kind not in data:
                continue
            t = data[kind]
            label = f"{where}.{kind}"
            if not isinstance(t, dict):
                raise ValueError(f"{label}: expected a table like {{ offset = ..., sigma = ... }}")
            bad = sorted(set(t) - {"offset", "random_sign", "sigma"})
            if bad:
                raise ValueError(
                    f"{label}: unknown key(s) {bad}; allowed: offset, random_sign, sigma"
                )
            off = parse_quantity(f"{label}.offset", t.get("offset", 0.0), _DIM[kind])
            sig = parse_quantity(f"{label}.sigma", t.get("sigma", 0.0), _DIM[kind])
            rs = t.get("random_sign", False)
            if not isinstance(rs, bool):
                raise ValueError(f"{label}.random_sign: must be true or false, got {rs!r}")
            if not (math.isfinite(off) and math.isfinite(sig) and sig >= 0):
                raise ValueError(f"{label}: offset must be finite and sigma finite and >= 0")
            if kind == "scale" and (off <= -1 or (rs and abs(off) >= 1)):
                # a relative gain error of -1 or below reads nothing (or negative lengths)
                raise ValueError(
                    f"{label}.offset: a gain error must be > -1 (|offset| < 1 with "
                    f"random_sign), got {off}"
                )
            kinds.append((kind, KindMismatch(off, rs, sig)))
        return cls(seed, tuple(kinds), where)

    @classmethod
    def load(cls, arg: str | Path, field: str = "--mismatch") -> Mismatch:
        """A mismatch file, or the word ``default`` for :data:`DEFAULT_MISMATCH`; errors
        name ``field`` (the argument that gave it) or the file."""
        if str(arg) == "default":
            return cls.from_toml(DEFAULT_MISMATCH, "default")
        p = Path(arg)
        if not p.is_file():
            raise ValueError(f"{field}: {p} is not a file (or use 'default')")
        try:
            text = p.read_text(encoding="utf-8")
        except UnicodeDecodeError as exc:
            raise ValueError(f"{field}: {p.name} is not a UTF-8 TOML file ({exc.reason})") from None
        return cls.from_toml(text, p.name)

    def offsets(self, spec: RobotSpec, check: bool = False) -> dict[str, float]:
        """Offsets of every geometry parameter of the spec's estimator model ({name: SI}).
        ``check``: refuse offsets that move a line off the disks (or to a negative radius),
        naming the file and key, as the command line does.

        Draws are seeded per kind, so adding a kind does not change another kind's draws.
        ``radius``/``phase`` on a constant-pitch line become its rx, ry offsets (exactly:
        the hole moves to polar(R + dR, a + da))."""
        model = spec.sensing_model()
        out: dict[str, float] = {p.name: 0.0 for p in all_parameters(model)}
        targets = {kind: [p for p in all_parameters(model) if p.kind == kind] for kind in KINDS}
        draws: dict[str, dict[int, float]] = {}
        for kind, km in self.kinds:
            rng = np.random.default_rng([self.seed, KINDS.index(kind)])
            if kind in ("radius", "phase"):  # every line, whatever its path
                idx = list(range(len(model.lines)))
            elif kind in LINE_KINDS:
                idx = [p.index for p in targets[kind]]
            else:
                idx = list(range(model.n_channels))
            vals = {}
            for i in idx:
                sign = rng.choice([-1.0, 1.0]) if km.random_sign else 1.0
                vals[i] = float(km.offset * sign + km.sigma * rng.normal())
            draws[kind] = vals
        for i, ln in enumerate(model.lines):
            name = ln.name or f"line{i}"
            dR = draws.get("radius", {}).get(i, 0.0)
            da = draws.get("phase", {}).get(i, 0.0)
            if f"{name}.radius" in out:
                out[f"{name}.radius"] += dR
                out[f"{name}.phase"] += da
            elif dR or da:
                R, a = math.hypot(ln.path.rx, ln.path.ry), math.atan2(ln.path.ry, ln.path.rx)
                out[f"{name}.rx"] += (R + dR) * math.cos(a + da) - ln.path.rx
                out[f"{name}.ry"] += (R + dR) * math.sin(a + da) - ln.path.ry
        for kind in ("rx", "ry", "anchor"):
            for p in targets[kind]:
                out[p.name] += draws.get(kind, {}).get(p.index, 0.0)
        for kind in ("bias", "scale"):
            for p in targets[kind]:
                out[p.name] += draws.get(kind, {}).get(p.index, 0.0)
        if check:
            self._check_routing(spec, out)
        return out

    def _check_routing(self, spec: RobotSpec, out: dict[str, float]) -> None:
        """Refuse offsets that move a line off the disks (or to a negative radius), naming
        this file and the key: the robot's own check would name neither (a bare number is
        SI, so ``offset = 0.3`` is 0.3 m)."""
        try:
            perturbed_spec(spec, {n: v for n, v in out.items() if not n.endswith(".anchor")})
            return
        except ValueError as whole:
            culprit, reason = None, str(whole)
            for kind, km in self.kinds:  # the first kind that fails alone is the one to name
                if kind not in ("radius", "phase", "rx", "ry"):
                    continue
                alone = Mismatch(self.seed, ((kind, km),), self.source)
                try:
                    perturbed_spec(spec, alone.offsets(spec))
                except ValueError as exc:
                    culprit, reason = (kind, km), str(exc)
                    break
        if culprit is None:
            given = [k for k, _ in self.kinds if k in ("radius", "phase", "rx", "ry")]
            raise ValueError(f"{self.source}: {', '.join(given)}: together: {reason}")
        kind, km = culprit
        unit = {"length": "m", "angle": "rad"}[_DIM[kind]]
        given = [(k, v) for k, v in (("offset", km.offset), ("sigma", km.sigma)) if v]
        keys = "/".join(k for k, _ in given)
        values = ", ".join(f"{k} {v:g} {unit}" for k, v in given)
        raise ValueError(
            f"{self.source}: {kind}.{keys}: {reason} ({values}; a bare "
            f'number is in {unit}: write units, e.g. "0.3 mm")'
        )


def layout_for(spec: RobotSpec, routing: str = "continuous", names=None) -> GeometryLayout:
    """The geometry layout of the spec's estimator (continuous, or hole-to-hole through the
    disks) over ``names`` (default: every parameter that routing has)."""
    model = spec.sensing_model()
    if routing == "discrete":
        model = SensingModel(
            model.basis, model.lines, channels=model.channels, routing="discrete", holes=spec.disks
        )
    elif routing != "continuous":
        raise ValueError(f"routing: must be 'continuous' or 'discrete', got {routing!r}")
    if names is None:
        names = [
            p.name
            for p in all_parameters(model)
            if not (routing == "discrete" and p.kind == "anchor")
        ]
    return GeometryLayout(model, names)


def mismatched_estimator(
    spec: RobotSpec, offsets: dict[str, float], routing: str = "continuous"
) -> tuple[GeometryLayout, np.ndarray]:
    """The estimator's view with ``offsets`` applied: (layout, g).  Use ``layout.model(g)`` to
    estimate from ``layout.correct(reading, g)``.  The hole-to-hole model refuses anchor
    offsets (its lines end in disk holes)."""
    layout = layout_for(spec, routing)
    if routing == "discrete":
        bad = [n for n, v in offsets.items() if n.endswith(".anchor") and v]
        if bad:
            raise ValueError(
                f"mismatch: anchor offsets {bad} do not apply to the hole-to-hole model"
            )
        offsets = {n: v for n, v in offsets.items() if not n.endswith(".anchor")}
    g = layout.vector(offsets)
    layout.model(g)  # builds the perturbed routing now: a radius below 0 is refused by name
    return layout, g


def perturbed_spec(spec: RobotSpec, offsets: dict[str, float]) -> RobotSpec:
    """The RobotSpec whose routing carries ``offsets`` (radius, phase, rx, ry): the "true"
    robot for simulated calibration data.  Anchor offsets cannot be simulated (MuJoCo ties a
    line at a disk) and are refused by name; encoder bias/scale are not spec fields (apply
    them to the readings)."""
    bad = [n for n, v in offsets.items() if n.endswith(".anchor") and v]
    if bad:
        raise ValueError(f"perturb: the simulated robot ties lines at disks; anchor offsets {bad}")
    lines = []
    for ln in spec.lines:
        ps = ln.path
        d = {k: offsets.get(f"{ln.name}.{k}", 0.0) for k in ("radius", "phase", "rx", "ry")}
        if ps.kind == "helical":
            ps = dataclasses.replace(
                ps, radius=ps.radius + d["radius"], phase=ps.phase + d["phase"]
            )
        else:
            ps = dataclasses.replace(ps, rx=ps.rx + d["rx"], ry=ps.ry + d["ry"])
        lines.append(dataclasses.replace(ln, path=PathSpec(**ps.to_dict())))
    return spec.replace(lines=tuple(lines))


def channel_encoder(spec: RobotSpec, offsets: dict[str, float]) -> tuple[np.ndarray, np.ndarray]:
    """Per-channel (bias, scale) from ``offsets``, in ``spec.channels()`` order."""
    names = [ch.name for ch in spec.channels()]
    bias = np.array([offsets.get(f"{n}.bias", 0.0) for n in names])
    scale = np.array([offsets.get(f"{n}.scale", 0.0) for n in names])
    return bias, scale


# ----------------------------------------------------------------------------- sensitivity
PER_UNIT = {"m": (1e-3, "mm"), "rad": (math.pi / 180, "deg"), "1": (1e-3, "0.1 %")}


def sensitivity(layout: GeometryLayout, C: np.ndarray, s: float) -> dict:
    """First-order end-disk error per unit of each parameter over shapes C (B, m).

    dc = -J_yc^+ J_yg dg (the estimator's model is off by dg, the readings are not), then
    dp = R J_v dc and dtheta = J_omega dc at arc length s (eq. 20).  Per parameter: mean and
    max over the shapes of |dp| (mm) and |dtheta| (deg) per unit (mm, deg or 0.1 % of gain).
    """
    dp, dth = tip_sensitivity(layout, C, layout.zeros(), s)  # (B, 3, k)
    rows = []
    for j, p in enumerate(layout.params):
        unit, label = PER_UNIT[p.unit]
        ep = 1e3 * unit * np.linalg.norm(dp[..., j], axis=-1)
        et = np.degrees(unit * np.linalg.norm(dth[..., j], axis=-1))
        rows.append(
            {
                "parameter": p.name,
                "per": label,
                "p_e_mm": {"mean": float(ep.mean()), "max": float(ep.max())},
                "theta_e_deg": {"mean": float(et.mean()), "max": float(et.max())},
            }
        )
    return {"rows": rows, "dp": dp, "dtheta": dth}


def predicted_displacement(layout: GeometryLayout, C: np.ndarray, g: np.ndarray, s: float):
    """First-order end-disk displacement of the estimate when the model is off by g:
    (B,) position (m) and (B,) angle (rad)."""
    dp, dth = tip_sensitivity(layout, C, layout.zeros(), s)
    return np.linalg.norm(dp @ g, axis=-1), np.linalg.norm(dth @ g, axis=-1)


# ----------------------------------------------------------------------------- scenarios
ROUTINGS = (("continuous", "continuous"), ("discrete", "hole-to-hole"))
_METRICS = ("p_e(L)", "p_e(s_k)", "theta_e(L)", "theta_e(s_k)")


def _pose_errors(model, c, truth, s) -> list[float]:
    from sensing import angle_error, position_error

    T = model.frames(c, s)
    pe = 1e3 * position_error(truth[:, :3, 3], T[:, :3, 3])
    th = np.degrees(angle_error(truth[:, :3, :3], T[:, :3, :3]))
    return [float(pe[1]), float(pe[0]), float(th[1]), float(th[0])]


def run_mismatch(
    sc,
    mismatch: Mismatch,
    *,
    noise: bool = True,
    noise_std: float | None = None,
    seed: int = 0,
    limit: int | None = None,
    progress: bool = True,
) -> dict:
    """Run a scenario's configurations once each and estimate every one twice per length
    model: with the exact geometry and with the mismatched one (MuJoCo keeps the true).

    Returns a document with per-estimator errors (mm, deg), the first-order check (the
    predicted end-disk displacement -J_xi J_yc^+ J_yg g against the measured displacement
    between the two estimates, m) and the per-parameter sensitivity table."""
    from models.robot import SettleError, VirtualRobot

    from .runner import _apply_step  # the scenario's own step semantics

    if limit is not None and (isinstance(limit, bool) or not isinstance(limit, int) or limit < 1):
        raise ValueError(f"limit: must be an integer >= 1 or None, got {limit!r}")  # [:-1] drops
    spec = sc.spec
    if noise_std is not None:
        if not noise_std >= 0:
            raise ValueError(f"noise: encoder noise must be >= 0 m, got {noise_std}")
        spec = spec.replace(encoder=dataclasses.replace(spec.encoder, noise=float(noise_std)))
    offsets = mismatch.offsets(spec, check=True)
    robot = VirtualRobot(spec, seed=seed)
    k = sc.intermediate_disk
    s = np.array([spec.disks[k - 1], spec.length])
    idx = [k - 1, len(spec.disks) - 1]
    ests, notes = [], []
    for routing, label in ROUTINGS:
        exact = layout_for(spec, routing)
        try:
            lay, g = mismatched_estimator(spec, offsets, routing)
        except ValueError as exc:
            notes.append(f"{label}: no mismatch run ({exc})")
            continue
        ests.append({"routing": routing, "label": label, "exact": exact, "layout": lay, "g": g})
    steps = sc.steps[:limit] if limit else sc.steps
    errors = {f"{e['label']}, {w}": [] for e in ests for w in ("exact", "mismatch")}
    C = {e["routing"]: [] for e in ests}
    moved = {e["routing"]: [] for e in ests}
    warm: dict[str, np.ndarray | None] = {}
    skipped = []
    for i, step in enumerate(steps):
        _apply_step(robot, step)
        try:
            robot.settle()
        except SettleError as exc:
            skipped.append({"index": i, "label": step.label, "reason": str(exc)})
            continue
        truth = robot.disk_poses()[idx]
        y = robot.read(noise=noise).channels
        for e in ests:
            m0, m1 = e["exact"].nominal, e["layout"].model(e["g"])
            key0, key1 = e["label"] + "0", e["label"] + "1"
            r0 = m0.solve(y, c0=warm.get(key0))
            r1 = m1.solve(e["layout"].correct(y, e["g"]), c0=warm.get(key1))
            warm[key0] = r0.c if r0.converged else None
            warm[key1] = r1.c if r1.converged else None
            errors[f"{e['label']}, exact"].append(_pose_errors(m0, r0.c, truth, s))
            errors[f"{e['label']}, mismatch"].append(_pose_errors(m1, r1.c, truth, s))
            C[e["routing"]].append(r0.c)
            p0 = m0.frames(r0.c, s[1:])[0, :3, 3]
            p1 = m1.frames(r1.c, s[1:])[0, :3, 3]
            moved[e["routing"]].append(float(np.linalg.norm(p1 - p0)))
        if progress:
            import sys

            sys.stderr.write(f"\rmismatch {sc.name}: {i + 1}/{len(steps)}")
            sys.stderr.flush()
    if progress:
        import sys

        sys.stderr.write("\n")
    if not any(C.values()):
        raise RuntimeError(f"mismatch: no configuration of {sc.name} settled")
    summary = {}
    for name, E in errors.items():
        E = np.array(E)
        summary[name] = {
            m: {"mean": float(E[:, j].mean()), "max": float(E[:, j].max())}
            for j, m in enumerate(_METRICS)
        }
    check, sens = {}, {}
    for e in ests:
        Cr = np.array(C[e["routing"]])
        pred, _ = predicted_displacement(e["layout"], Cr, e["g"], spec.length)
        meas = np.array(moved[e["routing"]])
        check[e["label"]] = {
            "predicted_mm": float(1e3 * pred.mean()),
            "measured_mm": float(1e3 * meas.mean()),
        }
        full = layout_for(spec, e["routing"])
        sd = sensitivity(full, Cr, spec.length)
        by_kind = {}
        dp = sd["dp"]
        g_full = full.vector({n: v for n, v in offsets.items() if n in full.names})
        for kind in KINDS:
            mask = np.array([p.kind == kind for p in full.params])
            if not mask.any() or not np.any(g_full[mask]):
                continue
            d = np.linalg.norm(dp[..., mask] @ g_full[mask], axis=-1)
            by_kind[kind] = {"mean_mm": float(1e3 * d.mean()), "max_mm": float(1e3 * d.max())}
        sens[e["label"]] = {"per_parameter": sd["rows"], "this_mismatch_by_kind": by_kind}
    return {
        "scenario": sc.name,
        "robot": spec.name,
        "mismatch": mismatch.source,
        "offsets": {n: v for n, v in offsets.items() if v},
        "configurations": len(steps),
        "settled": len(steps) - len(skipped),
        "skipped": skipped,
        "intermediate_disk": k,
        "units": {"p_e": "mm", "theta_e": "deg"},
        "errors": summary,
        "first_order_check": check,
        "sensitivity": sens,
        "notes": notes,
    }


def mismatch_text(doc: dict) -> str:
    """Both tables side by side, the first-order check and the sensitivity table."""
    from .output import format_table

    k = doc["intermediate_disk"]
    names = list(doc["errors"])
    rows = []
    for m in _METRICS:
        label = m.replace("s_k", f"s_{k}") + (" mm" if m.startswith("p") else " deg")
        rows.append(
            [label]
            + [
                f"{doc['errors'][n][m]['mean']:.3g} ({doc['errors'][n][m]['max']:.3g})"
                for n in names
            ]
        )
    parts = [
        format_table(
            ["mean (max)", *names],
            rows,
            title=f"{doc['scenario']} on {doc['robot']}, mismatch {doc['mismatch']}: "
            f"{doc['settled']} configurations, exact and mismatched estimator geometry",
        )
    ]
    chk = doc["first_order_check"]
    parts.append(
        format_table(
            ["end-disk displacement of the estimate, mm", "first order (Jacobians)", "measured"],
            [[n, f"{v['predicted_mm']:.4g}", f"{v['measured_mm']:.4g}"] for n, v in chk.items()],
        )
    )
    labels = list(doc["sensitivity"])
    if labels:
        first = doc["sensitivity"][labels[0]]["per_parameter"]
        per = {
            lb: {r["parameter"]: r for r in doc["sensitivity"][lb]["per_parameter"]}
            for lb in labels
        }
        rows = []
        for r in first:
            row = [r["parameter"], r["per"]]
            for lb in labels:
                x = per[lb].get(r["parameter"])
                row.append(
                    "-" if x is None else f"{x['p_e_mm']['mean']:.3g} ({x['p_e_mm']['max']:.3g})"
                )
            rows.append(row)
        parts.append(
            format_table(
                ["parameter", "per", *[f"{lb}: end-disk mm mean (max)" for lb in labels]],
                rows,
                title="first-order sensitivity: end-disk error per unit of each parameter",
            )
        )
        kinds = sorted(
            {kd for lb in labels for kd in doc["sensitivity"][lb]["this_mismatch_by_kind"]}
        )
        rows = []
        for kd in kinds:
            row = [kd]
            for lb in labels:
                x = doc["sensitivity"][lb]["this_mismatch_by_kind"].get(kd)
                row.append("-" if x is None else f"{x['mean_mm']:.3g} ({x['max_mm']:.3g})")
            rows.append(row)
        if rows:
            parts.append(
                format_table(
                    ["this file's offsets, one kind at a time", *[f"{lb}, mm" for lb in labels]],
                    rows,
                )
            )
    parts += doc["notes"]
    return "\n\n".join(parts)
