"""The batched estimation pipeline against one solve per sample, the covariance against the
model's own, flagged readings, and the chi-square test of a redundant robot."""

from __future__ import annotations

import numpy as np

from tools.hardware.pipeline import (
    NON_FINITE_READING,
    OUT_OF_RANGE,
    SampleEstimator,
    estimate_recording,
)


def test_batched_equals_one_solve_per_sample(spec, playback):
    est = SampleEstimator(spec)
    Y = playback.Y[::7]
    e = estimate_recording(est, Y, chunk=9, stride=4)
    m = spec.sensing_model()
    assert e.converged.all()
    for i in (0, 5, len(Y) - 1):
        r = m.solve(Y[i])
        np.testing.assert_allclose(e.C[i], r.c, atol=1e-9)
        T = m.frames(r.c, spec.disk_positions)
        np.testing.assert_allclose(e.P[i], T[:, :3, 3], atol=1e-8)
        Rq = T[-1, :3, :3]
        w, x, y, z = e.Q[i, -1]
        R = np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ])  # fmt: skip
        np.testing.assert_allclose(R, Rq, atol=1e-8)
        # the std is the diagonal of the model's own position covariance
        cov = m.position_covariance(r.c, spec.disk_positions, spec.channel_noise())
        sd = np.sqrt(np.diagonal(cov, axis1=-2, axis2=-1))
        np.testing.assert_allclose(e.std[i], sd, rtol=1e-3, atol=1e-10)  # 8-step grid
    # the chunking does not change the answer
    e2 = estimate_recording(est, Y, chunk=1000, stride=1)
    np.testing.assert_allclose(e2.P, e.P, atol=1e-9)


def test_bad_readings_are_flagged_and_the_rest_go_on(spec, playback):
    est = SampleEstimator(spec)
    Y = playback.Y[:6].copy()
    Y[1, 2] = np.nan
    Y[3, 0] += 10.0  # ten metres longer: no robot does that
    e = est.estimate(Y)
    assert list(e.status[[1, 3]]) == [NON_FINITE_READING, OUT_OF_RANGE]
    assert not e.converged[[1, 3]].any() and np.isnan(e.P[[1, 3]]).all()
    assert e.converged[[0, 2, 4, 5]].all()


def test_stuck_channel_fails_the_chi_square_test(redundant, redundant_playback):
    est = SampleEstimator(redundant)
    Y = redundant_playback.Y[::5]
    e = est.estimate(Y)
    assert np.isfinite(e.pvalue).all() and e.converged.mean() > 0.9
    stuck = Y.copy()
    stuck[:, 1] = Y[0, 1] + 3e-3  # a seized encoder 3 mm from where it should read
    bad = est.estimate(stuck)
    # every one flagged: the chi-square test, or the residual far above any noise
    assert not bad.converged.any()
    assert set(bad.status) <= {"INCONSISTENT", "RESIDUAL"} and "INCONSISTENT" in set(bad.status)
