"""The two-segment study's accuracy, consistency and timing targets (issue 29, item 6),
measured on a :class:`.runner.RunResult` of ``two-segment-loads``: the primary estimator's tip
and segment-1-end errors in % of L, the ratio to the tendons-only PCC baseline on the same
samples, the chi-square p-values' uniformity (Kolmogorov-Smirnov) on unloaded and on loaded
samples, INCONSISTENT solves, and one solve's median time paired with a one-segment solve.
"""

from __future__ import annotations

import time
from collections.abc import Sequence

import numpy as np
from scipy import stats
from stringsense.sensing.estimation import SolveStatus

from .runner import RunResult
from .scenario import Scenario

#: target -> (bound, "<=" or ">="); position errors as fractions of L
#: the primary's twin with the lines' span shortening (builtin.two_segment_loads)
SPAN_SHORTENING = "h2h_span_shortening"

TARGETS = {
    "tip_mean_of_L": (0.003, "<="),
    "tip_max_of_L": (0.015, "<="),
    "segment1_end_mean_of_L": (0.002, "<="),
    "baseline_ratio": (5.0, ">="),
    "ks_pvalue_unloaded": (0.05, ">="),
    "ks_pvalue_loaded": (0.05, ">="),
    "inconsistent": (0, "<="),
    "solve_ms_median": (2.0, "<="),
}


def _unloaded(res: RunResult) -> np.ndarray:
    return np.array([str(g).endswith("/unloaded") for g in res.groups], dtype=bool)


def accuracy_targets(res: RunResult, baseline: str = "pcc_tendons") -> dict:
    """The figures of the primary estimator over the run's main part (the separate parts,
    e.g. above buckling, left out): name -> {"value", "bound", "op", "pass"}, plus "n"."""
    if not res.segments:
        raise ValueError(f"res: a run on a robot of several segments, got {res.robot}")
    main = res.in_part(None) if res.separate else np.ones(len(res.index), dtype=bool)
    if not main.any():
        raise ValueError("res: no settled configuration outside the separate parts")
    e, b = res.col(res.primary), res.col(baseline)
    unl = _unloaded(res) & main
    lod = ~_unloaded(res) & main
    out: dict = {
        "n": {"all": int(main.sum()), "unloaded": int(unl.sum()), "loaded": int(lod.sum())}
    }
    out.update(_estimator_targets(res, e, b, main, unl, lod))
    out["baseline_max_ratio"] = float(res.errors[main, b, 0].max() / res.errors[main, e, 0].max())
    if SPAN_SHORTENING in res.keys:  # the same tests on the span-shortening twin
        out[SPAN_SHORTENING] = _estimator_targets(res, res.col(SPAN_SHORTENING), b, main, unl, lod)
    return out


def _estimator_targets(res: RunResult, e: int, b: int, main, unl, lod) -> dict:
    """Estimator column ``e``'s accuracy and consistency figures, judged (``b``: the
    baseline's column; ``main``, ``unl``, ``lod``: the rows of the main part, unloaded and
    loaded)."""
    tip = res.errors[main, e, 0] / res.length
    p = res.pvalue[:, e]
    values = {
        "tip_mean_of_L": float(tip.mean()),
        "tip_max_of_L": float(tip.max()),
        "segment1_end_mean_of_L": float((res.segment_errors[main, e, 0, 0] / res.length).mean()),
        "baseline_ratio": float(res.errors[main, b, 0].mean() / res.errors[main, e, 0].mean()),
        "ks_pvalue_unloaded": _ks(p[unl]),
        "ks_pvalue_loaded": _ks(p[lod]),
        "inconsistent": int((res.status[main, e] == SolveStatus.INCONSISTENT.name).sum()),
    }
    return {name: _judge(name, v) for name, v in values.items()}


def _ks(p: np.ndarray) -> float:
    p = p[np.isfinite(p)]
    return float(stats.kstest(p, "uniform").pvalue) if p.size else float("nan")


def _judge(name: str, value: float) -> dict:
    bound, op = TARGETS[name]
    ok = value <= bound if op == "<=" else value >= bound
    return {"value": value, "bound": bound, "op": op, "pass": bool(ok)}


def _primary_inputs(sc: Scenario, res: RunResult) -> tuple[object, np.ndarray]:
    """The primary estimator's model and its readings (k, n) of a run, as the runner fed it."""
    est = next(e for e in sc.estimators if e.role == "primary")
    model = est.build(sc.spec)
    names = list(res.channel_names)
    sel = np.array([names.index(ch.name) for ch in model.channels], dtype=int)
    return model, res.measured[:, sel]


