"""An independent reference for the backbone chain: a discrete-disk Kirchhoff rod.

Written for the joint-convergence tests without any code from ``models/`` (only numbers pass
in): a continuous, inextensible, unshearable rod (Kirchhoff) between rigid disks.  Per
interval between disks, in base-frame coordinates (arc length s, metres)::

    p' = R e3,   R' = R u^,   n' = -f,   m' = -p' x n
    u_xy = (R^T m)_xy / EI,   u_z = (R^T m)_z / GJ   (u_z = 0 for a torsionally stiff rod)

with n, m the internal force and moment (the distal part acting on the proximal part) and
f = mu g the rod's weight per length.  At disk k the pose (p, R) is continuous and (n, m)
jump by the disk's load: n(s_k-) = n(s_k+) + F_k, m(s_k-) = m(s_k+) + M_k, where F_k, M_k
(about p_k) are the disk's weight and the pulls of the lines that pass through it.  A line is
a polyline from hole to hole (hole r in the disk frame, at P = p_k + R_k r) under constant
tension T: every hole is pulled towards its neighbours, T (P_prev - P)/|.| + T (P_next -
P)/|.|.  Base: p(0) = 0, R(0) = I (holes of disk 0 are fixed in the base frame); free end:
n(L+) = m(L+) = 0.

Solved by multiple shooting: the unknowns are (p, rotation vector, n, m) at the start of every
interval; each interval is integrated by classical RK4 with a fixed number of steps (all
intervals, and every finite-difference perturbation of the Jacobian, as one numpy batch: RK4
is written out because scipy's ODE solvers integrate one trajectory at a time), and
``scipy.optimize.root`` solves the matching conditions.  Lengths are scaled by L, forces by
EI / L^2 and moments by EI / L.  Large loads are reached by load continuation.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import root
from scipy.spatial.transform import Rotation

NS = 18  # integrated state: p (3), R (9, row-major), n (3), m (3)
NU = 12  # unknowns per interval: p (3), rotation vector (3), n (3), m (3)


@dataclass
class Line:
    """A line's holes in order, ``(k, r)``: disk k (0 = the base plate) and the hole in that
    disk's frame (3,), m; ``tension`` in N."""

    holes: list[tuple[int, np.ndarray]]
    tension: float


