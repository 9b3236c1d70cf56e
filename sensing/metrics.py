"""Error metrics between estimated and true poses (eq. 37, 49, 50), in SI.

:data:`POSE_METRICS` are the four a scenario reports per configuration and estimator, with
their SI units in :data:`METRIC_UNITS`; :func:`pose_errors` evaluates them.  Display units
(mm, deg, %) are :data:`models.units.DISPLAY`'s business, applied only when printing.
"""

from __future__ import annotations

import numpy as np


def position_error(p_true: np.ndarray, p_est: np.ndarray) -> np.ndarray:
    """||p_true - p_est||: (..., 3) -> (...), metres."""
    return np.linalg.norm(np.asarray(p_true, float) - np.asarray(p_est, float), axis=-1)


def position_error_percent(p_true: np.ndarray, p_est: np.ndarray, length: float) -> np.ndarray:
    """e_p of eq. 37: position error in % of the segment length L (m)."""
    return 100.0 * position_error(p_true, p_est) / float(length)


def angle_error(R_true: np.ndarray, R_est: np.ndarray) -> np.ndarray:
    """Geodesic angle of eq. 49, arccos((tr(R_true R_est^T) - 1) / 2): (..., 3, 3) -> (...), rad.

    Evaluated as atan2(|vee(skew)|, (tr - 1) / 2), which equals the arccos but keeps full
    precision near 0 and pi.
    """
    D = np.asarray(R_true, float) @ np.swapaxes(np.asarray(R_est, float), -1, -2)
    cos = (np.trace(D, axis1=-2, axis2=-1) - 1.0) / 2.0
    sk = np.stack(
        [D[..., 2, 1] - D[..., 1, 2], D[..., 0, 2] - D[..., 2, 0], D[..., 1, 0] - D[..., 0, 1]],
        axis=-1,
    )
    sin = np.linalg.norm(sk, axis=-1) / 2.0
    return np.arctan2(sin, cos)


def normalized_error(T_true: np.ndarray, T_est: np.ndarray, char_length: float) -> np.ndarray:
    """e_n of eq. 50, sqrt(||dp|| + c_l theta_e): (..., 4, 4) -> (...), sqrt(m)."""
    T_true, T_est = np.asarray(T_true, float), np.asarray(T_est, float)
    dp = position_error(T_true[..., :3, 3], T_est[..., :3, 3])
    th = angle_error(T_true[..., :3, :3], T_est[..., :3, :3])
    return np.sqrt(dp + float(char_length) * th)


#: position error at the end disk and at disk k (m), angle error at the end disk and at disk
#: k (rad); eq. 37 and eq. 49
POSE_METRICS = ("p_e(L)", "p_e(s_k)", "theta_e(L)", "theta_e(s_k)")
METRIC_UNITS = ("m", "m", "rad", "rad")


def pose_errors(frames: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """The :data:`POSE_METRICS` (..., 4) in SI of estimated frames against true ones, both
    (..., 2, 4, 4) at (s_k, L): disk k first, then the end disk."""
    frames, truth = np.asarray(frames, float), np.asarray(truth, float)
    pe = position_error(truth[..., :3, 3], frames[..., :3, 3])
    th = angle_error(truth[..., :3, :3], frames[..., :3, :3])
    return np.stack([pe[..., 1], pe[..., 0], th[..., 1], th[..., 0]], axis=-1)


def summarize(values: np.ndarray) -> dict[str, float]:
    """Mean and max, the paper's "mean (max)" cells."""
    v = np.asarray(values, dtype=float)
    return {"mean": float(np.mean(v)), "max": float(np.max(v)), "n": int(v.size)}
