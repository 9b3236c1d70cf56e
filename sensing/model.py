"""String-length kinematics, shape estimation and its uncertainty (eq. 12-13, 16-20).

Quadrature.  Lengths (eq. 12) and J_lc (eq. 18) are integrals of smooth functions of s: the
curvature is a low-degree polynomial and the path a polynomial or a helix.  Composite
Gauss-Legendre (``panels`` sub-intervals of ``nodes`` points over each line's interval) is
exact for polynomial integrands up to degree 2 * nodes - 1 and converges exponentially for the
helix: the default single panel of 12 points gives lengths within 3e-13 m and J_lc within
1e-12 of a 16 x 12 rule over 200 admissible shapes of the Section VI segment (2 x 8 points:
3e-14 m, at a third more solver time), where the paper's 80-point trapezoid rule is
second-order (about 1e-6 m here).  ``quadrature="trapezoid"`` reproduces the paper.

Measurement channels.  What the robot reports need not be single line lengths: a capstan
measures a combination (the differential loops of eq. 45).  A channel is a row of weights over
the lines; a ``relative`` channel reports the change from the straight configuration, as a
motor encoder zeroed at home does.  Without channels each line is its own channel.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg.lapack import dgesv as _dgesv

from .basis import ModalBasis
from .lie import hat3
from .magnus import MagnusGrid
from .paths import String

# ufunc reductions called directly: ndarray.min/max go through a Python wrapper that costs more
# than the 8-element reduction in the solver's hot path
_min, _max = np.minimum.reduce, np.maximum.reduce
_CUSP_MESSAGE = "; the solution violates the no-cusp constraint (eq. 14)"
_STATUS = {
    "ftol": "residual below ftol",
    "xtol": "step below xtol",
    "max_iter": "maximum iterations reached",
}


@dataclass(frozen=True)
class Channel:
    """One measurement: ``sum_i weights[i] * l_i`` (minus its straight value if relative)."""

    weights: tuple[tuple[int, float], ...]
    relative: bool = False
    name: str = ""


def line_channel(i: int, name: str = "", relative: bool = False) -> Channel:
    """The length of line i on its own."""
    return Channel(((i, 1.0),), relative=relative, name=name)


def differential_pair(
    plus: Sequence[int], minus: Sequence[int], name: str = "", relative: bool = True
) -> Channel:
    """Capstan channel of eq. 45: half the difference of the two loop halves.

    A capstan that hauls in loop ``plus`` by d pays out loop ``minus`` by d, so
    Delta(sum plus) = -Delta(sum minus) = l_theta; both equations are used at once by
    l_theta = (Delta sum(plus) - Delta sum(minus)) / 2.
    """
    w = [(int(i), 0.5) for i in plus] + [(int(i), -0.5) for i in minus]
    return Channel(tuple(w), relative=relative, name=name)


@dataclass
class SolveResult:
    """Result of :meth:`SensingModel.solve` (eq. 16)."""

    c: np.ndarray  # (m,) modal coefficients, 1/m
    converged: bool
    residual: np.ndarray  # (n,) predicted minus measured, m
    iterations: int
    message: str = ""
    cusp_margin: float = float("nan")  # min over lines and nodes of w'.e3 (eq. 14), must be > 0
    # (n, m) d measure / dc at c, or a function that computes it on first use
    _J: np.ndarray | Callable[[], np.ndarray] | None = field(default=None, repr=False)
    aleph: float | None = field(default=None, repr=False)

    @property
    def admissible(self) -> bool:
        return bool(self.cusp_margin > 0)

    @property
    def jacobian(self) -> np.ndarray | None:
        """(n, m) d measure / dc at the solution, metres per (1/m), computed on first use."""
        if callable(self._J):
            self._J = self._J()
        return self._J

    @property
    def noise_amplification(self) -> float:
        """aleph(J) at the solution (eq. 23), computed on first use."""
        if self.aleph is None:
            J = self.jacobian
            self.aleph = float("nan") if J is None else _aleph(J)
        return self.aleph


@dataclass
class BatchSolveResult:
    """Result of :meth:`SensingModel.solve_batch`: one row per problem."""

    c: np.ndarray  # (B, m)
    converged: np.ndarray  # (B,) bool, also False where J has lost rank
    residual: np.ndarray  # (B, n) m
    iterations: np.ndarray  # (B,)
    cusp_margin: np.ndarray  # (B,)
    noise_amplification: np.ndarray  # (B,)


@dataclass
class SensingModel:
    """The estimator's model of a segment: modal basis, routed lines, quadrature, Magnus.

    basis: the modal basis Phi (its length is L unless ``length`` is given);
    lines: routed strings and tendons; channels: optional measurement channels;
    quadrature: "gauss" (composite Gauss-Legendre) or "trapezoid"; panels, nodes: its size;
    magnus_order: 4 or 6; steps: uniform Magnus intervals over [0, L] (query points are added);
    routing: "continuous" (the paper's path r(s), eq. 12) or "discrete" (straight segments
    from hole to hole at the arc lengths ``holes`` plus the base plate at s = 0, as a real
    string runs; lengths from forward kinematics at the disks).
    """

    basis: ModalBasis
    lines: Sequence[String]
    length: float | None = None
    channels: Sequence[Channel] | None = None
    quadrature: str = "gauss"
    panels: int = 1
    nodes: int = 12
    magnus_order: int = 4
    steps: int = 32
    routing: str = "continuous"
    holes: Sequence[float] | None = None
    _grids: dict = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        L = float(self.basis.length if self.length is None else self.length)
        if not (np.isfinite(L) and L > 0):
            raise ValueError(f"length: must be a finite arc length > 0 m, got {self.length!r}")
        if abs(L - self.basis.length) > 1e-12 * L:
            raise ValueError(
                f"length: the basis is defined on L = {self.basis.length} m but length = {L} m"
            )
        self.length = L
        self.lines = tuple(self.lines)
        if not self.lines:
            raise ValueError("lines: at least one routed line is needed")
        if self.magnus_order not in (4, 6):
            raise ValueError(f"magnus_order: must be 4 or 6, got {self.magnus_order!r}")
        if int(self.steps) < 1:
            raise ValueError(f"steps: must be >= 1, got {self.steps!r}")
        if self.routing not in ("continuous", "discrete"):
            raise ValueError(f"routing: must be 'continuous' or 'discrete', got {self.routing!r}")
        self._build_quadrature()
        if self.routing == "discrete":
            self._build_discrete()
        self._build_channels()
        # Constant J_lc (eq. 35, 38, 43-44, 48): straight paths and no torsion make w' = e3 (1 +
        # r_y u_x - r_x u_y), linear in c while the path has no cusp.
        self.constant_jacobian = (
            self.routing == "continuous"
            and self.basis.orders[2] == 0
            and all(ln.path.constant_pitch for ln in self.lines)
        )
        self._const = None
        if self.constant_jacobian:
            zero = np.zeros(self.m)
            y0 = self.measure(zero)
            J = self.measurement_jacobian(zero)
            self._const = (y0, J, np.linalg.pinv(J), int(np.linalg.matrix_rank(J)))

    # ------------------------------------------------------------------ set-up
    @property
    def m(self) -> int:
        return self.basis.m

    @property
    def p(self) -> int:
        return len(self.lines)

    @property
    def n_channels(self) -> int:
        return self._C.shape[0]

    def _build_quadrature(self) -> None:
        L = self.length
        if self.quadrature == "gauss":
            if self.panels < 1 or self.nodes < 1:
                raise ValueError("panels, nodes: must both be >= 1")
            x, w = np.polynomial.legendre.leggauss(int(self.nodes))
            t = np.concatenate([(j + (x + 1) / 2) / self.panels for j in range(self.panels)])
            wt = np.tile(w / 2 / self.panels, self.panels)
        elif self.quadrature == "trapezoid":
            n = int(self.nodes) * int(self.panels)
            if n < 2:
                raise ValueError("nodes * panels: the trapezoid rule needs >= 2 points")
            t = np.linspace(0.0, 1.0, n)
            wt = np.full(n, 1.0 / (n - 1))
            wt[[0, -1]] *= 0.5
        else:
            raise ValueError(f"quadrature: must be 'gauss' or 'trapezoid', got {self.quadrature!r}")
        s_nodes, weights = [], []
        jumps = np.asarray(self.basis.jumps, dtype=float)
        for ln in self.lines:
            s0, s1 = ln.interval(L)
            # Every line gets 1 + len(jumps) pieces, split at the jumps inside its interval
            # (where Phi is discontinuous) and then at the midpoint of its longest piece, so
            # that all lines keep the same node count (the hot path relies on it).
            cuts = [s0, *jumps[(jumps > s0) & (jumps < s1)], s1]
            while len(cuts) < len(jumps) + 2:
                k = int(np.argmax(np.diff(cuts)))
                cuts.insert(k + 1, 0.5 * (cuts[k] + cuts[k + 1]))
            a, b = np.array(cuts[:-1]), np.array(cuts[1:])
            s_nodes.append((a[:, None] + (b - a)[:, None] * t[None, :]).reshape(-1))
            weights.append(((b - a)[:, None] * wt[None, :]).reshape(-1))
        s = np.array(s_nodes)  # (p, Q)
        self._s = s
        self._w = np.array(weights)  # (p, Q)
        phi = self.basis.phi(s)  # (p, Q, 3, m)
        r = np.stack([ln.path.r(si) for ln, si in zip(self.lines, s, strict=True)])
        dr = np.stack([ln.path.dr(si) for ln, si in zip(self.lines, s, strict=True)])
        b = dr.copy()
        b[..., 2] += 1.0
        M = -hat3(r) @ phi  # w' = b + M c (eq. 13)
        p, Q = s.shape
        self._b = b.reshape(p, Q * 3)
        self._M = M.reshape(p, Q * 3, self.m)
        self._Mflat = M.reshape(p * Q * 3, self.m)
        agg = np.zeros((p, p * Q))  # quadrature weights laid out per line
        for i in range(p):
            agg[i, i * Q : (i + 1) * Q] = self._w[i]
        self._agg = agg
        # Solver hot path (see _eval1).  With c^ = [c; 1] and per node the bordered matrix
        # K^ = [[M^T M, M^T b], [b^T M, b.b]], |w'|^2 = c^.K^ c^ and the first m entries of
        # K^ c^ are M^T w', so d|w'|/dc = (K^ c^)[:m] / |w'|: one mat-vec gives both.
        m, N = self.m, p * Q
        b3 = b.reshape(N, 3)
        Kh = np.empty((N, m + 1, m + 1))
        M3 = M.reshape(N, 3, m)
        Kh[:, :m, :m] = np.einsum("nim,nik->nmk", M3, M3)
        Kh[:, :m, m] = Kh[:, m, :m] = np.einsum("nim,ni->nm", M3, b3)
        Kh[:, m, m] = np.einsum("ni,ni->n", b3, b3)
        self._Kht = np.ascontiguousarray(Kh.reshape(N * (m + 1), m + 1).T)
        self._vshape = (N, m + 1)
        self._Mzh = np.ascontiguousarray(np.concatenate([M3[:, 2, :], b3[:, 2:3]], axis=1))

    def _build_discrete(self) -> None:
        """Hole-to-hole segments of every line: which knots they join and r at both ends."""
        L = self.length
        if self.holes is None or len(self.holes) == 0:
            raise ValueError("holes: discrete routing needs the disks' arc lengths (m)")
        h = np.asarray(self.holes, dtype=float)
        if np.any(~np.isfinite(h)) or np.any(h <= 0) or np.any(h > L * (1 + 1e-12)):
            raise ValueError(f"holes: arc lengths must lie in (0, L = {L:g}] m, got {list(h)}")
        knots = np.unique(np.concatenate([[0.0], np.minimum(h, L)]))
        seg_line, seg_a, seg_b, ra, rb = [], [], [], [], []
        for i, ln in enumerate(self.lines):
            s0, s1 = ln.interval(L)
            on = np.flatnonzero((knots >= s0 - 1e-12 * L) & (knots <= s1 + 1e-12 * L))
            for end in (s0, s1):
                if np.min(np.abs(knots - end)) > 1e-9 * L:
                    raise ValueError(
                        f"holes: line {ln.name or i} ends at s = {end:g} m, where there is no "
                        "disk hole; discrete routing needs every anchor on a disk"
                    )
            for a, b in itertools.pairwise(on):
                seg_line.append(i)
                seg_a.append(a)
                seg_b.append(b)
                ra.append(ln.path.r(np.array(knots[a])))
                rb.append(ln.path.r(np.array(knots[b])))
        self._knots = knots
        self._seg_a = np.array(seg_a)
        self._seg_b = np.array(seg_b)
        self._seg_ra = np.array(ra)
        self._seg_rb = np.array(rb)
        agg = np.zeros((self.p, len(seg_line)))
        agg[np.array(seg_line), np.arange(len(seg_line))] = 1.0
        self._seg_agg = agg

    def _discrete_lengths_and_jacobian(self, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Sum of straight hole-to-hole segments: lengths (..., p), J (..., p, m).

        A hole at r (in T(s_k)) sits at w = p + R r; a body twist [omega; v] moves it by
        R (v + omega x r), so dw/dc = R (J_v - r^ J_omega) with J the body Jacobian (eq. 20).
        """
        T, J = self.grid(self._knots).frames(self._check_c(c), jacobian=True)
        R, P = T[..., :3, :3], T[..., :3, 3]
        Jw, Jv = J[..., :3, :], J[..., 3:, :]

        def hole(idx, r):
            Ri = R[..., idx, :, :]
            w = P[..., idx, :] + np.einsum("...sij,sj->...si", Ri, r)
            dw = Ri @ (Jv[..., idx, :, :] - hat3(r) @ Jw[..., idx, :, :])
            return w, dw

        wa, dwa = hole(self._seg_a, self._seg_ra)
        wb, dwb = hole(self._seg_b, self._seg_rb)
        d = wb - wa
        n = np.linalg.norm(d, axis=-1)
        u = d / n[..., None]
        dn = np.einsum("...si,...sim->...sm", u, dwb - dwa)
        return n @ self._seg_agg.T, self._seg_agg @ dn

    def _build_channels(self) -> None:
        p = self.p
        chans = self.channels
        if chans is None:
            chans = [line_channel(i, self.lines[i].name) for i in range(p)]
        chans = tuple(chans)
        C = np.zeros((len(chans), p))
        for k, ch in enumerate(chans):
            for i, w in ch.weights:
                if not 0 <= i < p:
                    raise ValueError(f"channels[{k}]: line index {i} outside [0, {p - 1}]")
                C[k, i] += w
        self.channels = chans
        self._C = C
        self._aggc = C @ self._agg
        rel = np.array([ch.relative for ch in chans], dtype=bool)
        self._offset = np.where(rel, C @ self.lengths(np.zeros(self.m)), 0.0)

    def grid(self, s: np.ndarray) -> MagnusGrid:
        key = tuple(np.round(np.atleast_1d(np.asarray(s, dtype=float)), 15))
        g = self._grids.get(key)
        if g is None:
            if len(self._grids) > 64:
                self._grids.clear()
            g = MagnusGrid(self.basis, np.array(key), int(self.steps), int(self.magnus_order))
            self._grids[key] = g
        return g

    # ------------------------------------------------------------------ string kinematics
    def _wprime(self, c: np.ndarray) -> np.ndarray:
        """w' of eq. 13 at every node: c (..., m) -> (..., p, Q, 3)."""
        c = self._check_c(c)
        p, Q3 = self._b.shape
        wp = (c @ self._Mflat.T).reshape(*c.shape[:-1], p, Q3) + self._b
        return wp.reshape(*c.shape[:-1], p, Q3 // 3, 3)

    def _check_c(self, c: np.ndarray) -> np.ndarray:
        c = np.asarray(c, dtype=float)
        if c.shape[-1:] != (self.m,):
            raise ValueError(f"c: expected shape (..., {self.m}), got {c.shape}")
        return c

    def lengths(self, c: np.ndarray) -> np.ndarray:
        """Line lengths (eq. 12): c (..., m) -> (..., p), metres."""
        if self.routing == "discrete":
            return self._discrete_lengths_and_jacobian(c)[0]
        n = np.linalg.norm(self._wprime(c), axis=-1)
        return np.einsum("...pq,pq->...p", n, self._w)

    def lengths_and_jacobian(self, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lengths (..., p) and J_lc (..., p, m) of eq. 18 from one pass over the nodes."""
        if self.routing == "discrete":
            return self._discrete_lengths_and_jacobian(c)
        wp = self._wprime(c)
        n = np.linalg.norm(wp, axis=-1)
        ell = np.einsum("...pq,pq->...p", n, self._w)
        g = wp * (self._w / n)[..., None]  # weighted unit tangents
        g = g.reshape(*g.shape[:-3], self.p, 1, -1)  # (..., p, 1, 3Q)
        J = (g @ self._M)[..., 0, :]
        return ell, J

    def length_jacobian(self, c: np.ndarray) -> np.ndarray:
        """J_lc (eq. 18): c (..., m) -> (..., p, m), metres per (1/m)."""
        return self.lengths_and_jacobian(c)[1]

    def cusp_margin(self, c: np.ndarray) -> np.ndarray:
        """min over lines and nodes of w'.e3 (eq. 14): (..., m) -> (...); must stay > 0."""
        return self._wprime(c)[..., 2].min(axis=(-1, -2))

    # ------------------------------------------------------------------ channels
    def measure(self, c: np.ndarray) -> np.ndarray:
        """What the sensors report: c (..., m) -> (..., n_channels), metres."""
        return self.lengths(c) @ self._C.T - self._offset

    def channels_from_lengths(self, lengths: np.ndarray) -> np.ndarray:
        """Channel values for given line lengths (..., p) -> (..., n_channels), m."""
        return np.asarray(lengths, dtype=float) @ self._C.T - self._offset

    def measurement_jacobian(self, c: np.ndarray) -> np.ndarray:
        """d measure / dc: (..., n_channels, m)."""
        return self._C @ self.length_jacobian(c)

    def _measure_and_jacobian(self, c):
        f, J = self._eval_generic(c)
        return f - self._offset, J

    def _eval_generic(self, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Channel values before the offset (..., n) and their Jacobian (..., n, m)."""
        ell, J = self.lengths_and_jacobian(c)
        return ell @ self._C.T, self._C @ J

    def _eval1(self, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Solver hot path for one c (m,): channel values before the offset (n,) and their
        Jacobian (n, m).  Written with the bordered quadratic form per quadrature node
        (``_Kht``) so that it takes a handful of small numpy calls: the call overhead, not
        the arithmetic, bounds a single solve."""
        ch = np.append(c, 1.0)
        v = (ch @ self._Kht).reshape(self._vshape)  # (N, m + 1): [M^T w', b.w']
        n = np.sqrt(v @ ch)  # |w'| per node
        return self._aggc @ n, (v.T @ (self._aggc / n).T)[:-1].T

    def _gauss_newton1(self, y, c, xtol, ftol, max_iter):
        """Undamped Gauss-Newton for a square continuous-routing system, inlined.

        y: channel sums to match (offset added); c: start.  Returns (c^, r, lu, it, status)
        (c^ = [c; 1])
        with status "ftol" or "xtol" when converged, "max_iter", or "fallback" when a step
        failed to lower the residual or J was singular (then c, r are the last accepted
        iterate and the damped loop takes over).  J is formed only after a step is accepted,
        as the transpose of a product so that it reaches LAPACK in Fortran order without a
        copy; the accepted step's LU (J one step back) is returned for the rank check.
        """
        Kht, ag, shape, sqrt = self._Kht, self._aggc, self._vshape, np.sqrt
        dot = np.dot  # np.dot dispatches faster than the @ operator on these tiny operands
        m = shape[1] - 1
        ch = np.append(c, 1.0)  # the iterate with the border entry, which steps never touch
        dh = np.zeros(m + 1)
        v = dot(ch, Kht).reshape(shape)
        n = sqrt(dot(v, ch))
        r = dot(ag, n) - y
        J = dot(v.T, (ag / n).T)[:m].T
        cost = dot(r, r)
        ftol2, xtol2 = ftol * ftol, xtol * xtol
        lu = None
        for it in range(1, max_iter + 1):
            if cost <= ftol2:
                return ch, r, lu, it, "ftol"
            lu_k, _, dc, info = _dgesv(J, r)  # dc is minus the step
            dc2 = dot(dc, dc)
            if info or not dc2 < np.inf:
                return ch, r, lu, it, "fallback"
            dh[:m] = dc
            c_new = ch - dh
            v = dot(c_new, Kht).reshape(shape)
            n = sqrt(dot(v, c_new))
            r_new = dot(ag, n) - y
            cost_new = dot(r_new, r_new)
            small = dc2 <= xtol2 * 1e6 and dc2 <= xtol2 * dot(ch, ch)  # c^.c^ = 1 + c.c
            if not (cost_new <= cost or small):
                return ch, r, lu, it, "fallback"
            ch, r, cost, lu = c_new, r_new, cost_new, lu_k
            if small:
                return ch, r, lu, it, "xtol"
            J = dot(v.T, (ag / n).T)[:m].T
        return ch, r, lu, max_iter, "max_iter"

    def _margin1(self, c: np.ndarray) -> float:
        """cusp_margin for one c (m,) without the batching machinery."""
        return float(_min(self._Mzh @ np.append(c, 1.0)))

    # ------------------------------------------------------------------ backbone
    def frames(self, c: np.ndarray, s: np.ndarray) -> np.ndarray:
        """T(s) by Magnus expansion (eq. 5): c (..., m), s (k,) -> (..., k, 4, 4); T(0) = I."""
        s1 = np.atleast_1d(s)
        return self.grid(s1).frames(self._check_c(c))[0]

    def frames_and_jacobian(self, c: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """T(s) (..., k, 4, 4) and J_xi_c(s) (..., k, 6, m) in one pass."""
        return self.grid(np.atleast_1d(s)).frames(self._check_c(c), jacobian=True)

    def body_jacobian(self, c: np.ndarray, s) -> np.ndarray:
        """J_xi_c(s) (eq. 20), [omega; v] in T(s).

        Scalar s -> (..., 6, m); an array of k arc lengths -> (..., k, 6, m).
        """
        J = self.frames_and_jacobian(c, s)[1]
        return J[..., 0, :, :] if np.ndim(s) == 0 else J

    # ------------------------------------------------------------------ estimation
    def _check_measured(self, measured: np.ndarray) -> np.ndarray:
        y = np.asarray(measured, dtype=float)
        n = self.n_channels
        if y.shape[-1:] != (n,):
            raise ValueError(f"measured: expected {n} channel values, got shape {y.shape}")
        if n < self.m:
            raise ValueError(
                f"measured: {n} measurements cannot determine m = {self.m} modal coefficients "
                "(need at least as many measurements as modes, eq. 16)"
            )
        if y.ndim == 1 and math.isfinite(y @ y):  # one dot product for the common case
            return y
        bad = ~np.isfinite(y)
        if np.any(bad):
            idx = np.argwhere(bad)[:5].tolist()
            raise ValueError(f"measured: non-finite length(s) at {idx}; lengths must be finite m")
        return y

    def _weight_vector(self, weights) -> np.ndarray | None:
        if weights is None:
            return None
        w = np.broadcast_to(np.asarray(weights, dtype=float), (self.n_channels,))
        if not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError("weights: every channel weight must be finite and > 0")
        return np.sqrt(w)

    def solve_constant(self, measured: np.ndarray) -> np.ndarray:
        """Closed-form solve for a constant J_lc (eq. 38, 44, 48), batched: (..., n) -> (..., m).

        One matrix product with the stored pseudo-inverse; least squares when n > m.
        """
        if not self.constant_jacobian:
            raise ValueError("solve_constant: this model's J_lc depends on c; use solve()")
        y0, J, Jp, rank = self._const
        y = self._check_measured(measured)
        if rank < self.m:
            raise np.linalg.LinAlgError(self._singular_message(J, rank))
        return (y - y0) @ Jp.T

    def _singular_message(self, J: np.ndarray, rank: int) -> str:
        anchors = [(ln.name or f"line {i}", ln.anchor, ln.mount) for i, ln in enumerate(self.lines)]
        return (
            f"J_lc is rank-deficient (rank {rank} < m = {self.m}): the routing does not observe "
            f"every mode. Repeated anchors on radially collinear lines cause this (Section V-A); "
            f"anchors: {anchors}"
        )

    def solve(
        self,
        measured: np.ndarray,
        c0: np.ndarray | None = None,
        *,
        weights=None,
        xtol: float = 1e-11,
        ftol: float = 1e-14,
        max_iter: int = 60,
    ) -> SolveResult:
        """Solve l(c) = l* (eq. 16) for c by Gauss-Newton with Levenberg-Marquardt damping.

        measured: (n,) channel values (m); c0: warm start (m,), default straight; weights:
        per-channel weights (e.g. 1 / sigma^2), least squares when n > m.  Converged when the
        weighted residual norm is below ``ftol`` (m) or the step below ``xtol`` relative to
        c, and J at the solution has full rank (else c is not unique).  A square, unweighted
        system with continuous routing first runs undamped Gauss-Newton inline and hands over
        to the damped loop at the first step that does not lower the residual.  Hand-written
        rather than scipy.optimize.least_squares because the problem is tiny (8 x 8) and its
        per-call overhead is 20x the work; ``bench sensing`` measures both side by side.
        """
        y = measured
        if not (  # the common case in one test; anything else gets the full checks
            type(y) is np.ndarray
            and y.dtype == np.float64
            and y.shape == self._C.shape[:1]
            and self._C.shape[0] >= self.m
            and math.isfinite(np.dot(y, y))
        ):
            y = self._check_measured(measured)
        sw = self._weight_vector(weights)
        m = self.m
        if self.constant_jacobian and sw is None:
            y0, J, Jp, rank = self._const
            c = Jp @ (y - y0)
            margin = float(self.cusp_margin(c))
            if rank < m:
                msg = self._singular_message(J, rank)
                return SolveResult(c, False, J @ c + y0 - y, 0, msg, margin, J, 0.0)
            message = "constant J_lc: closed form"
            if margin <= 0:
                message += _CUSP_MESSAGE
            return SolveResult(c, True, J @ c + y0 - y, 1, message, margin, J)
        c = np.zeros(m) if c0 is None else np.array(c0, dtype=float)
        if c.shape != (m,):
            raise ValueError(f"c0: the warm start must have shape ({m},), got {c.shape}")
        if not math.isfinite(np.dot(c, c)):
            raise ValueError("c0: the warm start must be finite")
        square = self.n_channels == m
        if self.routing == "continuous":
            ev, margin_of = self._eval1, self._margin1
        else:
            ev, margin_of = self._eval_generic, lambda x: float(self.cusp_margin(x))
        y = y + self._offset  # compare raw channel sums, saving a subtraction per evaluation
        it0 = 0
        if self.routing == "continuous" and square and sw is None:
            ch, r, lu, it0, status = self._gauss_newton1(y, c, xtol, ftol, max_iter)
            if status != "fallback":
                return self._result1(ch, r, lu, it0, status)
            c = ch[:m].copy()
        f, J = ev(c)
        r = f - y
        if sw is not None:
            r, J = r * sw, J * sw[:, None]
        cost = r @ r
        lu = None
        ftol2 = ftol * ftol
        xtol2 = xtol * xtol
        lam = 0.0
        converged = False
        message = "maximum iterations reached"
        it = 0
        # Scalar tests are dot products on 8-vectors: np.max/np.abs wrappers would cost more
        # than the linear algebra here.
        for it in range(it0 + 1, max_iter + 1):  # noqa: B007 - it is reported
            if cost <= ftol2:
                converged, message = True, "residual below ftol"
                break
            if lam == 0.0 and square:
                # plain Gauss-Newton on a square system: one LU solve, no normal equations
                lu_k, _, dc, info = _dgesv(J, r)  # dc is minus the step
                if info == 0:
                    lu = lu_k
            else:
                H = J.T @ J
                if lam:
                    H = H + lam * np.diag(np.diag(H) + 1e-12)
                _, _, dc, info = _dgesv(H, J.T @ r)
                lu = None
            dc2 = dc @ dc
            if info != 0 or not dc2 < np.inf:
                lam = max(lam * 10.0, 1e-6)
                if lam > 1e12:
                    message = "damping diverged: no descent direction"
                    break
                continue
            c_new = c - dc
            f_new, J_new = ev(c_new)
            r_new = f_new - y
            if sw is not None:
                r_new, J_new = r_new * sw, J_new * sw[:, None]
            cost_new = r_new @ r_new
            small = dc2 <= xtol2 * 1e6 and dc2 <= xtol2 * (1.0 + c @ c)
            if cost_new <= cost or small:
                c, r, J, cost = c_new, r_new, J_new, cost_new
                lam = lam / 10.0 if lam > 1e-9 else 0.0
                if small:
                    converged, message = True, "step below xtol"
                    break
            else:
                lam = max(lam * 10.0, 1e-6)
                if lam > 1e12:
                    message = "damping diverged: no descent direction"
                    break
        resid = r / sw if sw is not None else r
        Jm = J / sw[:, None] if sw is not None else J
        singular = self._rank_deficiency(lu, lambda: Jm)[0]
        if singular:
            converged, message = False, singular
        margin = margin_of(c)
        if margin <= 0:
            message += _CUSP_MESSAGE
        return SolveResult(c, converged, resid, it, message, margin, Jm)

    def _rank_deficiency(self, lu, jacobian: Callable[[], np.ndarray]):
        """c is unique only where J has full rank.  The last LU's pivots (J at the previous
        iterate, a step of at most ~sqrt(xtol) away) settle that cheaply when they are all
        well away from zero; otherwise the SVD of ``jacobian()`` (J at c) decides.  Returns
        (message or None, J if it was formed else None)."""
        pivots = None if lu is None else np.abs(lu.diagonal())
        if pivots is not None and _min(pivots) > 1e-8 * _max(pivots):
            return None, None
        J = jacobian()
        sv = np.linalg.svd(J, compute_uv=False)
        rank = int(np.sum(sv > sv[0] * 1e-10)) if sv[0] > 0 else 0
        return (self._singular_message(J, rank) if rank < self.m else None), J

    def _result1(self, ch, r, lu, it, status) -> SolveResult:
        """SolveResult of the fast Gauss-Newton path: rank from the LU pivots (SVD when they
        are small), the no-cusp margin, J at c formed on first use."""
        c = ch[:-1]
        converged = status != "max_iter"
        message = _STATUS[status]
        singular, J = self._rank_deficiency(lu, lambda: self._eval1(c)[1])
        if singular:
            converged, message = False, singular
        margin = float(_min(np.dot(self._Mzh, ch)))
        if margin <= 0:
            message += _CUSP_MESSAGE
        lazy_J = J if J is not None else (lambda: self._eval1(c)[1])
        return SolveResult(c, converged, r, it, message, margin, lazy_J)

    def solve_batch(
        self,
        measured: np.ndarray,
        c0: np.ndarray | None = None,
        *,
        xtol: float = 1e-11,
        ftol: float = 1e-14,
        max_iter: int = 60,
    ) -> BatchSolveResult:
        """Eq. 16 for B measurement vectors at once: measured (B, n) -> c (B, m).

        The same Gauss-Newton / Levenberg-Marquardt iteration as :meth:`solve`, every problem
        with its own damping and convergence flag, all advanced by batched numpy calls (the
        per-call overhead that bounds a single solve is paid once per iteration for the batch).
        """
        Y = np.atleast_2d(self._check_measured(measured))
        B, m = Y.shape[0], self.m
        C = np.zeros((B, m)) if c0 is None else np.array(np.broadcast_to(c0, (B, m)), float)
        if not np.all(np.isfinite(C)):
            raise ValueError("c0: the warm start must be finite")
        F, J = self._measure_and_jacobian(C)
        R = F - Y
        cost = np.einsum("bi,bi->b", R, R)
        lam = np.zeros(B)
        active = np.ones(B, dtype=bool)
        conv = np.zeros(B, dtype=bool)
        iters = np.zeros(B, dtype=int)
        eye = np.eye(m)
        for _ in range(max_iter):
            done = active & (cost <= ftol * ftol)
            conv |= done
            active &= ~done
            idx = np.flatnonzero(active)
            if idx.size == 0:
                break
            Ja, Ra, la = J[idx], R[idx], lam[idx]
            H = np.swapaxes(Ja, -1, -2) @ Ja
            H = H + (la[:, None, None] * (H * eye + 1e-12 * eye))
            g = np.einsum("bij,bi->bj", Ja, Ra)
            try:
                dc = -np.linalg.solve(H, g[..., None])[..., 0]
            except np.linalg.LinAlgError:
                dc = -np.einsum("bij,bj->bi", np.linalg.pinv(H), g)
            Cn = C[idx] + dc
            Fn, Jn = self._measure_and_jacobian(Cn)
            Rn = Fn - Y[idx]
            cn = np.einsum("bi,bi->b", Rn, Rn)
            small = np.einsum("bi,bi->b", dc, dc) <= xtol * xtol * (
                1.0 + np.einsum("bi,bi->b", C[idx], C[idx])
            )
            ok = (cn <= cost[idx]) | small
            acc = idx[ok]
            C[acc], J[acc], R[acc], cost[acc] = Cn[ok], Jn[ok], Rn[ok], cn[ok]
            lam[acc] = np.where(lam[acc] > 1e-9, lam[acc] / 10.0, 0.0)
            rej = idx[~ok]
            lam[rej] = np.maximum(lam[rej] * 10.0, 1e-6)
            iters[idx] += 1
            fin = idx[ok & small]
            conv[fin] = True
            active[fin] = False
            active[lam > 1e12] = False
        sv = np.linalg.svd(J, compute_uv=False)
        full_rank = sv[:, -1] > sv[:, 0] * 1e-10
        margin = self.cusp_margin(C)
        return BatchSolveResult(
            c=C,
            converged=conv & full_rank,
            residual=R,
            iterations=iters,
            cusp_margin=margin,
            noise_amplification=np.where(sv[:, 0] > 0, sv[:, -1] ** 2 / sv[:, 0], 0.0),
        )

    # ------------------------------------------------------------------ uncertainty
    def _noise_cov(self, sigma) -> np.ndarray:
        n = self.n_channels
        s = np.asarray(sigma, dtype=float)
        if s.ndim == 0:
            S = np.eye(n) * float(s) ** 2
        elif s.shape == (n,):
            S = np.diag(s**2)
        elif s.shape == (n, n):
            S = s
        else:
            raise ValueError(f"sigma: expected a scalar, ({n},) or ({n}, {n}), got {s.shape}")
        if not np.all(np.isfinite(S)):
            raise ValueError("sigma: must be finite")
        return S

    def coefficient_covariance(self, c: np.ndarray, sigma, weights=None) -> np.ndarray:
        """Covariance of the estimate of c implied by encoder noise: (m, m), 1/m^2.

        J^+ Sigma J^+T with J^+ the (weighted) least-squares inverse of the measurement
        Jacobian at c; sigma is a scalar std (m), per-channel stds, or a covariance.
        """
        J = self.measurement_jacobian(c)
        S = self._noise_cov(sigma)
        if weights is None:
            Jp = np.linalg.pinv(J)
        else:
            W = np.diag(np.broadcast_to(np.asarray(weights, dtype=float), (self.n_channels,)))
            Jp = np.linalg.solve(J.T @ W @ J, J.T @ W)
        return Jp @ S @ Jp.T

    def pose_covariance(self, c: np.ndarray, s, sigma, weights=None) -> np.ndarray:
        """Covariance of the body twist error at T(s): (k, 6, 6), [omega; v] in T(s)."""
        Sc = self.coefficient_covariance(c, sigma, weights)
        J = self.frames_and_jacobian(c, np.atleast_1d(s))[1]
        return J @ Sc @ np.swapaxes(J, -1, -2)

    def position_covariance(self, c: np.ndarray, s, sigma, weights=None) -> np.ndarray:
        """Covariance of the backbone position p(s) in the base frame: (k, 3, 3), m^2."""
        Sc = self.coefficient_covariance(c, sigma, weights)
        T, J = self.frames_and_jacobian(c, np.atleast_1d(s))
        G = T[..., :3, :3] @ J[..., 3:, :]  # dp = R v
        return G @ Sc @ np.swapaxes(G, -1, -2)


def _aleph(A: np.ndarray) -> float:
    sv = np.linalg.svd(A, compute_uv=False)
    return float(sv[-1] ** 2 / sv[0]) if sv[0] > 0 else 0.0