@dataclass
class DiskRod:
    """The robot as numbers: ``disks`` (n,) arc positions (m, the last at ``length``),
    ``EI`` (N m^2), ``GJ`` (N m^2, None = torsionally stiff, u_z = 0), rod mass per length
    ``mu`` (kg/m), ``disk_mass`` (n,) kg with the centre of mass at the disk frame's origin,
    ``gravity`` (3,) m/s^2 in the base frame, ``tip_force`` (N) and ``tip_moment`` (N m) at
    the end disk's centre in fixed base-frame directions; ``steps`` RK4 steps per interval."""

    length: float
    disks: np.ndarray
    EI: float
    GJ: float | None
    mu: float = 0.0
    disk_mass: np.ndarray | None = None
    gravity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    tip_force: np.ndarray = field(default_factory=lambda: np.zeros(3))
    tip_moment: np.ndarray = field(default_factory=lambda: np.zeros(3))
    steps: int = 24

    def __post_init__(self) -> None:
        self.disks = np.asarray(self.disks, dtype=float)
        if abs(self.disks[-1] - self.length) > 1e-12 * self.length:
            raise ValueError("disks: the last disk must sit at the end, s = length")
        if self.disk_mass is None:
            self.disk_mass = np.zeros(len(self.disks))
        self.gravity = np.asarray(self.gravity, dtype=float)
        L = self.length
        self._F0 = self.EI / L**2
        self._f = self.mu * self.gravity * L / self._F0  # scaled weight per scaled length
        self._dtau = np.diff(np.concatenate([[0.0], self.disks])) / L  # (n,)

    # ------------------------------------------------------------------ integration
    def _rhs(self, Y: np.ndarray) -> np.ndarray:
        """d/ds~ of the state, components first: Y (18, ...).  Written out per component (a
        cross product and R u^ by hand) because numpy's cross/stack overhead dominated."""
        R = Y[3:12]  # R_ij at 3 i + j
        n0, n1, n2 = Y[12], Y[13], Y[14]
        m0, m1, m2 = Y[15], Y[16], Y[17]
        # u L = R^T m (moments in EI / L)
        u0 = R[0] * m0 + R[3] * m1 + R[6] * m2
        u1 = R[1] * m0 + R[4] * m1 + R[7] * m2
        if self.GJ is None:
            u2 = np.zeros_like(u0)
        else:
            u2 = (R[2] * m0 + R[5] * m1 + R[8] * m2) * (self.EI / self.GJ)
        out = np.empty_like(Y)
        t0, t1, t2 = R[2], R[5], R[8]  # p' = R e3
        out[0], out[1], out[2] = t0, t1, t2
        for i in range(3):  # row i of R u^ : (R_i1 u2 - R_i2 u1, R_i2 u0 - R_i0 u2, ...)
            r0, r1, r2 = R[3 * i], R[3 * i + 1], R[3 * i + 2]
            out[3 + 3 * i] = r1 * u2 - r2 * u1
            out[4 + 3 * i] = r2 * u0 - r0 * u2
            out[5 + 3 * i] = r0 * u1 - r1 * u0
        out[12:15] = -self._f.reshape((3,) + (1,) * (Y.ndim - 1))
        out[15] = -(t1 * n2 - t2 * n1)  # m' = -p' x n
        out[16] = -(t2 * n0 - t0 * n2)
        out[17] = -(t0 * n1 - t1 * n0)
        return out

    def _integrate(self, Y: np.ndarray) -> np.ndarray:
        """RK4 over every interval: Y (B, n, 18) at the interval starts -> ends."""
        Y = np.ascontiguousarray(np.moveaxis(Y, -1, 0))  # (18, B, n)
        h = self._dtau / self.steps  # (n,)
        for _ in range(self.steps):
            k1 = self._rhs(Y)
            k2 = self._rhs(Y + 0.5 * h * k1)
            k3 = self._rhs(Y + 0.5 * h * k2)
            k4 = self._rhs(Y + h * k3)
            Y = Y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return np.moveaxis(Y, 0, -1)

    # ------------------------------------------------------------------ matching
    def _loads(self, P: np.ndarray, R: np.ndarray, lines: list[Line], lam: float):
        """Scaled force and moment about p_k on disks 1..n, (B, n, 3) each; P (B, n + 1, 3),
        R (B, n + 1, 3, 3) the poses of disks 0..n (disk 0 the base)."""
        L = self.length
        F = np.zeros(P.shape)
        M = np.zeros(P.shape)
        F[:, 1:] += self.disk_mass[:, None] * self.gravity / self._F0
        F[:, -1] += lam * np.asarray(self.tip_force, dtype=float) / self._F0
        M[:, -1] += lam * np.asarray(self.tip_moment, dtype=float) / (self._F0 * L)
        for ln in lines:
            ks = np.array([k for k, _ in ln.holes])
            r = np.array([np.asarray(v, dtype=float) for _, v in ln.holes]) / L
            H = P[:, ks] + np.einsum("bhij,hj->bhi", R[:, ks], r)  # (B, h, 3)
            d = np.diff(H, axis=1)
            t = lam * ln.tension / self._F0 * d / np.linalg.norm(d, axis=-1, keepdims=True)
            pull = np.zeros(H.shape)
            pull[:, :-1] += t  # towards the next hole
            pull[:, 1:] -= t  # towards the previous one
            np.add.at(F, (slice(None), ks), pull)
            np.add.at(M, (slice(None), ks), np.cross(H - P[:, ks], pull))
        return F[:, 1:], M[:, 1:]

    def _start_states(self, Z: np.ndarray) -> np.ndarray:
        """Unknowns Z (B, n, 12) -> integrable states (B, n, 18)."""
        B, n, _ = Z.shape
        R = Rotation.from_rotvec(Z[..., 3:6].reshape(-1, 3)).as_matrix().reshape(B, n, 9)
        return np.concatenate([Z[..., 0:3], R, Z[..., 6:12]], axis=-1)

    def _residual(self, Z: np.ndarray, lines: list[Line], lam: float) -> np.ndarray:
        """Matching conditions (B, 12 n) for unknowns (B, 12 n)."""
        n = len(self.disks)
        B = Z.shape[0]
        Z = Z.reshape(B, n, NU)
        A = self._start_states(Z)
        E = self._integrate(A)
        Re = E[..., 3:12].reshape(B, n, 3, 3)
        P = np.concatenate([np.zeros((B, 1, 3)), E[..., 0:3]], axis=1)
        R = np.concatenate([np.broadcast_to(np.eye(3), (B, 1, 3, 3)), Re], axis=1)
        F, M = self._loads(P, R, lines, lam)
        Ra = A[..., 3:12].reshape(B, n, 3, 3)
        # rotation mismatch of interval k's end against interval k + 1's start
        mis = Rotation.from_matrix(
            (np.swapaxes(Ra[:, 1:], -1, -2) @ Re[:, :-1]).reshape(-1, 3, 3)
        ).as_rotvec()
        nxt_n = np.concatenate([A[:, 1:, 12:15], np.zeros((B, 1, 3))], axis=1)
        nxt_m = np.concatenate([A[:, 1:, 15:18], np.zeros((B, 1, 3))], axis=1)
        res = [
            Z[:, 0, 0:6],
            (E[:, :-1, 0:3] - A[:, 1:, 0:3]).reshape(B, -1),
            mis.reshape(B, -1),
            (E[..., 12:15] - nxt_n - F).reshape(B, -1),
            (E[..., 15:18] - nxt_m - M).reshape(B, -1),
        ]
        return np.concatenate(res, axis=1)

    def solve(self, lines: list[Line], load_steps: int = 1, tol: float = 1e-13) -> np.ndarray:
        """Static equilibrium under ``lines``: the disk frames (n, 4, 4) in the base frame, m.
        Load continuation in ``load_steps`` increments of the line tensions and the tip wrench
        (gravity at full weight throughout); RuntimeError if the matching conditions fail."""
        n = len(self.disks)
        s = np.concatenate([[0.0], self.disks[:-1]]) / self.length
        Z = np.zeros((n, NU))
        Z[:, 2] = s  # straight rod
        z = Z.ravel()
        eps = 1e-7
        for i in range(1, load_steps + 1):
            lam = i / load_steps

            def fun(x, lam=lam):
                return self._residual(x[None], lines, lam)[0]

            def jac(x, lam=lam):
                # forward differences, every column in one batch
                r = self._residual(np.vstack([x, x + eps * np.eye(x.size)]), lines, lam)
                return ((r[1:] - r[0]) / eps).T

            sol = root(fun, z, jac=jac, method="hybr", options={"xtol": tol})
            z = sol.x
            res = np.max(np.abs(self._residual(z[None], lines, lam)))
            if res > 1e-9:
                raise RuntimeError(
                    f"reference rod: matching failed at load {i}/{load_steps}: residual "
                    f"{res:.3g} ({sol.message})"
                )
        A = self._start_states(z.reshape(1, n, NU))
        E = self._integrate(A)[0]
        T = np.tile(np.eye(4), (n, 1, 1))
        T[:, :3, :3] = E[:, 3:12].reshape(n, 3, 3)
        T[:, :3, 3] = E[:, 0:3] * self.length
        self.residual = res
        return T
