"""Routing design (sensing.design) against independent truth: per-design SensingModels,
task_jacobian, scipy quad, the paper's Table I and Section V counts."""

import itertools

import numpy as np
import pytest
from scipy.integrate import quad

from sensing import (
    AdmissibleWorkspace,
    ChebyshevBasis,
    ConstantPitch,
    Helical,
    SensingModel,
    String,
    noise_amplification,
)
from sensing.design import (
    DesignSpace,
    RoutingFamily,
    alias_bank,
    fit_curvature,
    pareto_front,
    piecewise_lengths,
    planar_aleph,
    planar_design,
    planar_jacobian,
    planar_peaks,
    score_aliasing,
    score_noise,
    score_noise_loop,
    solve_designs,
)
from sensing.paper import (
    BELLOWS_LENGTH,
    ROUTINGS,
    STRING_ANGLES,
    bellows_segment,
    helical_segment,
    helical_twist_rate,
)

from .test_conditioning import TABLE_I

L_H = 0.293


def _helical_space(anchors=(3, 6, 10), orders=(3, 3, 2)):
    tendons = [ln for ln in helical_segment().lines if ln.role == "tendon"]
    fam = RoutingFamily(
        angles=tuple(np.deg2rad(STRING_ANGLES)),
        anchors=tuple(L_H * k / 10 for k in anchors),
        radii=(0.03,),
        twist_rates=(helical_twist_rate(1),),
        senses=(1, -1),
    )
    return DesignSpace(ChebyshevBasis(L_H, orders), fam, tendons)


def _configs(model, n, seed=0):
    ws = AdmissibleWorkspace(
        model,
        disks=L_H / 10 * np.arange(1, 11),
        subsegment_bend=np.deg2rad(10),
        subsegment_twist=np.deg2rad(7.5),
    )
    return ws.sample(n, np.random.default_rng(seed), box=np.r_[[6.0] * 6, [4.5] * 2])


def test_enumeration_counts_numbering_and_models():
    sp = _helical_space()
    assert sp.n_designs == 2 * 3**4
    assert len(sp.candidate_lines()) == 2 * 4 * 3
    tab = sp.table()
    # every (twist, anchors) combination exactly once
    keys = {
        (tab["twist_rate"][d], *(tab[f"anchor{i}"][d] for i in range(1, 5)))
        for d in range(sp.n_designs)
    }
    assert len(keys) == sp.n_designs
    # design 0 and the last one; the model's strings carry the table's parameters
    d = sp.n_designs - 1
    m = sp.model(d)
    strings = [ln for ln in m.lines if ln.role == "string"]
    assert [ln.anchor for ln in strings] == [tab[f"anchor{i}"][d] for i in range(1, 5)]
    assert all(isinstance(ln.path, Helical) for ln in strings)
    assert strings[0].path.twist_rate == pytest.approx(tab["twist_rate"][d])
    assert tab["twist_rate"][0] == -tab["twist_rate"][d]
    # a design equal to the paper's helical segment
    ref = helical_segment((3, 6, 10, 10))
    idx = [i for i in range(sp.n_designs) if tab["twist_rate"][i] > 0]
    dd = next(
        i
        for i in idx
        if [round(tab[f"anchor{k}"][i] / (L_H / 10)) for k in range(1, 5)] == [3, 6, 10, 10]
    )
    c = np.random.default_rng(1).normal(size=8)
    ours = sp.model(dd)
    order = [4, 5, 6, 7, 0, 1, 2, 3]  # ref: tendons first, channels in line order
    assert np.allclose(ours.measure(c), ref.measure(c)[order], atol=1e-13)


