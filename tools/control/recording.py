"""rerun recording of env episodes: a gymnasium wrapper around the scenario Recorder."""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from tools.output.recording import EST_RGB, STRING_RGB, TENDON_RGB, TRUE_RGB, Recorder

TARGET_RGB = [220, 40, 40]


class RerunRecorder(gym.Wrapper):
    """Records a stringsense env with rerun: the scenario recordings' entities (true disks,
    backbone and lines, the estimate's disks, backbone and 2-sigma band when the env runs
    the estimator, the tip load) plus the target, one step of the ``env_step`` timeline per
    env step (continuing across episodes; ``episode`` is logged beside it).  The file is
    handled by tools.output.recording.Recorder (written whole on :meth:`close`); the per-step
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
