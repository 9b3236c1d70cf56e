"""``stringsense control``: closed-loop control of an env with an example controller.

Policies:

- ``estimate-rr``: resolved rate on the estimator's model, seeing only what the robot's
  encoders report (``observation="estimate"``: the modal coefficients c the estimator fits,
  eq. 16, warm-started each step).  The tip p(c) and the body Jacobian J_xi_c(L) (eq. 20)
  give dp/dc = R(L) J_v(L); a linear modal-stiffness model gives dc/dtau = -K_c^-1 J_lt^T
  (K_c = int Phi^T diag(EI, EI, GJ) Phi ds, J_lt the tendon rows of J_lc, eq. 18: pulling a
  tendon does the work -tau dl).  The step is a damped least-squares solve of
  dp/da da = gain (p* - p_hat) with a small pull towards the start command in the null space.
- ``privileged-rr``: the same controller on the true tip (``observation="privileged"``), its
  Jacobian at the coefficients fitted to the noise-free channels (privileged as well).
- ``random``: uniform random actions.

It prints the success rate (true tip within 2 mm at the episode's end), the final and mean
true tip errors, with a progress bar; ``--save run.rrd`` records the episodes with rerun;
``--table`` runs the disturbance/noise study.

One command: the example controller, its evaluation and study tables, and its recording
wrapper, which share the environment set-up and the metrics (past 400 lines for that).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np

import envs  # registers the ids
from models.units import quantity_type

from .output import emit, format_table
from .recording import EST_RGB, STRING_RGB, TENDON_RGB, TRUE_RGB, Recorder

POLICIES = ("estimate-rr", "privileged-rr", "random")
#: the ids the resolved-rate policies control (a tip target in a flat Box observation)
RR_ENV_IDS = ("stringsense/TipReach-v0",)


class ResolvedRate:
    """Resolved-rate tip control in normalised tension commands (tension mode only)."""

    def __init__(
        self,
        task,
        gain: float = 0.5,
        damping: float = 1e-4,
        max_step: float = 0.2,
        null_gain: float = 0.05,
    ):
        if task.actions.mode != "tension":
            raise ValueError(
                "policy: resolved rate needs a tension-mode robot (soft_helical, planar)"
            )
        self.task = task
        self.model = task.sensing
        self.gain, self.damping, self.max_step = gain, damping, max_step
        self.null_gain = null_gain
        spec = task.spec
        names = [ch.name for ch in spec.channels()]
        self.tendon_rows = np.array([names.index(t) for t in task.actions.names])
        self.L = spec.length
        # modal stiffness K_c = int_0^L Phi^T diag(EI, EI, GJ) Phi ds (Gauss-Legendre per
        # subsegment between the basis' jumps, where Phi steps)
        knots = np.unique(np.concatenate([[0.0], spec.disk_positions, [spec.length]]))
        x, w = np.polynomial.legendre.leggauss(6)
        s = (knots[:-1, None] + (knots[1:] - knots[:-1])[:, None] * (x + 1) / 2).ravel()
        ws = ((knots[1:] - knots[:-1])[:, None] * w / 2).ravel()
        Phi = self.model.basis.phi(s)  # (q, 3, m)
        k = np.array([spec.bending_rigidity, spec.bending_rigidity, spec.torsional_rigidity])
        self.Kc = np.einsum("q,qim,i,qin->mn", ws, Phi, k, Phi)
        self.scale = task.actions.scale / 2.0  # N per unit of normalised action

    def jacobian(self, c: np.ndarray) -> np.ndarray:
        """(3, k) d tip / d normalised action at c, m."""
        T = self.model.frames(c, np.array([self.L]))[0]
        Jb = self.model.body_jacobian(c, self.L)  # (6, m), [omega; v] in T(L)
        dp_dc = T[:3, :3] @ Jb[3:]
        Jl = self.model.measurement_jacobian(c)[self.tendon_rows]  # (k, m)
        dc_dtau = -np.linalg.solve(self.Kc, Jl.T)  # (m, k)
        return dp_dc @ dc_dtau * self.scale

    def tip(self, c: np.ndarray) -> np.ndarray:
        return self.model.frames(c, np.array([self.L]))[0, :3, 3]

    def action(self, c, tip, target, a_prev, a_rest) -> np.ndarray:
        """The next normalised command: a damped least-squares step towards the target with
        the actuators at a limit (pushed further into it) taken out of the solve, so the
        others take over (an active set over the box [-1, 1]^k)."""
        J = self.jacobian(c)
        e = self.gain * (np.asarray(target) - np.asarray(tip))
        k = len(a_prev)
        free = np.ones(k, dtype=bool)
        da = np.zeros(k)
        for _ in range(k):
            Jf = J[:, free]
            JJt = Jf @ Jf.T
            mu = self.damping * np.trace(JJt) / 3 + 1e-12
            Jp = Jf.T @ np.linalg.inv(JJt + mu * np.eye(3))
            null = np.eye(free.sum()) - Jp @ Jf
            d = Jp @ e + self.null_gain * null @ (a_rest - a_prev)[free]
            da[:] = 0.0
            da[free] = d
            out = free & (
                ((a_prev >= 1.0 - 1e-9) & (da > 0)) | ((a_prev <= -1.0 + 1e-9) & (da < 0))
            )
            if not out.any():
                break
            free &= ~out
            if not free.any():
                break
        big = np.max(np.abs(da))
        if big > self.max_step:
            da *= self.max_step / big
        return np.clip(a_prev + da, -1.0, 1.0)


TARGET_RGB = [220, 40, 40]


class RerunRecorder(gym.Wrapper):
    """Records a stringsense env with rerun: the scenario recordings' entities (true disks,
    backbone and lines, the estimate's disks, backbone and 2-sigma band when the env runs
    the estimator, the tip load) plus the target, one step of the ``env_step`` timeline per
    env step (continuing across episodes; ``episode`` is logged beside it).  The file is
    handled by tools.recording.Recorder (written whole on :meth:`close`); the per-step
    logging is its own, as the Recorder's is per scenario configuration."""

    def __init__(self, env: gym.Env, path, samples: int = 30):
        super().__init__(env)
        self.recorder = Recorder(path, "env", samples=samples)
        self.path = self.recorder.path
        self._s = None
        self._step = 0
        self._episode = -1
        self._disk_paths: set[str] = set()

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._episode += 1
        self._log(info, 0.0)
        return obs, info

    def step(self, action):
        obs, reward, term, trunc, info = self.env.step(action)
        self._log(info, reward)
        return obs, reward, term, trunc, info

    def _disks(self, path: str, T: np.ndarray, rgb) -> None:
        import rerun as rr
        from scipy.spatial.transform import Rotation

        rec = self.recorder.rec
        if path not in self._disk_paths:
            d = self.env.unwrapped.task.spec.disk
            for k in range(len(T)):
                rr.log(
                    f"{path}/disk{k + 1}",
                    rr.Cylinders3D(lengths=[d.thickness], radii=[d.radius], colors=[rgb]),
                    static=True,
                    recording=rec,
                )
            self._disk_paths.add(path)
        for k, q in enumerate(Rotation.from_matrix(T[:, :3, :3]).as_quat()):  # x-y-z-w
            rr.log(
                f"{path}/disk{k + 1}",
                rr.Transform3D(translation=T[k, :3, 3], quaternion=rr.Quaternion(xyzw=q)),
                recording=rec,
            )

    def _lines(self, robot) -> None:
        import mujoco
        import rerun as rr

        m, d = robot.model, robot.data
        B = robot.base_frame()
        strips, colors = [], []
        for ln in robot.spec.lines:
            i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, robot.info.line_tendons[ln.name])
            adr, num = m.tendon_adr[i], m.tendon_num[i]
            ids = m.wrap_objid[adr : adr + num]
            strips.append((d.site_xpos[ids] - B[:3, 3]) @ B[:3, :3])
            colors.append(STRING_RGB if ln.role == "string" else TENDON_RGB)
        rr.log(
            "world/true/lines",
            rr.LineStrips3D(strips, colors=colors, radii=[0.0006]),
            recording=self.recorder.rec,
        )

    def _log(self, info: dict, reward: float) -> None:
        import rerun as rr

        u = self.env.unwrapped
        robot, task, rec = u.physics.robot, u.task, self.recorder.rec
        if self._s is None:
            self.recorder.static(robot, task.sensing)
            self._s = np.linspace(0.0, task.spec.length, self.recorder.samples)
        s = self._s
        rr.set_time("env_step", sequence=self._step, recording=rec)
        self._step += 1
        self._disks("world/true/disks", robot.disk_poses(), TRUE_RGB)
        rr.log(
            "world/true/backbone",
            rr.LineStrips3D([robot.backbone_points(s)], colors=[TRUE_RGB], radii=[0.0015]),
            recording=rec,
        )
        self._lines(robot)
        w = u.physics.tip_wrench
        rr.log(
            "world/loads",
            rr.Arrows3D(
                origins=[info["tip"]], vectors=[0.005 * w[:3]], colors=[[220, 40, 40]]
            ),  # 5 mm per N (the tip wrench is world-frame; the base frame is the world's here)
            recording=rec,
        )
        c = task._c
        if task.needs_estimate and c is not None:
            m = task.sensing
            self._disks("world/estimate/strings/disks", m.frames(c, task.disk_s), EST_RGB)
            P = m.frames(c, s)[:, :3, 3]
            rr.log(
                "world/estimate/strings/backbone",
                rr.LineStrips3D([P], colors=[EST_RGB], radii=[0.0015]),
                recording=rec,
            )
            cov = m.position_covariance(c, s[1:], task.sigma)
            sd = np.sqrt(np.clip(np.linalg.eigvalsh(cov)[:, -1], 0, None))
            rr.log(
                "world/estimate/uncertainty",
                rr.Points3D(P[1:], radii=2 * sd, colors=[[*EST_RGB, 60]]),
                recording=rec,
            )
            rr.log(
                "errors/position/estimate/end_disk",
                rr.Scalars(1e3 * info["estimation_error"]),
                recording=rec,
            )
        target = np.reshape(info["target"], (-1, 3))
        rr.log("world/target", rr.Points3D(target, radii=0.004, colors=[TARGET_RGB]), recording=rec)
        rr.log("errors/position/target/tip", rr.Scalars(1e3 * info["tip_error"]), recording=rec)
        rr.log("reward", rr.Scalars(float(reward)), recording=rec)
        rr.log("episode", rr.Scalars(float(self._episode)), recording=rec)
        for name, v in info["reward_terms"].items():
            rr.log(f"reward_terms/{name}", rr.Scalars(float(v)), recording=rec)

    def close(self):
        super().close()
        self.recorder.close()