def test_fast_noise_scores_equal_per_design_models_and_task_jacobian():
    sp = _helical_space()
    C = _configs(sp.bank_model(), 6)
    s = [L_H, 0.4 * L_H]
    sc = score_noise(sp, C, s, 0.0375, chunk_size=37)
    designs = [0, 17, 80, 161]
    ref = score_noise_loop(sp, C, s, 0.0375, designs)
    assert np.allclose(sc.aleph_g_Jlc[designs], ref["aleph_g_Jlc"], rtol=1e-10)
    ok = ~sc.singular[designs]
    assert ok.any()
    assert np.allclose(sc.aleph_g_Jlxi[designs][ok], ref["aleph_g_Jlxi"][ok], rtol=1e-8)
    # chunking does not change anything
    sc2 = score_noise(sp, C, s, 0.0375, chunk_size=1000)
    assert np.array_equal(sc.aleph_g_Jlxi, sc2.aleph_g_Jlxi, equal_nan=True)


def test_non_square_path_uses_task_jacobian():
    # 2 strings + 4 tendons with only 4 modes: n = 6 > m = 4 (least squares, eq. 16)
    tendons = [ln for ln in helical_segment().lines if ln.role == "tendon"]
    fam = RoutingFamily(angles=(0.5, 2.0), anchors=(0.1, 0.2, 0.293), radii=(0.03,))
    sp = DesignSpace(ChebyshevBasis(L_H, (2, 2, 0)), fam, tendons)
    C = np.random.default_rng(0).normal(size=(5, 4))
    sc = score_noise(sp, C, [L_H], 0.0375)
    ref = score_noise_loop(sp, C, [L_H], 0.0375, range(sp.n_designs))
    assert np.allclose(sc.aleph_g_Jlxi[:, 0], ref["aleph_g_Jlxi"][:, 0], rtol=1e-8)


def _bellows_space():
    seg = bellows_segment()
    tendons = [ln for ln in seg.lines if ln.role == "tendon"]
    from sensing.model import Channel

    chans = [
        Channel(tuple((i - 4, w) for i, w in ch.weights), ch.relative, ch.name)
        for ch in seg.channels[4:]
    ]
    L = BELLOWS_LENGTH
    fam = RoutingFamily(
        angles=tuple(np.deg2rad(STRING_ANGLES)),
        anchors=tuple(L * k / 6 for k in range(1, 6)),
        radii=(0.0652,),
        mount="end",
    )
    return DesignSpace(ChebyshevBasis(L, (3, 3, 0)), fam, tendons, chans)


def test_bellows_singular_filter_counts_225_and_keeps_the_optimal_routings():
    sp = _bellows_space()
    C = np.zeros((1, 6))
    sc = score_noise(sp, C, [BELLOWS_LENGTH], 0.0652, epsilon=1e-7)
    assert sp.n_designs == 625
    assert int(sc.singular.sum()) == 225
    # independent truth: the rank of each design's own SensingModel (test_conditioning's way)
    rank_def = [
        np.linalg.matrix_rank(bellows_segment(d).measurement_jacobian(np.zeros(6))) < 6
        for d in itertools.product(range(1, 6), repeat=4)
    ]
    assert np.array_equal(sc.singular, np.array(rank_def))
    for d in ROUTINGS.values():
        assert not sc.singular[np.ravel_multi_index(tuple(x - 1 for x in d), (5,) * 4)]
    # a filter that passes everything must be able to fail: a huge epsilon rejects all
    hi = score_noise(sp, C, [BELLOWS_LENGTH], 0.0652, epsilon=1.0)
    assert hi.singular.all()
    with pytest.raises(ValueError, match="every design is singular"):
        hi.best()


@pytest.mark.parametrize("eps", [0.0, -1e-3, float("nan")])
def test_bad_epsilon_names_the_option(eps):
    sp = _bellows_space()
    with pytest.raises(ValueError, match="epsilon"):
        score_noise(sp, np.zeros((1, 6)), [0.3], 0.0652, epsilon=eps)


