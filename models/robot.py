"""VirtualRobot: the MuJoCo segment as the estimator's "real robot".

It takes actuation and loads, settles to static equilibrium (or steps dynamics), reports what
the robot's sensors would (string encoders, tendon/capstan encoders, with the encoder model)
and, separately, the ground truth (every disk's pose).

Statics.  With zero velocity the static residual is ``qfrc_smooth`` after ``mj_forward``
(passive springs, actuators, applied loads, minus gravity).  :meth:`settle` solves residual = 0
by Newton's method with a finite-difference Jacobian, a backtracking line search and, when a
full step fails, load continuation; it reports convergence and raises :class:`SettleError`
(restoring the previous state) rather than return a shape it did not reach.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from .build import build_model
from .spec import RobotSpec


class SettleError(RuntimeError):
    """settle() did not reach static equilibrium; ``result`` says how far it got."""

    def __init__(self, message: str, result: SettleResult):
        super().__init__(message)
        self.result = result


class SimulationDiverged(RuntimeError):
    """MuJoCo reported a warning while stepping (it resets mjData silently)."""


@dataclass
class SettleResult:
    converged: bool
    residual: float  # max |qfrc_smooth| at the end, N m (or N)
    iterations: int
    load_steps: int
    message: str = ""


@dataclass
class Load:
    """A wrench on a body at a point: force (N) and moment (N m); ``frame`` "world" or "body"
    (a follower load in the body's frame); ``point`` in the body frame (m)."""

    body: int
    force: np.ndarray
    moment: np.ndarray
    point: np.ndarray
    frame: str = "world"
    name: str = ""


@dataclass
class Reading:
    """What the sensors report.  ``channels`` follow ``RobotSpec.channels()``: strings, then
    tendons (tension mode) or capstans (displacement of eq. 46 from the motor encoder)."""

    channels: np.ndarray
    names: list[str]
    lines: dict[str, float] = field(default_factory=dict)  # true line lengths (m), no noise


class VirtualRobot:
    """A RobotSpec in MuJoCo with named read-outs.

    ``actuate(tensions=..., capstan_angles=..., base_angle=...)``, ``apply_load(...)``,
    ``settle()``, ``step(n)``, ``read()``, ``disk_poses()``.
    """

    def __init__(self, spec: RobotSpec, timestep: float = 1e-3, seed: int | None = None):
        self.spec = spec
        self.model, self.info = build_model(spec, timestep)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._g0 = m.opt.gravity.copy()
        self._rng = np.random.default_rng(spec.encoder.seed if seed is None else seed)
        self.loads: list[Load] = []
        self.max_joint_step = 0.1  # rad per Newton iteration (trust region)
        self._smooth_eps = 0.0
        self._bias = np.zeros(m.nv)
        ball = np.flatnonzero(m.jnt_type == mujoco.mjtJoint.mjJNT_BALL)
        self._ball_q = (m.jnt_qposadr[ball][:, None] + np.arange(4)).astype(int)
        self._ball_d = (m.jnt_dofadr[ball][:, None] + np.arange(3)).astype(int)
        delta = self.info.torsion_delta
        self._tdelta = np.zeros(len(ball)) if delta is None else np.asarray(delta, dtype=float)
        self._id = lambda kind, name: mujoco.mj_name2id(m, kind, name)
        self.disk_body = np.array(
            [self._id(mujoco.mjtObj.mjOBJ_BODY, n) for n in self.info.disk_names], dtype=int
        )
        self.link_body = np.array(
            [self._id(mujoco.mjtObj.mjOBJ_BODY, n) for n in self.info.body_names], dtype=int
        )
        self.mount_body = self._id(mujoco.mjtObj.mjOBJ_BODY, "mount")
        self._tendon = {
            ln: self._id(mujoco.mjtObj.mjOBJ_TENDON, t) for ln, t in self.info.line_tendons.items()
        }
        self._loop = {
            lp: self._id(mujoco.mjtObj.mjOBJ_TENDON, t) for lp, t in self.info.loop_tendons.items()
        }
        act = lambda name: self._id(mujoco.mjtObj.mjOBJ_ACTUATOR, name)  # noqa: E731
        self._motor = {ln: act(a) for ln, a in self.info.tendon_actuators.items()}
        self._spring = {ln: act(a) for ln, a in self.info.spring_actuators.items()}
        self._servo = {lp: act(a) for lp, a in self.info.loop_actuators.items()}
        self._base_act = act(self.info.base_actuator) if self.info.base_actuator else None
        self._servo_ids = np.array(list(self._servo.values()), dtype=int)
        self._servo_ten = np.array([self._loop[lp] for lp in self._servo], dtype=int)
        self._servo_kp = m.actuator_gainprm[self._servo_ids, 0].copy()
        self._channel_names = [ch.name for ch in spec.channels()]
        self.capstan_angles = np.zeros(len(spec.actuation.capstans))
        self.base_angle = 0.0
        mujoco.mj_forward(m, self.data)
        self._loop0 = {lp: float(self.data.ten_length[i]) for lp, i in self._loop.items()}
        self._line0 = {ln: float(self.data.ten_length[i]) for ln, i in self._tendon.items()}
        for _ln, a in self._spring.items():
            self.data.ctrl[a] = self.model.actuator_ctrlrange[a, 1]
        self.actuate(
            capstan_angles=self.capstan_angles,
            base_angle=0.0 if self._base_act is not None else None,
        )
        self.bias = self._encoder_bias()

    # ------------------------------------------------------------------ commands
    @property
    def tendon_names(self) -> list[str]:
        return list(self._motor)

    def actuate(self, tensions=None, capstan_angles=None, base_angle=None) -> None:
        """Set the commands.  tensions: {tendon: N} or a sequence in ``tendon_names`` order
        (tension mode, >= 0); capstan_angles: rad per capstan (capstan mode); base_angle: rad."""
        spec = self.spec
        if tensions is not None:
            if spec.actuation.mode != "tension":
                raise ValueError("tensions: this robot is displacement-controlled (capstan mode)")
            if not isinstance(tensions, dict):
                vals = np.asarray(tensions, dtype=float).reshape(-1)
                if vals.size != len(self._motor):
                    raise ValueError(
                        f"tensions: expected {len(self._motor)} values, got {vals.size}"
                    )
                tensions = dict(zip(self._motor, vals, strict=True))
            hi = spec.actuation.max_tension
            for name, t in tensions.items():
                if name not in self._motor:
                    raise ValueError(
                        f"tensions: unknown tendon {name!r}; tendons: {list(self._motor)}"
                    )
                if not (math.isfinite(t) and 0 <= t <= hi):
                    raise ValueError(
                        f"tensions[{name!r}]: must be in [0, {hi:g}] N (pull only), got {t}"
                    )
                self.data.ctrl[self._motor[name]] = t
        if capstan_angles is not None:
            caps = spec.actuation.capstans
            ang = np.asarray(capstan_angles, dtype=float).reshape(-1)
            if ang.size != len(caps):
                raise ValueError(f"capstan_angles: expected {len(caps)} values, got {ang.size}")
            for cap, a in zip(caps, ang, strict=True):
                if not (math.isfinite(a) and abs(a) <= cap.max_angle):
                    raise ValueError(
                        f"capstan_angles[{cap.name!r}]: must be in [-{cap.max_angle:g}, "
                        f"{cap.max_angle:g}] rad, got {a}"
                    )
            self.capstan_angles = ang.copy()
            for cap, a in zip(caps, ang, strict=True):
                d = float(cap.displacement(a))
                pre = cap.pretension / cap.stiffness
                for lp in cap.haul:
                    self.data.ctrl[self._servo[lp]] = self._loop0[lp] - pre - d
                for lp in cap.payout:
                    self.data.ctrl[self._servo[lp]] = self._loop0[lp] - pre + d
        if base_angle is not None:
            if self._base_act is None:
                raise ValueError("base_angle: this robot has no base joint (actuation.base_joint)")
            if not (math.isfinite(base_angle) and abs(base_angle) <= math.pi):
                raise ValueError(f"base_angle: must be in [-pi, pi] rad, got {base_angle}")
            self.base_angle = float(base_angle)
            self.data.ctrl[self._base_act] = base_angle

    def body_at(self, s: float) -> tuple[int, float]:
        """(body id, offset along its z axis) of the backbone point at arc length s (m)."""
        L = self.spec.length
        if not (0 <= s <= L * (1 + 1e-12)):
            raise ValueError(f"s: must lie on the backbone, [0, {L:g}] m, got {s}")
        js = self.info.joints_s
        i = int(np.searchsorted(js, s, side="right")) - 1
        if i < 0:
            return self.mount_body, float(s)
        return int(self.link_body[i]), float(s - js[i])

    def apply_load(
        self,
        force=(0, 0, 0),
        moment=(0, 0, 0),
        *,
        disk: int | None = None,
        s: float | None = None,
        point=(0, 0, 0),
        frame: str = "world",
        name: str = "",
    ) -> Load:
        """Add a wrench at a disk (1..n) or at arc length s, at ``point`` (m) in that frame.

        frame "world": fixed world directions; "body": follows the body (follower load)."""
        if frame not in ("world", "body"):
            raise ValueError(f"frame: must be 'world' or 'body', got {frame!r}")
        if (disk is None) == (s is None):
            raise ValueError("apply_load: give exactly one of disk= or s=")
        f = np.asarray(force, dtype=float).reshape(3)
        mo = np.asarray(moment, dtype=float).reshape(3)
        pt = np.asarray(point, dtype=float).reshape(3)
        if not (np.all(np.isfinite(f)) and np.all(np.isfinite(mo)) and np.all(np.isfinite(pt))):
            raise ValueError("apply_load: force, moment and point must be finite")
        if disk is not None:
            n = len(self.disk_body)
            if not 1 <= disk <= n:
                raise ValueError(f"disk: must be in [1, {n}], got {disk}")
            body = int(self.disk_body[disk - 1])
        else:
            js = self.info.joints_s
            j = int(np.argmin(np.abs(js - s)))
            if abs(js[j] - s) <= 1e-9 * self.spec.length:
                # exactly on a joint: half on each side, the lumping of a point load that
                # keeps the element's curvature second-order accurate
                parent = self.mount_body if j == 0 else int(self.link_body[j - 1])
                off = js[j] - (0.0 if j == 0 else js[j - 1])
                halves = [
                    Load(parent, f / 2, mo / 2, pt + np.array([0.0, 0.0, off]), frame, name),
                    Load(int(self.link_body[j]), f / 2, mo / 2, pt.copy(), frame, name),
                ]
                self.loads.extend(halves)
                return halves[1]
            body, off = self.body_at(float(s))
            pt = pt + np.array([0.0, 0.0, off])
        load = Load(body, f, mo, pt, frame, name)
        self.loads.append(load)
        return load

    def hang_weight(self, mass: float, disk: int, g: float = 9.81) -> Load:
        """A weight of ``mass`` kg hanging from a disk's centre (world -z)."""
        if not (math.isfinite(mass) and mass >= 0):
            raise ValueError(f"mass: must be >= 0 kg, got {mass}")
        return self.apply_load(force=(0, 0, -mass * g), disk=disk, name=f"weight {mass:g} kg")

    def clear_loads(self) -> None:
        self.loads.clear()

    def reset(self) -> None:
        """Straight, at rest (qpos0), loads kept, commands kept."""
        self.data.qpos[:] = self.model.qpos0
        self.data.qvel[:] = 0.0
        mujoco.mj_forward(self.model, self.data)

    def set_gravity(self, g) -> None:
        """World gravity vector (m/s^2)."""
        g = np.asarray(g, dtype=float).reshape(3)
        if not np.all(np.isfinite(g)):
            raise ValueError("gravity: must be finite")
        self._g0 = g.copy()
        self.model.opt.gravity[:] = g

    # ------------------------------------------------------------------ statics
    def _apply(self, scale: float = 1.0) -> None:
        """Map the loads onto qfrc_applied at the current kinematics."""
        d = self.data
        d.qfrc_applied[:] = 0.0
        for ld in self.loads:
            R = d.xmat[ld.body].reshape(3, 3)
            p = d.xpos[ld.body] + R @ ld.point
            f, mo = (R @ ld.force, R @ ld.moment) if ld.frame == "body" else (ld.force, ld.moment)
            mujoco.mj_applyFT(self.model, d, scale * f, scale * mo, p, ld.body, d.qfrc_applied)

    def _residual(self, q: np.ndarray, scale: float, correction: bool = True) -> np.ndarray:
        """qfrc_smooth at zero velocity without the mass matrix: passive + actuator + applied
        - bias (gravity), from the position-stage functions only.  mj_forward would also
        factor the dense chain's mass matrix, 10x the cost of the rest, and Newton needs nv
        of these per Jacobian."""
        m, d = self.model, self.data
        d.qpos[:] = q
        d.qvel[:] = 0.0
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_tendon(m, d)
        mujoco.mj_transmission(m, d)
        mujoco.mj_comVel(m, d)
        mujoco.mj_passive(m, d)
        mujoco.mj_fwdActuation(m, d)
        self._apply(scale)
        mujoco.mj_rne(m, d, 0, self._bias)
        r = d.qfrc_passive + d.qfrc_actuator + d.qfrc_applied - self._bias
        if correction and self._ball_q.size:
            r += self.torsion_correction(q)
        if self._smooth_eps > 0 and self._servo_ids.size:
            r += self._smoothed_servo_change()
        return r

    def _smoothed_servo_change(self) -> np.ndarray:
        """Replace each pull-only servo's clamp max(0, x) (x = kp (length - target)) by the
        softplus eps log(1 + exp(x / eps)) while settle() homes in on the slack/taut switch;
        the final Newton pass runs with eps = 0, MuJoCo's own force."""
        m, d = self.model, self.data
        a = self._servo_ids
        eps = self._smooth_eps
        x = self._servo_kp * (d.ten_length[self._servo_ten] - d.ctrl[a])
        smooth = eps * np.logaddexp(0.0, x / eps)
        f_new = -np.minimum(smooth, -m.actuator_forcerange[a, 0])  # keep any tension limit
        J = d.ten_J.reshape(m.ntendon, m.nv)[self._servo_ten]
        return (f_new - d.actuator_force[a]) @ J

    def _newton(self, q, scale, tol, max_iter):
        """Newton on the joint manifold (ball joints move by mj_integratePos).

        The finite-difference Jacobian (nv residuals) is computed at the start and whenever
        a step fails; in between, Broyden's rank-one update keeps it current at the cost of
        one residual per iteration (superlinear instead of quadratic convergence).  With
        pull-only servos, whose slack switch a secant cannot follow, it is recomputed at every
        iteration.
        """
        m = self.model
        eps = 1e-7
        r = self._residual(q, scale)

        def moved(q0, dq):
            q1 = q0.copy()
            mujoco.mj_integratePos(m, q1, dq, 1.0)
            return q1

        K, fresh = None, False
        for it in range(1, max_iter + 1):
            if np.max(np.abs(r)) <= tol:
                return q, r, it - 1, True
            if K is None:
                K, fresh = self._jacobian(q, r, scale, moved, eps), True
            try:
                dq = -np.linalg.solve(K, r)
            except np.linalg.LinAlgError:
                if fresh:
                    return q, r, it, False
                K = None
                continue
            if not np.all(np.isfinite(dq)):
                if fresh:
                    return q, r, it, False
                K = None
                continue
            # trust region: no joint turns more than 0.1 rad per iteration, so Newton stays on
            # the branch it started on (a folded segment has spurious equilibria)
            big = np.max(np.abs(dq))
            if big > self.max_joint_step:
                dq *= self.max_joint_step / big
            f0 = r @ r
            alpha = 1.0
            while alpha > 1e-4:
                qn = moved(q, alpha * dq)
                rn = self._residual(qn, scale)
                if rn @ rn < f0 or np.max(np.abs(rn)) <= tol:
                    break
                alpha *= 0.5
            else:
                if fresh:
                    return q, r, it, False
                K = None  # the updated Jacobian misled the step: recompute it
                continue
            step = alpha * dq
            if self._servo_ids.size:
                K = None  # pull-only servos switch on and off: keep the true tangent
            else:
                K = K + np.outer(rn - r - K @ step, step) / (step @ step)
            fresh = False
            q, r = qn, rn
        return q, r, max_iter, bool(np.max(np.abs(r)) <= tol)

    def _jacobian(self, q, r, scale, moved, eps):
        """Forward-difference d residual / dq (nv, nv).  The torsion correction acts on each
        ball joint alone, so its block-diagonal part comes from 3 perturbations of all joints
        at once instead of nv."""
        nv = self.model.nv
        K = np.empty((nv, nv))
        e = np.zeros(nv)
        corr0 = self.torsion_correction(q) if self._ball_q.size else None
        base = r - corr0 if corr0 is not None else r
        for j in range(nv):
            e[j] = eps
            K[:, j] = (self._residual(moved(q, e), scale, correction=False) - base) / eps
            e[j] = 0.0
        if corr0 is not None:
            D = self._ball_d
            for k in range(3):
                e[:] = 0.0
                e[D[:, k]] = eps
                col = (self.torsion_correction(moved(q, e)) - corr0) / eps
                for i in range(3):
                    K[D[:, i], D[:, k]] += col[D[:, i]]
        return K

    def torsion_correction(self, qpos: np.ndarray) -> np.ndarray:
        """Generalised force (nv,) of the torsion stiffness beyond MuJoCo's isotropic ball
        spring: energy (GJ - EI) / (2 h) phi_z^2 per joint, phi the rotation vector of the
        joint, force -J_r^-T(phi) dE/dphi (J_r the right Jacobian of SO(3), as the ball
        joint's velocity is in the child frame)."""
        out = np.zeros(self.model.nv)
        if self._ball_q.size == 0:
            return out
        quat = qpos[self._ball_q]  # (N, 4) w x y z
        v = quat[:, 1:]
        sv = np.linalg.norm(v, axis=1)
        w = quat[:, 0]
        theta = 2 * np.arctan2(sv, w)
        scale = np.where(sv > 1e-12, theta / np.where(sv > 1e-12, sv, 1.0), 2.0)
        phi = v * scale[:, None]
        g = np.zeros_like(phi)
        g[:, 2] = self._tdelta * phi[:, 2]
        t2 = theta * theta
        small = theta < 1e-3
        ts = np.where(small, 1.0, theta)
        cc = np.where(
            small, 1 / 12 + t2 / 720, 1 / ts**2 - (1 + np.cos(ts)) / (2 * ts * np.sin(ts))
        )
        pg = np.cross(phi, g)
        tau = g - 0.5 * pg + cc[:, None] * np.cross(phi, pg)
        out[self._ball_d] = -tau
        return out

    def settle(
        self,
        tol: float | None = None,
        max_iter: int = 40,
        max_load_steps: int = 64,
        strict: bool = True,
    ) -> SettleResult:
        """Drive the robot to static equilibrium under the current commands and loads.

        tol: max |residual generalised force| (N m), default 1e-9 of the largest joint spring
        torque at 1 rad.  On failure the previous state is restored and, with ``strict``,
        :class:`SettleError` is raised.
        """
        m, d = self.model, self.data
        q_prev = d.qpos.copy()
        if tol is None:
            tol = 1e-9 * max(1.0, float(np.max(m.jnt_stiffness)))
        g = self._g0.copy()
        # load continuation: scale every load (gravity, applied, actuator commands relative to
        # the current state) from what is already balanced up to 1
        ctrl = d.ctrl.copy()
        lam, step = 0.0, 1.0
        q = q_prev.copy()
        iters, steps = 0, 0
        ok = True
        msg = ""
        ctrl0 = self._ctrl_at_rest(q)
        while lam < 1.0:
            target = min(1.0, lam + step)
            m.opt.gravity[:] = target * g
            d.ctrl[:] = ctrl0 + target * (ctrl - ctrl0)
            qn, it, conv = self._solve_at(q, target, tol, max_iter)
            iters += it
            steps += 1
            if conv:
                q, lam = qn, target
                step = min(1.0, step * 2)
            else:
                step /= 4
                if steps > max_load_steps or step < 1e-4:
                    ok = False
                    msg = f"Newton failed at load fraction {target:.4g} (reached {lam:.4g})"
                    break
        m.opt.gravity[:] = g
        d.ctrl[:] = ctrl
        if ok:
            r = self._residual(q, 1.0)
            res = float(np.max(np.abs(r))) if r.size else 0.0
            result = SettleResult(res <= tol * 10, res, iters, steps, "converged")
            ok = result.converged
            if not ok:
                msg = f"residual {res:.3g} above tolerance {tol:.3g}"
        if not ok:
            self._residual(q_prev, 1.0)
            d.qpos[:] = q_prev
            mujoco.mj_forward(m, d)
            result = SettleResult(False, float("nan"), iters, steps, msg)
            if strict:
                raise SettleError(f"settle: {msg}", result)
            return result
        d.qvel[:] = 0.0
        d.qacc[:] = 0.0
        mujoco.mj_forward(m, d)
        return result

    def _solve_at(self, q, scale, tol, max_iter):
        """Newton at one load fraction.  Pull-only servos: first with their tension limit
        lifted and their slack switch smoothed (eps in N, then 0), then with MuJoCo's exact
        clamp.  A displacement command that would overload a tendon on the way clamps at the
        limit, where the tangent loses kp and Newton stalls; lifting the limit avoids that
        and the last pass restores it."""
        if not self._servo_ids.size:
            q, _, it, conv = self._newton(q, scale, tol, max_iter)
            return q, it, conv
        fr = self.model.actuator_forcerange
        saved = fr[self._servo_ids, 0].copy()
        total = 0
        try:
            fr[self._servo_ids, 0] = -1e12
            for eps in (1.0, 1e-2, 0.0):
                self._smooth_eps = eps
                q, _, it, conv = self._newton(q, scale, tol, max_iter)
                total += it
                if not conv:
                    return q, total, False
        finally:
            self._smooth_eps = 0.0
            fr[self._servo_ids, 0] = saved
        q, _, it, conv = self._newton(q, scale, tol, max_iter)
        return q, total + it, conv

    def _ctrl_at_rest(self, q: np.ndarray) -> np.ndarray:
        """Controls that the current shape already balances, the start of load continuation:
        motors and springs at 0, servos at their current tendon lengths (no force)."""
        c = np.zeros(self.model.nu)
        d = self.data
        d.qpos[:] = q
        mujoco.mj_forward(self.model, d)
        for lp, a in self._servo.items():
            c[a] = d.ten_length[self._loop[lp]]
        if self._base_act is not None:
            c[self._base_act] = d.qpos[0]
        return c

    # ------------------------------------------------------------------ dynamics
    def step(self, n: int = 1) -> None:
        """Advance the dynamics n steps; raise SimulationDiverged on any MuJoCo warning."""
        m, d = self.model, self.data
        before = [int(w.number) for w in d.warning]
        for _ in range(int(n)):
            self._apply()
            if self._ball_q.size:
                d.qfrc_applied += self.torsion_correction(d.qpos)
            mujoco.mj_step(m, d)
            now = [int(w.number) for w in d.warning]
            if now != before:
                bad = [
                    mujoco.mjtWarning(i).name
                    for i, (a, b) in enumerate(zip(now, before, strict=True))
                    if a != b
                ]
                raise SimulationDiverged(f"step: MuJoCo warning {bad} at t = {d.time:.4g} s")

    # ------------------------------------------------------------------ read-outs
    def _encoder_bias(self) -> np.ndarray:
        return np.full(len(self._channel_names), self.spec.encoder.bias)

    def line_lengths(self) -> dict[str, float]:
        """True (hole-to-hole) length of every line, m."""
        return {ln: float(self.data.ten_length[i]) for ln, i in self._tendon.items()}

    def true_channels(self) -> np.ndarray:
        """The channels without encoder effects, in ``spec.channel_layout()`` order: string
        lengths, tendon lengths or the true differential loop displacement (eq. 45)."""
        return self.spec.channel_layout().values(self.line_lengths(), home=self._line0)

    def read(self, noise: bool = True) -> Reading:
        """Encoder readings.  Strings (and tension-mode tendons) are measured at the encoder:
        quantised to the resolution, plus bias and Gaussian noise.  Capstans report eq. 46 of
        the motor-encoder angle (quantised to motor_counts per turn): what the controller
        knows, not the loops' true length change."""
        spec, enc = self.spec, self.spec.encoder
        layout = spec.channel_layout()
        meas = layout.values(self.line_lengths(), home=self._line0)
        lin = layout.indices("string", "tendon")  # lengths measured at an encoder
        caps = {cap.name: (k, cap) for k, cap in enumerate(spec.actuation.capstans)}
        for i in layout.indices("capstan"):
            k, cap = caps[layout.channels[i].name]
            a = self.capstan_angles[k]
            if enc.motor_counts:
                step = 2 * math.pi / enc.motor_counts
                a = step * np.round(a / step)
            # the capstan hauls the loop halves; channel = half the differential (eq. 45)
            meas[i] = -float(cap.displacement(a)) * len(cap.haul)
        if noise:
            if enc.resolution:
                meas[lin] = enc.resolution * np.round(meas[lin] / enc.resolution)
            meas[lin] = meas[lin] + self.bias[lin]
            if enc.noise:
                meas[lin] = meas[lin] + self._rng.normal(scale=enc.noise, size=meas[lin].shape)
        return Reading(meas, list(self._channel_names), self.line_lengths())

    def element_curvature(self) -> np.ndarray:
        """The simulated backbone's curvature, constant per element: the joint's relative
        rotation vector over the element length, (N, 3) in 1/m (local frame)."""
        d = self.data
        parents = np.concatenate([[self.mount_body], self.link_body[:-1]])
        Rp = d.xmat[parents].reshape(-1, 3, 3)
        Rc = d.xmat[self.link_body].reshape(-1, 3, 3)
        rel = np.swapaxes(Rp, -1, -2) @ Rc
        phi = Rotation.from_matrix(rel).as_rotvec()
        return phi / np.diff(self.info.boundaries)[:, None]

    def continuous_lengths(self, nodes: int = 6) -> dict[str, float]:
        """Lengths the lines would have if they followed their path r(s) continuously on the
        simulated backbone (the estimator's continuous-routing assumption), m: eq. 12 with the
        element-wise curvature of :meth:`element_curvature`, Gauss-Legendre per element."""
        spec = self.spec
        b = self.info.boundaries
        u = self.element_curvature()
        x, w = np.polynomial.legendre.leggauss(nodes)
        out = {}
        for ln in spec.lines:
            s0 = 0.0 if ln.mount == "base" else spec.anchor_arc(ln)
            s1 = spec.anchor_arc(ln) if ln.mount == "base" else spec.length
            lo, hi = np.maximum(b[:-1], s0), np.minimum(b[1:], s1)
            e = np.flatnonzero(hi > lo)
            sq = lo[e, None] + (hi - lo)[e, None] * (x + 1) / 2  # (E, q)
            wq = (hi - lo)[e, None] * w / 2
            path = ln.path.to_path()
            r, dr = path.r(sq), path.dr(sq)
            wp = np.cross(np.broadcast_to(u[e, None, :], r.shape), r) + dr
            wp[..., 2] += 1.0
            out[ln.name] = float(np.sum(wq * np.linalg.norm(wp, axis=-1)))
        return out

    def base_frame(self) -> np.ndarray:
        """T(0): the segment's base frame in the world (4, 4)."""
        d = self.data
        T = np.eye(4)
        T[:3, :3] = d.xmat[self.mount_body].reshape(3, 3)
        T[:3, 3] = d.xpos[self.mount_body]
        return T

    def disk_poses(self, frame: str = "base") -> np.ndarray:
        """Ground truth: every disk's pose (n, 4, 4), in the base frame T(0) or the world."""
        d = self.data
        n = len(self.disk_body)
        T = np.tile(np.eye(4), (n, 1, 1))
        T[:, :3, :3] = d.xmat[self.disk_body].reshape(n, 3, 3)
        T[:, :3, 3] = d.xpos[self.disk_body]
        if frame == "world":
            return T
        if frame != "base":
            raise ValueError(f"frame: must be 'base' or 'world', got {frame!r}")
        B = self.base_frame()
        Bi = np.eye(4)
        Bi[:3, :3] = B[:3, :3].T
        Bi[:3, 3] = -B[:3, :3].T @ B[:3, 3]
        return Bi @ T

    def backbone_points(self, s, frame: str = "base") -> np.ndarray:
        """Backbone positions at arc lengths s (k,) -> (k, 3), m (piecewise-rigid bodies)."""
        d = self.data
        out = []
        for si in np.atleast_1d(s):
            b, off = self.body_at(float(si))
            R = d.xmat[b].reshape(3, 3)
            out.append(d.xpos[b] + R[:, 2] * off)
        P = np.array(out)
        if frame == "world":
            return P
        B = self.base_frame()
        return (P - B[:3, 3]) @ B[:3, :3]
