"""The planar segment of Section IV: constant-pitch lines bending one axis, J_lc in closed form
(eq. 38), aleph(J_lc) and aleph_g(J_lxi(L)) landscapes over two anchors (Fig. 8), their local
maxima refined by scipy (Tables I and II), the planar admissible set, and the continuous
design of eq. 36.  Lengths are normalised to L = 1 unless a length is given.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from ..basis import ChebyshevBasis
from ..conditioning import noise_amplification
from ..model import SensingModel
from ..paths import ConstantPitch, String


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


# ----------------------------------------------------------------------------- aleph_g (Table II)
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
    m = SensingModel(ChebyshevBasis(1.0, (0, 3, 0)), [String(ConstantPitch(0.25, 0.0), 1.0)])
    return m.frames_and_jacobian(C, np.array([1.0]))[1][:, 0]


def planar_global(
    radii: np.ndarray, anchors: np.ndarray, Jxi: np.ndarray, char_length: float
) -> np.ndarray:
    """aleph_g(J_lxi(L)) for planar designs (..., 3) over the configurations' J_xi (j, 6, 3):
    the mean of sigma_min(A) / sigma_max(A)^2, A = Jx J_lc^-1 (eq. 25, 27; see
    :func:`sensing.design.score_noise_chunk`)."""
    J = planar_jacobian(radii, anchors)  # (..., 3, 3)
    Jx = Jxi * np.array([char_length] * 3 + [1.0] * 3)[:, None]
    Jinv = np.linalg.pinv(J)  # the grid's edges and diagonal are singular: pinv, masked later
    A = np.einsum("jam,...mn->...jan", Jx, Jinv)
    sv = np.linalg.svd(A, compute_uv=False)
    sv = sv[..., :3]  # J_xi has rank 3 (omega_y, v_x, v_z)
    return (sv[..., -1] / sv[..., 0] ** 2).mean(axis=-1)


@dataclass(frozen=True)
class PlanarLandscape:
    """Fig. 8 for one radius pair (L = 1): the anchor axis (g,), aleph(J_lc) (g, g) and
    aleph_g(J_lxi(L)) (g, g) indexed [i1, i2] (0 where J_lc is singular), and their local
    maxima refined by scipy, [(s_a1, s_a2, value)] highest first (Tables I and II)."""

    r1: float
    r2: float
    axis: np.ndarray
    aleph: np.ndarray
    aleph_g: np.ndarray
    peaks: list[tuple[float, float, float]]
    peaks_g: list[tuple[float, float, float]]


def planar_landscapes(
    r1: float, r2: float, Jxi: np.ndarray, char_length: float, grid: int = 101, r3: float = 0.25
) -> PlanarLandscape:
    """Both landscapes of strings at r1, r2 and the tendon at r3 (s_a3 = L = 1) over the
    configurations' J_xi(L) (j, 6, 3), with c_l = ``char_length`` (in L)."""
    t, Z = planar_landscape(r1, r2, grid, r3)
    S1, S2 = np.meshgrid(t, t, indexing="ij")
    anchors = np.stack([S1, S2, np.ones_like(S1)], -1)
    radii = np.broadcast_to(np.array([r1, r2, r3]), anchors.shape)
    with np.errstate(all="ignore"):
        Zg = np.where(Z > 1e-12, planar_global(radii, anchors, Jxi, char_length), 0.0)
    rr = np.array([r1, r2, r3])

    def f1(x):
        return float(planar_aleph(rr, np.array([x[0], x[1], 1.0])))

    def f2(x):
        a = np.array([x[0], x[1], 1.0])
        if f1(x) < 1e-9:
            return 0.0
        return float(planar_global(rr, a, Jxi, char_length))

    return PlanarLandscape(r1, r2, t, Z, Zg, refine_peaks(f1, t, Z), refine_peaks(f2, t, Zg))