def _blocks(env) -> dict[str, slice]:
    out, i = {}, 0
    for g in env.unwrapped.task.groups():
        out[g.name] = slice(i, i + g.size)
        i += g.size
    return out


def make_env(env_id: str, policy: str, **options):
    if policy not in POLICIES:
        raise ValueError(f"policy: must be one of {list(POLICIES)}, got {policy!r}")
    if env_id not in envs.ENV_IDS:  # before gym.make, whose NameNotFound is a traceback
        raise ValueError(
            f"--env: unknown environment {env_id!r}; registered: {sorted(envs.ENV_IDS)}"
        )
    if env_id not in RR_ENV_IDS and policy != "random":
        raise ValueError(
            f"--env: the resolved-rate policies control {list(RR_ENV_IDS)}, got {env_id!r} "
            "(use --policy random for the others)"
        )
    obs = {"estimate-rr": "estimate", "privileged-rr": "privileged"}.get(policy, "sensors")
    options.setdefault("observation", obs)
    return gym.make(env_id, **options)


def run_episode(env, policy: str, seed: int, controller: ResolvedRate | None):
    """One episode; returns (final true tip error, mean true tip error, clipped steps)."""
    o, info = env.reset(seed=seed)
    u = env.unwrapped
    blocks = _blocks(env) if not isinstance(o, dict) else {}
    a = np.asarray(o[blocks["command"]]) if blocks else np.zeros(env.action_space.shape)
    a_rest = np.zeros_like(a)  # the null-space motion keeps tensions mid-range
    errs = []
    rng = np.random.default_rng(seed)
    while True:
        if policy == "random":
            a = rng.uniform(-1, 1, env.action_space.shape)
        else:
            target = o[blocks["target"]]
            if policy == "estimate-rr":
                c = o[blocks["coefficients"]]
                tip = controller.tip(c)
            else:
                tip = o[blocks["disk_positions"]][-3:]
                c = u.task.sensing.solve(u.physics.true_channels(), c0=u.task._c).c
                u.task._c = c
            a = controller.action(c, tip, target, a, a_rest)
        o, _r, term, trunc, info = env.step(a.astype(np.float32))
        errs.append(info["tip_error"])
        if term or trunc:
            break
    return float(errs[-1]), float(np.mean(errs)), int(info["clipped_steps"]), info["failure"]


