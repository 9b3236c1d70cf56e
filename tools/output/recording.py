"""rerun recordings of a scenario run (rerun-sdk 0.41).

Data preparation stays in the runner; the recorder buffers each configuration's arrays and
sends them as columns (``rr.send_columns``) every ``batch`` configurations: logging row by
row made a 480-configuration run 47 MB in 36,793 chunks.  Static geometry is logged once;
every configuration is one step of the ``config`` timeline.  The recording is written to a
temporary file beside the target (named with the writer's pid, so a later run can remove one
that a killed run left) and renamed when the run ends.
"""

from __future__ import annotations

import itertools
import os
import tempfile
from collections import defaultdict
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb
from scipy.spatial.transform import Rotation

from models.fileio import default_mode
from tools.scenarios.estimators import slug  # entity-path-safe names: "tendon 1" -> "tendon_1"

TRUE_RGB = [70, 130, 220]
EST_RGB = [240, 140, 30]
BASE_RGB = [150, 150, 150]
# further estimators' backbones, in the order the runner lists them after "strings"
OTHER_RGB = [[60, 180, 90], [170, 90, 200], [220, 90, 140], [120, 200, 220]]
STRING_RGB = [250, 170, 40]
TENDON_RGB = [40, 40, 40]


def clean_stale_temps(path: Path) -> list[Path]:
    """Remove ``.<name>.<pid>-*.tmp`` beside ``path`` whose writer process is gone."""
    from .rundir import pid_alive

    removed = []
    for p in Path(path).parent.glob(f".{Path(path).name}.*.tmp"):
        try:
            pid = int(p.name[len(Path(path).name) + 2 :].split("-", 1)[0])
        except ValueError:
            continue
        if pid != os.getpid() and not pid_alive(pid):
            p.unlink(missing_ok=True)
            removed.append(p)
    return removed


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

    def __init__(self, path: str | os.PathLike, name: str, samples: int = 40, batch: int = 64):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        clean_stale_temps(self.path)
        fd, tmp = tempfile.mkstemp(
            prefix=f".{self.path.name}.{os.getpid()}-", suffix=".tmp", dir=self.path.parent
        )
        os.close(fd)
        self._tmp = Path(tmp)
        self.rec = rr.RecordingStream("stringsense", make_default=False)
        self.rec.save(str(self._tmp), default_blueprint=blueprint())
        rr.log("config/name", rr.TextDocument(name), static=True, recording=self.rec)
        self.samples = samples
        self.batch = batch
        self._closed = False
        self._reset()

    def _reset(self) -> None:
        self._times: list[int] = []
        self._tf: dict[str, list] = defaultdict(list)  # path -> [(translation, xyzw)]
        self._strips: dict[str, list] = defaultdict(list)  # path -> [[strip, ...] per row]
        self._style: dict[str, tuple] = {}  # path -> (rgb per strip, radius)
        self._scalars: dict[str, list[float]] = defaultdict(list)
        self._points: list = []  # uncertainty (positions, radii) per row
        self._arrows: list = []  # loads (origins, vectors) per row
        self._text: list[str] = []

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
    def log(self, i, step, robot, ests, estimates, y, errors, channel_names) -> None:
        """Buffer configuration ``i``: ``ests`` the runner's estimators (``.spec``, ``.model``),
        ``estimates`` key -> SolveResult, ``y`` the channels read, ``errors`` (E, 4) SI."""
        self._times.append(int(i))
        spec = robot.spec
        self._disks("world/true/disks", robot.disk_poses(), TRUE_RGB)
        self._strip("world/true/backbone", [robot.backbone_points(self._s)], [TRUE_RGB], 0.0015)
        others = itertools.cycle(OTHER_RGB)
        primary = None
        for e in ests:
            if e.spec.data != "reading":
                continue  # the error budget has no backbone of its own
            r = estimates[e.spec.key]
            P = e.model.frames(r.c, self._s)[:, :3, 3]
            if e.spec.role == "primary":
                primary = e
                rgb = EST_RGB
                T = e.model.frames(r.c, np.asarray(spec.disks))
                self._disks(f"world/estimate/{e.spec.key}/disks", T, rgb)
            else:
                rgb = BASE_RGB if e.spec.role == "baseline" else next(others)
            self._strip(f"world/estimate/{e.spec.key}/backbone", [P], [rgb], 0.0015)
        # the estimate's uncertainty as a band of 2-sigma spheres along the backbone
        c = estimates[primary.spec.key].c
        sig = spec.encoder.noise or spec.encoder.resolution / np.sqrt(12)
        cov = primary.model.position_covariance(c, self._s[1:], sig)
        sd = np.sqrt(np.clip(np.linalg.eigvalsh(cov)[:, -1], 0, None))
        P = primary.model.frames(c, self._s[1:])[:, :3, 3]
        self._points.append((P, 2 * sd))
        self._lines(robot)
        self._loads(robot)
        for e, vals in zip(ests, errors, strict=True):
            for j, name in enumerate(("end_disk", "disk_k")):
                self._scalars[f"errors/position/{e.spec.key}/{name}"].append(1e3 * vals[j])
                self._scalars[f"errors/angle/{e.spec.key}/{name}"].append(np.degrees(vals[2 + j]))
        pred = primary.model.measure(c)
        for name, a, b in zip(channel_names, y, pred, strict=True):
            n = slug(name)
            self._scalars[f"lengths/measured/{n}"].append(float(a))
            self._scalars[f"lengths/predicted/{n}"].append(float(b))
            self._scalars[f"lengths/residual/{n}"].append(1e6 * (a - b))
        self._text.append(step.label)
        if len(self._times) >= self.batch:
            self.flush()

    def _disks(self, path, T, rgb) -> None:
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
            self._tf[f"{path}/disk{k + 1}"].append((T[k, :3, 3], q))

    def _strip(self, path, strips, colors, radius) -> None:
        self._strips[path].append([np.asarray(P, dtype=np.float32) for P in strips])
        self._style[path] = (colors, radius)

    def _lines(self, robot) -> None:
        m, d = robot.model, robot.data
        B = robot.base_frame()
        strips, colors = [], []
        for ln in robot.spec.lines:
            i = robot._tendon[ln.name]
            adr, num = m.tendon_adr[i], m.tendon_num[i]
            ids = m.wrap_objid[adr : adr + num]
            strips.append((d.site_xpos[ids] - B[:3, 3]) @ B[:3, :3])
            colors.append(STRING_RGB if ln.role == "string" else TENDON_RGB)
        self._strip("world/true/lines", strips, colors, 0.0006)

    def _loads(self, robot) -> None:
        d = robot.data
        B = robot.base_frame()
        origins, vectors = [], []
        for ld in robot.loads:
            R = d.xmat[ld.body].reshape(3, 3)
            p = d.xpos[ld.body] + R @ ld.point
            f = R @ ld.force if ld.frame == "body" else ld.force
            origins.append((p - B[:3, 3]) @ B[:3, :3])
            vectors.append(0.005 * (f @ B[:3, :3]))  # 5 mm per N
        self._arrows.append((np.reshape(origins, (-1, 3)), np.reshape(vectors, (-1, 3))))

    # -------------------------------------------------------------- columns
    def flush(self) -> None:
        """Send the buffered configurations as one chunk per entity."""
        if not self._times:
            return
        rec = self.rec
        idx = [rr.TimeColumn("config", sequence=self._times)]
        n = len(self._times)
        for path, rows in self._tf.items():
            rr.send_columns(
                path,
                indexes=idx,
                columns=rr.Transform3D.columns(
                    translation=np.array([t for t, _ in rows]),
                    quaternion=np.array([q for _, q in rows]),
                ),
                recording=rec,
            )
        for path, rows in self._strips.items():
            colors, radius = self._style[path]
            k = len(rows[0])
            rr.send_columns(
                path,
                indexes=idx,
                columns=rr.LineStrips3D.columns(
                    strips=[P for row in rows for P in row],
                    colors=np.tile(np.asarray(colors, dtype=np.uint8), (n, 1)),
                    radii=np.full(n * k, radius, dtype=np.float32),
                ).partition([k] * n),
                recording=rec,
            )
        pts = np.concatenate([P for P, _ in self._points])
        rad = np.concatenate([r for _, r in self._points])
        m = len(self._points[0][0])
        rr.send_columns(
            "world/estimate/uncertainty",
            indexes=idx,
            columns=rr.Points3D.columns(
                positions=pts,
                radii=rad,
                colors=np.tile(np.array([[*EST_RGB, 60]], dtype=np.uint8), (n * m, 1)),
            ).partition([m] * n),
            recording=rec,
        )
        counts = [len(o) for o, _ in self._arrows]
        rr.send_columns(
            "world/loads",
            indexes=idx,
            columns=rr.Arrows3D.columns(
                origins=np.concatenate([o for o, _ in self._arrows]).reshape(-1, 3),
                vectors=np.concatenate([v for _, v in self._arrows]).reshape(-1, 3),
                colors=np.tile(np.array([[220, 40, 40]], dtype=np.uint8), (sum(counts), 1)),
            ).partition(counts),
            recording=rec,
        )
        for path, vals in self._scalars.items():
            rr.send_columns(
                path, indexes=idx, columns=rr.Scalars.columns(scalars=vals), recording=rec
            )
        rr.send_columns(
            "config/label", indexes=idx, columns=rr.TextLog.columns(text=self._text), recording=rec
        )
        self._reset()

    # -------------------------------------------------------------- finish
    def close(self, keep: bool = True) -> Path | None:
        """Send what is buffered, flush and move the recording into place (or discard it)."""
        if self._closed:
            return None
        self._closed = True
        try:
            if keep:
                self.flush()
            self.rec.flush()
        finally:
            self.rec.disconnect()
        if keep:
            os.chmod(self._tmp, default_mode())
            os.replace(self._tmp, self.path)
            return self.path
        self._tmp.unlink(missing_ok=True)
        return None
