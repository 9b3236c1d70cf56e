"""rerun recordings of a scenario run (rerun-sdk 0.41).

Data preparation stays in the runner; the ``_log_*`` helpers only turn arrays into rerun
archetypes.  Static geometry is logged once; every configuration is one step of the
``config`` timeline.  The recording is written to a temporary file beside the target and
renamed when the run ends, so an interrupted run leaves no half-written ``.rrd``.
"""

from __future__ import annotations

import itertools
import os
import tempfile
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb
from scipy.spatial.transform import Rotation

from models.fileio import default_mode

TRUE_RGB = [70, 130, 220]
EST_RGB = [240, 140, 30]
BASE_RGB = [150, 150, 150]
# further estimators' backbones, in the order the runner lists them after "strings"
OTHER_RGB = [[60, 180, 90], [170, 90, 200], [220, 90, 140], [120, 200, 220]]
STRING_RGB = [250, 170, 40]
TENDON_RGB = [40, 40, 40]


def slug(name: str) -> str:
    """An entity-path-safe name: "strings, hole-to-hole" -> "strings_hole_to_hole"."""
    out = "".join(ch if ch.isalnum() else "_" for ch in name.replace("+", "plus"))
    return "_".join(p for p in out.split("_") if p)


def _quat_xyzw(R: np.ndarray) -> np.ndarray:
    """Rotation matrices (k, 3, 3) -> quaternions x-y-z-w (rerun's order)."""
    return Rotation.from_matrix(R).as_quat()


def blueprint(length: float | None = None) -> rrb.Blueprint:
    """3D view beside the error and length-residual plots; with the segment ``length`` (m)
    the camera looks at the segment's middle from 45 deg off its bending planes."""
    eye = None
    if length is not None:
        eye = rrb.EyeControls3D(
            position=[0.8 * length, -0.8 * length, 0.75 * length],
            look_target=[0.0, 0.0, 0.5 * length],
            eye_up=[0.0, 0.0, 1.0],
        )
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(name="robot", origin="world", eye_controls=eye),
            rrb.Vertical(
                rrb.TimeSeriesView(name="position error (mm)", origin="errors/position"),
                rrb.TimeSeriesView(name="angle error (deg)", origin="errors/angle"),
                rrb.TimeSeriesView(
                    name="measured - predicted length (um)", origin="lengths/residual"
                ),
            ),
            column_shares=[3, 2],
        ),
        collapse_panels=True,
    )


