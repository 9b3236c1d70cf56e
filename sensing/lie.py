"""SO(3)/SE(3) kernels in the paper's conventions (eq. 2, 3, 21, 22), batched over leading axes.

Twists are ``[omega; v]`` (angular part first).  Closed forms are written out here instead of
calling ``scipy.linalg.expm`` because the estimator needs them for thousands of small stacked
matrices per call, with Taylor branches near zero so that the straight configuration
(``omega = 0``) is exact and smooth.  ``scipy.spatial.transform.Rotation`` is used where a
library routine fits (rotation conversions in :mod:`sensing.metrics`).
"""

from __future__ import annotations

import math

import numpy as np


def hat3(w: np.ndarray) -> np.ndarray:
    """so(3) hat: ``(..., 3) -> (..., 3, 3)`` skew matrix with ``hat3(a) @ b == cross(a, b)``.

    Two numpy calls through fancy indexing whatever the stack (six strided assignments cost
    more than the products they feed in the one-configuration kinematics)."""
    w = np.asarray(w, dtype=float)
    out = np.zeros((*w.shape[:-1], 9))
    out[..., _HAT_AT] = w[..., _HAT_FROM] * _HAT_SIGN
    return out.reshape(*w.shape[:-1], 3, 3)


_HAT_AT = np.array([1, 2, 3, 5, 6, 7])  # flat indices of a 3 x 3 skew matrix's entries
_HAT_FROM = np.array([2, 1, 2, 0, 1, 0])
_HAT_SIGN = np.array([-1.0, 1.0, 1.0, -1.0, -1.0, 1.0])


def vee3(W: np.ndarray) -> np.ndarray:
    """so(3) vee: ``(..., 3, 3) -> (..., 3)``, inverse of :func:`hat3`."""
    W = np.asarray(W, dtype=float)
    return np.stack([W[..., 2, 1], W[..., 0, 2], W[..., 1, 0]], axis=-1)


def hat6(xi: np.ndarray) -> np.ndarray:
    """se(3) hat (eq. 2): ``(..., 6) [omega; v] -> (..., 4, 4)``."""
    xi = np.asarray(xi, dtype=float)
    out = np.zeros((*xi.shape[:-1], 4, 4))
    out[..., :3, :3] = hat3(xi[..., :3])
    out[..., :3, 3] = xi[..., 3:]
    return out


def vee6(X: np.ndarray) -> np.ndarray:
    """se(3) vee: ``(..., 4, 4) -> (..., 6)`` ``[omega; v]``."""
    X = np.asarray(X, dtype=float)
    return np.concatenate([vee3(X[..., :3, :3]), X[..., :3, 3]], axis=-1)


def ad6(xi: np.ndarray) -> np.ndarray:
    """Adjoint of se(3) (eq. 3): ``(..., 6) -> (..., 6, 6)``, ``[[w^, 0], [v^, w^]]``."""
    xi = np.asarray(xi, dtype=float)
    W = hat3(xi[..., :3])
    out = np.zeros((*xi.shape[:-1], 6, 6))
    out[..., :3, :3] = W
    out[..., 3:, 3:] = W
    out[..., 3:, :3] = hat3(xi[..., 3:])
    return out


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis (..., 3); written out because np.cross costs about
    15 us per call on small stacks, which dominated the Magnus step."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def bracket6(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Lie bracket in vector form, ``[a^, b^]^vee = ad(a) b``; ``(..., 6)`` each."""
    wa, va = a[..., :3], a[..., 3:]
    wb, vb = b[..., :3], b[..., 3:]
    return np.concatenate([cross3(wa, wb), cross3(wa, vb) + cross3(va, wb)], axis=-1)


def Ad(T: np.ndarray) -> np.ndarray:
    """Adjoint of SE(3): ``(..., 4, 4) -> (..., 6, 6)``, ``[[R, 0], [p^ R, R]]``."""
    T = np.asarray(T, dtype=float)
    R = T[..., :3, :3]
    out = np.zeros((*T.shape[:-2], 6, 6))
    out[..., :3, :3] = R
    out[..., 3:, 3:] = R
    out[..., 3:, :3] = hat3(T[..., :3, 3]) @ R
    return out


def inv_se3(T: np.ndarray) -> np.ndarray:
    """Inverse of SE(3) elements, ``(..., 4, 4)``."""
    T = np.asarray(T, dtype=float)
    R = T[..., :3, :3]
    Rt = np.swapaxes(R, -1, -2)
    out = np.zeros_like(T)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def _series(theta2: np.ndarray, coef, terms: int) -> np.ndarray:
    """Horner evaluation of ``sum_k coef(k) (-theta2)^k`` for k < terms."""
    out = np.zeros_like(theta2)
    for k in range(terms - 1, -1, -1):
        out = out * (-theta2) + coef(k)
    return out


