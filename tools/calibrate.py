"""``stringsense calibrate``: identify a robot's routing geometry and encoder offsets from data.

Data: one row per configuration, the encoder channels (named as ``RobotSpec.channels()``, m)
and the end disk's pose from a tracker in the base frame T(0): ``tip_x, tip_y, tip_z`` (m),
``tip_qw, tip_qx, tip_qy, tip_qz`` (unit quaternion, w first).  Or a bag with an encoder and a
tracker topic (``tools.hardware.bag.calibration_data``: poses matched to encoder samples, one
row per held configuration).

Output: one complete robot file (``--out CAL.toml``): the routing geometry moved, every
channel's encoder bias (and scale) set, and a ``[calibration]`` provenance table (the data
file's sha256, configurations, reduced chi-square, each parameter with its std, date, code
version); ``RobotSpec.load(CAL.toml).sensing_model()`` estimates with the offsets applied.

Fit: joint nonlinear least squares over the geometry parameters g (``sensing.geometry``) and
every configuration's modal coefficients c_j, residuals weighted by their standard deviations:
channels (y(c_j, g) - y_j) / sigma_y, tip position (p(c_j) - p_j) / sigma_p and tip rotation
log(R_j^T R(c_j)) / sigma_theta.  The Jacobian is analytic and block sparse (g columns touch
every configuration's channel rows, c_j columns only configuration j's rows);
scipy.optimize.least_squares solves it.  Standard deviations come from the reduced information
of g (each c_j eliminated by its Schur complement), scaled by the reduced chi-square when
that exceeds 1.  Parameters that the data cannot determine are named and refused.

``--simulate PRESET --perturb FILE.toml --configs N --out DATA.csv`` writes such a data set
from the virtual robot with the perturbed geometry (see ``tools.scenarios.mismatch`` for the file).

Past 400 lines as one job: the data file, the synthetic data, the fit, its identifiability
report and the command share the parameter layout and the data's columns; the next split
(data / fit / command) is due when the tool grows.
"""

from __future__ import annotations

import argparse
import csv
import io
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.sparse
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from models.fileio import atomic_write, check_target
from models.perturbation import calibrated_spec
from models.presets import PRESETS, preset
from models.robot import SettleError, VirtualRobot
from models.spec import CalibrationSpec, RobotSpec
from models.units import parse_quantity
from sensing.geometry import DEFAULT_KINDS, GeometryLayout, select_parameters
from tools.scenarios.mismatch import Mismatch, channel_encoder, layout_for, perturbed_spec

from .output import emit, format_table

POSE_COLUMNS = ("tip_x", "tip_y", "tip_z", "tip_qw", "tip_qx", "tip_qy", "tip_qz")
#: a parameter whose standard deviation exceeds this is reported as not determined
STD_LIMITS = {"m": 1e-3, "rad": math.radians(5.0), "1": 0.05}
BOUNDS = {"m": 5e-3, "rad": 0.5, "1": 0.5}  # |offset| limits of the fit
RANK_TOL = 1e-6  # normalised singular value below which a direction is unobservable
WEAK_TOL = 1e-2  # ... below which its parameters are reported as hard to separate


class CalibrationRefused(ValueError):
    """The data cannot determine some parameters; ``report`` holds the identifiability."""

    def __init__(self, message: str, report: dict):
        super().__init__(message)
        self.report = report


# ----------------------------------------------------------------------------- data sets
@dataclass
class CalibrationData:
    """Channels Y (N, n) m; tip positions P (N, 3) m; tip quaternions Q (N, 4) w-x-y-z or
    None (position-only tracker); channel names (n,)."""

    names: list[str]
    Y: np.ndarray
    P: np.ndarray
    Q: np.ndarray | None = None

    @property
    def n_configs(self) -> int:
        return self.Y.shape[0]


def data_csv(data: CalibrationData) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    pose = POSE_COLUMNS if data.Q is not None else POSE_COLUMNS[:3]
    w.writerow([*data.names, *pose])
    for j in range(data.n_configs):
        vals = [*data.Y[j], *data.P[j], *(data.Q[j] if data.Q is not None else ())]
        w.writerow([repr(float(v)) for v in vals])
    return buf.getvalue()