class Recorder:
    """Collects a run into a rerun recording; :meth:`close` writes it whole."""

    def __init__(self, path: str | os.PathLike, name: str, samples: int = 40):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(
            prefix=f".{self.path.name}.", suffix=".tmp", dir=self.path.parent
        )
        os.close(fd)
        self._tmp = Path(tmp)
        self.rec = rr.RecordingStream("stringsense", make_default=False)
        self.rec.save(str(self._tmp), default_blueprint=blueprint())
        self.samples = samples
        self._closed = False

    # -------------------------------------------------------------- static
    def static(self, robot, model) -> None:
        spec = robot.spec
        rr.send_blueprint(
            blueprint(spec.length), make_active=True, make_default=True, recording=self.rec
        )
        rr.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True, recording=self.rec)
        d = spec.disk
        r = d.radius if d else 0.01
        t = d.thickness if d else 0.002
        rr.log(
            "world/base_plate",
            rr.Cylinders3D(lengths=[t], radii=[r], centers=[[0, 0, -t / 2]], colors=[BASE_RGB]),
            static=True,
            recording=self.rec,
        )
        self._disk_geom = (t, r)
        self._disks_logged: set[str] = set()
        self._s = np.linspace(0.0, spec.length, self.samples)

    # -------------------------------------------------------------- per configuration
    def log(self, i, step, robot, ests, estimates, y, row, channel_names) -> None:
        rec = self.rec
        rr.set_time("config", sequence=i, recording=rec)
        spec = robot.spec
        T_true = robot.disk_poses()
        self._log_disks("world/true/disks", T_true, TRUE_RGB)
        self._log_backbone("world/true/backbone", robot.backbone_points(self._s), TRUE_RGB)
        others = itertools.cycle(OTHER_RGB)
        for e in ests:
            r = estimates[e.name]
            tag = slug(e.name)
            P = e.model.frames(r.c, self._s)[:, :3, 3]
            if e.name == "strings":
                rgb = EST_RGB
                T = e.model.frames(r.c, np.asarray(spec.disks))
                self._log_disks(f"world/estimate/{tag}/disks", T, rgb)
            else:
                rgb = BASE_RGB if e.name == "actuation only" else next(others)
            self._log_backbone(f"world/estimate/{tag}/backbone", P, rgb)
        # the estimate's uncertainty as a band of 2-sigma spheres along the backbone
        full = ests[0]
        sig = spec.encoder.noise or spec.encoder.resolution / np.sqrt(12)
        cov = full.model.position_covariance(estimates[full.name].c, self._s[1:], sig)
        sd = np.sqrt(np.clip(np.linalg.eigvalsh(cov)[:, -1], 0, None))
        P = full.model.frames(estimates[full.name].c, self._s[1:])[:, :3, 3]
        rr.log(
            "world/estimate/uncertainty",
            rr.Points3D(P, radii=2 * sd, colors=[[*EST_RGB, 60]]),
            recording=rec,
        )
        self._log_lines(robot)
        self._log_loads(robot)
        for e, vals in row["errors"].items():
            for j, name in enumerate(("end_disk", "disk_k")):
                rr.log(f"errors/position/{slug(e)}/{name}", rr.Scalars(vals[j]), recording=rec)
                rr.log(f"errors/angle/{slug(e)}/{name}", rr.Scalars(vals[2 + j]), recording=rec)
        pred = full.model.measure(estimates[full.name].c)
        for name, a, b in zip(channel_names, y, pred, strict=True):
            n = slug(name)
            rr.log(f"lengths/measured/{n}", rr.Scalars(a), recording=rec)
            rr.log(f"lengths/predicted/{n}", rr.Scalars(b), recording=rec)
            rr.log(f"lengths/residual/{n}", rr.Scalars(1e6 * (a - b)), recording=rec)
        rr.log("config/label", rr.TextLog(step.label), recording=rec)

    def _log_disks(self, path, T, rgb) -> None:
        """One entity per disk: a static cylinder in the disk frame, moved by Transform3D."""
        if path not in self._disks_logged:
            t, r = self._disk_geom
            for k in range(len(T)):
                rr.log(
                    f"{path}/disk{k + 1}",
                    rr.Cylinders3D(lengths=[t], radii=[r], colors=[rgb]),
                    static=True,
                    recording=self.rec,
                )
            self._disks_logged.add(path)
        for k, q in enumerate(_quat_xyzw(T[:, :3, :3])):
            rr.log(
                f"{path}/disk{k + 1}",
                rr.Transform3D(translation=T[k, :3, 3], quaternion=rr.Quaternion(xyzw=q)),
                recording=self.rec,
            )

    def _log_backbone(self, path, P, rgb) -> None:
        rr.log(path, rr.LineStrips3D([P], colors=[rgb], radii=[0.0015]), recording=self.rec)

    def _log_lines(self, robot) -> None:
        m, d = robot.model, robot.data
        B = robot.base_frame()
        strips, colors = [], []
        for ln in robot.spec.lines:
            i = robot._tendon[ln.name]
            adr, num = m.tendon_adr[i], m.tendon_num[i]
            ids = m.wrap_objid[adr : adr + num]
            P = (d.site_xpos[ids] - B[:3, 3]) @ B[:3, :3]
            strips.append(P)
            colors.append(STRING_RGB if ln.role == "string" else TENDON_RGB)
        rr.log(
            "world/true/lines",
            rr.LineStrips3D(strips, colors=colors, radii=[0.0006]),
            recording=self.rec,
        )

    def _log_loads(self, robot) -> None:
        d = robot.data
        B = robot.base_frame()
        origins, vectors = [], []
        for ld in robot.loads:
            R = d.xmat[ld.body].reshape(3, 3)
            p = d.xpos[ld.body] + R @ ld.point
            f = R @ ld.force if ld.frame == "body" else ld.force
            origins.append((p - B[:3, 3]) @ B[:3, :3])
            vectors.append(0.005 * (f @ B[:3, :3]))  # 5 mm per N
        rr.log(
            "world/loads",
            rr.Arrows3D(
                origins=np.reshape(origins, (-1, 3)),
                vectors=np.reshape(vectors, (-1, 3)),
                colors=[[220, 40, 40]],
            ),
            recording=self.rec,
        )

    # -------------------------------------------------------------- finish
    def close(self, keep: bool = True) -> Path | None:
        """Flush and move the recording into place (or discard it)."""
        if self._closed:
            return None
        self._closed = True
        self.rec.flush()
        self.rec.disconnect()
        if keep:
            os.chmod(self._tmp, default_mode())
            os.replace(self._tmp, self.path)
            return self.path
        self._tmp.unlink(missing_ok=True)
        return None
