"""The virtual robot's statics against the closed form of a rod pulled by straight line runs.

A line runs straight from hole to hole, so the moment it puts on the backbone at arc length s
is that of its tension along the run that crosses s: M(s) = sum_i (P_i - x(s)) x (-T_i t_i),
P_i a hole of that run and t_i its direction (base to anchor). With gravity off and no tip
load a settled, massless-rod equilibrium has EI u(s) = M(s) at every joint. Mid-span the
backbone bows away from the runs by their sagitta (kappa l^2 / 8), so the moment arm and the
curvature rise between disks: the effect that leaves the hole-to-hole estimator's smooth
basis a few micrometres short on the tendons (docs/two_segment.md)."""

from __future__ import annotations

import numpy as np
import pytest
from stringsense.models import VirtualRobot, preset


def _line_moment_curvature(robot: VirtualRobot) -> tuple[np.ndarray, np.ndarray]:
    """(bending curvature magnitude at every joint from the line forces / EI, the simulated
    element curvature's), both (N,) 1/m."""
    spec, d = robot.spec, robot.data
    knots = np.concatenate([[0.0], spec.disks])
    tension = robot.tensions()
    runs = []
    for ln in spec.lines:
        t = tension.get(ln.name, 0.0)
        if t > 0:
            pts = robot.line_points(ln.name, frame="world")
            runs.append((t, pts, knots[: len(pts)]))
    ei = spec.rod.bending_rigidity
    pred = []
    for s in robot.info.joints_s:
        b, off = robot.body_at(float(s))
        R = d.xmat[b].reshape(3, 3)
        x = d.xpos[b] + R[:, 2] * off
        M = np.zeros(3)
        for t, pts, ks in runs:
            k = np.searchsorted(ks, s, side="right") - 1
            if k < len(pts) - 1:  # the run that crosses s
                e = pts[k + 1] - pts[k]
                M += np.cross(pts[k] - x, -t * e / np.linalg.norm(e))
        z = R[:, 2]
        pred.append(np.linalg.norm(M - z * (M @ z)) / ei)
    meas = np.linalg.norm(robot.element_curvature()[:, :2], axis=1)
    return np.array(pred), meas


@pytest.mark.parametrize(
    ("tensions", "least_rise"),
    [((0.0, 0.0, 0.0, 6.0, 6.0, 0.0), 1.03), ((4.0, 0.0, 0.0, 0.0, 2.0, 0.0), 1.02)],
)
def test_element_curvature_is_the_line_runs_moment_and_rises_mid_span(tensions, least_rise):
    """two_segment, gravity off: at every joint the simulated curvature is the straight runs'
    moment over EI to 1e-6 (Rao et al.'s case 4 N / 2 N among the tension sets), and within a
    span the curvature is lower at the disks than mid-span in every span, by 2-3 % or more
    in the most bent one (a smooth curvature basis has it constant)."""
    spec = preset("two_segment").replace(gravity=False)
    robot = VirtualRobot(spec)
    robot.actuate(tensions=np.array(tensions))
    robot.settle()
    pred, meas = _line_moment_curvature(robot)
    assert np.all(meas > 0.5)  # bent everywhere: a relative comparison means something
    np.testing.assert_allclose(meas, pred, rtol=1e-6)
    n = spec.segments[0].elements if spec.segments else spec.elements
    spans = meas.reshape(-1, n)  # one row per disk-to-disk span
    mid, ends = spans[:, n // 2 - 1 : n // 2 + 1].mean(1), spans[:, [0, -1]].mean(1)
    rise = mid / ends
    assert np.all(rise > 1.0), rise
    assert rise.max() > least_rise, rise
