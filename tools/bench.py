"""``stringsense bench SUITE``: throughputs as medians, each next to a baseline run in the
same process (these machines are shared and noisy, so no test asserts a timing).

The framework: a suite is a function ``(repeats, quick) -> dict`` whose document lists its
:class:`Goal` s under ``"goals"``, and optionally a text function for its tables.  Register
one with a single line, ``SUITES["envs"] = Suite(bench_envs, envs_text)`` (or the
:func:`suite` decorator).  :func:`run` prints the machine (nproc, CPU model, load before and
after), the suite's tables, then every goal with PASS or FAIL, ratios to an in-run baseline
first; it exits 1 when a goal is missed (``--no-fail`` only reports).

Its length is the framework plus the sensing, models, runner and design suites; the envs and
calibration suites live in their own modules and register here.
"""

from __future__ import annotations

import argparse
import operator
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np
from scipy.optimize import least_squares

from sensing.paper import (
    HELICAL_LENGTH,
    bellows_segment,
    helical_segment,
    sample_helical,
)

from .output import emit, format_table, machine

# the kinds of goal, in the order they are printed: ratios to a baseline run in the same
# process come first because they carry over between machines; absolute rates do not
GOAL_KINDS = ("ratio", "accuracy", "absolute")
_OPS = {">=": operator.ge, "<=": operator.le, ">": operator.gt, "<": operator.lt}


@dataclass(frozen=True)
class Goal:
    """One goal: ``value op target`` (e.g. 21.3 >= 20 for a ratio to scipy).

    kind: "ratio" (to an in-run baseline), "accuracy" (an error bound), or "absolute" (a rate
    or time on this machine: see the machine line printed beside it)."""

    name: str
    value: float
    target: float
    op: str = ">="
    unit: str = ""
    kind: str = "ratio"

    def __post_init__(self) -> None:
        if self.op not in _OPS:
            raise ValueError(f"goal {self.name}: op must be one of {sorted(_OPS)}, got {self.op}")
        if self.kind not in GOAL_KINDS:
            raise ValueError(f"goal {self.name}: kind must be one of {GOAL_KINDS}")

    @property
    def passed(self) -> bool:
        v = float(self.value)
        return bool(np.isfinite(v) and _OPS[self.op](v, float(self.target)))

    def to_dict(self) -> dict:
        return {**asdict(self), "passed": self.passed}


@dataclass(frozen=True)
class Suite:
    """A benchmark suite: ``fn(repeats=, quick=) -> dict`` with ``"goals"``: [Goal], and an
    optional ``text(doc) -> str`` for its own tables."""

    fn: Callable[..., dict]
    text: Callable[[dict], str] | None = None


def goals_table(goals: list[Goal]) -> str:
    order = sorted(goals, key=lambda g: GOAL_KINDS.index(g.kind))
    rows = [
        (
            g.name,
            "PASS" if g.passed else "FAIL",
            g.kind,
            f"{g.value:.4g} {g.unit}".strip(),
            f"{g.op} {g.target:.4g} {g.unit}".strip(),
        )
        for g in order
    ]
    n_fail = sum(not g.passed for g in goals)
    return format_table(
        ["goal", "result", "kind", "measured", "target"],
        rows,
        title=f"goals: {len(goals) - n_fail} of {len(goals)} met",
    )


def machine_line(before: dict, after: dict) -> str:
    return (
        f"machine: {before['nproc']} cores, {before['cpu']}; load (1, 5, 15 min) "
        f"{before['load_1_5_15']} before, {after['load_1_5_15']} after"
    )


def preset_spec(name: str):
    from models.presets import preset

    return preset(name)


