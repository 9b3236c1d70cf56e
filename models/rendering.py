"""Offscreen pictures of a robot: one lit scene, one GL context made when a picture is asked for.

Nothing here chooses a GL backend at import (importing this module loads no GL library and
leaves ``MUJOCO_GL`` alone).  :class:`SceneRenderer` makes, when it is constructed, an OpenGL
context of its own (``mujoco.egl.GLContext``, else ``mujoco.osmesa.GLContext``, or
``mujoco.glfw.GLContext`` where there is a display; ``MUJOCO_GL``, when set, is tried
first), an ``MjrContext`` on it, and draws with ``mjv_updateScene``, ``mjr_render`` and
``mjr_readPixels``.  When no backend works the error names every backend tried and why.

The scene is the robot (compiled from its RobotSpec, so it matches any VirtualRobot of that
spec) plus :data:`STYLE`: a gradient sky, a checker floor just under the base plate, a key
light and a fill light, a headlight, and tendons drawn at least :data:`MIN_LINE_WIDTH`
thick.  The same style is what ``models/<preset>/scene.xml`` adds (:func:`scene_elements_xml`),
and the colours are the project's (disks, strings, tendons: ``models.build``).
"""

from __future__ import annotations

import math
import os
import warnings

import mujoco
import numpy as np

from ._environ import unchanged_environ
from .build import build_mjspec
from .spec import RobotSpec

#: the scene around the robot (``scene.xml`` and every offscreen picture)
STYLE = {
    "sky": ((0.93, 0.95, 0.98), (0.62, 0.70, 0.80)),  # gradient skybox, top and bottom
    "floor": ((0.78, 0.78, 0.76), (0.62, 0.64, 0.64)),  # checker squares
    "floor_repeat": 8,
    "headlight": {"ambient": 0.35, "diffuse": 0.45, "specular": 0.05},
    "key_light": {"dir": (0.3, -0.4, -1.0), "diffuse": 0.55},
    "fill_light": {"dir": (-0.5, 0.6, -0.6), "diffuse": 0.25},
}
MIN_LINE_WIDTH = 0.0015  # m: strings and tendons drawn at least this thick (radius)

_BACKENDS = ("egl", "osmesa", "glfw")


def floor_height(spec: RobotSpec) -> float:
    """The floor's z (world frame): just under the base plate."""
    plate = spec.disk.thickness if spec.disk else spec.rod.diameter
    return -plate - 0.001


def add_scene(s: mujoco.MjSpec, spec: RobotSpec) -> mujoco.MjSpec:
    """Add :data:`STYLE`'s sky, floor and lights to an MjSpec of ``spec``'s robot."""
    L = spec.length
    tex, pattern = mujoco.mjtTexture, mujoco.mjtBuiltin
    textures = (  # name, kind, pattern, STYLE colours, size (px)
        ("sky", tex.mjTEXTURE_SKYBOX, pattern.mjBUILTIN_GRADIENT, "sky", 256),
        ("grid", tex.mjTEXTURE_2D, pattern.mjBUILTIN_CHECKER, "floor", 512),
    )
    for name, kind, builtin, colours, size in textures:
        s.add_texture(
            name=name,
            type=kind,
            builtin=builtin,
            rgb1=list(STYLE[colours][0]),
            rgb2=list(STYLE[colours][1]),
            width=size,
            height=size,
        )
    mat = s.add_material(name="grid", texrepeat=[STYLE["floor_repeat"]] * 2, reflectance=0.0)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "grid"
    h = STYLE["headlight"]
    s.visual.headlight.ambient = [h["ambient"]] * 3
    s.visual.headlight.diffuse = [h["diffuse"]] * 3
    s.visual.headlight.specular = [h["specular"]] * 3
    for name in ("key_light", "fill_light"):
        li = STYLE[name]
        s.worldbody.add_light(
            name=name,
            type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
            pos=[0.0, 0.0, 3 * L],
            dir=list(li["dir"]),
            diffuse=[li["diffuse"]] * 3,
            specular=[0.1] * 3,
            castshadow=False,
        )
    fs = 2 * L
    s.worldbody.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[fs, fs, 0.05],
        pos=[0.0, 0.0, floor_height(spec)],
        material="grid",
        contype=0,
        conaffinity=0,
    )
    return s


def _fmt3(v) -> str:
    return " ".join(f"{x:.3g}" for x in v)


