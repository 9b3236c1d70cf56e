"""String-routing design (Section III eq. 27-33, Sections IV-VI): enumerate, score, rank.

A design space is a family of candidate string routings for fixed lines (the tendons) and a
fixed modal basis.  Every string slot i takes one candidate line (an anchor arc length and a
pitch radius of its own; a twist rate and helical sense shared by all strings, as the paper's
helical strings share one to stay parallel).  Scores:

- noise (eq. 23, 27, 28): aleph_g(J_lc) and aleph_g(J_lxi(s)) at chosen arc lengths, the mean
  over sampled admissible configurations; designs with aleph_g(J_lc) < epsilon are singular.
- aliasing: the pose error at chosen arc lengths of the estimate solved from the exact
  continuous-routing lengths of given (simulated) shapes, in the design's basis: the error the
  basis truncation leaks through the lengths, with no noise at all.

Fast path.  A row of J_lc belongs to one line and depends on that line and on c only, and
J_xi(s) does not depend on the routing at all.  So for every configuration the rows of every
candidate line, the fixed channels' rows and J_xi(s) are computed once (one SensingModel over
the whole candidate bank), and a design only gathers its rows: no SensingModel per design.
Designs are scored in independent chunks (:func:`score_noise_chunk`,
:func:`score_aliasing_chunk`) so that a process pool or a cluster can map them.

Past 400 lines because the enumeration, the shared candidate bank, both scores and the planar
continuous design all index one :class:`DesignSpace`.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize

from .basis import ChebyshevBasis, ModalBasis
from .conditioning import (
    noise_amplification,
    noise_amplification_from_singular_values,
    task_jacobian,
)
from .estimation import SolveStatus, jacobian_rank, levenberg_marquardt
from .lie import hat3
from .metrics import angle_error, position_error
from .model import Channel, SensingModel, line_channel
from .paths import ConstantPitch, Helical, Path, String


# ----------------------------------------------------------------------------- enumeration
@dataclass(frozen=True)
class RoutingFamily:
    """Candidate string routings (the design parameters k of eq. 27).

    angles: the polar angle (rad) of each string slot at s = 0 (one entry per string);
    anchors: candidate anchor arc lengths s_a (m), one tuple for all slots or one per slot;
    radii: candidate pitch radii (m), one tuple for all slots or one per slot (a negative
    radius puts the line on the opposite side, as in the planar eq. 38);
    twist_rates: helix twist rates w (rad/m of arc, eq. 51), shared by all strings; 0 gives a
    straight constant-pitch line (eq. 41); senses: +1 and/or -1, the helix's handedness (the
    sign multiplying w); mount: where the encoders sit ("base" or "end", Section V-B).
    """

    angles: tuple[float, ...]
    anchors: tuple[float, ...] | tuple[tuple[float, ...], ...]
    radii: tuple[float, ...] | tuple[tuple[float, ...], ...]
    twist_rates: tuple[float, ...] = (0.0,)
    senses: tuple[int, ...] = (1,)
    mount: str = "base"

    def __post_init__(self) -> None:
        angles = _reals(self.angles, "angles")
        object.__setattr__(self, "angles", angles)
        n = len(angles)
        if n < 1:
            raise ValueError("angles: a routing family needs at least one string slot")
        object.__setattr__(self, "twist_rates", _reals(self.twist_rates, "twist_rates"))
        for name in ("anchors", "radii"):
            v = getattr(self, name)
            per = _per_slot(v, n, name)
            object.__setattr__(self, name, per)
            for i, c in enumerate(per):
                if len(c) == 0:
                    raise ValueError(f"{name}[{i}]: no candidates (give at least one value)")
                if not all(math.isfinite(x) for x in c):
                    raise ValueError(f"{name}[{i}]: candidates must be finite, got {c}")
        if any(r == 0 for c in self.radii for r in c):
            raise ValueError("radii: a pitch radius of 0 m carries no shape information")
        if not self.twist_rates or not self.senses:
            raise ValueError("twist_rates, senses: give at least one value each")
        if any(isinstance(s, bool) or s not in (1, -1) for s in self.senses):
            raise ValueError(f"senses: each must be +1 or -1, got {self.senses}")
        if self.mount not in ("base", "end"):
            raise ValueError(f"mount: must be 'base' or 'end', got {self.mount!r}")

    @property
    def n_slots(self) -> int:
        return len(self.angles)

    @property
    def shared(self) -> list[float]:
        """The shared signed twist rates w * sense (rad/m), in enumeration order."""
        return [w * s for w in self.twist_rates for s in self.senses]

    def slot_choices(self, i: int) -> list[tuple[int, int]]:
        """(anchor index, radius index) pairs of slot i, in enumeration order."""
        return list(itertools.product(range(len(self.anchors[i])), range(len(self.radii[i]))))

    @property
    def n_designs(self) -> int:
        return len(self.shared) * math.prod(len(self.slot_choices(i)) for i in range(self.n_slots))

    def path(self, i: int, radius: float, twist: float) -> Path:
        """The path r(s) of slot i with pitch radius ``radius`` (m) and twist ``twist``."""
        a = self.angles[i] + (math.pi if radius < 0 else 0.0)
        if twist == 0.0:
            return ConstantPitch.polar(abs(radius), a)
        return Helical(abs(radius), twist, a)


def _reals(v, name: str) -> tuple[float, ...]:
    """A sequence of finite real numbers as floats, else a ValueError naming ``name``."""
    if isinstance(v, str) or not isinstance(v, Sequence | np.ndarray):
        raise ValueError(f"{name}: must be a sequence of numbers, got {v!r}")
    out = []
    for i, x in enumerate(v):
        ok = isinstance(x, int | float | np.integer | np.floating) and not isinstance(x, bool)
        if not (ok and math.isfinite(x)):
            raise ValueError(f"{name}[{i}]: must be a finite number, got {x!r}")
        out.append(float(x))
    return tuple(out)


def _per_slot(v, n: int, name: str) -> tuple[tuple[float, ...], ...]:
    if isinstance(v, str) or not isinstance(v, Sequence | np.ndarray):
        raise ValueError(f"{name}: must be a sequence of candidates (or one per slot), got {v!r}")
    v = tuple(v)
    nested = [isinstance(x, Sequence | np.ndarray) and not isinstance(x, str) for x in v]
    if v and all(nested):
        if len(v) != n:
            raise ValueError(f"{name}: {len(v)} per-slot tuples for {n} string slots")
        return tuple(_reals_or_nan(c, f"{name}[{i}]") for i, c in enumerate(v))
    if any(nested):
        raise ValueError(f"{name}: give numbers, or one tuple per slot, not a mix: {v!r}")
    return tuple(_reals_or_nan(v, name) for _ in range(n))


def _reals_or_nan(v, name: str) -> tuple[float, ...]:
    """Numbers as floats (non-finite ones kept: the caller names them per slot)."""
    out = []
    for i, x in enumerate(v):
        if isinstance(x, bool) or not isinstance(x, int | float | np.integer | np.floating):
            raise ValueError(f"{name}[{i}]: must be a number, got {x!r}")
        out.append(float(x))
    return tuple(out)


class DesignSpace:
    """Every design of a :class:`RoutingFamily` for fixed lines, channels and basis.

    fixed_lines: lines every design has (tendons), fixed_channels: their measurement channels
    (indices into fixed_lines; default one per line).  A design's channels are its strings in
    slot order, then the fixed channels (the order of ``RobotSpec.channels``).

    Designs are numbered g * prod(choices) + a mixed-radix index over the slots' (anchor,
    radius) choices, g the shared twist index: :meth:`line_index` maps design numbers to the
    rows of the candidate bank (:meth:`candidate_lines`).
    """

    def __init__(
        self,
        basis: ModalBasis,
        family: RoutingFamily,
        fixed_lines: Sequence[String] = (),
        fixed_channels: Sequence[Channel] | None = None,
        **model_kwargs,
    ) -> None:
        if not isinstance(family, RoutingFamily):
            raise ValueError(f"family: must be a RoutingFamily, got {type(family).__name__}")
        if not (hasattr(basis, "length") and hasattr(basis, "m")):
            raise ValueError(f"basis: must be a ModalBasis, got {type(basis).__name__}")
        self.basis = basis
        self.family = family
        self.length = float(basis.length)
        self.fixed_lines = tuple(fixed_lines)
        if fixed_channels is None:
            fixed_channels = [line_channel(i, ln.name) for i, ln in enumerate(self.fixed_lines)]
        self.fixed_channels = tuple(fixed_channels)
        self.model_kwargs = model_kwargs
        L = self.length
        for i, anchors in enumerate(family.anchors):
            for a in anchors:
                ok = 0 < a <= L * (1 + 1e-12) if family.mount == "base" else 0 <= a < L
                if not ok:
                    side = "(0, L]" if family.mount == "base" else "[0, L)"
                    raise ValueError(
                        f"anchors[{i}]: {a:g} m is off the segment; a {family.mount}-mounted "
                        f"string needs s_a in {side} = {L:g} m"
                    )
        self._choices = [family.slot_choices(i) for i in range(family.n_slots)]
        # candidate bank: for each shared twist g, slot i, choice k -> one line
        self._offset = np.zeros((len(family.shared), family.n_slots), dtype=int)
        lines = []
        for g, w in enumerate(family.shared):
            for i, ch in enumerate(self._choices):
                self._offset[g, i] = len(lines)
                for ia, ir in ch:
                    lines.append(
                        String(
                            family.path(i, family.radii[i][ir], w),
                            family.anchors[i][ia],
                            mount=family.mount,
                            name=f"string{i + 1}",
                        )
                    )
        self._candidates = lines
        self._radix = np.array([len(c) for c in self._choices])

    # -------------------------------------------------------------- numbering
    @property
    def n_designs(self) -> int:
        return self.family.n_designs

    @property
    def n_slots(self) -> int:
        return self.family.n_slots

    def candidate_lines(self) -> list[String]:
        return list(self._candidates)

    def decode(self, designs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Design numbers (D,) -> shared twist index (D,) and per-slot choice index (D, S)."""
        d = np.asarray(designs)
        if d.dtype.kind not in "iu" or d.ndim != 1:
            raise ValueError(
                f"designs: must be a 1-D array of integer design numbers, got shape {d.shape} "
                f"dtype {d.dtype}"
            )
        d = d.astype(np.int64)
        if d.size and (d.min() < 0 or d.max() >= self.n_designs):
            raise ValueError(f"designs: numbers must be in [0, {self.n_designs - 1}]")
        per = int(np.prod(self._radix))
        g, rest = np.divmod(d, per)
        choice = np.zeros((d.size, self.n_slots), dtype=np.int64)
        for i in range(self.n_slots - 1, -1, -1):
            rest, choice[:, i] = np.divmod(rest, self._radix[i])
        return g, choice

    def line_index(self, designs: np.ndarray) -> np.ndarray:
        """Rows of the candidate bank each design uses: (D,) -> (D, S)."""
        g, choice = self.decode(designs)
        return self._offset[g] + choice

    def table(self, designs: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """Design parameters as columns: twist (rad/m), per slot anchor (m) and radius (m)."""
        d = np.arange(self.n_designs) if designs is None else np.asarray(designs)
        g, choice = self.decode(d)
        out = {"design": d, "twist_rate": np.asarray(self.family.shared)[g]}
        for i, ch in enumerate(self._choices):
            ia = np.array([c[0] for c in ch])[choice[:, i]]
            ir = np.array([c[1] for c in ch])[choice[:, i]]
            out[f"anchor{i + 1}"] = np.asarray(self.family.anchors[i])[ia]
            out[f"radius{i + 1}"] = np.asarray(self.family.radii[i])[ir]
        return out

    def design_strings(self, design: int) -> list[String]:
        idx = self.line_index(np.array([design]))[0]
        return [self._candidates[k] for k in idx]

    def model(self, design: int) -> SensingModel:
        """A SensingModel of one design (the slow path; fixed lines first, strings' channels
        first as in ``RobotSpec.channels``)."""
        strings = self.design_strings(design)
        F = len(self.fixed_lines)
        chans = [line_channel(F + i, ln.name) for i, ln in enumerate(strings)]
        chans += list(self.fixed_channels)
        return SensingModel(
            self.basis, [*self.fixed_lines, *strings], channels=chans, **self.model_kwargs
        )

    def bank_model(self) -> SensingModel:
        """One SensingModel over the fixed lines and every candidate line: candidate channels
        first (one per line), then the fixed channels."""
        F = len(self.fixed_lines)
        chans = [line_channel(F + k) for k in range(len(self._candidates))]
        chans += list(self.fixed_channels)
        return SensingModel(
            self.basis, [*self.fixed_lines, *self._candidates], channels=chans, **self.model_kwargs
        )


def chunks(n: int, size: int) -> list[np.ndarray]:
    """Design numbers 0..n-1 in consecutive chunks of ``size`` (the unit of parallel work)."""
    if size < 1:
        raise ValueError(f"chunk size: must be >= 1, got {size}")
    if n < 0:
        raise ValueError(f"n: the number of designs must be >= 0, got {n}")
    return [np.arange(a, min(a + size, n)) for a in range(0, n, size)]


def _serial_map(fn: Callable, items: Sequence) -> list:
    return [fn(x) for x in items]


# ----------------------------------------------------------------------------- noise score
@dataclass
class NoiseBank:
    """Per configuration, what every design draws on (eq. 18, 20): candidate rows of J_lc
    (j, K, m), the fixed channels' rows (j, F, m), and J_xi(s) (j, k, 6, m) with its angular
    rows scaled by the characteristic length c_l (eq. 25)."""

    Jc: np.ndarray
    Jf: np.ndarray
    Jxi: np.ndarray
    char_length: float


def noise_bank(
    space: DesignSpace, configs: np.ndarray, s: Sequence[float], char_length: float
) -> NoiseBank:
    """The bank of :class:`NoiseBank` for configurations (j, m) and arc lengths s (k,) m."""
    if not (math.isfinite(char_length) and char_length > 0):
        raise ValueError(f"char_length: must be > 0 m, got {char_length!r}")
    s = np.atleast_1d(np.asarray(s, dtype=float))
    L = space.length
    if s.size == 0 or np.any(s <= 0) or np.any(s > L * (1 + 1e-12)):
        raise ValueError(f"target arc lengths: must lie in (0, L = {L:g}] m, got {s.tolist()}")
    C = np.atleast_2d(np.asarray(configs, dtype=float))
    if C.shape[0] == 0:
        raise ValueError("configs: at least one admissible configuration is needed")
    bank = space.bank_model()
    J = bank.measurement_jacobian(C)  # (j, K + F, m)
    K = len(space.candidate_lines())
    Jxi = bank.frames_and_jacobian(C, s)[1]  # (j, k, 6, m)
    Jxi = Jxi * np.array([char_length] * 3 + [1.0] * 3)[:, None]
    return NoiseBank(J[:, :K], J[:, K:], Jxi, float(char_length))


def design_jacobians(bank: NoiseBank, line_idx: np.ndarray) -> np.ndarray:
    """J_lc of designs (D, S) rows of the bank at every configuration: (D, j, n, m)."""
    D = line_idx.shape[0]
    j, F, m = bank.Jf.shape
    Js = bank.Jc[:, line_idx]  # (j, D, S, m)
    Jf = np.broadcast_to(bank.Jf[:, None], (j, D, F, m))
    return np.swapaxes(np.concatenate([Js, Jf], axis=2), 0, 1)


def score_noise_chunk(bank: NoiseBank, line_idx: np.ndarray) -> dict[str, np.ndarray]:
    """Noise scores of a chunk of designs (D, S) over the bank's j configurations.

    Returns aleph_g(J_lc) (D,), min_j aleph(J_lc) (D,) and aleph_g(J_lxi(s)) (D, k) (eq. 28;
    NaN where J_lc has lost rank at a configuration, where J_lxi is not defined).
    """
    J = design_jacobians(bank, np.asarray(line_idx))  # (D, j, n, m)
    D, j, n, m = J.shape
    k = bank.Jxi.shape[1]
    # one SVD serves aleph(J_lc) (noise_amplification's sigma_min^2 / sigma_max, eq. 23) and
    # the rank test; calling noise_amplification too would repeat the costliest step
    sv = np.linalg.svd(J, compute_uv=False)
    a_lc = noise_amplification_from_singular_values(sv)  # (D, j)
    full = jacobian_rank(J, sv) == m
    out_lxi = np.full((D, j, k), np.nan)
    if n == m:
        # J_lxi = (Jx J_lc^-1)^+ (eq. 25).  Its singular values are the reciprocals of those of
        # A = Jx J_lc^-1 (6 x m, full row rank), so aleph(J_lxi) = sigma_min(A) / sigma_max(A)^2:
        # one batched solve and one SVD of A instead of task_jacobian's two pseudo-inverses
        # (3x faster here; tests check the two agree).
        Jok = J[full]  # (N, m, m)
        X = np.broadcast_to(bank.Jxi[None], (D, j, k, 6, m))[full].reshape(-1, k * 6, m)
        A = np.swapaxes(np.linalg.solve(np.swapaxes(Jok, -1, -2), np.swapaxes(X, -1, -2)), -1, -2)
        svA = np.linalg.svd(A.reshape(-1, k, 6, m), compute_uv=False)
        with np.errstate(divide="ignore"):  # sigma(A) = 0: J_lxi unbounded, aleph 0
            out_lxi[full] = noise_amplification_from_singular_values(1.0 / svA[..., ::-1])
    else:
        Jl = task_jacobian(bank.Jxi[None] / _angular_scale(bank), J[:, :, None], bank.char_length)
        out_lxi = np.where(full[..., None], noise_amplification(Jl), np.nan)
    return {
        "aleph_g_Jlc": a_lc.mean(axis=1),
        "aleph_min_Jlc": a_lc.min(axis=1),
        "aleph_g_Jlxi": out_lxi.mean(axis=1),
    }


def _angular_scale(bank: NoiseBank) -> np.ndarray:
    return np.array([bank.char_length] * 3 + [1.0] * 3)[:, None]


@dataclass
class NoiseScores:
    """Scores of every design: aleph_g(J_lc) (D,), min aleph(J_lc) (D,), aleph_g(J_lxi(s))
    (D, k) at arc lengths s (k,) m, and the singular flag aleph_g(J_lc) < epsilon (eq. 27)."""

    s: np.ndarray
    epsilon: float
    aleph_g_Jlc: np.ndarray
    aleph_min_Jlc: np.ndarray
    aleph_g_Jlxi: np.ndarray
    configurations: int
    singular: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.singular = ~(self.aleph_g_Jlc >= self.epsilon)

    def best(self, target: int = 0) -> int:
        """The design that maximises aleph_g(J_lxi(s_target)) among the non-singular (eq. 27)."""
        v = np.where(self.singular, -np.inf, np.nan_to_num(self.aleph_g_Jlxi[:, target], nan=-1))
        if not np.any(~self.singular):
            raise ValueError("epsilon: every design is singular (aleph_g(J_lc) < epsilon)")
        return int(np.argmax(v))


def check_epsilon(epsilon: float) -> float:
    ok = isinstance(epsilon, int | float | np.floating) and not isinstance(epsilon, bool)
    if not (ok and math.isfinite(epsilon) and epsilon > 0):
        raise ValueError(f"epsilon: the singular-design bound must be > 0, got {epsilon!r}")
    return float(epsilon)


def score_noise(
    space: DesignSpace,
    configs: np.ndarray,
    s: Sequence[float],
    char_length: float,
    epsilon: float = 1e-7,
    chunk_size: int = 500,
    map_fn: Callable[[Callable, list], list] | None = None,
    designs: np.ndarray | None = None,
) -> NoiseScores:
    """Eq. 27-28 for every design (or ``designs``): the fast path, chunked.

    map_fn(fn, items) -> results maps the chunks (default serial; a dask client's map works
    the same, and the chunks are independent, so the results do not depend on it).
    """
    epsilon = check_epsilon(epsilon)
    bank = noise_bank(space, configs, s, char_length)
    d = np.arange(space.n_designs) if designs is None else np.asarray(designs)
    if d.size == 0:
        raise ValueError("designs: no candidate designs to score")
    parts = [space.line_index(d[c]) for c in chunks(d.size, chunk_size)]
    res = (map_fn or _serial_map)(_NoiseTask(bank), parts)
    cat = {k: np.concatenate([r[k] for r in res]) for k in res[0]}
    return NoiseScores(
        np.atleast_1d(np.asarray(s, dtype=float)),
        epsilon,
        cat["aleph_g_Jlc"],
        cat["aleph_min_Jlc"],
        cat["aleph_g_Jlxi"],
        int(np.atleast_2d(configs).shape[0]),
    )


@dataclass
class _NoiseTask:
    """A picklable callable for map_fn: scores one chunk of line indices."""

    bank: NoiseBank

    def __call__(self, line_idx: np.ndarray) -> dict[str, np.ndarray]:
        return score_noise_chunk(self.bank, line_idx)


def score_noise_loop(
    space: DesignSpace,
    configs: np.ndarray,
    s: Sequence[float],
    char_length: float,
    designs: Sequence[int],
) -> dict[str, np.ndarray]:
    """The same scores with one SensingModel per design and task_jacobian (the reference and
    the benchmark's baseline): aleph_g(J_lc) (D,), aleph_g(J_lxi(s)) (D, k)."""
    C = np.atleast_2d(np.asarray(configs, dtype=float))
    s = np.atleast_1d(np.asarray(s, dtype=float))
    a_lc, a_lxi = [], []
    for d in designs:
        model = space.model(int(d))
        J = model.measurement_jacobian(C)
        Jxi = model.frames_and_jacobian(C, s)[1]
        a_lc.append(np.mean(noise_amplification(J)))
        a_lxi.append(
            np.mean(noise_amplification(task_jacobian(Jxi, J[:, None], char_length)), axis=0)
        )
    return {"aleph_g_Jlc": np.array(a_lc), "aleph_g_Jlxi": np.array(a_lxi)}


# ----------------------------------------------------------------------------- aliasing score
def piecewise_lengths(
    lines: Sequence[String], boundaries: np.ndarray, u: np.ndarray, length: float, nodes: int = 6
) -> np.ndarray:
    """Exact continuous-routing lengths (eq. 12) on a piecewise-constant curvature.

    boundaries (E + 1,) element ends in m, u (..., E, 3) curvature per element in 1/m (local
    frame): w' = e3 + r' + u x r integrated by Gauss-Legendre on every element -> (..., p) m.
    """
    b = np.asarray(boundaries, dtype=float)
    u = np.asarray(u, dtype=float)
    if u.shape[-2:] != (b.size - 1, 3):
        raise ValueError(
            f"u: expected (..., {b.size - 1}, 3) for {b.size} boundaries, got {u.shape}"
        )
    x, w = np.polynomial.legendre.leggauss(nodes)
    out = np.zeros((*u.shape[:-2], len(lines)))
    for i, ln in enumerate(lines):
        s0, s1 = ln.interval(length)
        lo, hi = np.maximum(b[:-1], s0), np.minimum(b[1:], s1)
        e = np.flatnonzero(hi > lo)
        sq = lo[e, None] + (hi - lo)[e, None] * (x + 1) / 2  # (e, q)
        wq = (hi - lo)[e, None] * w / 2
        r, dr = ln.path.r(sq), ln.path.dr(sq)  # (e, q, 3)
        ue = u[..., e, None, :]  # (..., e, 1, 3)
        wp = np.cross(np.broadcast_to(ue, (*u.shape[:-2], *r.shape)), r) + dr
        wp[..., 2] += 1.0
        out[..., i] = np.einsum("...eq,eq->...", np.linalg.norm(wp, axis=-1), wq)
    return out


def fit_curvature(basis: ModalBasis, boundaries: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Least-squares fit of a piecewise-constant curvature in the basis: (..., E, 3) -> (..., m).

    Minimises the integral of |Phi(s) c - u(s)|^2 over [0, L] (Gauss-Legendre per element,
    exact for polynomial bases): the best the basis can do, independent of the routing.
    """
    b = np.asarray(boundaries, dtype=float)
    x, w = np.polynomial.legendre.leggauss(8)
    sq = b[:-1, None] + np.diff(b)[:, None] * (x + 1) / 2  # (E, q)
    wq = np.diff(b)[:, None] * w / 2
    P = basis.phi(sq)  # (E, q, 3, m)
    G = np.einsum("eq,eqim,eqik->mk", wq, P, P)
    rhs = np.einsum("eq,eqim,...ei->...m", wq, P, np.asarray(u, dtype=float))
    return np.linalg.solve(G, rhs[..., None])[..., 0]


@dataclass
class AliasBank:
    """What the aliasing score of every design draws on, for B shapes.

    b (K + F, Q3), M (K + F, Q3, m), w (K + F, Q): each line's w' = b + M c at its quadrature
    nodes (eq. 13) and weights; candidate lines first, then the fixed lines.  C (n, S + F):
    channel weights (strings, then fixed channels).  ell (B, K + F): the exact lengths of
    every line on each shape; c0 (B, m): the start (the basis fit); truth (B, k, 4, 4): the
    simulated poses at the target arc lengths s (k,).
    """

    b: np.ndarray
    M: np.ndarray
    w: np.ndarray
    C: np.ndarray
    n_candidates: int
    ell: np.ndarray
    c0: np.ndarray
    truth: np.ndarray
    s: np.ndarray
    basis: ModalBasis
    iterations: int = 12
    tol: float = 1e-11


def _line_quadrature(
    basis: ModalBasis, line: String, length: float, nodes: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """b (Q*3,), M (Q*3, m), w (Q,) of one line: Gauss-Legendre over its interval, split at
    the basis jumps (and at the midpoint of the longest piece so every line has as many
    pieces as the basis has jumps + 1, giving one node count for the batch)."""
    s0, s1 = line.interval(length)
    jumps = np.asarray(basis.jumps, dtype=float)
    cuts = [s0, *jumps[(jumps > s0) & (jumps < s1)], s1]
    while len(cuts) < len(jumps) + 2:
        k = int(np.argmax(np.diff(cuts)))
        cuts.insert(k + 1, 0.5 * (cuts[k] + cuts[k + 1]))
    x, wt = np.polynomial.legendre.leggauss(nodes)
    a, bb = np.array(cuts[:-1]), np.array(cuts[1:])
    s = (a[:, None] + (bb - a)[:, None] * (x + 1) / 2).reshape(-1)
    w = ((bb - a)[:, None] * wt / 2).reshape(-1)
    r, dr = line.path.r(s), line.path.dr(s)
    bvec = dr.copy()
    bvec[:, 2] += 1.0
    M = -hat3(r) @ basis.phi(s)  # w' = b + M c (eq. 13)
    return bvec.reshape(-1), M.reshape(-1, basis.m), w


def alias_bank(
    space: DesignSpace,
    boundaries: np.ndarray,
    u: np.ndarray,
    truth: np.ndarray,
    s: Sequence[float],
    nodes: int = 12,
) -> AliasBank:
    """The :class:`AliasBank` for simulated shapes: element boundaries (E + 1,) m, element
    curvatures u (B, E, 3) 1/m and the true poses truth (B, k, 4, 4) at arc lengths s (k,)."""
    lines = [*space.candidate_lines(), *space.fixed_lines]
    L = space.length
    q = [_line_quadrature(space.basis, ln, L, nodes) for ln in lines]
    S, F = space.n_slots, len(space.fixed_lines)
    C = np.zeros((S + len(space.fixed_channels), S + F))
    C[:S, :S] = np.eye(S)
    for k, ch in enumerate(space.fixed_channels):
        for i, wgt in ch.weights:
            C[S + k, S + i] += wgt
    u = np.asarray(u, dtype=float)
    truth = np.asarray(truth, dtype=float)
    s = np.atleast_1d(np.asarray(s, dtype=float))
    if truth.shape != (u.shape[0], s.size, 4, 4):
        raise ValueError(f"truth: expected ({u.shape[0]}, {s.size}, 4, 4), got {truth.shape}")
    return AliasBank(
        b=np.stack([x[0] for x in q]),
        M=np.stack([x[1] for x in q]),
        w=np.stack([x[2] for x in q]),
        C=C,
        n_candidates=len(space.candidate_lines()),
        ell=piecewise_lengths(lines, boundaries, u, L),
        c0=fit_curvature(space.basis, boundaries, u),
        truth=truth,
        s=s,
        basis=space.basis,
    )


def solve_designs(bank: AliasBank, line_idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 16 from the exact lengths for designs (D, S) and all B shapes at once.

    Gauss-Newton from the basis fit, batched over designs and shapes (normal equations when
    there are more channels than modes).  Returns c (D, B, m) and converged (D, B): the
    weighted residual below ``tol`` m or the step below 1e-12 relative to c.
    """
    line_idx = np.asarray(line_idx)
    D = line_idx.shape[0]
    K = bank.n_candidates
    F = bank.b.shape[0] - K
    rows = np.concatenate([line_idx, np.broadcast_to(K + np.arange(F), (D, F))], axis=1)
    b, M, w = bank.b[rows], bank.M[rows], bank.w[rows]  # (D, n_l, Q3), (D, n_l, Q3, m), ...
    n_l, Q3, m = M.shape[1:]
    Mf = M.reshape(D, n_l * Q3, m)
    ell = bank.ell[:, rows]  # (B, D, n_l)
    ell = np.moveaxis(ell, 0, 1)  # (D, B, n_l)
    y = ell @ bank.C.T  # (D, B, n)
    B = ell.shape[1]
    n = bank.C.shape[0]

    def evaluate(cf: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Channels (D B, n) and their Jacobian (D B, n, m) of every design at c (D B, m):
        eq. 12 and 18 with each design's own rows, one batched product per design."""
        c = cf.reshape(D, B, m)
        wp = (Mf @ np.swapaxes(c, 1, 2)).reshape(D, n_l, Q3, B) + b[..., None]
        wp = wp.reshape(D, n_l, Q3 // 3, 3, B)
        nrm = np.linalg.norm(wp, axis=3)  # (D, n_l, Q, B)
        lens = np.einsum("dlqb,dlq->dbl", nrm, w)
        g = (wp * (w[..., None] / nrm)[:, :, :, None, :]).reshape(D, n_l, Q3, B)
        Jl = np.swapaxes(g, 2, 3) @ M  # (D, n_l, B, m)
        J = np.einsum("cl,dlbm->dbcm", bank.C, Jl)
        return (lens @ bank.C.T).reshape(D * B, n), J.reshape(D * B, n, m)

    # the estimator's one Gauss-Newton / Levenberg-Marquardt iteration (sensing.estimation),
    # over all designs x shapes; every row has its design's model, so it evaluates whole
    c0 = np.broadcast_to(bank.c0, (D, B, m)).reshape(D * B, m).copy()
    c, _, _, _, status = levenberg_marquardt(
        evaluate,
        y.reshape(D * B, n),
        c0,
        None,
        xtol=1e-11,
        ftol=bank.tol,
        max_iter=bank.iterations,
        whole_batch=True,
    )
    ok = np.isin(status, (SolveStatus.FTOL, SolveStatus.XTOL))
    return c.reshape(D, B, m), ok.reshape(D, B)


def score_aliasing_chunk(bank: AliasBank, line_idx: np.ndarray) -> dict[str, np.ndarray]:
    """Aliasing errors of a chunk of designs: position (mm) and angle (deg) at every target
    arc length, mean and max over the shapes, (D, k) each; ``converged`` (D,) all shapes."""
    c, conv = solve_designs(bank, line_idx)
    D, B, m = c.shape
    model = _fk_model(bank.basis)
    T = model.frames(c.reshape(D * B, m), bank.s).reshape(D, B, -1, 4, 4)
    truth = bank.truth[None]
    pe = 1e3 * position_error(truth[..., :3, 3], T[..., :3, 3])  # (D, B, k)
    th = np.degrees(angle_error(truth[..., :3, :3], T[..., :3, :3]))
    bad = ~conv
    pe = np.where(bad[..., None], np.nan, pe)
    th = np.where(bad[..., None], np.nan, th)
    return {
        "p_mean": pe.mean(axis=1),
        "p_max": pe.max(axis=1),
        "theta_mean": th.mean(axis=1),
        "theta_max": th.max(axis=1),
        "converged": conv.all(axis=1),
    }


_FK_CACHE: dict = {}


def _fk_model(basis: ModalBasis) -> SensingModel:
    """A SensingModel used only for its Magnus forward kinematics (any line will do)."""
    key = (type(basis).__name__, basis.length, basis.orders, basis.jumps)
    if key not in _FK_CACHE:
        _FK_CACHE[key] = SensingModel(basis, [String(ConstantPitch(0.01, 0.0), basis.length)])
    return _FK_CACHE[key]


@dataclass
class _AliasTask:
    bank: AliasBank

    def __call__(self, line_idx: np.ndarray) -> dict[str, np.ndarray]:
        return score_aliasing_chunk(self.bank, line_idx)


def score_aliasing(
    space: DesignSpace,
    bank: AliasBank,
    designs: np.ndarray | None = None,
    chunk_size: int = 100,
    map_fn: Callable[[Callable, list], list] | None = None,
) -> dict[str, np.ndarray]:
    """The aliasing score of ``designs`` (default all), chunked like :func:`score_noise`."""
    d = np.arange(space.n_designs) if designs is None else np.asarray(designs)
    if d.size == 0:
        raise ValueError("designs: no candidate designs to score")
    parts = [space.line_index(d[c]) for c in chunks(d.size, chunk_size)]
    res = (map_fn or _serial_map)(_AliasTask(bank), parts)
    return {k: np.concatenate([r[k] for r in res]) for k in res[0]}


def pareto_front(*objectives: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated points when every objective is minimised: (D,) each.

    NaN counts as worst.  O(D^2 / chunk) memory-light pairwise test, sorted by the first.
    """
    shapes = {np.shape(o) for o in objectives}
    if len(shapes) != 1 or len(next(iter(shapes))) != 1:
        raise ValueError(f"objectives: give one or more (D,) arrays of one length, got {shapes}")
    X = np.stack([np.nan_to_num(np.asarray(o, dtype=float), nan=np.inf) for o in objectives], 1)
    keep = np.ones(len(X), dtype=bool)
    for i in range(len(X)):
        if not keep[i]:
            continue
        dom = np.all(X <= X[i], axis=1) & np.any(X < X[i], axis=1)
        if dom.any():
            keep[i] = False
    idx = np.flatnonzero(keep & np.all(np.isfinite(X), axis=1))
    return idx[np.argsort(X[idx, 0], kind="stable")]


# ----------------------------------------------------------------------------- planar (Sec. IV)
def planar_jacobian(radii: np.ndarray, anchors: np.ndarray, length: float = 1.0) -> np.ndarray:
    """J_lc of eq. 38 for constant-pitch lines at radii r_x (..., p) anchored at s_a (..., p)
    with p Chebyshev y-curvature terms: J_ij = -r_i int_0^{s_ai} T_j((2s - L)/L) ds, (..., p, p).

    Closed form (T_j's antiderivative) rather than a SensingModel so that the landscape and the
    optimiser evaluate thousands of designs per call; tests compare it with SensingModel.
    """
    r = np.asarray(radii, dtype=float)
    s = np.asarray(anchors, dtype=float)
    if r.ndim < 1 or r.shape != s.shape:
        raise ValueError(f"radii, anchors: must have one shape (..., p), got {r.shape}, {s.shape}")
    p = r.shape[-1]
    x = 2 * s / length - 1  # T_j argument at the anchor
    integ = np.empty((*s.shape, p))
    for j in range(p):
        # int_{-1}^{x} T_j(t) dt, times ds/dt = L/2
        Tj = np.polynomial.chebyshev.Chebyshev.basis(j).integ(lbnd=-1)
        integ[..., j] = Tj(x) * length / 2
    return -r[..., None] * integ


def planar_aleph(radii: np.ndarray, anchors: np.ndarray, length: float = 1.0) -> np.ndarray:
    """aleph(J_lc) of the planar segment (eq. 23, 38): (..., p) -> (...)."""
    return noise_amplification(planar_jacobian(radii, anchors, length))


def planar_landscape(
    r1: float, r2: float, grid: int = 201, r3: float = 0.25, length: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """Fig. 8(a): aleph(J_lc) over (s_a1/L, s_a2/L) for strings at r1, r2 and the tendon at r3,
    s_a3 = L (L = 1 by default, as the paper's Table I).  Returns (axis (g,), aleph (g, g)
    indexed [i1, i2])."""
    t = np.linspace(0.0, 1.0, grid)
    S1, S2 = np.meshgrid(t, t, indexing="ij")
    anchors = np.stack([S1, S2, np.ones_like(S1)], -1) * length
    radii = np.broadcast_to(np.array([r1, r2, r3]) * length, anchors.shape)
    return t, planar_aleph(radii, anchors, length)


def local_maxima(Z: np.ndarray) -> list[tuple[int, int]]:
    """Interior grid points strictly above their 8 neighbours: [(i, j)], highest first."""
    Zp = np.pad(Z, 1, constant_values=-np.inf)
    c = Zp[1:-1, 1:-1]
    mx = np.ones_like(c, dtype=bool)
    for di, dj in itertools.product((-1, 0, 1), repeat=2):
        if di or dj:
            mx &= c > Zp[1 + di : Zp.shape[0] - 1 + di, 1 + dj : Zp.shape[1] - 1 + dj]
    ij = [tuple(int(v) for v in x) for x in np.argwhere(mx)]
    return sorted(ij, key=lambda k: -Z[k])


def refine_peaks(
    f: Callable[[np.ndarray], float], axis: np.ndarray, Z: np.ndarray
) -> list[tuple[float, float, float]]:
    """Each grid local maximum of Z refined by scipy (Nelder-Mead on -f over (s1, s2) / L):
    [(s1, s2, f)], highest first."""
    out = []
    for i, j in local_maxima(Z):
        x0 = np.array([axis[i], axis[j]])
        r = minimize(
            lambda x: -f(x), x0, method="Nelder-Mead", options={"xatol": 1e-7, "fatol": 1e-14}
        )
        out.append((float(r.x[0]), float(r.x[1]), float(-r.fun)))
    return sorted(out, key=lambda t: -t[2])


def planar_peaks(r1: float, r2: float, r3: float = 0.25, grid: int = 101) -> list[tuple]:
    """Table I: the local maxima of aleph(J_lc) over (s_a1, s_a2) for L = 1: [(s1, s2, aleph)]."""
    t, Z = planar_landscape(r1, r2, grid, r3)

    def f(x):
        return float(planar_aleph(np.array([r1, r2, r3]), np.array([x[0], x[1], 1.0])))

    return refine_peaks(f, t, Z)


def planar_design(p: int, length: float = 0.3, disks: int = 30) -> list[tuple[float, float]]:
    """Eq. 36: maximise aleph(J_lc) over pitch radii and anchors of lines 2..p, line 1 the
    tendon at r = 0.25 L, s_a = L (L = 1 normalisation), radii in [0.02, 0.25] L in magnitude;
    anchors rounded to the nearest of ``disks`` disks.  Returns [(r_x, s_a)] in metres (scipy
    SLSQP from evenly spaced anchors, alternating radii, and a scaled second start)."""
    if p < 1:
        raise ValueError(f"p: the number of lines must be >= 1, got {p}")
    if not (math.isfinite(length) and length > 0):
        raise ValueError(f"length: must be > 0 m, got {length!r}")
    if isinstance(disks, bool) or not isinstance(disks, int) or disks < 2:
        raise ValueError(f"disks: must be an integer >= 2, got {disks!r}")
    lo, hi = 0.02, 0.25
    if p == 1:
        return [(0.25 * length, length)]

    def aleph(x):
        r = np.r_[0.25, x[: p - 1]]
        s = np.r_[1.0, x[p - 1 :]]
        return float(planar_aleph(r, s))

    sgn = np.array([(-1) ** (i + 1) for i in range(p - 1)])
    x0 = np.r_[sgn * 0.2, (np.arange(1, p) / p)]
    bounds = [(-hi, hi)] * (p - 1) + [(0.02, 0.98)] * (p - 1)
    best = max(
        (minimize(lambda x: -aleph(x), x0 * f, bounds=bounds, method="SLSQP") for f in (1.0, 0.8)),
        key=lambda r: -r.fun,
    )
    x = best.x
    radii = np.r_[0.25, np.sign(x[: p - 1]) * np.clip(np.abs(x[: p - 1]), lo, hi)] * length
    spacing = length / disks
    anchors = np.r_[
        length, np.clip(np.round(x[p - 1 :] * length / spacing), 1, disks - 1) * spacing
    ]
    return [(float(r), float(a)) for r, a in zip(radii, anchors, strict=True)]


def planar_basis(p: int, length: float = 1.0) -> ChebyshevBasis:
    return ChebyshevBasis(length=length, orders=(0, p, 0))