def median_rate(fn: Callable[[], int], repeats: int, min_time: float = 0.05) -> float:
    """Median over ``repeats`` runs of items per second; ``fn`` returns the items it did.

    Not ``timeit``: its repeat() gives seconds per fixed loop count, while the suites need
    items per second of calls that do different amounts of work (a batch, a single solve)
    and alternate with their baseline inside each repeat (:func:`paired_rates`)."""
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
        "goals": [
            Goal(
                "warm single solve vs scipy least_squares (FD), paired",
                paired["warm"],
                20,
                unit="x",
            ),
            Goal(
                "cold single solve vs scipy least_squares (FD), paired",
                paired["cold"],
                20,
                unit="x",
            ),
            Goal(
                "constant-J_lc round trip, max |c - c_true|",
                const_err,
                1e-9,
                "<",
                "1/m",
                "accuracy",
            ),
            Goal("8-mode solve, warm start", rows["solve_warm"], 2000, unit="/s", kind="absolute"),
            Goal("8-mode solve, cold start", rows["solve_cold"], 500, unit="/s", kind="absolute"),
            Goal(
                "forward kinematics, 100 frames",
                rows["fk_100_frames"],
                5000,
                unit="/s",
                kind="absolute",
            ),
            Goal(
                "constant-J_lc solve, batched",
                rows["constant_batched"],
                1e7,
                unit="shapes/s",
                kind="absolute",
            ),
        ],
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
    rows = [(name, q[rk], bname, r[k], r[bk], goal) for name, k, goal, bname, bk, rk in spec]
    rows.insert(
        4,
        (
            "forward kinematics, 100 frames",
            q["fk_vs_paper_45Hz"],
            "paper MATLAB",
            r["fk_100_frames"],
            45.0,
            ">= 5000",
        ),
    )
    return format_table(
        ["benchmark", "ratio", "baseline", "median /s", "baseline /s", "goal /s"],
        rows,
        title=f"bench sensing (median of {doc['repeats']} runs; single solves and scipy run "
        "alternately, ratio = median of the paired ratios; goal >= 20x)",
    )


def _random_commands(robot, rng) -> None:
    """A random command jump: capstans within +-500 deg, tensions up to half their limit."""
    spec = robot.spec
    if spec.actuation.mode == "capstan":
        robot.actuate(capstan_angles=rng.uniform(-1, 1, len(spec.actuation.capstans)) * 8.7)
    else:
        pre = [ln.preload for ln in spec.lines if ln.role == "tendon"]
        hi = 0.5 * spec.actuation.max_tension
        robot.actuate(tensions=np.maximum(pre, rng.uniform(0, hi, len(robot.tendon_names))))


def jacobian_unit_ms(model, data, repeats: int = 7) -> float:
    """The machine-independent unit of statics cost: one finite-difference Jacobian, nv calls
    of mj_forward on this model (median of ``repeats``), in ms."""
    import mujoco

    def forwards(m=model, d=data):
        for _ in range(m.nv):
            mujoco.mj_forward(m, d)
        return 1

    return 1e3 / median_rate(forwards, repeats, min_time=0.02)


