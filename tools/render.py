"""``stringsense render PRESET|ROBOT.toml --out x.png``: a headless picture of any robot.

The project's lit scene (``models.rendering``: sky, floor, lights, its colours for disks,
strings and tendons) through a GL context made for this picture (EGL, else OSMesa; or the
backend ``MUJOCO_GL`` names); the robot is first settled under its preloads, so the picture
shows the shape the simulator holds.  Pillow (from the ``plot`` extra) encodes the PNG.
"""

from __future__ import annotations

import argparse
import io
import math
import os
from pathlib import Path

import numpy as np

from models.fileio import atomic_write, check_target
from models.presets import PRESETS, preset
from models.spec import RobotSpec

from .output import emit


def load_robot(name: str) -> RobotSpec:
    """A preset by name or a RobotSpec TOML file by path."""
    if name in PRESETS:
        return preset(name)
    p = Path(name)
    if p.suffix == ".toml":
        if not p.exists():
            raise ValueError(f"robot: file {p} does not exist")
        return RobotSpec.load(p)
    raise ValueError(f"robot: {name!r} is neither a preset {sorted(PRESETS)} nor a .toml file")


def render_pixels(
    spec: RobotSpec,
    width: int = 640,
    height: int = 480,
    azimuth: float = 120.0,
    elevation: float = -20.0,
    settle: bool = True,
) -> tuple[np.ndarray, bool]:
    """(height, width, 3) uint8 RGB of the robot, and whether it was settled."""
    import mujoco

    from models.robot import SettleError, VirtualRobot

    for name, v, hi in (("width", width, 4096), ("height", height, 4096)):
        if not (isinstance(v, int) and 16 <= v <= hi):
            raise ValueError(f"--{name}: an integer in [16, {hi}] pixels, got {v!r}")
    if not math.isfinite(azimuth):
        raise ValueError(f"--azimuth: a finite angle in degrees, got {azimuth!r}")
    if not (math.isfinite(elevation) and -90 <= elevation <= 90):
        raise ValueError(f"--elevation: an angle in [-90, 90] degrees, got {elevation!r}")
    robot = VirtualRobot(spec)
    settled = False
    if settle:
        try:
            robot.settle()
            settled = True
        except SettleError:
            settled = False
    from models.rendering import SceneRenderer, camera

    mujoco.mj_forward(robot.model, robot.data)
    cam = camera(spec, azimuth, elevation, 1.6, base=robot.base_frame())
    with SceneRenderer(robot.spec, width=width, height=height) as r:
        pixels = r.render(robot.data.qpos, cam)
    return np.asarray(pixels, dtype=np.uint8), settled


def write_png(pixels: np.ndarray, path: str | os.PathLike) -> Path:
    """Encode RGB pixels as PNG and write the file whole (atomically)."""
    try:
        from PIL import Image
    except ImportError:  # pragma: no cover - Pillow comes with the plot extra
        raise RuntimeError("render: needs Pillow; pip install 'stringsense[plot]'") from None
    buf = io.BytesIO()
    Image.fromarray(pixels).save(buf, format="PNG")
    try:
        return atomic_write(path, buf.getvalue())
    except OSError as exc:
        raise ValueError(f"--out: cannot write {path}: {exc.strerror or exc}") from None


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("robot", help=f"a preset ({sorted(PRESETS)}) or a RobotSpec .toml file")
    p.add_argument("--out", type=Path, default=None, help="PNG path (default <robot name>.png)")
    p.add_argument("--width", type=int, default=640, help="pixels")
    p.add_argument("--height", type=int, default=480, help="pixels")
    p.add_argument("--azimuth", type=float, default=120.0, help="camera azimuth, deg")
    p.add_argument("--elevation", type=float, default=-20.0, help="camera elevation, deg")
    p.add_argument("--no-settle", action="store_true", help="draw the initial straight shape")
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def run(args: argparse.Namespace) -> int:
    spec = load_robot(args.robot)
    out = args.out or Path(f"{spec.name}.png")
    if out.suffix.lower() != ".png":
        raise ValueError(f"--out: a PNG file name ends in .png, got {out}")
    check_target(out, "--out")  # before rendering
    pixels, settled = render_pixels(
        spec, args.width, args.height, args.azimuth, args.elevation, not args.no_settle
    )
    path = write_png(pixels, out)
    doc = {"robot": spec.name, "file": str(path), "size": [args.width, args.height]}
    doc["settled"] = settled
    note = "" if settled or args.no_settle else " (did not settle: initial shape)"
    emit(doc, f"wrote {path} ({args.width} x {args.height}){note}", args.json)
    return 0