def paired_solve_ms(runs: Sequence[tuple[Scenario, RunResult]], repeats: int = 3) -> list[dict]:
    """One solve's time (ms) of each run's primary estimator on its own readings, the runs
    interleaved reading by reading (each warm-started from its previous estimate, as in the
    runner) so that all see the same machine load: per run {"scenario", "median", "mean"},
    over ``repeats`` passes."""
    if not runs or repeats < 1:
        raise ValueError(
            f"runs, repeats: at least one run and one repeat, got {len(runs)}, {repeats}"
        )
    inputs = [_primary_inputs(sc, res) for sc, res in runs]
    n = min(len(y) for _, y in inputs)
    if n == 0:
        raise ValueError("runs: every run needs a settled configuration")
    times: list[list[float]] = [[] for _ in runs]
    for _ in range(repeats):
        c0: list = [None] * len(runs)
        for i in range(n):
            for j, (model, y) in enumerate(inputs):
                t0 = time.perf_counter()
                r = model.solve(y[i], c0=c0[j])
                times[j].append(time.perf_counter() - t0)
                c0[j] = r.c if r.converged else c0[j]
    return [
        {
            "scenario": res.scenario,
            "median": float(1e3 * np.median(t)),
            "mean": float(1e3 * np.mean(t)),
            "solves": len(t),
        }
        for (_, res), t in zip(runs, times, strict=True)
    ]


def commanded_line_tensions(sc: Scenario, model, i: int) -> np.ndarray:
    """Tension (p,) N of every line of ``model`` in step ``i`` of ``sc``: the step's commands
    for the tendons, the preloads for the strings (tension mode)."""
    tendons = [ln.name for ln in sc.spec.lines if ln.role == "tendon"]
    cmd = dict(zip(tendons, sc.steps[i].tensions, strict=True))
    preload = {ln.name: ln.preload for ln in sc.spec.lines if ln.role == "string"}
    return np.array([cmd.get(ln.name, preload.get(ln.name, 0.0)) for ln in model.lines])


def span_shortening_solve_ms(sc: Scenario, res: RunResult, repeats: int = 3) -> dict:
    """One solve's time (ms) of the primary and of its span-shortening twin on the same
    readings, interleaved reading by reading (each warm-started from its own previous
    estimate): {"primary", "span_shortening"} medians and their ratio. The twin's tensions
    are the commands of each configuration's step and the strings' preloads (what the
    robot's actuators apply in tension mode)."""
    from .estimators import span_shortening

    model, Y = _primary_inputs(sc, res)
    twin = next(e for e in sc.estimators if e.key == SPAN_SHORTENING)
    sh = span_shortening(sc.spec, twin.build(sc.spec))
    T = [commanded_line_tensions(sc, model, i) for i in res.index]
    times: dict[str, list[float]] = {"primary": [], "span_shortening": []}
    for _ in range(repeats):
        c0 = c1 = None
        for y, t in zip(Y, T, strict=True):
            t0 = time.perf_counter()
            r = model.solve(y, c0=c0)
            times["primary"].append(time.perf_counter() - t0)
            c0 = r.c if r.converged else c0
            t0 = time.perf_counter()
            r = sh.solve(y, t, c0=c1)
            times["span_shortening"].append(time.perf_counter() - t0)
            c1 = r.c if r.converged else c1
    out = {k: float(1e3 * np.median(v)) for k, v in times.items()}
    out["ratio"] = out["span_shortening"] / out["primary"]
    return out


def timing_target(paired: list[dict]) -> dict:
    """The solve-time target on the first run of :func:`paired_solve_ms`, with the ratio to
    the second (the one-segment reference)."""
    out = _judge("solve_ms_median", paired[0]["median"])
    if len(paired) > 1:
        out["ratio_to_" + paired[1]["scenario"]] = paired[0]["median"] / paired[1]["median"]
    return out


def measure(every: int = 1, repeats: int = 3, progress: bool = False) -> dict:
    """Run ``two-segment-loads`` (every ``every``-th configuration) and a quarter of
    ``soft-helical-loads`` (the one-segment reference, its own primary), and return every
    target with the machine load before and after: {"accuracy", "timing", "paired", "load"}."""
    import dataclasses
    import os

    from .builtin import soft_helical_loads, two_segment_loads
    from .runner import run_scenario

    load0 = os.getloadavg()
    sc = two_segment_loads()
    res = run_scenario(sc, every=every, progress=progress)
    sh = soft_helical_loads()
    ref = dataclasses.replace(sh, steps=sh.steps[::4])
    res_ref = run_scenario(ref, progress=progress)
    paired = paired_solve_ms([(sc, res), (ref, res_ref)], repeats=repeats)
    twin = span_shortening_solve_ms(sc, res, repeats=repeats)
    twin["target"] = _judge("solve_ms_median", twin["span_shortening"])
    return {
        "accuracy": accuracy_targets(res),
        "span_shortening_timing": twin,
        "above_buckling": res.part_doc(next(iter(res.separate))) if res.separate else None,
        "paired": paired,
        "timing": timing_target(paired),
        "load": {"before": list(load0), "after": list(os.getloadavg())},
    }


if __name__ == "__main__":  # python -m stringsense.tools.scenarios.targets [EVERY]
    import json
    import sys

    print(json.dumps(measure(int(sys.argv[1]) if len(sys.argv) > 1 else 1), indent=2))
