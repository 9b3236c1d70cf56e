"""``stringsense bench SUITE``: throughputs as medians, each next to a baseline run in the
same process (these machines are shared and noisy, so no absolute timing is asserted)."""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import numpy as np
from scipy.optimize import least_squares

from sensing import AdmissibleWorkspace
from sensing.paper import HELICAL_DISKS, HELICAL_LENGTH, bellows_segment, helical_segment

from .output import emit, format_table


def median_rate(fn: Callable[[], int], repeats: int, min_time: float = 0.05) -> float:
    """Median over ``repeats`` runs of items per second; ``fn`` returns the items it did."""
    rates = []
    fn()  # warm caches
    for _ in range(repeats):
        n, t0 = 0, time.perf_counter()
        while True:
            n += fn()
            dt = time.perf_counter() - t0
            if dt >= min_time:
                break
        rates.append(n / dt)
    return float(np.median(rates))


def paired_rates(
    fn: Callable[[], int], base: Callable[[], int], repeats: int, min_time: float = 0.1
) -> tuple[float, float, float]:
    """Median rates of ``fn`` and of its baseline ``base``, run alternately in each repeat, and
    the median of the per-repeat ratios.  Pairing cancels the slow drifts of a shared
    machine's load, which would otherwise land on one side of the ratio only."""
    a, b = [], []
    for _ in range(repeats):
        a.append(median_rate(fn, 1, min_time))
        b.append(median_rate(base, 1, min_time))
    a, b = np.array(a), np.array(b)
    return float(np.median(a)), float(np.median(b)), float(np.median(a / b))


def helical_workspace(model) -> AdmissibleWorkspace:
    """Section VI admissible set: <= 10 deg bend and <= 7.5 deg twist per subsegment."""
    ds = HELICAL_LENGTH / HELICAL_DISKS
    return AdmissibleWorkspace(
        model,
        disks=ds * np.arange(1, HELICAL_DISKS + 1),
        subsegment_bend=np.deg2rad(10.0),
        subsegment_twist=np.deg2rad(7.5),
    )


def sample_helical(model, n: int, seed: int = 0) -> np.ndarray:
    """n admissible c for the Section VI segment (box: a 10 deg subsegment is u ~ 6 1/m)."""
    ws = helical_workspace(model)
    return ws.sample(n, np.random.default_rng(seed), box=np.array([6, 6, 6, 6, 6, 6, 4.5, 4.5]))