def statics_speed(name: str, configurations: int, seed: int = 0, repeats: int = 3) -> dict:
    """settle() after random command jumps on preset ``name``: the Newton solver with the
    servos analytic against the earlier softplus-smoothed solver, both from the same start
    state on the same configurations, run alternately.  Costs in Jacobian units (measured
    around each pair, so load drifts cancel) and ms; the equilibria must agree to 1 um."""
    import mujoco

    from models.presets import preset
    from models.robot import VirtualRobot
    from models.statics import settle

    robot = VirtualRobot(preset(name))
    robot.settle()
    d = robot.data
    rng = np.random.default_rng(seed)
    rows = []
    for k in range(configurations):
        start = d.qpos.copy()
        _random_commands(robot, rng)
        out = {}
        order = ("newton", "smoothed") if k % 2 == 0 else ("smoothed", "newton")
        unit = jacobian_unit_ms(robot.model, d, repeats)
        for method in order:
            d.qpos[:] = start
            t0 = time.perf_counter()
            if method == "newton":
                # what VirtualRobot.settle() does: continue from the commands (and Newton's
                # tangent) of the equilibrium it is at
                res = robot.settle(strict=False)
            else:
                # today's solver as it was: continuation from rest, no stability test
                res = settle(
                    robot.statics,
                    d,
                    robot.ctrl,
                    robot.loads,
                    robot.gravity,
                    method="smoothed",
                    strict=False,
                    stability=False,
                )
            ms = 1e3 * (time.perf_counter() - t0)
            pos = robot.disk_poses()[:, :3, 3] if res.converged else None
            out[method] = (ms, res, pos)
            if method == "newton":
                q_new = d.qpos.copy()
        unit = 0.5 * (unit + jacobian_unit_ms(robot.model, d, repeats))
        (ms_n, res_n, p_n), (ms_s, res_s, p_s) = out["newton"], out["smoothed"]
        diff = float(np.max(np.abs(p_n - p_s))) if p_n is not None and p_s is not None else None
        rows.append(
            {
                "unit_ms": unit,
                "newton_ms": ms_n,
                "smoothed_ms": ms_s,
                "newton_units": ms_n / unit,
                "smoothed_units": ms_s / unit,
                "newton_evaluations": res_n.evaluations,
                "smoothed_evaluations": res_s.evaluations,
                "newton_converged": res_n.converged,
                "smoothed_converged": res_s.converged,
                "max_disk_difference_m": diff,
            }
        )
        # the next jump starts from this configuration's equilibrium, as the robot has it
        d.qpos[:] = q_new
        mujoco.mj_forward(robot.model, d)

    def med(key):
        return float(np.median([r[key] for r in rows]))

    diffs = [r["max_disk_difference_m"] for r in rows]
    return {
        "preset": name,
        "nv": int(robot.model.nv),
        "configurations": configurations,
        "unit_ms": med("unit_ms"),
        "newton_units_median": med("newton_units"),
        "newton_units_max": float(max(r["newton_units"] for r in rows)),
        "smoothed_units_median": med("smoothed_units"),
        "newton_ms_median": med("newton_ms"),
        "smoothed_ms_median": med("smoothed_ms"),
        "speedup_median": float(np.median([r["smoothed_ms"] / r["newton_ms"] for r in rows])),
        "all_converged": all(r["newton_converged"] and r["smoothed_converged"] for r in rows),
        "max_disk_difference_m": None if None in diffs else float(max(diffs)),
        "goal_units": 5.0,
        "goal_met": all(r["newton_converged"] for r in rows) and med("newton_units") <= 5.0,
        "rows": rows,
    }


def bench_models(repeats: int = 7, quick: bool = False) -> dict:
    """SoRoSim statics (tip error vs the published MuJoCo rod), settle() time against damped
    dynamics relaxation on the same case, and the mj_step rate of every preset."""
    import mujoco

    from models.presets import PRESETS
    from models.reference import PUBLISHED, compare, load_cases, rod_spec, run_case
    from models.robot import VirtualRobot

    doc: dict = {
        "suite": "models",
        "repeats": repeats,
        "sorosim": [],
        "settle": {},
        "step": {},
        "statics_speed": [],
    }
    # capstan statics (issue 9 item 7): settle() after random command jumps, in Jacobian
    # units, against the earlier solver on the same configurations
    for name in ("bellows", "soft_helical"):
        doc["statics_speed"].append(statics_speed(name, 3 if quick else 12, repeats=3))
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
    goals = [
        Goal(
            f"SoRoSim {o['rod']} N={o['elements']}: tip error mean below the published rod's",
            o["tip_mean_pct"],
            o["published_mean_pct"],
            "<",
            "% L",
            "accuracy",
        )
        for o in doc["sorosim"]
    ]
    goals += [
        Goal(
            f"SoRoSim {o['rod']} N={o['elements']}: cases that failed to settle",
            len(o["failed"]),
            0,
            "<=",
            kind="accuracy",
        )
        for o in doc["sorosim"]
    ]
    st = doc["settle"]
    goals += [
        Goal(
            "settle() vs damped mj_step relaxation, same case",
            st["speedup_vs_relaxation"],
            1,
            ">",
            "x",
        ),
        Goal(
            "settle(), 50-link steel rod, median",
            st["median_ms_50_links"],
            10,
            "<=",
            "ms",
            "absolute",
        ),
    ]
    doc["goals"] = goals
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
    rows = [
        (
            o["preset"],
            o["nv"],
            o["configurations"],
            f"{o['unit_ms']:.3g}",
            f"{o['newton_units_median']:.2f} ({o['newton_units_max']:.2f})",
            f"{o['smoothed_units_median']:.2f}",
            f"{o['newton_ms_median']:.3g}",
            f"{o['smoothed_ms_median']:.3g}",
            "-" if o["max_disk_difference_m"] is None else f"{o['max_disk_difference_m']:.2g}",
            "met" if o["goal_met"] else "MISSED",
        )
        for o in doc["statics_speed"]
    ]
    e = format_table(
        [
            "preset",
            "nv",
            "configs",
            "unit ms",
            "settle units median (max)",
            "earlier units",
            "settle ms",
            "earlier ms",
            "max disk diff m",
            "goal <= 5 units",
        ],
        rows,
        title="settle() after random command jumps; 1 unit = one finite-difference Jacobian "
        "(nv calls of mj_forward) timed in the same run; earlier = the softplus-smoothed solver",
    )
    return "\n\n".join([a, b, c, e])