def read_data(path: str | Path, channel_names: list[str], position_only: bool) -> CalibrationData:
    """Read and check a data CSV: columns exactly the channels and the tip pose (the quaternion
    columns may be absent with ``position_only``, and are then ignored); every cell finite."""
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"{p}: data file does not exist")
    try:
        text = p.read_text(encoding="utf-8-sig")  # a spreadsheet's byte-order mark is not a column
    except UnicodeDecodeError as exc:
        raise ValueError(f"data: {p} is not a UTF-8 text (CSV) file ({exc.reason})") from None
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        raise ValueError(f"{p}: empty file; expected a header row and one row per configuration")
    header = [h.strip() for h in rows[0]]
    dup = sorted({h for h in header if header.count(h) > 1})
    if dup:
        raise ValueError(f"{p}: repeated column(s) {dup}")
    need = list(channel_names) + list(POSE_COLUMNS[:3])
    optional = list(POSE_COLUMNS[3:]) if position_only else []
    if not position_only:
        need += list(POSE_COLUMNS[3:])
    missing = [c for c in need if c not in header]
    extra = [c for c in header if c not in need and c not in optional]
    if missing or extra:
        msg = []
        if missing:
            msg.append(f"missing column(s) {missing}")
        if extra:
            msg.append(f"unknown column(s) {extra}")
        raise ValueError(
            f"{p}: {'; '.join(msg)}; the robot's channels are {list(channel_names)}, then "
            f"{list(POSE_COLUMNS)}"
        )
    col = {h: i for i, h in enumerate(header)}
    body = [r for r in rows[1:] if any(x.strip() for x in r)]
    A = np.empty((len(body), len(need)))
    for j, r in enumerate(body):
        if len(r) != len(header):
            raise ValueError(f"{p}: row {j + 2} has {len(r)} cells, the header {len(header)}")
        for k, name in enumerate(need):
            cell = r[col[name]].strip()
            try:
                v = float(cell)
            except ValueError:
                raise ValueError(
                    f"{p}: row {j + 2}, column {name}: not a number: {cell!r}"
                ) from None
            if not math.isfinite(v):
                raise ValueError(f"{p}: row {j + 2}, column {name}: {cell!r} is not finite")
            A[j, k] = v
    n = len(channel_names)
    Q = None
    if not position_only:
        Q = A[:, n + 3 : n + 7]
        norm = np.linalg.norm(Q, axis=1)
        bad = np.flatnonzero(np.abs(norm - 1) > 1e-3)
        if bad.size:
            raise ValueError(
                f"{p}: row(s) {(bad + 2).tolist()}: tip_q* is not a unit quaternion "
                f"(norm {norm[bad[0]]:.4g})"
            )
        Q = Q / norm[:, None]
    return CalibrationData(list(channel_names), A[:, :n], A[:, n : n + 3], Q)


def min_configs(n_params: int, n_channels: int, m: int, pose_rows: int) -> int:
    """Fewest configurations whose equations outnumber the unknowns (and at least 3)."""
    per = n_channels + pose_rows - m
    if per <= 0:
        return 10**9
    return max(3, math.ceil((n_params + 1) / per))


# ----------------------------------------------------------------------------- simulation
def random_loads(
    spec: RobotSpec,
    n: int,
    seed: int = 0,
    *,
    tension: float = 300.0,
    force: float = 10.0,
    moment: float = 1.0,
) -> list[dict]:
    """n random loads for a tension-driven robot: 25 N on every tendon plus up to ``tension``
    (N) in a random bending direction (shared by the tendons by cos of their angle), a tip
    force of up to ``force`` (N) and a tip moment of up to ``moment`` (N m), each uniform in
    a ball."""
    if spec.actuation.mode != "tension":
        raise ValueError(
            f"--simulate: {spec.name} is capstan-driven; random loads are implemented for "
            "tension-driven robots"
        )
    rng = np.random.default_rng(seed)
    tendons = [ln for ln in spec.lines if ln.role == "tendon"]
    ang = np.array([math.atan2(ln.path.ry, ln.path.rx) for ln in tendons])
    out = []
    for _ in range(n):
        phi, f = rng.uniform(0, 2 * np.pi), rng.uniform(0, tension)
        t = 25.0 + f * np.maximum(0.0, np.cos(ang - phi))
        t = np.minimum(t, spec.actuation.max_tension)

        def ball(r):
            v = rng.normal(size=3)
            return r * rng.uniform() ** (1 / 3) * v / np.linalg.norm(v)

        out.append({"tensions": t, "force": ball(force), "moment": ball(moment)})
    return out


def simulate(
    spec: RobotSpec,
    offsets: dict[str, float],
    n: int,
    *,
    seed: int = 0,
    tracker_sigma: float = 1e-4,
    tracker_angle_sigma: float = math.radians(0.1),
    noise: bool = True,
    progress: bool = False,
    loads: dict | None = None,
) -> tuple[CalibrationData, list[np.ndarray]]:
    """Settle n random loads on the robot perturbed by ``offsets`` (the "true" robot) and
    record what a lab would: encoder readings (with the offsets' bias and gain) and the end
    disk pose from a tracker with Gaussian noise (per axis, m and rad).  Returns the data and
    the true end-disk poses (4, 4).  Loads (``loads``: keywords of :func:`random_loads`) that
    do not settle are replaced by new draws."""
    for label, v, unit in (
        ("tracker_sigma", tracker_sigma, "m"),
        ("tracker_angle_sigma", tracker_angle_sigma, "rad"),
    ):
        if not (math.isfinite(v) and v >= 0):
            raise ValueError(f"{label}: must be finite and >= 0 {unit}, got {v!r}")
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"n: the number of configurations must be an integer >= 1, got {n!r}")
    true_spec = perturbed_spec(spec, offsets)
    bias, scale = channel_encoder(spec, offsets)
    robot = VirtualRobot(true_spec, seed=seed)
    home = robot.true_channels()  # straight at rest (qpos0): where the encoders are zeroed
    rng = np.random.default_rng([seed, 1])
    names = [ch.name for ch in spec.channels()]
    Y, P, Q, truth = [], [], [], []
    k, attempts = 0, 0
    loads = random_loads(spec, 3 * n + 10, seed, **(loads or {}))
    n_disks = len(spec.disks)
    while len(Y) < n:
        if attempts >= len(loads):
            raise RuntimeError(f"--simulate: only {len(Y)} of {n} random loads settled")
        ld = loads[attempts]
        attempts += 1
        robot.clear_loads()
        robot.actuate(tensions=ld["tensions"])
        robot.apply_load(ld["force"], ld["moment"], disk=n_disks, name="tip")
        try:
            robot.settle()
        except SettleError:
            robot.reset()
            continue
        y = robot.read(noise=noise).channels
        Y.append(y + scale * (y - home) + bias)  # gain error on the change from home
        T = robot.disk_poses()[-1]
        truth.append(T)
        P.append(T[:3, 3] + tracker_sigma * rng.normal(size=3))
        Rm = Rotation.from_matrix(T[:3, :3]) * Rotation.from_rotvec(
            tracker_angle_sigma * rng.normal(size=3)
        )
        Q.append(Rm.as_quat(scalar_first=True))
        k += 1
        if progress:
            sys.stderr.write(f"\rsimulate {k}/{n}")
            sys.stderr.flush()
    if progress:
        sys.stderr.write("\n")
    return CalibrationData(names, np.array(Y), np.array(P), np.array(Q)), truth