def bench_sensing(repeats: int = 7, quick: bool = False) -> dict:
    """The sensing library's throughputs (issue acceptance figures)."""
    rng = np.random.default_rng(1)
    model = helical_segment()
    n_cfg = 20 if quick else 60
    C = sample_helical(model, n_cfg)
    Y = model.measure(C)
    warm0 = C + rng.normal(scale=0.1, size=C.shape)  # a streaming step away, 1/m
    idx = {"i": 0}

    def nxt():
        i = idx["i"] = (idx["i"] + 1) % n_cfg
        return i

    def warm():
        i = nxt()
        r = model.solve(Y[i], c0=warm0[i])
        assert r.converged
        return 1

    def cold():
        i = nxt()
        r = model.solve(Y[i])
        assert r.converged
        return 1

    def scipy_fd(c0):
        def run():
            i = nxt()
            x0 = np.zeros(model.m) if c0 is None else c0[i]
            least_squares(
                lambda c, y=Y[i]: model.measure(c) - y,
                x0,
                jac="2-point",
                xtol=1e-12,
                ftol=1e-12,
                gtol=1e-12,
            )
            return 1

        return run

    rows = {}
    paired = {}
    rows["solve_warm"], rows["scipy_fd_warm"], paired["warm"] = paired_rates(
        warm, scipy_fd(warm0), repeats
    )
    rows["solve_cold"], rows["scipy_fd_cold"], paired["cold"] = paired_rates(
        cold, scipy_fd(None), repeats
    )

    def batch_warm():
        r = model.solve_batch(Y, c0=warm0)
        assert r.converged.all()
        return n_cfg

    def batch_cold():
        r = model.solve_batch(Y)
        assert r.converged.all()
        return n_cfg

    rows["batch_warm"] = median_rate(batch_warm, repeats)
    rows["batch_cold"] = median_rate(batch_cold, repeats)
    s100 = np.linspace(0.0, HELICAL_LENGTH, 100)

    def fk():
        model.frames(C[nxt()], s100)
        return 1

    rows["fk_100_frames"] = median_rate(fk, repeats)

    bellows = bellows_segment()
    nb = 100_000 if quick else 1_000_000
    Cb = rng.normal(scale=2.0, size=(nb, bellows.m))
    Yb = bellows.measure(Cb)

    def const_batched():
        bellows.solve_constant(Yb)
        return nb

    def const_loop():
        for i in range(200):
            bellows.solve(Yb[i])
        return 200

    rows["constant_batched"] = median_rate(const_batched, max(3, repeats // 2), min_time=0.0)
    rows["constant_per_call"] = median_rate(const_loop, max(3, repeats // 2))
    check = bellows.solve_constant(Yb[:1000])
    const_err = float(np.abs(check - Cb[:1000]).max())
    return {
        "suite": "sensing",
        "repeats": repeats,
        "batch": n_cfg,
        "rates_per_s": rows,
        "ratios": {
            "warm_vs_scipy_fd_warm": paired["warm"],  # median of paired per-repeat ratios
            "cold_vs_scipy_fd_cold": paired["cold"],
            "batch_warm_vs_scipy_fd_warm": rows["batch_warm"] / rows["scipy_fd_warm"],
            "batch_cold_vs_scipy_fd_cold": rows["batch_cold"] / rows["scipy_fd_cold"],
            "fk_vs_paper_45Hz": rows["fk_100_frames"] / 45.0,
            "warm_vs_paper_4Hz": rows["solve_warm"] / 4.0,
            "constant_batched_vs_per_call": rows["constant_batched"] / rows["constant_per_call"],
        },
        "constant_roundtrip_max_abs_error": const_err,
    }


def _sensing_text(doc: dict) -> str:
    r, q = doc["rates_per_s"], doc["ratios"]
    nb = doc["batch"]
    spec = [
        (
            "8-mode helical solve, warm start",
            "solve_warm",
            ">= 2000",
            "scipy FD warm",
            "scipy_fd_warm",
            "warm_vs_scipy_fd_warm",
        ),
        (
            "8-mode helical solve, cold start",
            "solve_cold",
            ">= 500",
            "scipy FD cold",
            "scipy_fd_cold",
            "cold_vs_scipy_fd_cold",
        ),
        (
            f"same, solve_batch of {nb}, warm",
            "batch_warm",
            ">= 2000",
            "scipy FD warm",
            "scipy_fd_warm",
            "batch_warm_vs_scipy_fd_warm",
        ),
        (
            f"same, solve_batch of {nb}, cold",
            "batch_cold",
            ">= 500",
            "scipy FD cold",
            "scipy_fd_cold",
            "batch_cold_vs_scipy_fd_cold",
        ),
        (
            "constant-J_lc solve, batched (shapes)",
            "constant_batched",
            ">= 1e7",
            "one solve() per shape",
            "constant_per_call",
            "constant_batched_vs_per_call",
        ),
    ]
    rows = [(name, r[k], goal, bname, r[bk], q[rk]) for name, k, goal, bname, bk, rk in spec]
    rows.insert(
        4,
        (
            "forward kinematics, 100 frames",
            r["fk_100_frames"],
            ">= 5000",
            "paper MATLAB",
            45.0,
            q["fk_vs_paper_45Hz"],
        ),
    )
    return format_table(
        ["benchmark", "median /s", "goal", "baseline", "baseline /s", "ratio"],
        rows,
        title=f"bench sensing (median of {doc['repeats']} runs; single solves and scipy run "
        "alternately, ratio = median of the paired ratios; goal >= 20x)",
    )


def bench_models(repeats: int = 7, quick: bool = False) -> dict:
    """SoRoSim statics (tip error vs the published MuJoCo rod), settle() time against damped
    dynamics relaxation on the same case, and the mj_step rate of every preset."""
    import mujoco

    from models.presets import PRESETS
    from models.reference import PUBLISHED, compare, load_cases, rod_spec, run_case
    from models.robot import VirtualRobot

    doc: dict = {"suite": "models", "repeats": repeats, "sorosim": [], "settle": {}, "step": {}}
    stride = 25 if quick else 1
    for rod in ("steel", "tpu"):
        cases = load_cases(rod)
        for n in (25, 50, 100):
            t0 = time.perf_counter()
            out = compare(rod, n, cases, indices=range(0, len(cases), stride))
            out["seconds"] = time.perf_counter() - t0
            out["published_mean_pct"], out["published_max_pct"] = PUBLISHED[rod][n]
            doc["sorosim"].append(out)
    # settle() on one 50-link steel case vs relaxing the same case with damped mj_step
    cases = load_cases("steel")
    robot = VirtualRobot(rod_spec("steel", 50))
    times = []
    for i in range(repeats):
        t0 = time.perf_counter()
        run_case(robot, cases[i])
        times.append(time.perf_counter() - t0)
    doc["settle"]["median_ms_50_links"] = 1e3 * float(np.median(times))
    c = cases[0]
    tip_static = run_case(robot, c)[-1]
    relax = VirtualRobot(rod_spec("steel", 50))
    relax.reset()
    relax.set_gravity(c.gravity)
    L = relax.spec.length
    relax.apply_load(c.mid_force, c.mid_moment, s=L / 2)
    relax.apply_load(c.tip_force, c.tip_moment, s=L)
    t0 = time.perf_counter()
    steps = 0
    while steps < 20000:
        relax.step(100)
        steps += 100
        if np.max(np.abs(relax.data.qvel)) < 1e-6:
            break
    doc["settle"]["relaxation_ms"] = 1e3 * (time.perf_counter() - t0)
    doc["settle"]["relaxation_steps"] = steps
    tip_relax = relax.backbone_points([L], frame="world")[0]
    doc["settle"]["relaxation_tip_difference_m"] = float(np.linalg.norm(tip_relax - tip_static))
    doc["settle"]["speedup_vs_relaxation"] = (
        doc["settle"]["relaxation_ms"] / doc["settle"]["median_ms_50_links"]
    )
    for name, fn in PRESETS.items():
        r = VirtualRobot(fn())
        m, d = r.model, r.data

        def steps100(m=m, d=d):
            for _ in range(100):
                mujoco.mj_step(m, d)
            return 100

        def forwards100(m=m, d=d):
            for _ in range(100):
                mujoco.mj_forward(m, d)
            return 100

        doc["step"][name] = {
            "nv": int(m.nv),
            "mj_step_per_s": median_rate(steps100, repeats),
            "mj_forward_per_s": median_rate(forwards100, repeats),
        }
    return doc


def _models_text(doc: dict) -> str:
    rows = [
        (
            f"{o['rod']} N={o['elements']}",
            o["cases"],
            f"{o['tip_mean_pct']:.3f}",
            f"{o['tip_max_pct']:.3f}",
            o["published_mean_pct"],
            "-" if o["published_max_pct"] is None else o["published_max_pct"],
            len(o["failed"]),
        )
        for o in doc["sorosim"]
    ]
    a = format_table(
        ["rod", "cases", "tip mean %L", "tip max %L", "published mean", "published max", "failed"],
        rows,
        title="SoRoSim statics: tip position error, % of rod length",
    )
    st = doc["settle"]
    b = format_table(
        ["statics", "value"],
        [
            ("settle() median, 50-link steel rod (ms)", st["median_ms_50_links"]),
            ("damped mj_step relaxation, same case (ms)", st["relaxation_ms"]),
            ("relaxation steps", st["relaxation_steps"]),
            ("speed-up of settle() over relaxation", st["speedup_vs_relaxation"]),
            ("tip difference relaxation vs settle (m)", st["relaxation_tip_difference_m"]),
        ],
    )
    c = format_table(
        ["preset", "nv", "mj_step /s", "mj_forward /s", "step / forward"],
        [
            (
                k,
                v["nv"],
                v["mj_step_per_s"],
                v["mj_forward_per_s"],
                v["mj_step_per_s"] / v["mj_forward_per_s"],
            )
            for k, v in doc["step"].items()
        ],
    )
    return "\n\n".join([a, b, c])


def bench_runner(repeats: int = 7, quick: bool = False) -> dict:
    """The scenario runner's estimation step on soft-helical-loads (8 channels, 8 modes,
    warm-started as in the runner) against scipy least_squares (FD) on the same readings."""
    from .runner import run_scenario
    from .scenarios import soft_helical_loads

    sc = soft_helical_loads()
    res = run_scenario(sc, limit=60 if quick else 240, progress=False)
    model = sc.spec.sensing_model()
    Y = np.array([r["measured"] for r in res.rows])
    C = np.empty((len(Y), model.m))

    def ours():
        c = None
        for k, y in enumerate(Y):
            c = C[k] = model.solve(y, c0=c).c
        return len(Y)

    def scipy_fd():
        c = np.zeros(model.m)
        for y in Y[: max(10, len(Y) // 8)]:
            c = least_squares(
                lambda x, y=y: model.measure(x) - y,
                c,
                jac="2-point",
                xtol=1e-12,
                ftol=1e-12,
                gtol=1e-12,
            ).x
        return max(10, len(Y) // 8)

    rate = median_rate(ours, repeats, min_time=0.0)
    base = median_rate(scipy_fd, max(3, repeats // 2), min_time=0.0)
    return {
        "suite": "runner",
        "repeats": repeats,
        "configurations": len(Y),
        "in_run_ms_median": float(np.median(res.solve_ms)),
        "estimation_ms_per_configuration": 1e3 / rate,
        "scipy_fd_ms_per_configuration": 1e3 / base,
        "speedup": rate / base,
    }


def _runner_text(doc: dict) -> str:
    return format_table(
        ["estimation step, soft-helical-loads", "value"],
        [
            ("configurations", doc["configurations"]),
            ("ms per configuration (median of runs)", doc["estimation_ms_per_configuration"]),
            ("ms per solve inside the run (median)", doc["in_run_ms_median"]),
            ("scipy least_squares FD, ms per configuration", doc["scipy_fd_ms_per_configuration"]),
            ("speed-up", doc["speedup"]),
        ],
        title=f"bench runner (median of {doc['repeats']} runs; goal < 1 ms)",
    )


def _bench_envs(**kwargs) -> dict:  # imported on use: the envs suite needs gymnasium
    from .bench_envs import bench_envs

    return bench_envs(**kwargs)


def _envs_text(doc: dict) -> str:
    from .bench_envs import bench_envs_text

    return bench_envs_text(doc)


SUITES: dict[str, tuple[Callable[..., dict], Callable[[dict], str]]] = {
    "sensing": (bench_sensing, _sensing_text),
    "models": (bench_models, _models_text),
    "runner": (bench_runner, _runner_text),
    "envs": (_bench_envs, _envs_text),
}


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("suite", choices=sorted(SUITES), help="which benchmark suite to run")
    p.add_argument("--repeats", type=int, default=7, help="timed repeats; the median is reported")
    p.add_argument("--quick", action="store_true", help="smaller problem sizes (for tests)")
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def run(args: argparse.Namespace) -> int:
    fn, text = SUITES[args.suite]
    doc = fn(repeats=args.repeats, quick=args.quick)
    emit(doc, text(doc), args.json)
    return 0
