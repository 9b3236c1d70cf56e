"""External truth for the backbone model: SoRoSim static shapes (``models/reference_data``).

Each case is a clamped rod under gravity (direction varies), a point wrench at s = L/2 and one
at s = L, both in the fixed frame; the file gives positions at 14 stations.  The rod points
along +x in the file; ``FILE_TO_MODEL`` maps every 3-vector so that it points along +z.
"""

from __future__ import annotations

import csv
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .robot import SettleError, VirtualRobot
from .spec import RobotSpec, RodSpec

FILE_TO_MODEL = np.array([[0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]])

RODS = {
    "steel": dict(
        file="SpringSteelRodMuJoCo_dataStatics.csv",
        length=0.60,
        radius=0.8e-3,
        E=200e9,
        nu=0.33,
        rho=7870.0,
    ),
    "tpu": dict(
        file="TPURodMuJoCo_dataStatics.csv", length=0.40, radius=5e-3, E=70e6, nu=0.40, rho=1200.0
    ),
}

# opencr-mujoco's published tip errors (% of L), from the reference README
PUBLISHED = {
    "steel": {
        25: (0.67, 2.3),
        35: (0.48, 1.6),
        50: (0.19, 1.05),
        70: (0.14, 0.78),
        100: (0.097, 0.55),
    },
    "tpu": {
        25: (0.68, None),
        35: (0.44, None),
        50: (0.20, None),
        70: (0.15, None),
        100: (0.105, None),
    },
}


def reference_dir() -> Path:
    """The SoRoSim CSVs shipped in ``models/reference_data/sorosim_statics`` (MIT licence and
    attribution beside them), or $STRINGSENSE_REFERENCE when set."""
    env = os.environ.get("STRINGSENSE_REFERENCE")
    if env:
        return Path(env)
    return Path(__file__).resolve().parent / "reference_data" / "sorosim_statics"


@dataclass
class Case:
    gravity: np.ndarray  # (3,) model frame, m/s^2
    mid_force: np.ndarray
    mid_moment: np.ndarray
    tip_force: np.ndarray
    tip_moment: np.ndarray
    s: np.ndarray  # (k,) station arc lengths, m
    positions: np.ndarray  # (k, 3) model frame, m


def load_cases(rod: str, path: Path | None = None) -> list[Case]:
    """All cases of one rod ("steel" or "tpu"), in the model frame."""
    if rod not in RODS:
        raise ValueError(f"rod: must be one of {sorted(RODS)}, got {rod!r}")
    info = RODS[rod]
    f = (path or reference_dir()) / info["file"]
    if not f.exists():
        raise FileNotFoundError(f"SoRoSim reference data not found at {f}")
    with open(f, newline="") as fh:
        rows = list(csv.reader(fh))
    header, arcs = rows[0], rows[1]
    st = [i for i, h in enumerate(header) if h.startswith("seg")]
    seg = np.array([int(header[i][3]) for i in st])
    frac = np.array([float(arcs[i]) for i in st])
    s = info["length"] * (seg - 1 + frac) / 2
    keep = np.concatenate([[True], np.diff(s) > 1e-12])  # seg1 s=1 and seg2 s=0 coincide
    vals = np.array([[float(x) for x in r[1:]] for r in rows[2:]]).reshape(-1, 6, len(header) - 1)
    R = FILE_TO_MODEL
    cases = []
    for v in vals:
        P = v[3:, [i - 1 for i in st]].T @ R.T
        cases.append(
            Case(
                gravity=R @ v[3:, 0],
                mid_force=R @ v[3:, 1],
                mid_moment=R @ v[:3, 1],
                tip_force=R @ v[3:, 2],
                tip_moment=R @ v[:3, 2],
                s=s[keep],
                positions=P[keep],
            )
        )
    return cases


def rod_spec(rod: str, elements: int) -> RobotSpec:
    """The reference rod as a RobotSpec (bare rod, no disks, torsionally compliant)."""
    i = RODS[rod]
    return RobotSpec(
        name=f"sorosim_{rod}",
        length=i["length"],
        rod=RodSpec(
            diameter=2 * i["radius"], youngs_modulus=i["E"], poisson=i["nu"], density=i["rho"]
        ),
        elements=elements,
        gravity=True,
        description=f"SoRoSim reference {rod} rod",
    )


def run_case(robot: VirtualRobot, case: Case) -> np.ndarray:
    """Settle one case from the straight rod; positions at the stations (k, 3), model frame."""
    L = robot.spec.length
    robot.reset()
    robot.clear_loads()
    robot.set_gravity(case.gravity)
    robot.apply_load(case.mid_force, case.mid_moment, s=L / 2)
    robot.apply_load(case.tip_force, case.tip_moment, s=L)
    robot.settle()
    return robot.backbone_points(case.s, frame="world")


def compare(rod: str, elements: int, cases: list[Case] | None = None, indices=None) -> dict:
    """Tip and all-station position errors in % of L over the chosen cases."""
    cases = load_cases(rod) if cases is None else cases
    idx = range(len(cases)) if indices is None else indices
    robot = VirtualRobot(rod_spec(rod, elements))
    L = robot.spec.length
    tip, allst, failed = [], [], []
    for i in idx:
        c = cases[i]
        try:
            P = run_case(robot, c)
        except SettleError:
            failed.append(int(i))
            continue
        e = 100 * np.linalg.norm(P - c.positions, axis=1) / L
        tip.append(e[-1])
        allst.append(e.max())
    tip = np.array(tip)
    return {
        "rod": rod,
        "elements": elements,
        "cases": len(tip),
        "failed": failed,
        "tip_mean_pct": float(tip.mean()) if tip.size else float("nan"),
        "tip_max_pct": float(tip.max()) if tip.size else float("nan"),
        "station_max_pct": float(np.max(allst)) if allst else float("nan"),
    }
