"""``stringsense demo``: the virtual robot and the estimator end to end on the default preset.

The soft helical segment of Section VI is bent by its tendons in 8 directions at two tension
levels, with and without a world-frame tip wrench; MuJoCo settles each configuration, the
encoders report (12-bit quantisation and noise from the preset), and the shape is estimated
from those readings alone with the full model (4 tendons + 4 helical strings, 8 Chebyshev
modes, warm-started) and with the tendon-only baseline (4 modes).  The table gives the errors
at the end disk and disk 4 in the paper's mean (max) form (Table VI).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from models.presets import PRESETS, preset
from models.robot import SettleError, VirtualRobot
from sensing import ChebyshevBasis, SensingModel, angle_error, position_error

from .output import emit, format_table

WRENCHES = {
    "none": ((0, 0, 0), (0, 0, 0)),
    "+20 N x": ((20.0, 0, 0), (0, 0, 0)),
    "-20 N y": ((0, -20.0, 0), (0, 0, 0)),
    "+4 N m z": ((0, 0, 0), (0, 0, 4.0)),
}


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--preset",
        default="soft_helical",
        choices=["soft_helical"],
        help="robot preset (the demo's load set is Section VI's)",
    )
    p.add_argument(
        "--levels",
        type=float,
        nargs="+",
        default=[100.0, 300.0],
        help="extra tendon tension levels above the 25 N preload, N",
    )
    p.add_argument("--seed", type=int, default=0, help="encoder noise seed")
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def configurations(levels):
    """(tendon tensions (4,), wrench name) for 8 bending directions x levels x wrenches."""
    out = []
    for k in range(8):
        a = k * np.pi / 4
        w = np.maximum(0.0, np.cos(a - np.radians([0, 90, 180, 270])))
        for extra in levels:
            for name in WRENCHES:
                out.append((25.0 + extra * w, name))
    return out


def run(args: argparse.Namespace) -> int:
    if args.preset not in PRESETS:
        raise ValueError(f"--preset: unknown {args.preset!r}; valid: {sorted(PRESETS)}")
    if not args.levels or any(not 0 <= t <= 375 for t in args.levels):
        raise ValueError("--levels: each extra tension must be in [0, 375] N")
    spec = preset(args.preset)
    robot = VirtualRobot(spec, seed=args.seed)
    full = spec.sensing_model()
    n_str = sum(ln.role == "string" for ln in spec.lines)
    base = SensingModel(
        ChebyshevBasis(length=spec.length, orders=(2, 2, 0)),
        spec.sensing_lines(),
        channels=spec.channels(use_strings=False),
    )
    s = np.array([spec.disks[3], spec.length])
    rows_full, rows_base, skipped, not_conv = [], [], [], 0
    c_prev = None
    t_est = 0.0
    t0 = time.perf_counter()
    for i, (tensions, wrench) in enumerate(configurations(args.levels)):
        robot.clear_loads()
        f, mo = WRENCHES[wrench]
        robot.apply_load(force=f, moment=mo, disk=len(spec.disks))
        robot.actuate(tensions=tensions)
        try:
            robot.settle()
        except SettleError as exc:
            skipped.append((i, str(exc)))
            continue
        y = robot.read().channels
        t1 = time.perf_counter()
        est = full.solve(y, c0=c_prev)
        t_est += time.perf_counter() - t1
        not_conv += not est.converged
        c_prev = est.c
        est_b = base.solve(y[n_str:])
        truth = robot.disk_poses()[[3, len(spec.disks) - 1]]
        for rows, model, c in ((rows_full, full, est.c), (rows_base, base, est_b.c)):
            T = model.frames(c, s)
            rows.append(
                np.r_[
                    1e3 * position_error(truth[:, :3, 3], T[:, :3, 3]),
                    np.degrees(angle_error(truth[:, :3, :3], T[:, :3, :3])),
                ]
            )
    wall = time.perf_counter() - t0
    n = len(rows_full)
    if n == 0:
        raise RuntimeError("demo: no configuration settled")
    keys = ["p_e(L) mm", "p_e(s4) mm", "theta_e(L) deg", "theta_e(s4) deg"]
    order = [1, 0, 3, 2]
    doc = {
        "preset": spec.name,
        "configurations": n,
        "skipped": skipped,
        "solve_ms_mean": 1e3 * t_est / n,
        "not_converged": not_conv,
        "seconds": wall,
        "errors": {},
    }
    table = []
    for label, rows in (("strings + tendons", rows_full), ("tendons only", rows_base)):
        E = np.array(rows)[:, order]
        doc["errors"][label] = {
            k: {"mean": float(E[:, j].mean()), "max": float(E[:, j].max())}
            for j, k in enumerate(keys)
        }
        table.append([label] + [f"{E[:, j].mean():.3g} ({E[:, j].max():.3g})" for j in range(4)])
    title = (
        f"{spec.name}: {n} settled configurations ({len(skipped)} skipped), mean (max); "
        f"estimation {doc['solve_ms_mean']:.3f} ms each, {not_conv} not converged, "
        f"{wall:.1f} s in all"
    )
    emit(doc, format_table(["model", *keys], table, title=title), args.json)
    return 0 if not_conv == 0 else 1
