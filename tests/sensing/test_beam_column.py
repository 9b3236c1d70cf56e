"""sensing.beam_column: the span shortening against an independent integration of the beam
column's curvature, against the virtual robot, the fixed point's status, and bad inputs."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from stringsense.models import VirtualRobot, preset
from stringsense.models.presets import PRESETS
from stringsense.sensing.beam_column import SpanShortening
from stringsense.sensing.estimation import SolveStatus
from stringsense.tools.scenarios.estimators import EstimatorSpec, span_shortening


def _chord_deficit(u_bar: float, p_over_ei: float, ell: float) -> float:
    """Arc of the mean curvature's chord minus the chord of the beam column's curvature
    u(w) = u_bar (1 + p_over_ei (ell^2 / 12 - w^2) / 2) over one span (a planar curve
    integrated by an ODE solver, independent of the closed form)."""

    def rhs(s, y):  # y = (theta, x, z); w = s - ell / 2
        w = s - ell / 2
        u = u_bar * (1 + p_over_ei * (ell**2 / 12 - w**2) / 2)
        return [u, np.sin(y[0]), np.cos(y[0])]

    sol = solve_ivp(rhs, (0, ell), [0.0, 0.0, 0.0], rtol=1e-13, atol=1e-16)
    chord = np.hypot(sol.y[1, -1], sol.y[2, -1])
    th = u_bar * ell
    return 2 * np.sin(th / 2) / u_bar - chord


@pytest.mark.parametrize(
    ("u_bar", "p", "ei"), [(6.13, 14.4, 0.01018), (2.0, 5.0, 0.01), (10.0, 30.0, 0.05)]
)
def test_shortening_is_the_integrated_beam_column_chord_deficit(u_bar, p, ei):
    """Delta = u^2 P l^5 / (720 EI) (the module's closed form) is the chord deficit of the
    curvature profile it stands for, integrated as an ODE, to 1 % (first order in P / EI)."""
    spec = preset("two_segment")
    model = spec.sensing_model(length_model="discrete")
    sh = SpanShortening.of(model, ei)
    ell = float(np.diff(sh.knots)[0])
    # a constant curvature u_bar about x on every span, the given tension on every line
    s = np.linspace(0, model.length, 400)
    target = np.zeros((s.size, 3))
    target[:, 0] = u_bar
    c = np.linalg.lstsq(model.basis.phi(s).reshape(-1, model.m), target.ravel(), rcond=None)[0]
    t = np.zeros(len(model.lines))
    t[0] = p  # tendon1 alone crosses the first 10 spans
    delta = sh.shortening(c, t)
    assert delta[:10] == pytest.approx(_chord_deficit(u_bar, p / ei, ell), rel=1e-2)
    assert np.all(delta[10:] == 0)  # no tension crosses segment 2


def test_two_segment_tendon_bend_exact_lengths_fit_better_with_the_span_shortening():
    """On the virtual robot (gravity off, two distal tendons at 6 N, 14 elements), exact
    lengths leave the plain hole-to-hole solve a chi-square (non-centrality) that the span
    shortening with the actuators' tensions cuts by more than 4x (measured 7.8x; the rest is
    the chain's own second-order error), and its end disk is nearer the simulated one."""
    spec = PRESETS["two_segment"](14).replace(gravity=False)
    robot = VirtualRobot(spec)
    robot.actuate(tensions=np.array([0.0, 0.0, 0.0, 6.0, 6.0, 0.0]))
    robot.settle()
    model = spec.sensing_model(length_model="discrete")
    sh = span_shortening(spec, model)
    y = robot.true_channels()
    ten = robot.tensions()
    t = np.array([ten.get(ln.name, 0.0) for ln in model.lines])
    plain, fixed = model.solve(y), sh.solve(y, t)
    assert plain.converged and fixed.converged
    assert fixed.chi2 < plain.chi2 / 4, (plain.chi2, fixed.chi2)
    # and the end disk comes nearer the simulated one (measured 353 -> 292 um)
    tip = robot.disk_poses()[-1][:3, 3]

    def tip_error(r) -> float:
        return float(np.linalg.norm(model.frames(r.c, np.array([model.length]))[0, :3, 3] - tip))

    assert tip_error(fixed) < tip_error(plain)


def test_a_fixed_point_not_reached_says_so_and_exact_shortened_readings_give_c():
    spec = preset("two_segment")
    model = spec.sensing_model(length_model="discrete")
    sh = SpanShortening.of(model, spec.segment_list()[0].bending_rigidity)
    t = np.full(len(model.lines), 3.0)
    c = np.zeros(model.m)
    c[0] = 3.0
    y = model.measure(c) - sh.channel_shortening(c, t)
    r = sh.solve(y, t, max_solves=1)  # one solve cannot show a fixed point
    assert not r.converged and r.status is SolveStatus.MAX_ITER
    assert "no fixed point within 1 solves" in r.message
    r = sh.solve(y, t)
    assert r.converged
    # the exact answer of shortened readings, to the fixed point's tolerance (a hundredth of
    # the channels' noise in the readings)
    np.testing.assert_allclose(r.c, c, atol=1e-5)
    fit = model.measure(r.c) - sh.channel_shortening(r.c, t) - y
    assert np.abs(fit).max() < 0.02 * np.min(model.noise)
    with pytest.raises(ValueError, match="measured: non-finite"):  # the model's own check
        sh.solve(np.full(model.n_channels, np.nan), t)


def test_bad_inputs_name_the_field():
    spec = preset("two_segment")
    cont = spec.sensing_model(length_model="continuous")
    with pytest.raises(ValueError, match="hole-to-hole model's"):
        SpanShortening.of(cont, 0.01)
    disc = spec.sensing_model(length_model="discrete")
    with pytest.raises(ValueError, match="rigidity: EI of every span"):
        SpanShortening.of(disc, 0.0)
    sh = SpanShortening.of(disc, 0.01)
    with pytest.raises(ValueError, match="line_tension: one tension per line"):
        sh.shortening(np.zeros(disc.m), [1.0, 2.0])
    with pytest.raises(ValueError, match=r"line_tension: finite and >= 0 N"):
        sh.shortening(np.zeros(disc.m), np.full(len(disc.lines), -1.0))
    y, t = disc.measure(np.zeros(disc.m)), np.zeros(len(disc.lines))
    with pytest.raises(ValueError, match="tol: must be finite and > 0 m"):
        sh.solve(y, t, tol=0.0)
    with pytest.raises(ValueError, match="max_solves: an integer >= 1"):
        sh.solve(y, t, max_solves=0)
    with pytest.raises(ValueError, match="span_shortening: the hole-to-hole model"):
        EstimatorSpec("x", "x", span_shortening=True)
    with pytest.raises(ValueError, match="span_shortening: true or false"):
        EstimatorSpec("x", "x", length_model="discrete", span_shortening="yes")
    bellows = preset("bellows")
    with pytest.raises(ValueError, match="known in tension mode; bellows is capstan-driven"):
        span_shortening(bellows, bellows.sensing_model(length_model="discrete"))