# ----------------------------------------------------------------------------- the fit
def _so3_right_jacobian_inv(e: np.ndarray) -> np.ndarray:
    """J_r^{-1}(e) (..., 3, 3): d log(R0 exp(e^) exp(w^)) / dw at w = 0.  Closed form with
    a Taylor branch near 0 (scipy's Rotation has no Jacobians)."""
    th = np.linalg.norm(e, axis=-1)[..., None, None]
    E = np.zeros((*e.shape[:-1], 3, 3))
    E[..., 0, 1], E[..., 0, 2], E[..., 1, 2] = -e[..., 2], e[..., 1], -e[..., 0]
    E = E - np.swapaxes(E, -1, -2)
    small = th < 1e-4
    ths = np.where(small, 1.0, th)
    coef = np.where(small, 1.0 / 12.0, 1.0 / ths**2 - (1 + np.cos(ths)) / (2 * ths * np.sin(ths)))
    return np.eye(3) + 0.5 * E + coef * (E @ E)


@dataclass
class CalibrationResult:
    names: list[str]
    units: list[str]
    g: np.ndarray  # (k,) offsets from the nominal robot, SI
    std: np.ndarray  # (k,)
    C: np.ndarray  # (N, m) modal coefficients per configuration
    routing: str
    chi2_reduced: float
    residuals: dict  # rms and max per residual kind, SI
    identifiability: dict
    converged: bool
    message: str
    nfev: int
    layout: GeometryLayout = field(repr=False)

    def offsets(self) -> dict[str, float]:
        return {n: float(v) for n, v in zip(self.names, self.g, strict=True)}


def _sigma_channels(spec: RobotSpec) -> float:
    enc = spec.encoder
    s = math.sqrt(enc.noise**2 + enc.resolution**2 / 12.0)
    return s if s > 0 else 1e-6


def resolve_params(model, params: list[str] | None) -> list[str]:
    """The parameter names ``params`` picks: kinds, names or patterns as
    :func:`sensing.geometry.select_parameters` reads them, ``default`` for
    :data:`~sensing.geometry.DEFAULT_KINDS`, and ``-ENTRY`` to leave out what ENTRY matches
    (``["default", "-tendon3.ry"]``; only exclusions: from the default).  An entry, or an
    exclusion, that matches nothing is an error naming it."""
    params = [e.strip() for e in (params or []) if e.strip()]
    include = [e for e in params if not e.startswith("-")]
    exclude = [e[1:].strip() for e in params if e.startswith("-")]
    if not include:
        include = ["default"]
    expanded = []
    for e in include:
        expanded += list(DEFAULT_KINDS) if e == "default" else [e]
    names = select_parameters(model, expanded)
    if exclude:
        if any(not e for e in exclude):
            raise ValueError("params: a lone '-' excludes nothing; write -NAME or -PATTERN")
        drop = set(select_parameters(model, exclude))
        names = [n for n in names if n not in drop]
        if not names:
            raise ValueError(f"params: {params} leaves no parameter to fit")
    return names


def _leave_out(params: list[str] | None, undetermined: list[str]) -> str:
    """The --params value that fits what ``params`` did minus ``undetermined``."""
    keep = [e.strip() for e in (params or []) if e.strip()]
    if not keep or keep[0].startswith("-"):  # argparse reads "--params -x" as a flag
        keep.insert(0, "default")
    return "'" + ",".join(keep + [f"-{n}" for n in undetermined]) + "'"