def bench_runner(repeats: int = 7, quick: bool = False) -> dict:
    """The scenario runner's estimation step on soft-helical-loads (8 channels, 8 modes,
    warm-started as in the runner) against scipy least_squares (FD) on the same readings."""
    from .runner import run_scenario
    from .scenarios import soft_helical_loads

    sc = soft_helical_loads()
    res = run_scenario(sc, limit=20 if quick else 240, progress=False)
    model = sc.spec.sensing_model()
    Y = res.measured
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
        "in_run_ms_median": 1e3 * float(np.median(res.solve_s)),
        "estimation_ms_per_configuration": 1e3 / rate,
        "scipy_fd_ms_per_configuration": 1e3 / base,
        "speedup": rate / base,
        "goals": [
            Goal("estimation step vs scipy least_squares (FD)", rate / base, 1.0, ">", "x"),
            Goal("estimation step per configuration", 1e3 / rate, 1.0, "<", "ms", "absolute"),
        ],
    }


def _runner_text(doc: dict) -> str:
    return format_table(
        ["estimation step, soft-helical-loads", "value"],
        [
            ("speed-up over scipy least_squares FD", doc["speedup"]),
            ("configurations", doc["configurations"]),
            ("ms per configuration (median of runs)", doc["estimation_ms_per_configuration"]),
            ("ms per solve inside the run (median)", doc["in_run_ms_median"]),
            ("scipy least_squares FD, ms per configuration", doc["scipy_fd_ms_per_configuration"]),
        ],
        title=f"bench runner (median of {doc['repeats']} runs; goal < 1 ms)",
    )


def _bench_envs(**kwargs) -> dict:  # imported on use: the envs suite needs gymnasium
    from .bench_envs import bench_envs

    return bench_envs(**kwargs)


def _envs_text(doc: dict) -> str:
    from .bench_envs import bench_envs_text

    return bench_envs_text(doc)