_SERIES = {
    "A": lambda k: 1 / math.factorial(2 * k + 1),
    "B": lambda k: 1 / math.factorial(2 * k + 2),
    "C": lambda k: 1 / math.factorial(2 * k + 3),
    "D": lambda k: 1 / math.factorial(2 * k + 4),
    "E": lambda k: (k + 1) / math.factorial(2 * k + 5),
}
# Angle below which each closed form is replaced by its series, and the number of series terms
# (truncation below 1e-19).  B and C lose relative digits like eps / t^2 and multiply terms of
# size t; D and E lose eps / t^4 and multiply t^2-sized terms of Q, so they switch earlier.
_SMALL = {"A": (1e-4, 3), "B": (0.02, 4), "C": (0.02, 4), "D": (0.1, 7), "E": (0.1, 7)}


def _coefficients(theta2: np.ndarray, names: str = "ABCDE") -> tuple[np.ndarray, ...]:
    """A = sin t / t, B = (1 - cos t) / t^2, C = (t - sin t) / t^3 and the two higher ones
    D = (t^2 + 2 cos t - 2) / (2 t^4), E = (2 t - 3 sin t + t cos t) / (2 t^5), from t^2."""
    theta2 = np.asarray(theta2, dtype=float)
    t2 = np.where(theta2 > 0, theta2, 1.0)
    t = np.sqrt(t2)
    s, c = np.sin(t), np.cos(t)
    out = []
    for name in names:
        if name == "A":
            v = s / t
        elif name == "B":
            v = (1 - c) / t2
        elif name == "C":
            v = (t - s) / (t2 * t)
        elif name == "D":
            v = (t2 + 2 * c - 2) / (2 * t2 * t2)
        else:
            v = (2 * t - 3 * s + t * c) / (2 * t2 * t2 * t)
        limit, terms = _SMALL[name]
        small = theta2 < limit**2
        if np.any(small):
            v = np.where(small, _series(theta2, _SERIES[name], terms), v)
        out.append(v)
    return tuple(out)


#: the series of all five coefficients to this many terms where every angle is below 1 rad
#: (truncation below t^24 / 25!, under 1e-25 relative)
_STACK_TERMS = 12
_STACK_SERIES = np.array(
    [[_SERIES[name](k) for name in "ABCDE"] for k in range(_STACK_TERMS)]
)  # (terms, 5)
_STACK_POWERS = np.arange(_STACK_TERMS)


def coefficients_stack(theta2: np.ndarray) -> np.ndarray:
    """A, B, C, D, E of :func:`_coefficients` for angles squared theta2 (K,) -> (5, K).

    Where every angle is below 1 rad (a Magnus step's rotation, usually) all five are the
    one power series, three numpy calls for the lot instead of about forty: the single-sample
    kinematics are bound by the number of calls, not by arithmetic.  Otherwise the closed
    forms of :func:`_coefficients`."""
    theta2 = np.asarray(theta2, dtype=float)
    if theta2.size and theta2.max() < 1.0:
        return (np.power.outer(-theta2, _STACK_POWERS) @ _STACK_SERIES).T
    return np.array(_coefficients(theta2, "ABCDE"))


def _qqt_map() -> tuple[np.ndarray, np.ndarray]:
    """4 q q^T (4 x 4, w-x-y-z) of a rotation matrix is affine in its nine entries: the
    (9, 16) matrix and the constant of that map."""
    L = np.zeros((3, 3, 4, 4))
    z0 = np.zeros((4, 4))
    z0[0, 0] = z0[1, 1] = z0[2, 2] = z0[3, 3] = 1.0
    for i in range(3):  # 1 + tr on the diagonal's first entry, 1 + 2 m_ii - tr on the rest
        L[i, i, 0, 0] = 1.0
        for j in range(3):
            L[j, j, i + 1, i + 1] = 2.0 * (i == j) - 1.0
    for a, (i, j) in enumerate(((2, 1), (0, 2), (1, 0))):  # 4 w x, 4 w y, 4 w z
        L[i, j, 0, a + 1] = L[i, j, a + 1, 0] = 1.0
        L[j, i, 0, a + 1] = L[j, i, a + 1, 0] = -1.0
    for a, b, (i, j) in ((1, 2, (0, 1)), (1, 3, (0, 2)), (2, 3, (1, 2))):  # 4 x y, ...
        L[i, j, a, b] = L[j, i, a, b] = L[i, j, b, a] = L[j, i, b, a] = 1.0
    return L.reshape(9, 16), z0.reshape(16)


_QQT, _QQT0 = _qqt_map()