def test_bad_inputs_name_the_field():
    with pytest.raises(ValueError, match=r"anchors\[0\]: no candidates"):
        RoutingFamily(angles=(0.0,), anchors=(), radii=(0.03,))
    with pytest.raises(ValueError, match="radii"):
        RoutingFamily(angles=(0.0,), anchors=(0.1,), radii=(0.0,))
    fam = RoutingFamily(angles=(0.0,), anchors=(0.5,), radii=(0.03,))
    with pytest.raises(ValueError, match="off the segment"):
        DesignSpace(ChebyshevBasis(0.3, (1, 0, 0)), fam)
    sp = _helical_space()
    with pytest.raises(ValueError, match="target arc lengths"):
        score_noise(sp, np.zeros((1, 8)), [0.5], 0.0375)
    with pytest.raises(ValueError, match="char_length"):
        score_noise(sp, np.zeros((1, 8)), [0.2], 0.0)


def test_piecewise_lengths_against_quad_and_fit_is_exact_in_basis():
    rng = np.random.default_rng(3)
    b = np.linspace(0, L_H, 11)
    u = rng.normal(scale=2.0, size=(10, 3))
    ln = String(Helical(0.03, 10.0, 0.3), 0.2)

    def integrand(s):
        e = min(int(s / (L_H / 10)), 9)
        r, dr = ln.path.r(np.array(s)), ln.path.dr(np.array(s))
        wp = np.cross(u[e], r) + dr + np.array([0, 0, 1.0])
        return np.linalg.norm(wp)

    exact = sum(quad(integrand, a, min(c, 0.2))[0] for a, c in itertools.pairwise(b) if a < 0.2)
    got = piecewise_lengths([ln], b, u, L_H)
    assert got.shape == (1,)
    assert abs(got[0] - exact) < 1e-12
    # a curvature that the basis holds exactly is fitted exactly (fine elements)
    basis = ChebyshevBasis(L_H, (1, 1, 1))  # constant curvature per axis
    c = np.array([1.5, -2.0, 0.7])
    assert np.allclose(fit_curvature(basis, b, np.broadcast_to(c, (10, 3))), c)


def test_batched_aliasing_solve_equals_sensing_model_solve():
    """Exact lengths of a shape outside the basis: the batched Gauss-Newton over designs and
    shapes gives SensingModel.solve's answer for each design."""
    sp = _helical_space(anchors=(4, 10))
    basis = sp.basis
    b = np.linspace(0, L_H, 51)
    mid = 0.5 * (b[1:] + b[:-1])
    C = _configs(sp.bank_model(), 3, seed=2)
    u = np.einsum("eim,bm->bei", basis.phi(mid), C)
    u[:, mid < 0.7 * L_H, :2] += 0.5  # a step the basis cannot hold
    truth = SensingModel(basis, sp.fixed_lines).frames(C, np.array([L_H]))
    bank = alias_bank(sp, b, u, truth, [L_H])
    ok = ~score_noise(sp, C, [L_H], 0.0375).singular
    designs = np.flatnonzero(ok)[[0, 5, -1]]
    c, conv = solve_designs(bank, sp.line_index(designs))
    assert conv.all()
    for k, d in enumerate(designs):
        m = sp.model(int(d))
        ell = piecewise_lengths(m.lines, b, u, L_H)
        for j in range(len(C)):
            r = m.solve(m.channels_from_lengths(ell[j]), c0=bank.c0[j])
            assert r.converged
            assert np.allclose(c[k, j], r.c, atol=1e-9)
    al = score_aliasing(sp, bank, designs, chunk_size=2)
    T = np.stack([sp.model(int(d)).frames(c[k], np.array([L_H])) for k, d in enumerate(designs)])
    pe = 1e3 * np.linalg.norm(T[..., :3, 3] - truth[None, ..., :3, 3], axis=-1)
    assert np.allclose(al["p_mean"], pe.mean(axis=1))
    assert (al["p_mean"] > 0.01).all()  # the step aliases: the score can fail


