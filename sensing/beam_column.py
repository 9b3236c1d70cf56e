"""The lines' beam-column shortening of each disk-to-disk span, for the hole-to-hole model.

A line runs straight from hole to hole, so between two disks every line that crosses the span
presses it along the chord with its tension, in sum P_j, while the backbone bows away from
the chord by its sagitta: the moment arm, and the curvature with it, rises mid-span (a beam
column). With w the arc length from mid-span and u_bar the span's mean curvature,

    u(w) = u_bar (1 + (P_j / EI_j) (l_j^2 / 12 - w^2) / 2)       (first order in P_j / EI_j),

and disk to disk the span is shorter than the arc of its mean curvature by

    Delta_j = |u_bar_j|^2 P_j l_j^5 / (720 EI_j),                             (the shortening)

every line crossing it by as much (its runs lie along the chord to first order). The paper's
kinematics (a smooth curvature on an inextensible backbone) has no such term; the virtual
robot has it exactly (``tests/models/test_tendon_runs.py``). On two_segment's 0.4 m tendons
at 6 N it is 4.9 um, half a sigma of the encoders (docs/two_segment.md).

The tensions must be known: in tension mode the commanded ones and the strings' preloads.
:class:`SpanShortening` adds Delta, taken at the current answer, to the readings and solves
again until Delta moves the readings by under a hundredth of their noise (a fixed point:
Delta is micrometres, so one or two extra solves from a warm start), so that the status, the
chi-square test and the warm starts are the model's own. The test leaves out dDelta/dc
in its Jacobian, smaller than J's entries by Delta / (u r L) ~ 1e-4.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .estimation import SolveResult, SolveStatus
from .model import SensingModel

__all__ = ["SpanShortening"]

_NODES = 6  # Gauss-Legendre nodes per span for its mean curvature (exact to degree 11)


@dataclasses.dataclass(frozen=True)
class SpanShortening:
    """The shortening of every span of ``model`` (a hole-to-hole model) for given line
    tensions. ``knots`` (k + 1,) m: the base and the disks' arc lengths; ``rigidity`` (k,)
    N m^2: EI of each span; ``crossing`` (n, k): channel n's weight on span j's shortening
    (its lines' weights summed over the lines that cross the span); ``line_crossing`` (p, k):
    which lines cross which span (the tensions' sum)."""

    model: SensingModel
    knots: np.ndarray
    rigidity: np.ndarray
    crossing: np.ndarray
    line_crossing: np.ndarray
    mean_phi: np.ndarray  # (k, 2, m): the span-mean of the bending rows of Phi

    @classmethod
    def of(cls, model: SensingModel, rigidity) -> SpanShortening:
        """For a hole-to-hole ``model``; ``rigidity``: EI (N m^2), one per span or one for
        all (> 0 and finite)."""
        if model.length_model != "discrete":
            raise ValueError(
                f"model: the span shortening is the hole-to-hole model's (length_model "
                f"'discrete'), got {model.length_model!r}"
            )
        knots = np.concatenate([[0.0], np.unique(np.asarray(model.holes, dtype=float))])
        k = knots.size - 1
        ei = np.broadcast_to(np.asarray(rigidity, dtype=float), (k,)).copy()
        if not np.all(np.isfinite(ei) & (ei > 0)):
            raise ValueError(f"rigidity: EI of every span must be finite and > 0 N m^2, got {ei}")
        ends = np.array([ln.interval(model.length)[1] for ln in model.lines])  # anchors
        starts = np.array([ln.interval(model.length)[0] for ln in model.lines])
        tol = 1e-9 * model.length
        line_crossing = (
            (starts[:, None] <= knots[None, :-1] + tol) & (ends[:, None] >= knots[None, 1:] - tol)
        ).astype(float)
        g, w = np.polynomial.legendre.leggauss(_NODES)
        ell = np.diff(knots)
        s = knots[:-1, None] + (g[None, :] + 1) / 2 * ell[:, None]  # (k, nodes)
        phi = model.basis.phi(s.ravel()).reshape(k, _NODES, 3, model.m)[:, :, :2]
        mean_phi = np.einsum("q,kqim->kim", w / 2, phi)
        # channels are fixed weights on the lengths (minus a constant): the same weights
        # apply to the lengths' shortening
        crossing = (model.channels_from_lengths(line_crossing.T) + model.channel_offset).T
        return cls(model, knots, ei, crossing, line_crossing, mean_phi)

    def span_load(self, line_tension) -> np.ndarray:
        """P_j (k,) N: the tensions (p,) N of the model's lines summed over each span."""
        t = np.asarray(line_tension, dtype=float)
        if t.shape != (len(self.model.lines),):
            raise ValueError(
                f"line_tension: one tension per line of the model ({len(self.model.lines)}, "
                f"in its order), got shape {t.shape}"
            )
        if not np.all(np.isfinite(t) & (t >= 0)):
            raise ValueError(f"line_tension: finite and >= 0 N, got {t}")
        return t @ self.line_crossing

    def shortening(self, c: np.ndarray, line_tension) -> np.ndarray:
        """Delta_j (k,) m of every span (the shortening above) at coefficients c (m,)."""
        return self._shortening(c, self.span_load(line_tension))

    def channel_shortening(self, c: np.ndarray, line_tension) -> np.ndarray:
        """How much shorter (n,) m every channel reads than the model's smooth backbone."""
        return self.crossing @ self.shortening(c, line_tension)

    def _shortening(self, c: np.ndarray, load: np.ndarray) -> np.ndarray:
        """Delta_j (k,) m from the span loads P_j (k,) N (checked by :meth:`span_load`)."""
        ub = self.mean_phi @ np.asarray(c, dtype=float)  # (k, 2) 1/m
        ell = np.diff(self.knots)
        return (ub**2).sum(1) * load * ell**5 / (720 * self.rigidity)

    def solve(
        self,
        measured: np.ndarray,
        line_tension,
        c0: np.ndarray | None = None,
        *,
        max_solves: int = 6,
        tol: float | None = None,
    ) -> SolveResult:
        """The model's solve of ``measured`` (n,) m with every channel's shortening added
        back, the shortening taken at the previous answer (first at ``c0``, the warm start),
        until it changes the readings by less than ``tol`` (m; default a hundredth of the
        smallest channel noise, or 1 nm without a noise model): then the answer is the
        model's own solve of readings corrected at that answer. A fixed point not reached in
        ``max_solves`` solves is ``MAX_ITER``, not converged."""
        y = np.asarray(measured, dtype=float)
        if tol is None:
            noise = self.model.noise
            tol = 1e-9 if noise is None else 0.01 * float(np.min(noise))
        if not (np.isfinite(tol) and tol > 0):
            raise ValueError(f"tol: must be finite and > 0 m, got {tol!r}")
        if isinstance(max_solves, bool) or not isinstance(max_solves, int) or max_solves < 1:
            raise ValueError(f"max_solves: an integer >= 1, got {max_solves!r}")
        load = self.span_load(line_tension)  # checked and summed once per solve
        corr = (
            np.zeros(self.model.n_channels)
            if c0 is None
            else self.crossing @ self._shortening(c0, load)
        )
        for _ in range(max_solves):
            r = self.model.solve(y + corr, c0=c0)
            if not r.converged:
                return r
            new = self.crossing @ self._shortening(r.c, load)
            if float(np.max(np.abs(new - corr))) < tol:
                return r
            corr, c0 = new, r.c
        return dataclasses.replace(
            r,
            converged=False,
            status=SolveStatus.MAX_ITER,
            message=f"span shortening: no fixed point within {max_solves} solves",
        )