def calibrate(
    spec: RobotSpec,
    data: CalibrationData,
    *,
    params: list[str] | None = None,
    routing: str = "discrete",
    sigma_channels: float | None = None,
    sigma_position: float = 1e-4,
    sigma_angle: float = math.radians(0.1),
    max_nfev: int = 200,
) -> CalibrationResult:
    """Joint least squares over g and every c_j (see the module docstring).

    routing: the length model used in the fit, "discrete" (hole to hole, as the strings
    really run; default) or "continuous".  Raises :class:`CalibrationRefused` naming the
    parameters that the data cannot determine."""
    names_ch = [ch.name for ch in spec.channels()]
    if list(data.names) != names_ch:
        raise ValueError(f"data: channels {list(data.names)} do not match the robot's {names_ch}")
    base = layout_for(spec, routing, names=[])
    selected = resolve_params(base.nominal, params)
    if routing == "discrete":
        bad = [n for n in selected if n.endswith(".anchor")]
        if bad and params:
            raise ValueError(
                f"params: {bad}: the hole-to-hole model has no anchor offsets; use "
                "--routing continuous to fit anchors"
            )
        selected = [n for n in selected if not n.endswith(".anchor")]
    layout = GeometryLayout(base.nominal, selected)
    model0 = layout.nominal
    N, n, m, k = data.n_configs, model0.n_channels, model0.m, len(layout)
    pose = 3 if data.Q is None else 6
    need = min_configs(k, n, m, pose)
    if N < need:
        raise ValueError(
            f"data: {N} configurations cannot determine {k} geometry parameters and {m} modal "
            f"coefficients per configuration from {n} channels and {pose} pose values each; "
            f"need at least {need}"
        )
    sy = _sigma_channels(spec) if sigma_channels is None else float(sigma_channels)
    for label, v in (("sigma_channels", sy), ("sigma_position", sigma_position)):
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{label}: must be > 0 m, got {v}")
    if not (math.isfinite(sigma_angle) and sigma_angle > 0):
        raise ValueError(f"sigma_angle: must be > 0 rad, got {sigma_angle}")
    L = model0.length
    Rm = None if data.Q is None else Rotation.from_quat(data.Q, scalar_first=True).as_matrix()

    # start: nominal geometry, each configuration solved from its channels alone
    C0 = np.zeros((N, m))
    c = None
    for j in range(N):
        r = model0.solve(data.Y[j], c0=c)
        C0[j] = r.c
        c = r.c if r.converged else None
    rows = n + pose
    cache: dict[bytes, tuple] = {}

    def evaluate(x):
        key = x.tobytes()
        if key in cache:
            return cache[key]
        g, C = x[:k], x[k:].reshape(N, m)
        try:
            y, Jc, Jg = layout.jacobians(C, g)
        except ValueError as exc:
            raise ValueError(f"calibrate: the fit left the valid geometry: {exc}") from None
        T, J = layout.model(g).frames_and_jacobian(C, np.array([L]))
        T, J = T[:, 0], J[:, 0]
        R, p = T[:, :3, :3], T[:, :3, 3]
        res = np.empty((N, rows))
        res[:, :n] = (y - data.Y) / sy
        res[:, n : n + 3] = (p - data.P) / sigma_position
        Jp = (R @ J[:, 3:, :]) / sigma_position
        blocks = [Jc / sy, Jp]
        if Rm is not None:
            e = Rotation.from_matrix(np.swapaxes(Rm, -1, -2) @ R).as_rotvec()
            res[:, n + 3 :] = e / sigma_angle
            blocks.append(_so3_right_jacobian_inv(e) @ J[:, :3, :] / sigma_angle)
        Bc = np.concatenate(blocks, axis=1)  # (N, rows, m)
        A = np.zeros((N, rows, k))
        A[:, :n, :] = Jg / sy
        out = (res.reshape(-1), A, Bc)
        cache.clear()
        cache[key] = out
        return out

    n_x = k + N * m
    # The exact trust-region solve (an SVD per iteration) converges in ~10 iterations here;
    # LSMR on the sparse matrix did not converge in 200 evaluations on 120 configurations
    # (the joint problem's condition is ~1e3 to 1e4), so the block matrix is handed over
    # dense up to a few thousand columns.
    dense = n_x <= 4000
    ri = np.arange(N * rows).reshape(N, rows)
    rows_g = np.repeat(ri[:, :, None], k, axis=2).reshape(-1)
    cols_g = np.tile(np.arange(k), N * rows)
    cols_c = k + np.arange(N)[:, None, None] * m + np.arange(m)[None, None, :]
    rows_c = np.repeat(ri[:, :, None], m, axis=2).reshape(-1)
    cols_c = np.broadcast_to(cols_c, (N, rows, m)).reshape(-1)
    rr = np.concatenate([rows_g, rows_c])
    cc = np.concatenate([cols_g, cols_c])

    def jac(x):
        _, A, Bc = evaluate(x)
        J = scipy.sparse.csr_matrix(
            (np.concatenate([A.reshape(-1), Bc.reshape(-1)]), (rr, cc)), shape=(N * rows, n_x)
        )
        return J.toarray() if dense else J

    x0 = np.concatenate([layout.zeros(), C0.reshape(-1)])
    # Refuse before fitting when the data cannot determine some parameters at the start
    # (the fit would wander along the unobserved direction), then fit within bounds of a
    # manufacturing-sized error (5 mm, 0.5 rad, 50 %), far outside any tolerance.
    _, A0, B0 = evaluate(x0)
    pre = identifiability(layout, A0, B0, 1.0)
    if pre["undetermined"]:
        raise CalibrationRefused(
            "calibrate: the data cannot determine " + ", ".join(pre["undetermined"]) + "; leave "
            f"them out with --params {_leave_out(params, pre['undetermined'])}, or add "
            "configurations that move them",
            pre,
        )
    lim = np.array([BOUNDS[p.unit] for p in layout.params])
    low = -lim.copy()
    for i, p in enumerate(layout.params):
        if p.kind == "radius":  # a helix keeps a positive radius
            low[i] = max(low[i], -0.9 * model0.lines[p.index].path.radius)
    lo = np.concatenate([low, np.full(N * m, -np.inf)])
    hi = np.concatenate([lim, np.full(N * m, np.inf)])
    sol = least_squares(
        lambda x: evaluate(x)[0],
        x0,
        jac=jac,
        bounds=(lo, hi),
        method="trf",
        x_scale="jac",
        tr_solver="exact" if dense else "lsmr",
        xtol=1e-12,
        ftol=1e-12,
        gtol=1e-10,
        max_nfev=max_nfev,
    )
    r, A, Bc = evaluate(sol.x)
    dof = N * rows - n_x
    chi2 = float(r @ r / dof) if dof > 0 else float("nan")
    ident = identifiability(layout, A, Bc, chi2)
    g = sol.x[:k]
    for i in np.flatnonzero((g >= 0.999 * lim) | (g <= 0.999 * low)):
        if layout.names[i] not in ident["undetermined"]:
            ident["undetermined"].append(layout.names[i])  # stopped at its bound
    res = r.reshape(N, rows)
    resid = {
        "channels_m": _rms_max(res[:, :n] * sy),
        "tip_position_m": _rms_max(np.linalg.norm(res[:, n : n + 3], axis=1) * sigma_position),
    }
    if Rm is not None:
        resid["tip_angle_rad"] = _rms_max(np.linalg.norm(res[:, n + 3 :], axis=1) * sigma_angle)
    result = CalibrationResult(
        names=layout.names,
        units=layout.units,
        g=g,
        std=np.asarray(ident.pop("std")),
        C=sol.x[k:].reshape(N, m),
        routing=routing,
        chi2_reduced=chi2,
        residuals=resid,
        identifiability=ident,
        converged=bool(sol.success),
        message=str(sol.message),
        nfev=int(sol.nfev),
        layout=layout,
    )
    if ident["undetermined"]:
        raise CalibrationRefused(
            "calibrate: the data cannot determine "
            + ", ".join(ident["undetermined"])
            + f"; leave them out with --params {_leave_out(params, ident['undetermined'])}, "
            + "or add configurations that move them.\n"
            + identifiability_text(result),
            ident,
        )
    if not result.converged:
        raise RuntimeError(f"calibrate: least squares did not converge: {sol.message}")
    return result