def quaternions(R: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) -> unit quaternions (..., 4) w-x-y-z with w >= 0.

    Shepperd's method: 4 q q^T is affine in R's entries (one product with a fixed
    (9, 16) matrix); the row of its largest diagonal entry, over twice that entry's square
    root, is q.  Written here rather than scipy's ``Rotation.from_matrix`` (4x slower on a
    disk set, 126 against 32 us for 10, measured) because the live estimator and the env
    convert one disk set per sample or step."""
    lead = R.shape[:-2]
    Z = (R.reshape(-1, 9) @ _QQT + _QQT0).reshape(-1, 4, 4)
    n = Z.shape[0]
    k = np.argmax(Z.reshape(n, 16)[:, ::5], axis=1)  # the diagonal
    row = Z[np.arange(n), k]  # (n, 4) = 4 q_k q
    q = row / np.sqrt(np.maximum(row[np.arange(n), k], 1e-300))[:, None]
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    q /= np.sqrt(np.einsum("ni,ni->n", q, q))[:, None]
    return q.reshape(*lead, 4)


def exp_so3(w: np.ndarray) -> np.ndarray:
    """Rodrigues: ``(..., 3) -> (..., 3, 3)``."""
    w = np.asarray(w, dtype=float)
    W = hat3(w)
    A, B = _coefficients(np.sum(w * w, axis=-1), "AB")
    return np.eye(3) + A[..., None, None] * W + B[..., None, None] * (W @ W)


def exp_se3(xi: np.ndarray) -> np.ndarray:
    """Closed-form SE(3) exponential: ``(..., 6) [omega; v] -> (..., 4, 4)``.

    R = I + A w^ + B w^2 and V v = v + B w x v + C (w (w.v) - |w|^2 v), written per entry
    (hat(w)^2 = w w^T - |w|^2 I): this is the hot path of forward kinematics.
    """
    xi = np.asarray(xi, dtype=float)
    wx, wy, wz = xi[..., 0], xi[..., 1], xi[..., 2]
    vx, vy, vz = xi[..., 3], xi[..., 4], xi[..., 5]
    t2 = wx * wx + wy * wy + wz * wz
    A, B, C = _coefficients(t2, "ABC")
    Bxy, Bxz, Byz = B * wx * wy, B * wx * wz, B * wy * wz
    Ax, Ay, Az = A * wx, A * wy, A * wz
    out = np.zeros((*xi.shape[:-1], 4, 4))
    out[..., 0, 0] = 1 + B * (wx * wx - t2)
    out[..., 0, 1] = Bxy - Az
    out[..., 0, 2] = Bxz + Ay
    out[..., 1, 0] = Bxy + Az
    out[..., 1, 1] = 1 + B * (wy * wy - t2)
    out[..., 1, 2] = Byz - Ax
    out[..., 2, 0] = Bxz - Ay
    out[..., 2, 1] = Byz + Ax
    out[..., 2, 2] = 1 + B * (wz * wz - t2)
    wv = C * (wx * vx + wy * vy + wz * vz)
    k = 1 - C * t2
    out[..., 0, 3] = k * vx + B * (wy * vz - wz * vy) + wv * wx
    out[..., 1, 3] = k * vy + B * (wz * vx - wx * vz) + wv * wy
    out[..., 2, 3] = k * vz + B * (wx * vy - wy * vx) + wv * wz
    out[..., 3, 3] = 1.0
    return out


def left_jacobian_se3(xi: np.ndarray) -> np.ndarray:
    """SE(3) left Jacobian ``sum_k ad(xi)^k / (k+1)!`` in closed form: ``(..., 6) -> (..., 6, 6)``.

    Lower-left block is the standard ``Q(v, omega)`` series summed in closed form.
    """
    xi = np.asarray(xi, dtype=float)
    w, v = xi[..., :3], xi[..., 3:]
    W, V = hat3(w), hat3(v)
    B, C, D, E = _coefficients(np.sum(w * w, axis=-1), "BCDE")
    WV, VW = W @ V, V @ W
    WVW = WV @ W
    Q = (
        0.5 * V
        + C[..., None, None] * (WV + VW + WVW)
        + D[..., None, None] * (W @ WV + VW @ W - 3 * WVW)
        + E[..., None, None] * (WVW @ W + W @ WVW)
    )
    Jl = np.eye(3) + B[..., None, None] * W + C[..., None, None] * (W @ W)
    out = np.zeros((*xi.shape[:-1], 6, 6))
    out[..., :3, :3] = Jl
    out[..., 3:, 3:] = Jl
    out[..., 3:, :3] = Q
    return out


def dexp_se3(xi: np.ndarray) -> np.ndarray:
    """The paper's dexp (eq. 22), ``sum_k (-1)^k ad(xi)^k / (k+1)!``: ``(..., 6) -> (..., 6, 6)``.

    With it ``d/dc exp(Psi) = exp(Psi) (dexp(Psi) dPsi/dc)^`` (eq. 21); it is the SE(3) right
    Jacobian, equal to the left Jacobian at ``-xi``.
    """
    return left_jacobian_se3(-np.asarray(xi, dtype=float))


def dexp_series(xi: np.ndarray, terms: int = 30) -> np.ndarray:
    """Eq. 22 summed term by term (reference for tests): ``(..., 6) -> (..., 6, 6)``."""
    A = ad6(xi)
    out = np.zeros_like(A)
    term = np.broadcast_to(np.eye(6), A.shape).copy()
    fact = 1.0
    for k in range(terms):
        fact *= k + 1
        out += ((-1) ** k / fact) * term
        term = term @ A
    return out