def scene_elements_xml(spec: RobotSpec) -> dict[str, str]:
    """The same scene as :func:`add_scene`, as MJCF fragments for ``scene.xml``:
    ``visual``, ``asset`` and ``worldbody`` inner text."""
    L = spec.length
    h = STYLE["headlight"]
    visual = (
        f'    <headlight ambient="{_fmt3([h["ambient"]] * 3)}" '
        f'diffuse="{_fmt3([h["diffuse"]] * 3)}" specular="{_fmt3([h["specular"]] * 3)}"/>\n'
    )
    (s1, s2), (f1, f2) = STYLE["sky"], STYLE["floor"]
    r = STYLE["floor_repeat"]
    asset = (
        f'    <texture type="skybox" name="sky" builtin="gradient" rgb1="{_fmt3(s1)}" '
        f'rgb2="{_fmt3(s2)}"\n             width="256" height="256"/>\n'
        f'    <texture type="2d" name="grid" builtin="checker" rgb1="{_fmt3(f1)}" '
        f'rgb2="{_fmt3(f2)}"\n             width="512" height="512"/>\n'
        f'    <material name="grid" texture="grid" texrepeat="{r} {r}" reflectance="0"/>\n'
    )
    lights = []
    for name in ("key_light", "fill_light"):
        li = STYLE[name]
        shadow = "false"
        lights.append(
            f'    <light name="{name}" type="directional" pos="0 0 {3 * L:.4f}" '
            f'dir="{_fmt3(li["dir"])}"\n           diffuse="{_fmt3([li["diffuse"]] * 3)}" '
            f'specular="0.1 0.1 0.1" castshadow="{shadow}"/>\n'
        )
    fs = 2 * L
    world = "".join(lights) + (
        f'    <geom name="floor" type="plane" size="{fs:.3f} {fs:.3f} 0.05" '
        f'pos="0 0 {floor_height(spec):.4f}"\n          material="grid" contype="0" '
        'conaffinity="0"/>\n'
    )
    return {"visual": visual, "asset": asset, "worldbody": world}


# ---------------------------------------------------------------------------- GL context
def _context_class(backend: str):
    """The GLContext class of ``backend`` (imports its module: maps its GL library)."""
    with unchanged_environ():  # mujoco.egl / osmesa set PYOPENGL_PLATFORM when imported
        if backend == "egl":
            from mujoco.egl import GLContext
        elif backend == "osmesa":
            from mujoco.osmesa import GLContext
        else:
            with warnings.catch_warnings():
                warnings.filterwarnings("ignore", module="glfw")
                from mujoco.glfw import GLContext
    return GLContext


def backend_order() -> list[str]:
    """``MUJOCO_GL`` first when it names a backend, then EGL, OSMesa, and GLFW only where
    there is a display."""
    order = []
    want = os.environ.get("MUJOCO_GL", "").strip().lower()
    if want in _BACKENDS:
        order.append(want)
    for b in _BACKENDS:
        if b == "glfw" and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            continue
        if b not in order:
            order.append(b)
    return order


def gl_context(width: int, height: int):
    """(context, backend name): the first backend of :func:`backend_order` that makes a
    current context of that size; RuntimeError naming each backend tried and its error."""
    tried = []
    for b in backend_order():
        try:
            ctx = _context_class(b)(width, height)
            ctx.make_current()
            return ctx, b
        except Exception as exc:  # any failure of a backend: try the next one
            tried.append(f"{b} ({type(exc).__name__}: {str(exc).strip() or 'failed'})")
    raise RuntimeError(
        "rendering: no OpenGL backend worked; tried " + "; ".join(tried) + ". Headless "
        "rendering needs EGL or OSMesa (Debian: apt-get install libegl1 libosmesa6), or a "
        "display for GLFW; MUJOCO_GL=egl|osmesa|glfw picks which is tried first"
    )


def camera(spec: RobotSpec, azimuth: float, elevation: float, distance: float = 1.6, base=None):
    """A free camera looking at the middle of the straight segment (from the base frame
    ``base``, 4x4, world; default identity), ``distance`` lengths off."""
    B = np.eye(4) if base is None else np.asarray(base, dtype=float)
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = B[:3, 3] + B[:3, 2] * 0.5 * spec.length
    cam.distance = distance * spec.length
    cam.azimuth, cam.elevation = float(azimuth), float(elevation)
    return cam