def _rms_max(v: np.ndarray) -> dict:
    v = np.abs(np.asarray(v, dtype=float))
    return {"rms": float(np.sqrt(np.mean(v**2))), "max": float(v.max())}


def identifiability(layout: GeometryLayout, A: np.ndarray, Bc: np.ndarray, chi2: float) -> dict:
    """Rank and conditioning of the joint Jacobian, and of g once every c_j is eliminated.

    A (N, rows, k): weighted d residual / dg per configuration; Bc (N, rows, m): d / dc_j.
    The reduced information I_g = sum_j A_j^T (I - B_j B_j^+) A_j is what the data say about
    g alone; normalised by the diagonal of sum_j A_j^T A_j its eigenvalues lie in [0, 1]
    (1: the parameter's effect is unlike any other's; 0: another combination of parameters
    and shapes explains it).  Eigenvectors with small values name what cannot be separated.
    """
    N, rows, k = A.shape
    m = Bc.shape[2]
    names = layout.names
    Bp = np.linalg.pinv(Bc)  # (N, m, rows)
    PA = A - Bc @ (Bp @ A)
    Ig = np.einsum("nri,nrj->ij", A, PA)
    Ig = 0.5 * (Ig + Ig.T)
    D = np.einsum("nri,nri->i", A, A)
    sb = np.linalg.svd(Bc, compute_uv=False)
    shape_rank = int(np.min(np.sum(sb > sb[:, :1] * 1e-10, axis=1)))
    # the joint Jacobian's singular values, columns scaled to unit norm
    Jd = np.zeros((N * rows, k + N * m))
    Jd[:, :k] = A.reshape(N * rows, k)
    for j in range(N):
        Jd[j * rows : (j + 1) * rows, k + j * m : k + (j + 1) * m] = Bc[j]
    cn = np.linalg.norm(Jd, axis=0)
    sv = np.linalg.svd(Jd / np.where(cn > 0, cn, 1.0), compute_uv=False)
    joint_rank = int(np.sum(sv > sv[0] * RANK_TOL))
    zero = D <= 0
    d = np.where(zero, 1.0, np.sqrt(D))
    K = Ig / d[:, None] / d[None, :]
    lam, V = np.linalg.eigh(K)
    nsv = np.sqrt(np.clip(lam, 0.0, None))
    scale = max(1.0, chi2) if math.isfinite(chi2) else 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        cov = np.linalg.pinv(Ig, rcond=1e-14, hermitian=True) * scale
    std = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    undetermined: list[str] = [names[i] for i in np.flatnonzero(zero)]
    groups = []
    for j in np.argsort(nsv):
        if nsv[j] >= WEAK_TOL:
            break
        v = V[:, j]
        big = np.flatnonzero(np.abs(v) >= 0.25)
        big = big[np.argsort(-np.abs(v[big]))]
        groups.append(
            {
                "singular_value": float(nsv[j]),
                "parameters": {names[i]: float(v[i]) for i in big},
            }
        )
        if nsv[j] < RANK_TOL:
            undetermined += [names[i] for i in big if names[i] not in undetermined]
    for i, p in enumerate(layout.params):
        if not math.isfinite(std[i]) or std[i] > STD_LIMITS[p.unit]:
            if names[i] not in undetermined:
                undetermined.append(names[i])
    return {
        "joint_columns": int(k + N * m),
        "joint_rank": joint_rank,
        "joint_condition": float(sv[0] / sv[-1]) if sv[-1] > 0 else float("inf"),
        "shape_rank_min": shape_rank,
        "modes": int(m),
        "geometry_rank": int(np.sum(nsv >= RANK_TOL)),
        "geometry_parameters": int(k),
        "geometry_condition": float(nsv.max() / nsv.min()) if nsv.min() > 0 else float("inf"),
        "hard_to_separate": groups,
        "undetermined": undetermined,
        "std": std,
        "chi2_scale": scale,
    }


