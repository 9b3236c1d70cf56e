"""Forward kinematics T(s) by Magnus expansion (eq. 5) and the body Jacobian (eq. 19-22).

T' = T eta^ with eta(s) = [u(s); e3] and u = Phi(s) c.  Each interval [s_j, s_j + h] gives
Psi_j from eta at Gauss points; T(s) = T(0) prod_j exp(Psi_j).  The right-multiplied form
flips the sign of the even-degree (single-commutator) terms of the textbook Y' = A Y
formulas: Psi_R(a) = -Psi_L(-a).  The cumulative product is a parallel prefix scan
(log2(k) batched matmuls) so there is no Python loop per step.

The body Jacobian uses T_n^{-1} dT_n = sum_j Ad(T_n^{-1} T_{j+1}) dexp(Psi_j) dPsi_j
(eq. 20-21), i.e. a cumulative sum in the base frame pulled back by Ad(T_n^{-1}).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from .basis import ModalBasis
from .lie import Ad, ad6, bracket6, dexp_se3, exp_se3, inv_se3

_SQ3 = np.sqrt(3.0)
_SQ15 = np.sqrt(15.0)

GAUSS_NODES = {
    4: np.array([0.5 - _SQ3 / 6, 0.5 + _SQ3 / 6]),
    6: np.array([0.5 - _SQ15 / 10, 0.5, 0.5 + _SQ15 / 10]),
}


def _dual_bracket(x, dx, y, dy):
    """[x, y] and its derivative ad(x) dy - ad(y) dx; x, y (..., 6); dx, dy (..., 6, m)."""
    val = bracket6(x, y)
    if dx is None:
        return val, None
    return val, ad6(x) @ dy - ad6(y) @ dx


def magnus_step(a: np.ndarray, h: np.ndarray, order: int, da: np.ndarray | None = None):
    """One Magnus step for T' = T a^ with a at the order's Gauss points.

    a: (..., K, g, 6) twists at the g Gauss nodes of K intervals; h: (K,) interval lengths (m);
    da: optional (..., K, g, 6, m) derivatives of a with respect to c.
    Returns Psi (..., K, 6) and dPsi (..., K, 6, m) or None.
    """
    hh = h[:, None]
    if order == 4:
        a1, a2 = a[..., 0, :], a[..., 1, :]
        d1, d2 = (None, None) if da is None else (da[..., 0, :, :], da[..., 1, :, :])
        k = (_SQ3 / 12.0) * hh**2
        br, dbr = _dual_bracket(a1, d1, a2, d2)
        psi = 0.5 * hh * (a1 + a2) + k * br
        if da is None:
            return psi, None
        return psi, 0.5 * hh[..., None] * (d1 + d2) + k[..., None] * dbr
    if order == 6:
        # Left (Y' = A Y) sixth-order scheme of Blanes, Casas and Ros on the negated twists,
        # negated back (see module docstring).
        n = -a
        dn = None if da is None else -da
        a1, a2, a3 = n[..., 0, :], n[..., 1, :], n[..., 2, :]
        al1 = hh * a2
        al2 = (_SQ15 / 3.0) * hh * (a3 - a1)
        al3 = (10.0 / 3.0) * hh * (a3 - 2.0 * a2 + a1)
        if dn is None:
            e1 = e2 = e3 = None
        else:
            H = hh[..., None]
            d1, d2, d3 = dn[..., 0, :, :], dn[..., 1, :, :], dn[..., 2, :, :]
            e1 = H * d2
            e2 = (_SQ15 / 3.0) * H * (d3 - d1)
            e3 = (10.0 / 3.0) * H * (d3 - 2.0 * d2 + d1)
        C1, dC1 = _dual_bracket(al1, e1, al2, e2)
        t, dt = _dual_bracket(al1, e1, 2.0 * al3 + C1, None if e1 is None else 2.0 * e3 + dC1)
        C2 = -t / 60.0
        dC2 = None if dt is None else -dt / 60.0
        x = -20.0 * al1 - al3 + C1
        y = al2 + C2
        dx = None if e1 is None else -20.0 * e1 - e3 + dC1
        dy = None if e1 is None else e2 + dC2
        b, db = _dual_bracket(x, dx, y, dy)
        psi_l = al1 + al3 / 12.0 + b / 240.0
        if da is None:
            return -psi_l, None
        return -psi_l, -(e1 + e3 / 12.0 + db / 240.0)
    raise ValueError(f"magnus_order: must be 4 or 6, got {order!r}")


def cumulative_product(E: np.ndarray) -> np.ndarray:
    """Prefix products P_n = E_0 E_1 ... E_n along axis -3 of ``(..., K, 4, 4)``."""
    P = np.array(E, dtype=float, copy=True)
    K = P.shape[-3]
    d = 1
    while d < K:
        P[..., d:, :, :] = P[..., :-d, :, :] @ P[..., d:, :, :]
        d *= 2
    return P


@dataclass
class MagnusGrid:
    """Integration grid over [0, s_max] that contains the query arc lengths exactly.

    ``steps`` uniform intervals over [0, L] are merged with the query points; each interval
    stores Phi at its Gauss nodes so a call only does the c-dependent work.
    """

    basis: ModalBasis
    query: np.ndarray  # (k,) requested arc lengths
    steps: int
    order: int

    def __post_init__(self) -> None:
        L = self.basis.length
        q = np.asarray(self.query, dtype=float)
        if q.ndim != 1 or q.size == 0:
            raise ValueError(
                f"s: expected a non-empty 1-D array of arc lengths, got shape {q.shape}"
            )
        if not np.all(np.isfinite(q)) or q.min() < 0 or q.max() > L * (1 + 1e-12):
            raise ValueError(
                f"s: arc lengths must lie in [0, L = {L:g}] m, got [{q.min()}, {q.max()}]"
            )
        if self.steps < 1:
            raise ValueError(f"steps: must be >= 1, got {self.steps}")
        # query points and the basis' jumps (Phi is discontinuous there) as knots; gaps longer
        # than L / steps are cut into equal pieces
        pts = np.union1d([0.0], np.clip(q, 0.0, L))
        jumps = [b for b in self.basis.jumps if b < pts[-1]]
        pts = np.union1d(pts, jumps)
        hmax = L / self.steps
        pieces = [
            np.linspace(a, b, int(np.ceil((b - a) / hmax - 1e-9)) + 1)[:-1]
            for a, b in itertools.pairwise(pts)
        ]
        knots = np.concatenate([*pieces, pts[-1:]]) if pieces else pts
        knots = knots[np.concatenate([[True], np.diff(knots) > 1e-12 * L])]
        self.knots = knots  # (K + 1,)
        self.h = np.diff(knots)  # (K,)
        # index of each query point in the knot list (frame n = product of n steps)
        self.index = np.array([int(np.argmin(np.abs(knots - min(s, L)))) for s in q])
        g = GAUSS_NODES[self.order] if self.order in GAUSS_NODES else None
        if g is None:
            raise ValueError(f"magnus_order: must be 4 or 6, got {self.order!r}")
        nodes = knots[:-1, None] + self.h[:, None] * g[None, :]  # (K, g)
        self.phi = self.basis.phi(nodes)  # (K, g, 3, m)

    def twists(self, c: np.ndarray) -> np.ndarray:
        """eta at every Gauss node: c (..., m) -> (..., K, g, 6)."""
        u = np.einsum("kgim,...m->...kgi", self.phi, c)
        e3 = np.zeros((*u.shape[:-1], 3))
        e3[..., 2] = 1.0
        return np.concatenate([u, e3], axis=-1)

    def dtwists(self) -> np.ndarray:
        """d eta / dc at the Gauss nodes: (K, g, 6, m)."""
        K, g, _, m = self.phi.shape
        out = np.zeros((K, g, 6, m))
        out[:, :, :3, :] = self.phi
        return out

    def frames(self, c: np.ndarray, jacobian: bool = False):
        """T at the query points (..., k, 4, 4); with ``jacobian`` also J_xi_c (..., k, 6, m)."""
        c = np.asarray(c, dtype=float)
        a = self.twists(c)
        da = None
        if jacobian:
            da = np.broadcast_to(self.dtwists(), (*a.shape, self.phi.shape[-1]))
        psi, dpsi = magnus_step(a, self.h, self.order, da)
        E = exp_se3(psi)  # (..., K, 4, 4)
        P = cumulative_product(E)  # P[j] = T(knots[j + 1])
        eye = np.broadcast_to(np.eye(4), (*P.shape[:-3], 1, 4, 4))
        Tall = np.concatenate([eye, P], axis=-3)  # (..., K + 1, 4, 4)
        T = Tall[..., self.index, :, :]
        if not jacobian:
            return T, None
        b = dexp_se3(psi) @ dpsi  # (..., K, 6, m)
        S = np.cumsum(Ad(P) @ b, axis=-3)
        zero = np.zeros((*S.shape[:-3], 1, *S.shape[-2:]))
        Sall = np.concatenate([zero, S], axis=-3)
        J = Ad(inv_se3(T)) @ Sall[..., self.index, :, :]
        return T, J