def evaluate(
    env_id: str,
    policy: str,
    episodes: int,
    seed: int = 0,
    progress: bool = True,
    save=None,
    **options,
) -> dict:
    """Run ``episodes`` seeded episodes (seeds seed .. seed + episodes - 1); ``save``: write
    a rerun recording of them there."""
    env = make_env(env_id, policy, **options)
    if save is not None:
        env = RerunRecorder(env, save)
    ctrl = None if policy == "random" else ResolvedRate(env.unwrapped.task)
    radius = env.unwrapped.task.success_radius
    final, mean, failures = [], [], []
    it = range(seed, seed + episodes)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc=f"{policy} on {env_id}", unit="episode", file=sys.stderr)
    for s in it:
        f, m, _clip, fail = run_episode(env, policy, s, ctrl)
        final.append(f)
        mean.append(m)
        if fail:
            failures.append({"seed": s, "failure": fail})
    env.close()
    final, mean = np.array(final), np.array(mean)
    extra = {"recording": str(env.path)} if save is not None else {}
    return {
        "env": env_id,
        "policy": policy,
        "episodes": episodes,
        "options": {k: v for k, v in options.items() if k != "preset" or isinstance(v, str)},
        "success_radius_m": radius,
        "success_rate": float(np.mean(final <= radius)),
        "final_error_mm_mean": 1e3 * float(final.mean()),
        "final_error_mm_max": 1e3 * float(final.max()),
        "final_error_mm_median": 1e3 * float(np.median(final)),
        "mean_error_mm": 1e3 * float(mean.mean()),
        "failures": failures,
        **extra,
    }