# ----------------------------------------------------------------------------- reports
_SHOW = {"m": (1e3, "mm"), "rad": (180 / math.pi, "deg"), "1": (1e2, "%")}


def parameter_rows(res: CalibrationResult, truth: dict[str, float] | None = None) -> list:
    rows = []
    for name, unit, v, s in zip(res.names, res.units, res.g, res.std, strict=True):
        f, u = _SHOW[unit]
        row = [name, u, f"{f * v:+.4g}", f"{f * s:.3g}"]
        if truth is not None:
            t = truth.get(name, 0.0)
            row += [f"{f * t:+.4g}", f"{(v - t) / s:+.2f}" if s > 0 else "inf"]
        rows.append(row)
    return rows


def identifiability_text(res: CalibrationResult) -> str:
    idt = res.identifiability
    lines = [
        f"identifiability: joint Jacobian rank {idt['joint_rank']} of {idt['joint_columns']} "
        f"columns (condition {idt['joint_condition']:.3g}, columns scaled to unit norm); "
        f"geometry rank {idt['geometry_rank']} of {idt['geometry_parameters']} after "
        f"eliminating the shapes (condition {idt['geometry_condition']:.3g}); every "
        f"configuration's shape rank >= {idt['shape_rank_min']} of {idt['modes']} modes"
    ]
    for grp in idt["hard_to_separate"]:
        terms = ", ".join(f"{v:+.2f} {n}" for n, v in grp["parameters"].items())
        lines.append(f"  hard to separate (normalised sv {grp['singular_value']:.2g}): {terms}")
    if not idt["hard_to_separate"]:
        lines.append(f"  every direction has a normalised singular value >= {WEAK_TOL:g}")
    if idt["undetermined"]:
        lines.append(f"  not determined by these data: {', '.join(idt['undetermined'])}")
    return "\n".join(lines)


def result_text(res: CalibrationResult, truth: dict[str, float] | None = None) -> str:
    headers = ["parameter", "unit", "offset", "std"]
    if truth is not None:
        headers += ["true", "(est - true) / std"]
    t1 = format_table(
        headers,
        parameter_rows(res, truth),
        title=f"calibrated offsets from the nominal robot ({res.routing} length model, "
        f"std scaled by max(1, chi2_red = {res.chi2_reduced:.3g}))",
    )
    rr = res.residuals
    rows = [
        [
            "channels, um",
            f"{1e6 * rr['channels_m']['rms']:.3g}",
            f"{1e6 * rr['channels_m']['max']:.3g}",
        ],
        [
            "tip position, mm",
            f"{1e3 * rr['tip_position_m']['rms']:.3g}",
            f"{1e3 * rr['tip_position_m']['max']:.3g}",
        ],
    ]
    if "tip_angle_rad" in rr:
        a = rr["tip_angle_rad"]
        rows.append(
            ["tip angle, deg", f"{math.degrees(a['rms']):.3g}", f"{math.degrees(a['max']):.3g}"]
        )
    t2 = format_table(["fit residual", "rms", "max"], rows)
    return "\n\n".join([t1, t2, identifiability_text(res)])


def result_doc(res: CalibrationResult) -> dict:
    return {
        "routing": res.routing,
        "parameters": {
            n: {"offset": float(v), "std": float(s), "unit": u}
            for n, u, v, s in zip(res.names, res.units, res.g, res.std, strict=True)
        },
        "chi2_reduced": res.chi2_reduced,
        "residuals": res.residuals,
        "identifiability": res.identifiability,
        "converged": res.converged,
        "message": res.message,
        "function_evaluations": res.nfev,
        "configurations": int(res.C.shape[0]),
    }


def provenance(res: CalibrationResult, data_path: Path, data_sha256: str) -> CalibrationSpec:
    """The calibrated robot file's provenance table: the data file and its sha256, the
    number of configurations, the fit's routing and reduced chi-square, every fitted offset
    with its standard deviation, the date (UTC) and the code version."""
    from datetime import UTC, datetime

    from models.spec import FittedParameter

    from .output import code_version

    chi2 = float(res.chi2_reduced)
    return CalibrationSpec(
        data=data_path.name or str(data_path),
        data_sha256=data_sha256,
        configs=int(res.C.shape[0]),
        routing=res.routing,
        chi2_reduced=chi2 if math.isfinite(chi2) and chi2 >= 0 else 0.0,
        date=datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        code_version=code_version(),
        parameters=tuple(
            FittedParameter(n, u, float(v), float(sd) if math.isfinite(sd) else 0.0)
            for n, u, v, sd in zip(res.names, res.units, res.g, res.std, strict=True)
        ),
    )


def load_calibration(path: str | Path) -> dict[str, float]:
    """{parameter name: offset} from a calibrated robot file's provenance table."""
    spec = RobotSpec.load(path)
    if spec.calibration is None:
        raise ValueError(f"{path}: the robot file has no [calibration] table")
    return {p.name: p.offset for p in spec.calibration.parameters}


