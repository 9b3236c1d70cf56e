"""Pareto fronts of design scores (noise amplification against aliasing)."""

from __future__ import annotations

import numpy as np

__all__ = ["pareto_front"]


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