class SceneRenderer:
    """Pictures of ``spec``'s robot in the project's scene, at (height, width) pixels.

    ``render(qpos, cam)`` draws the robot at the joint positions ``qpos`` of any model built
    from the same spec (``VirtualRobot(spec).data.qpos``).  The GL context is made here and
    released by :meth:`close` (or ``with``)."""

    def __init__(self, spec: RobotSpec, width: int = 640, height: int = 480):
        s, _ = build_mjspec(spec)
        add_scene(s, spec)
        s.visual.global_.offwidth = max(int(width), 16)
        s.visual.global_.offheight = max(int(height), 16)
        self.model = s.compile()
        self.model.tendon_width[:] = np.maximum(self.model.tendon_width, MIN_LINE_WIDTH)
        self.data = mujoco.MjData(self.model)
        self.width, self.height = int(width), int(height)
        self._gl, self.backend = gl_context(self.width, self.height)
        try:
            self._ctx = mujoco.MjrContext(self.model, mujoco.mjtFontScale.mjFONTSCALE_50)
            mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._ctx)
        except Exception:
            self._gl.free()
            raise
        self._scene = mujoco.MjvScene(self.model, maxgeom=4000)
        self._opt = mujoco.MjvOption()
        self._pert = mujoco.MjvPerturb()
        self._rect = mujoco.MjrRect(0, 0, self.width, self.height)
        self._rgb = np.zeros((self.height, self.width, 3), dtype=np.uint8)

    def render(self, qpos: np.ndarray, cam: mujoco.MjvCamera) -> np.ndarray:
        """(height, width, 3) uint8 RGB of the robot at ``qpos``."""
        q = np.asarray(qpos, dtype=float)
        if q.shape != (self.model.nq,):
            raise ValueError(
                f"qpos: the scene's robot has nq = {self.model.nq}, got shape {q.shape}"
            )
        self._gl.make_current()
        self.data.qpos[:] = q
        mujoco.mj_fwdPosition(self.model, self.data)
        mujoco.mjv_updateScene(
            self.model,
            self.data,
            self._opt,
            self._pert,
            cam,
            mujoco.mjtCatBit.mjCAT_ALL,
            self._scene,
        )
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._ctx)
        mujoco.mjr_render(self._rect, self._scene, self._ctx)
        mujoco.mjr_readPixels(self._rgb, None, self._rect, self._ctx)
        return np.flipud(self._rgb).copy()

    def close(self) -> None:
        if getattr(self, "_gl", None) is not None:
            self._ctx.free()
            self._gl.free()
            self._gl = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):  # pragma: no cover - best effort when not closed
        try:
            self.close()
        except Exception:
            pass


def contrast(pixels: np.ndarray) -> dict[str, float]:
    """Mean and standard deviation of the luminance (0-255), and the spread between its 5th
    and 95th percentiles: a black or washed-out frame has a small spread."""
    y = np.asarray(pixels, dtype=float) @ [0.2126, 0.7152, 0.0722]
    p5, p95 = np.percentile(y, [5, 95])
    return {"mean": float(y.mean()), "std": float(y.std()), "spread": float(p95 - p5)}


def render_pixels(
    spec: RobotSpec,
    width: int = 640,
    height: int = 480,
    azimuth: float = 120.0,
    elevation: float = -20.0,
    settle: bool = True,
) -> tuple[np.ndarray, bool]:
    """A picture of the robot settled under its preloads (``settle``): (height, width, 3)
    uint8 RGB in the project's lit scene, and whether it settled.  Errors name the argument."""
    import mujoco

    from .robot import SettleError, VirtualRobot

    for name, v, hi in (("width", width, 4096), ("height", height, 4096)):
        if not (isinstance(v, int) and 16 <= v <= hi):
            raise ValueError(f"{name}: an integer in [16, {hi}] pixels, got {v!r}")
    if not math.isfinite(azimuth):
        raise ValueError(f"azimuth: a finite angle in degrees, got {azimuth!r}")
    if not (math.isfinite(elevation) and -90 <= elevation <= 90):
        raise ValueError(f"elevation: an angle in [-90, 90] degrees, got {elevation!r}")
    robot = VirtualRobot(spec)
    settled = False
    if settle:
        try:
            robot.settle()
            settled = True
        except SettleError:
            settled = False
    mujoco.mj_forward(robot.model, robot.data)
    cam = camera(spec, azimuth, elevation, 1.6, base=robot.base_frame())
    with SceneRenderer(robot.spec, width=width, height=height) as r:
        pixels = r.render(robot.data.qpos, cam)
    return np.asarray(pixels, dtype=np.uint8), settled