def test_pareto_front():
    a = np.array([1.0, 2.0, 3.0, 2.5, np.nan])
    b = np.array([3.0, 2.0, 1.0, 2.5, 0.0])
    assert pareto_front(a, b).tolist() == [0, 1, 2]


# ----------------------------------------------------------------------------- planar
def test_planar_closed_form_equals_sensing_model():
    r = np.array([0.1, -0.2, 0.25])
    s = np.array([0.3, 0.8, 1.0])
    lines = [String(ConstantPitch(ri, 0.0), si) for ri, si in zip(r, s, strict=True)]
    m = SensingModel(ChebyshevBasis(1.0, (0, 3, 0)), lines)
    assert np.allclose(planar_jacobian(r, s), m.length_jacobian(np.zeros(3)), atol=1e-14)


def test_table_I_local_maxima():
    """Table I: our maxima of aleph(J_lc) within 0.001 of the paper's anchors and 1 % of its
    values, except row 1-2 (r = 0.1, -0.1): the paper's (0.772, 0.204) is 0.005 from the
    true maximum (0.777, 0.208), where aleph is higher than at the paper's point."""
    for r1, r2 in [(0.1, -0.1), (0.1, -0.2), (0.2, -0.1), (0.2, -0.2)]:
        peaks = planar_peaks(r1, r2, grid=61)
        assert len(peaks) == 2
        rows = [row for row in TABLE_I if row[:2] == (r1, r2)]
        for s1, s2, a in peaks:
            row = min(rows, key=lambda t: abs(t[2] - s1) + abs(t[3] - s2))
            tol = 0.006 if (r1, r2) == (0.1, -0.1) else 0.001
            assert abs(s1 - row[2]) < tol and abs(s2 - row[3]) < tol, (s1, s2, row)
            assert abs(a * 1e3 - row[4]) < 0.01 * row[4]
            paper_point = planar_aleph(np.array([r1, r2, 0.25]), np.array([row[2], row[3], 1]))
            assert a >= paper_point - 1e-15


def test_planar_design_eq36_is_a_local_optimum_on_its_disks():
    design = planar_design(3, 0.3, 30)
    assert design[0] == (0.075, 0.3)
    r = np.array([d[0] for d in design]) / 0.3
    s = np.array([d[1] for d in design]) / 0.3
    a = planar_aleph(r, s)
    assert a > planar_aleph(r, np.array([1.0, 1 / 3, 2 / 3]))  # beats even spacing
    # no neighbouring disk choice does better
    for i in (1, 2):
        for step in (-1, 1):
            s2 = s.copy()
            s2[i] += step / 30
            assert planar_aleph(r, s2) <= a + 1e-15
    assert noise_amplification(planar_jacobian(r, s)) == pytest.approx(a)


def test_batched_aliasing_solve_does_not_converge_on_impossible_lengths():
    """The aliasing solve's converged flag is earned: lengths no shape can have (the exact
    ones scaled by 0.3, 1.5 or 3) never converge, while the exact ones do."""
    import dataclasses

    sp = _helical_space(anchors=(4, 10))
    b = np.linspace(0, L_H, 51)
    mid = 0.5 * (b[1:] + b[:-1])
    C = _configs(sp.bank_model(), 3, seed=2)
    u = np.einsum("eim,bm->bei", sp.basis.phi(mid), C)
    truth = SensingModel(sp.basis, sp.fixed_lines).frames(C, np.array([L_H]))
    bank = alias_bank(sp, b, u, truth, [L_H])
    designs = np.flatnonzero(~score_noise(sp, C, [L_H], 0.0375).singular)[[0, 5, -1]]
    idx = sp.line_index(designs)
    assert solve_designs(bank, idx)[1].all()
    for f in (0.3, 1.5, 3.0):
        assert not solve_designs(dataclasses.replace(bank, ell=f * bank.ell), idx)[1].any()
