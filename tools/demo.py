"""``stringsense demo``: the smallest real end-to-end job the project can do today.

Samples admissible shapes of the paper's Section VI segment, reads its 8 channels with the
12-bit encoder noise of Section V, reconstructs each shape with the full model (4 tendons + 4
helical strings, 8 Chebyshev modes) and with the tendon-only baseline, and prints the
end-disk and disk-4 errors in the paper's mean (max) form.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from sensing import angle_error, position_error
from sensing.paper import HELICAL_DISKS, HELICAL_LENGTH, helical_segment

from .bench import sample_helical
from .output import emit, format_table

# 12-bit magnetic encoder on a 12 mm capstan (Section V): one count is pi * 12 mm / 4096.
ENCODER_RESOLUTION = np.pi * 0.012 / 4096


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--shapes", type=int, default=200, help="number of sampled shapes")
    p.add_argument("--seed", type=int, default=0, help="random seed")
    p.add_argument(
        "--noise",
        type=float,
        default=ENCODER_RESOLUTION / np.sqrt(12),
        help="encoder noise std per channel, m (default: 12-bit quantisation)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def run(args: argparse.Namespace) -> int:
    if args.shapes < 1:
        raise ValueError(f"--shapes: must be >= 1, got {args.shapes}")
    if not args.noise >= 0:
        raise ValueError(f"--noise: must be >= 0 m, got {args.noise}")
    full = helical_segment()
    base = helical_segment(strings=False)
    C = sample_helical(full, args.shapes, seed=args.seed)
    rng = np.random.default_rng(args.seed + 1)
    ds = HELICAL_LENGTH / HELICAL_DISKS
    s = np.array([4 * ds, HELICAL_LENGTH])
    T_true = full.frames(C, s)
    Y = full.measure(C) + rng.normal(scale=args.noise, size=(len(C), full.n_channels))
    t0 = time.perf_counter()
    est, failed = [], 0
    for y in Y:  # independent shapes: each solve starts from the straight configuration
        r = full.solve(y)
        failed += not r.converged
        est.append(r.c)
    dt = (time.perf_counter() - t0) / len(Y)
    T_full = full.frames(np.array(est), s)
    est_b = [base.solve(y[:4]).c for y in Y]
    T_base = base.frames(np.array(est_b), s)
    doc = {
        "preset": "soft_helical (sensing model, Section VI)",
        "shapes": len(C),
        "noise_m": args.noise,
        "solve_ms_mean": 1e3 * dt,
        "not_converged": failed,
        "errors": {},
    }
    rows = []
    for name, T in (("strings + tendons", T_full), ("tendons only", T_base)):
        pe = 1e3 * position_error(T_true[..., :3, 3], T[..., :3, 3])
        th = np.rad2deg(angle_error(T_true[..., :3, :3], T[..., :3, :3]))
        cell = {
            "p_e(L) mm": (pe[:, 1].mean(), pe[:, 1].max()),
            "p_e(s4) mm": (pe[:, 0].mean(), pe[:, 0].max()),
            "theta_e(L) deg": (th[:, 1].mean(), th[:, 1].max()),
            "theta_e(s4) deg": (th[:, 0].mean(), th[:, 0].max()),
        }
        doc["errors"][name] = {k: {"mean": a, "max": b} for k, (a, b) in cell.items()}
        rows.append([name] + [f"{a:.3g} ({b:.3g})" for a, b in cell.values()])
    text = format_table(
        ["model", "p_e(L) mm", "p_e(s4) mm", "theta_e(L) deg", "theta_e(s4) deg"],
        rows,
        title=(
            f"Section VI segment, {len(C)} admissible shapes, noise {args.noise * 1e6:.1f} um:"
            f" mean (max); solve {1e3 * dt:.3f} ms each, {failed} not converged"
        ),
    )
    emit(doc, text, args.json)
    return 0 if failed == 0 else 1