# ----------------------------------------------------------------------------- command line
def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("robot", nargs="?", help="ROBOT.toml (a RobotSpec file) or a preset name")
    p.add_argument(
        "data",
        nargs="?",
        type=Path,
        help="DATA.csv (see the module help) or a bag (ROS 2 folder, .bag, .mcap, .db3) with "
        "an encoder and a tracker topic",
    )
    p.add_argument("--out", type=Path, default=None, help="CALIBRATED.toml (or DATA.csv)")
    p.add_argument(
        "--params",
        default=",".join(DEFAULT_KINDS),
        help="comma-separated kinds (radius, phase, rx, ry, anchor, bias, scale), names "
        "(string1.phase), patterns (tendon*.rx) or 'default' (%(default)s, the default); "
        "-ENTRY leaves out what ENTRY matches, e.g. 'default,-tendon3.ry,-string*.phase' "
        "(only exclusions: from the default; write --params=-ENTRY)",
    )
    p.add_argument("--position-only", action="store_true", help="the tracker gives no rotation")
    p.add_argument(
        "--routing",
        choices=("discrete", "continuous"),
        default="discrete",
        help="length model of the fit (discrete: hole to hole)",
    )
    p.add_argument("--tracker-sigma", default="0.1 mm", help="tracker position std")
    p.add_argument("--tracker-angle-sigma", default="0.1 deg", help="tracker rotation std")
    p.add_argument(
        "--channel-sigma", default=None, help="encoder std (default: from the robot's encoder)"
    )
    p.add_argument(
        "--simulate", default=None, help=f"write a data set from a preset {sorted(PRESETS)}"
    )
    p.add_argument(
        "--perturb",
        default=None,
        help="with --simulate: mismatch TOML or 'default' (see tools/mismatch.py); without it "
        "the data come from the nominal geometry (a note says so)",
    )
    p.add_argument("--configs", type=int, default=None, help="with --simulate: configurations (20)")
    p.add_argument(
        "--seed", type=int, default=None, help="with --simulate: load and noise seed (0)"
    )
    p.add_argument("--topic", default=None, help="bag: the encoder topic (default: the only one)")
    p.add_argument(
        "--tracker-topic",
        default=None,
        help="bag: the end disk's PoseStamped topic (default /stringsense/tracker)",
    )
    p.add_argument(
        "--tolerance", type=float, default=0.01, help="bag: s between a pose and its sample"
    )
    p.add_argument(
        "--no-segment",
        action="store_true",
        help="bag: one configuration per tracker pose (default: average each held one)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def _read_any(args, names: list[str]) -> tuple[CalibrationData, str]:
    """The data set from a CSV or a bag, and the data's sha256."""
    from .hardware.bag import TRACKER_TOPIC, calibration_data, data_sha256
    from .hardware.sources import is_bag

    if is_bag(args.data):
        data = calibration_data(
            args.data,
            names,
            args.topic,
            args.tracker_topic or TRACKER_TOPIC,
            tolerance=args.tolerance,
            segment=not args.no_segment,
            position_only=args.position_only,
        )
    else:
        bag_only = [
            f
            for f, on in (
                ("--topic", args.topic is not None),
                ("--tracker-topic", args.tracker_topic is not None),
                ("--no-segment", args.no_segment),
            )
            if on
        ]
        if bag_only:
            raise ValueError(f"{', '.join(bag_only)}: only for a bag (DATA is {args.data})")
        data = read_data(args.data, names, args.position_only)
    return data, data_sha256(args.data)


def _robot(arg: str, field: str = "robot") -> RobotSpec:
    if arg in PRESETS:
        return preset(arg)
    p = Path(arg)
    if not p.is_file():
        raise ValueError(f"{field}: {arg!r} is neither a preset {sorted(PRESETS)} nor a file")
    return RobotSpec.load(p)


def _std(flag: str, value: str, dimension: str) -> float:
    """A standard deviation from the command line: finite and > 0, named by its flag."""
    v = parse_quantity(flag, value, dimension)
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{flag}: a standard deviation must be finite and > 0, got {value!r}")
    return v


def _run_simulate(args) -> int:
    ignored = [
        flag
        for flag, on in (
            ("ROBOT", args.robot is not None),
            ("DATA", args.data is not None),
            ("--params", args.params != ",".join(DEFAULT_KINDS)),
            ("--routing", args.routing != "discrete"),
            ("--channel-sigma", args.channel_sigma is not None),
        )
        if on
    ]
    if ignored:
        raise ValueError(f"--simulate: writes a data set and takes no {ignored}")
    args.configs = 20 if args.configs is None else args.configs
    args.seed = 0 if args.seed is None else args.seed
    if args.out is None:
        raise ValueError("--out: required: where to write the simulated data set (.csv)")
    if args.out.suffix != ".csv":
        raise ValueError(f"--out: --simulate writes a .csv data set, got {args.out}")
    if args.configs < 1:
        raise ValueError(f"--configs: must be >= 1, got {args.configs}")
    if args.seed < 0:
        raise ValueError(f"--seed: must be an integer >= 0, got {args.seed}")
    check_target(args.out, "--out")
    sigma_p = _std("--tracker-sigma", args.tracker_sigma, "length")
    sigma_a = _std("--tracker-angle-sigma", args.tracker_angle_sigma, "angle")
    spec = _robot(args.simulate, "--simulate")
    mm = Mismatch.load(args.perturb, "--perturb") if args.perturb else Mismatch()
    offsets = mm.offsets(spec, check=True)
    data, _ = simulate(
        spec,
        offsets,
        args.configs,
        seed=args.seed,
        tracker_sigma=sigma_p,
        tracker_angle_sigma=sigma_a,
        progress=not args.json,
    )
    if args.position_only:
        data.Q = None
    try:
        atomic_write(args.out, data_csv(data))
    except OSError as exc:
        raise ValueError(f"--out: cannot write {args.out}: {exc.strerror or exc}") from None
    true = {n: v for n, v in offsets.items() if v}
    doc = {"out": str(args.out), "configurations": data.n_configs, "true_offsets": true}
    text = f"wrote {args.out}: {data.n_configs} configurations of {spec.name}\n"
    if true:
        text += format_table(["true offset", "value"], [[n, f"{v:+.4g}"] for n, v in true.items()])
    else:  # a data set of the nominal geometry: calibration should find nothing to correct
        note = (
            "note: no perturbation (no --perturb, or one with all offsets 0): the data come "
            "from the nominal geometry"
        )
        doc["note"] = note
        text += note
    emit(doc, text, args.json)
    return 0


def run(args: argparse.Namespace) -> int:
    if args.simulate is not None:
        return _run_simulate(args)
    only_sim = [
        flag
        for flag, v in (
            ("--perturb", args.perturb),
            ("--configs", args.configs),
            ("--seed", args.seed),
        )
        if v is not None
    ]
    if only_sim:
        raise ValueError(f"{', '.join(only_sim)}: only with --simulate (the fit takes data)")
    if args.robot is None or args.data is None:
        raise ValueError(
            "calibrate: give ROBOT.toml DATA.csv --out CALIBRATED.toml (or --simulate)"
        )
    if args.out is None:
        raise ValueError("--out: required: where to write the calibrated robot (.toml)")
    if args.out.suffix != ".toml":
        raise ValueError(f"--out: the calibrated robot is a .toml file, got {args.out}")
    check_target(args.out, "--out")  # before the fit: a failing write must not waste it
    if not (math.isfinite(args.tolerance) and args.tolerance >= 0):
        raise ValueError(f"--tolerance: must be finite and >= 0 s, got {args.tolerance}")
    sigma_p = _std("--tracker-sigma", args.tracker_sigma, "length")
    sigma_a = _std("--tracker-angle-sigma", args.tracker_angle_sigma, "angle")
    sy = None
    if args.channel_sigma is not None:
        sy = _std("--channel-sigma", args.channel_sigma, "length")
    spec = _robot(args.robot)
    names = [ch.name for ch in spec.channels()]
    data, digest = _read_any(args, names)
    if args.position_only:
        data.Q = None
    params = [s for s in args.params.split(",") if s.strip()]
    if not params:
        raise ValueError(f"--params: selects nothing ({args.params!r}); give kinds or names")
    try:
        res = calibrate(
            spec,
            data,
            params=params,
            routing=args.routing,
            sigma_channels=sy,
            sigma_position=sigma_p,
            sigma_angle=sigma_a,
        )
    except CalibrationRefused as exc:
        if not args.json:
            raise
        # a refusal is a result with --json: one document on stdout (argument errors above
        # stay plain text on stderr)
        emit({"error": str(exc), "undetermined": list(exc.report["undetermined"])}, "", True)
        return 2
    # one complete robot file: the geometry moved, the encoder offsets set, the provenance
    cal = calibrated_spec(
        spec,
        {n: v for n, v in res.offsets().items() if not n.endswith(".anchor")},
        provenance(res, args.data, digest),
    )
    cal = cal.replace(description=(cal.description + " (calibrated)").strip())
    text_cal = cal.to_toml()  # formed before any write
    try:
        atomic_write(args.out, text_cal)
    except OSError as exc:
        raise ValueError(f"--out: cannot write {args.out}: {exc.strerror or exc}") from None
    doc = result_doc(res)
    doc["files"] = [str(args.out)]
    emit(doc, result_text(res) + f"\n\nwrote {args.out}", args.json)
    return 0


__all__ = [
    "CalibrationData",
    "CalibrationRefused",
    "CalibrationResult",
    "calibrate",
    "load_calibration",
    "read_data",
    "simulate",
]


# ----------------------------------------------------------------------------- evaluation
def tip_errors(
    spec: RobotSpec,
    offsets: dict[str, float],
    data: CalibrationData,
    truth: list[np.ndarray],
    routing: str,
) -> np.ndarray:
    """End-disk position error (N,) m of the estimator whose geometry carries ``offsets``
    (from the nominal ``spec``), on readings ``data.Y`` against the true poses."""
    from tools.scenarios.mismatch import mismatched_estimator

    layout, g = mismatched_estimator(spec, offsets, routing)
    model = layout.model(g)
    Y = layout.correct(data.Y, g)
    out, c = [], None
    for y, T in zip(Y, truth, strict=True):
        r = model.solve(y, c0=c)
        c = r.c if r.converged else None
        p = model.frames(r.c, np.array([model.length]))[0, :3, 3]
        out.append(np.linalg.norm(p - T[:3, 3]))
    return np.array(out)
