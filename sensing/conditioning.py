"""Kinematic conditioning and the admissible workspace (Section III).

Noise amplification aleph (eq. 23) of J_lc and of the task Jacobian J_lxi (eq. 24-26, with the
characteristic length c_l), its global mean over admissible configurations (eq. 27-28), the
admissible set C_a (eq. 29) with the strain, disk-collision (eq. 30-33) and no-cusp
(eq. 14-15) constraints.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import brentq

if TYPE_CHECKING:  # the model is only passed in: conditioning sits below the estimator
    from .model import SensingModel


def noise_amplification_from_singular_values(sv: np.ndarray) -> np.ndarray | float:
    """sigma_min^2 / sigma_max (eq. 23) from singular values sv (..., k), largest first;
    0 for a zero matrix.  The one place the formula is written."""
    sv = np.asarray(sv, dtype=float)
    smax = sv[..., 0]
    out = np.where(smax > 0, sv[..., -1] ** 2 / np.where(smax > 0, smax, 1.0), 0.0)
    return out if out.ndim else float(out)


def noise_amplification(A: np.ndarray) -> np.ndarray | float:
    """Noise amplification index sigma_min^2 / sigma_max (eq. 23), batched: (..., r, k) -> (...)."""
    sv = np.linalg.svd(np.asarray(A, dtype=float), compute_uv=False)
    return noise_amplification_from_singular_values(sv)


def task_jacobian(J_xic: np.ndarray, J_lc: np.ndarray, char_length: float) -> np.ndarray:
    """J_lxi = (J_xic J_lc^+)^+ (eq. 25) with the angular rows of J_xic times c_l.

    J_xic (..., 6, m), J_lc (..., p, m) -> (..., p, 6).  ``char_length`` c_l in metres.
    """
    if not (np.isfinite(char_length) and char_length > 0):
        raise ValueError(f"char_length: must be > 0 m, got {char_length!r}")
    scale = np.array([char_length] * 3 + [1.0] * 3)
    Jx = J_xic * scale[:, None]
    return np.linalg.pinv(Jx @ np.linalg.pinv(J_lc))


def disk_collision_radius(subsegment: float, disk_height: float, disk_radius: float) -> float:
    """rho*: the radius of curvature at which neighbouring disks touch (eq. 32), metres.

    Solves 2 (rho - r_d) tan(L_s / (2 rho)) = h_d; needs h_d < L_s (disks leave a gap).
    """
    Ls, hd, rd = float(subsegment), float(disk_height), float(disk_radius)
    if not (Ls > 0 and rd > 0 and hd >= 0):
        raise ValueError("subsegment, disk_radius must be > 0 m and disk_height >= 0 m")
    if hd >= Ls:
        raise ValueError(
            f"disk_height: must be below the subsegment length {Ls:g} m, got {hd:g} m "
            "(the disks would touch when straight)"
        )

    def f(rho):
        return 2 * (rho - rd) * np.tan(Ls / (2 * rho)) - hd

    # f -> L_s - h_d > 0 as rho -> inf; bending (rho falling) first closes the gap at the
    # largest root, so walk down a geometric grid to the first sign change, then refine.
    floor = max(rd, Ls / np.pi) * (1 + 1e-9)  # rho > r_d and tan's argument below pi / 2
    hi = max(1e3 * Ls, 10 * floor)
    while True:
        lo = hi / 1.05
        if lo <= floor:
            raise ValueError(
                f"disk_height: disks of radius {rd:g} m and height {hd:g} m on {Ls:g} m "
                "subsegments never touch (eq. 32 has no root); omit the collision constraint"
            )
        if f(lo) <= 0:
            return float(brentq(f, lo, hi, xtol=1e-15, rtol=1e-14))
        hi = lo


@dataclass
class AdmissibleWorkspace:
    """The admissible set C_a = {c | f(c) <= 0} (eq. 29) with the paper's constraints.

    max_strain: eq. 30 with ``backbone_diameter`` (|u_j| <= eps_j / (d_b / 2)), per axis or one
    value; collision_radius: rho* of eq. 32 for eq. 33; subsegment_bend/subsegment_twist (rad)
    with ``disks`` (arc lengths): the integrated bend and twist of each subsegment (Section VI);
    the no-cusp constraint (eq. 14-15) is always enforced for the model's lines.
    """

    model: SensingModel
    max_strain: float | tuple[float, float, float] | None = None
    backbone_diameter: float | None = None
    collision_radius: float | None = None
    disks: np.ndarray | None = None
    subsegment_bend: float | None = None
    subsegment_twist: float | None = None
    samples_per_length: int = 64

    def __post_init__(self) -> None:
        L = self.model.length
        self._s = np.linspace(0.0, L, self.samples_per_length + 1)
        self._phi = self.model.basis.phi(self._s)  # (k, 3, m)
        if self.max_strain is not None and not (self.backbone_diameter or 0) > 0:
            raise ValueError("backbone_diameter: needed (> 0 m) with max_strain")
        if (self.subsegment_bend or self.subsegment_twist) and self.disks is None:
            raise ValueError("disks: needed with subsegment_bend / subsegment_twist")
        if self.disks is not None:
            d = np.concatenate([[0.0], np.sort(np.asarray(self.disks, dtype=float))])
            # per-subsegment integrals of Phi by Gauss-Legendre (exact for the polynomials)
            x, w = np.polynomial.legendre.leggauss(8)
            a, b = d[:-1, None], d[1:, None]
            nodes = a + (b - a) * (x + 1) / 2
            self._Iphi = np.einsum("nq,nqim->nim", (b - a) * w / 2, self.model.basis.phi(nodes))

    def constraint_values(self, c: np.ndarray) -> dict[str, np.ndarray]:
        """Each constraint's worst value, <= 0 when satisfied: c (..., m) -> dict of (...)."""
        c = np.asarray(c, dtype=float)
        u = np.einsum("kim,...m->...ki", self._phi, c)
        out = {"cusp": -self.model.cusp_margin(c)}
        if self.max_strain is not None:
            eps = np.broadcast_to(np.asarray(self.max_strain, dtype=float), (3,))
            lim = eps / (self.backbone_diameter / 2)
            out["strain"] = (np.abs(u) / lim).max(axis=(-1, -2)) - 1.0
        if self.collision_radius is not None:
            out["collision"] = (
                np.linalg.norm(u[..., :2], axis=-1).max(axis=-1) * float(self.collision_radius)
                - 1.0
            )
        if self.disks is not None and (self.subsegment_bend or self.subsegment_twist):
            ang = np.einsum("nim,...m->...ni", self._Iphi, c)
            if self.subsegment_bend:
                bend = np.linalg.norm(ang[..., :2], axis=-1).max(axis=-1)
                out["bend"] = bend / self.subsegment_bend - 1.0
            if self.subsegment_twist:
                out["twist"] = np.abs(ang[..., 2]).max(axis=-1) / self.subsegment_twist - 1.0
        return out

    def contains(self, c: np.ndarray) -> np.ndarray:
        """True where every constraint holds: (..., m) -> (...) bool."""
        vals = self.constraint_values(c)
        ok = np.ones(np.shape(c)[:-1], dtype=bool)
        for k, v in vals.items():
            ok &= v < 0 if k == "cusp" else v <= 0
        return ok

    def sample(
        self, n: int, rng: np.random.Generator, box: float | np.ndarray, max_draws: int = 200
    ) -> np.ndarray:
        """n admissible configurations by rejection from the box |c_i| <= box (1/m): (n, m)."""
        box = np.broadcast_to(np.asarray(box, dtype=float), (self.model.m,))
        kept, total = [], 0
        for _ in range(max_draws):
            cand = rng.uniform(-1, 1, size=(max(4 * n, 256), self.model.m)) * box
            ok = cand[self.contains(cand)]
            kept.append(ok)
            total += len(ok)
            if total >= n:
                return np.concatenate(kept)[:n]
        raise RuntimeError(
            f"sample: only {total} of {n} admissible configurations found; shrink the box"
        )


def global_noise_amplification(
    model: SensingModel, configs: np.ndarray, s: float, char_length: float
) -> dict[str, float]:
    """aleph_g (eq. 28) of J_lc and of J_lxi(s) over sampled admissible configurations.

    configs (j, m) -> {"J_lc": mean aleph(J_lc), "J_lxi": mean aleph(J_lxi(s))}.
    """
    configs = np.asarray(configs, dtype=float)
    Jlc = model.measurement_jacobian(configs)  # (j, n, m)
    Jxi = model.frames_and_jacobian(configs, np.array([s]))[1][:, 0]  # (j, 6, m)
    Jlx = task_jacobian(Jxi, Jlc, char_length)
    return {
        "J_lc": float(np.mean(noise_amplification(Jlc))),
        "J_lxi": float(np.mean(noise_amplification(Jlx))),
    }