def study(env_id: str, episodes: int, seed: int = 0, progress: bool = True) -> list[dict]:
    """Success and error against disturbance and noise; privileged-rr as the reference."""
    rows = []
    cases = [("privileged-rr", 0.0, None)]
    cases += [("estimate-rr", d, None) for d in (0.0, 2.0, 5.0)]
    cases += [("estimate-rr", 0.0, n) for n in (0.0, 3e-5, 1e-4)]
    cases += [("privileged-rr", 5.0, None)]
    for pol, dist, noise in cases:
        r = evaluate(env_id, pol, episodes, seed, progress, disturbance=dist, noise=noise)
        r["disturbance_N"], r["noise_m"] = dist, noise
        rows.append(r)
    return rows


def _text(doc: dict) -> str:
    if "study" in doc:
        rows = [
            (
                r["policy"],
                r["disturbance_N"],
                "spec (10 um)" if r["noise_m"] is None else f"{1e6 * r['noise_m']:g} um",
                f"{100 * r['success_rate']:.0f} %",
                r["final_error_mm_mean"],
                r["final_error_mm_max"],
                r["mean_error_mm"],
            )
            for r in doc["study"]
        ]
        return format_table(
            ["policy", "disturbance (N)", "noise", "success", "final mm", "final max", "mean mm"],
            rows,
            title=f"control study on {doc['env']}, {doc['episodes']} seeded episodes per row",
        )
    r = doc
    lines = [
        f"{r['policy']} on {r['env']}: {r['episodes']} episodes",
        f"success (true tip within {1e3 * r['success_radius_m']:g} mm at the end): "
        f"{100 * r['success_rate']:.0f} %",
        f"final tip error: mean {r['final_error_mm_mean']:.3g} mm, median "
        f"{r['final_error_mm_median']:.3g} mm, max {r['final_error_mm_max']:.3g} mm",
        f"mean tip error over the episode: {r['mean_error_mm']:.3g} mm",
    ]
    if r["failures"]:
        lines.append(f"physics failures (truncated): {r['failures']}")
    if "recording" in r:
        lines.append(f"recording: {r['recording']}  (rerun {r['recording']})")
    return "\n".join(lines)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--env",
        default="stringsense/TipReach-v0",
        help=f"a stringsense env id {sorted(envs.ENV_IDS)}; the resolved-rate policies "
        f"control only {list(RR_ENV_IDS)}, --policy random any of them",
    )
    p.add_argument(
        "--policy",
        default="estimate-rr",
        choices=POLICIES,
        help=f"controller; estimate-rr and privileged-rr need --env in {list(RR_ENV_IDS)}",
    )
    p.add_argument("--episodes", type=int, default=10, help="seeded episodes")
    p.add_argument("--seed", type=int, default=0, help="first episode seed")
    p.add_argument(
        "--disturbance",
        type=float,
        default=None,
        help="largest random tip force, N (default: the env's 2 N)",
    )
    p.add_argument(
        "--noise",
        type=quantity_type("--noise", "length"),
        default=None,
        help="encoder noise std: '10 um', or a bare number in m (default: the spec's)",
    )
    p.add_argument(
        "--dynamics", default="dynamic", choices=("dynamic", "quasistatic"), help="env dynamics"
    )
    p.add_argument("--save", default=None, help="write a rerun recording (.rrd)")
    p.add_argument("--table", action="store_true", help="the disturbance/noise study")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def check_save(path: Path) -> None:
    """Refuse a --save path that cannot take a recording, before any episode runs."""
    if path.suffix != ".rrd":
        raise ValueError(f"--save: give a rerun recording file ending in .rrd, got {str(path)!r}")
    if path.is_dir():
        raise ValueError(f"--save: {path} is a folder; give a .rrd file")
    for q in path.parents:
        if q.exists():
            if not q.is_dir():
                raise ValueError(f"--save: {q} is a file, so {path} cannot be written")
            break


def run(args: argparse.Namespace) -> int:
    if args.episodes < 1:
        raise ValueError(f"--episodes: must be >= 1, got {args.episodes}")
    if args.seed < 0:
        raise ValueError(f"--seed: must be an integer >= 0, got {args.seed}")
    if args.save is not None:
        check_save(Path(args.save))
    progress = not args.no_progress
    if args.table:
        given = [f"--{n}" for n in ("disturbance", "noise", "save") if getattr(args, n) is not None]
        if given:  # the study sets its own disturbances and noise levels and records nothing
            raise ValueError(f"--table: runs its own study; it does not take {given}")
        doc = {
            "env": args.env,
            "episodes": args.episodes,
            "study": study(args.env, args.episodes, args.seed, progress),
        }
        emit(doc, _text(doc), args.json)
        return 0
    options = {"dynamics": args.dynamics}
    if args.disturbance is not None:
        options["disturbance"] = args.disturbance
    if args.noise is not None:
        options["noise"] = args.noise
    doc = evaluate(args.env, args.policy, args.episodes, args.seed, progress, args.save, **options)
    emit(doc, _text(doc), args.json)
    return 0 if math.isfinite(doc["final_error_mm_mean"]) else 1