def bench_design(repeats: int = 7, quick: bool = False) -> dict:
    """Section VI's noise sweep (20,000 designs, 32 configurations, 3 target disks): the whole
    sweep timed once, and designs/s of the fast path against a SensingModel per design, paired
    per repeat (the loop scores ``loop_n`` designs, the fast path a 2,000-design slice)."""
    from sensing.design import score_noise, score_noise_loop

    from .design import build_problem

    problem = build_problem(preset_spec("soft_helical"), "soft_helical")
    sp = problem.space
    args = (problem.configs, problem.s, problem.spec.char_length)
    slice_n = 400 if quick else 2000
    loop_n = 4 if quick else 20
    designs = np.arange(slice_n)
    loop_designs = np.linspace(0, sp.n_designs - 1, loop_n).astype(int)

    def fast():
        score_noise(sp, *args, designs=designs)
        return slice_n

    def loop():
        score_noise_loop(sp, *args, loop_designs)
        return loop_n

    r_fast, r_loop, ratio = paired_rates(fast, loop, max(1, repeats // 2 if not quick else 1))
    full_s = None
    if not quick:
        t0 = time.perf_counter()
        sc = score_noise(sp, *args)
        full_s = time.perf_counter() - t0
        singular = int(sc.singular.sum())
    else:
        singular = None
    goals = [
        Goal("fast path vs a SensingModel per design, paired", ratio, 5.0, ">=", "x"),
    ]
    if full_s is not None:
        goals.append(Goal("full noise sweep, 20,000 designs", full_s, 60.0, "<", "s", "absolute"))
    return {
        "goals": goals,
        "designs": sp.n_designs,
        "configurations": len(problem.configs),
        "targets": list(problem.targets),
        "full_sweep_s": full_s,
        "full_sweep_designs_per_s": sp.n_designs / full_s if full_s else None,
        "singular": singular,
        "fast_designs_per_s": r_fast,
        "loop_designs_per_s": r_loop,
        "speedup": ratio,
        "slice": slice_n,
        "loop_designs": loop_n,
        "repeats": repeats,
        "quick": quick,
    }


def _design_text(doc: dict) -> str:
    rows = [
        ("designs x configurations", f"{doc['designs']} x {doc['configurations']}"),
        ("full noise sweep, s (goal < 60)", doc["full_sweep_s"] or "-"),
        ("full sweep, designs/s", doc["full_sweep_designs_per_s"] or "-"),
        (f"fast path, designs/s ({doc['slice']}-design slices)", doc["fast_designs_per_s"]),
        ("SensingModel per design, designs/s", doc["loop_designs_per_s"]),
        ("speed-up (median of paired repeats)", doc["speedup"]),
    ]
    return format_table(
        ["bench design: Section VI noise sweep", "value"], rows, title="stringsense bench design"
    )


# suite name -> Suite; one line registers another (``SUITES["envs"] = Suite(fn, text)``)
SUITES: dict[str, Suite] = {
    "sensing": Suite(bench_sensing, _sensing_text),
    "models": Suite(bench_models, _models_text),
    "runner": Suite(bench_runner, _runner_text),
    "design": Suite(bench_design, _design_text),
    "envs": Suite(_bench_envs, _envs_text),
}


def suite(name: str, text: Callable[[dict], str] | None = None):
    """Decorator form: ``@suite("envs")`` above ``def bench_envs(repeats, quick) -> dict``."""

    def register(fn: Callable[..., dict]) -> Callable[..., dict]:
        SUITES[name] = Suite(fn, text)
        return fn

    return register


def _bench_calibration(repeats: int = 7, quick: bool = False) -> dict:
    from .calibrate import bench_calibration

    return bench_calibration(repeats, quick)


def _calibration_text(doc: dict) -> str:
    from .calibrate import bench_calibration_text

    return bench_calibration_text(doc)


SUITES["calibration"] = Suite(_bench_calibration, _calibration_text)  # issue 13


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("suite", help="which benchmark suite to run: " + ", ".join(sorted(SUITES)))
    p.add_argument("--repeats", type=int, default=7, help="timed repeats; the median is reported")
    p.add_argument("--quick", action="store_true", help="smaller problem sizes (for tests)")
    p.add_argument("--no-fail", action="store_true", help="exit 0 even when a goal is missed")
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def run_suite(name: str, repeats: int = 7, quick: bool = False) -> tuple[dict, list[Goal]]:
    """Run one registered suite; its document gains "machine", "goals" (as dicts) and
    "passed"."""
    if name not in SUITES:
        raise ValueError(f"suite: unknown {name!r}; valid: {sorted(SUITES)}")
    if not (isinstance(repeats, int) and repeats >= 1):
        raise ValueError(f"--repeats: must be an integer >= 1, got {repeats!r}")
    before = machine()
    doc = dict(SUITES[name].fn(repeats=repeats, quick=quick))
    after = machine()
    goals = [g if isinstance(g, Goal) else Goal(**g) for g in doc.get("goals", [])]
    if not goals:
        raise RuntimeError(f"bench {name}: the suite states no goals")
    doc["goals"] = [g.to_dict() for g in goals]
    doc["passed"] = all(g.passed for g in goals)
    doc["machine"] = {"before": before, "after": after}
    return doc, goals


def run(args: argparse.Namespace) -> int:
    doc, goals = run_suite(args.suite, args.repeats, args.quick)
    m = doc["machine"]
    parts = [machine_line(m["before"], m["after"])]
    text = SUITES[args.suite].text
    if text is not None:
        parts.append(text(doc))
    parts.append(goals_table(goals))
    emit(doc, "\n\n".join(parts), args.json)
    return 0 if doc["passed"] or args.no_fail else 1
