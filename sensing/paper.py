"""The paper's example segments as sensing models (Sections IV, V, VI).

These are geometry only (paths, anchors, bases); the virtual robots in ``models`` carry the
same numbers in their RobotSpec presets and build these models from them.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .basis import ChebyshevBasis, ConstantCurvatureBasis, ModalBasis
from .channels import ChannelLayout
from .conditioning import AdmissibleWorkspace
from .model import SensingModel
from .paths import ConstantPitch, Helical, String

# Section VI: 293 mm rod, 10 disks (evenly spaced, disk 10 is the end disk), radius 37.5 mm.
HELICAL_LENGTH = 0.293
HELICAL_DISKS = 10
HELICAL_HOLES = 32
HELICAL_ROUTING_RADIUS = 0.030  # m, hole circle; the paper gives the 37.5 mm disk radius only
HELICAL_CHAR_LENGTH = 0.0375  # m, the segment radius (Section VI)
# The paper does not print its optimal helical designs.  A brute-force search of eq. 27 over
# string anchor disks 1..10 with n = +-1 (32 admissible configurations, c_l = 37.5 mm) gave
# these: aleph_g(J_lxi(L)) = 4.3e-3 for "end disk" (paper 3.47e-3) and aleph_g(J_lxi(s_4)) =
# 7.9e-5 for "fourth disk" (paper 8.85e-5); both with n = +1.
HELICAL_ROUTINGS = {"end disk": (4, 4, 10, 5), "fourth disk": (4, 2, 5, 2)}
HELICAL_TENDON_ANGLES = (0, 90, 180, 270)  # deg on the hole circle
HELICAL_TENDON_ANCHORS = (10, 10, 7, 7)  # disk numbers (Section VI)
STRING_ANGLES = (45, 135, 225, 315)  # deg; strings 1 and 3, 2 and 4 radially opposite


def helical_twist_rate(n_skip: float, length: float = HELICAL_LENGTH) -> float:
    """Twist rate w = n * (2 pi / 32) per disk spacing, in rad per metre of arc (Section VI)."""
    return float(n_skip) * (2 * np.pi / HELICAL_HOLES) / (length / HELICAL_DISKS)


def helical_segment(
    string_anchors: Sequence[int] = HELICAL_ROUTINGS["end disk"],
    n_skip: float = 1.0,
    orders: tuple[int, int, int] = (3, 3, 2),
    strings: bool = True,
    **kwargs,
) -> SensingModel:
    """Section VI segment: 4 straight tendons (2 at the end disk, 2 at disk 7), 4 helical strings.

    Tendons sit at 0, 90, 180, 270 deg on the hole circle (0 and 90 deg anchored at disk 10,
    180 and 270 deg at disk 7, so each pair is radially non-collinear, Section V-A); strings
    start at 45, 135, 225, 315 deg and advance ``n_skip`` holes per disk.  Anchors are disk
    numbers 1..10.  ``strings=False`` gives the tendon-only baseline (orders (2, 2, 0)).
    """
    L = HELICAL_LENGTH
    ds = L / HELICAL_DISKS
    R = HELICAL_ROUTING_RADIUS
    lines = [
        String(ConstantPitch.polar(R, np.deg2rad(a)), d * ds, name=f"tendon{i + 1}", role="tendon")
        for i, (a, d) in enumerate(zip(HELICAL_TENDON_ANGLES, HELICAL_TENDON_ANCHORS, strict=True))
    ]
    if strings:
        w = helical_twist_rate(n_skip)
        lines += [
            String(Helical(R, w, np.deg2rad(a)), d * ds, name=f"string{i + 1}")
            for i, (a, d) in enumerate(zip(STRING_ANGLES, string_anchors, strict=True))
        ]
    else:
        orders = (2, 2, 0)
    return SensingModel(ChebyshevBasis(length=L, orders=orders), lines, **kwargs)


def helical_workspace(model: SensingModel) -> AdmissibleWorkspace:
    """Section VI admissible set: <= 10 deg bend and <= 7.5 deg twist per subsegment."""
    ds = HELICAL_LENGTH / HELICAL_DISKS
    return AdmissibleWorkspace(
        model,
        disks=ds * np.arange(1, HELICAL_DISKS + 1),
        subsegment_bend=np.deg2rad(10.0),
        subsegment_twist=np.deg2rad(7.5),
    )


def sample_helical(model: SensingModel, n: int, seed: int = 0) -> np.ndarray:
    """n admissible c (n, 8) for the Section VI segment (box: a 10 deg subsegment is u ~ 6 1/m)."""
    ws = helical_workspace(model)
    return ws.sample(n, np.random.default_rng(seed), box=np.array([6, 6, 6, 6, 6, 6, 4.5, 4.5]))


def planar_segment(
    radii: Sequence[float], anchors: Sequence[float], length: float = 0.3, **kwargs
) -> SensingModel:
    """Section IV planar segment: lines at pitch radius r_x (m), anchored at s_a (m), base-mounted;
    a y-curvature Chebyshev basis with one term per line (p = m)."""
    lines = [
        String(ConstantPitch(r, 0.0), a, name=f"line{i + 1}")
        for i, (r, a) in enumerate(zip(radii, anchors, strict=True))
    ]
    return SensingModel(ChebyshevBasis(length=length, orders=(0, len(lines), 0)), lines, **kwargs)


# Section V collaborative module.
BELLOWS_LENGTH = 0.30065
BELLOWS_DISKS = 6  # 5 intermediate disks and the end disk
BELLOWS_KINEMATIC_RADIUS = 0.0652  # m, tendon bushing circle (Fig. 10, 130.4 mm diameter)
BELLOWS_STRING_RADIUS = 0.0652  # m, assumed: the paper does not give the string hole circle
#: the bellows segment's two string routings (anchor disk per string), Section V-B
BELLOWS_ROUTINGS = {"end disk": (4, 4, 2, 2), "third disk": (1, 1, 3, 3)}
# tendon bushings 5..12 (Fig. 10(c) is not given): pairs 20 deg apart about the four axes
_HALF = 10.0
BELLOWS_TENDON_ANGLES = {
    5: -_HALF,
    6: _HALF,
    7: 90 - _HALF,
    8: 90 + _HALF,
    9: 180 - _HALF,
    10: 180 + _HALF,
    11: 270 - _HALF,
    12: 270 + _HALF,
}


def bellows_segment(
    string_anchors: Sequence[int] = BELLOWS_ROUTINGS["end disk"],
    basis: ModalBasis | None = None,
    strings: bool = True,
    **kwargs,
) -> SensingModel:
    """Section V module: 4 end-plate string encoders and 2 capstans driving differential loops.

    Strings 1..4 sit at 45, 135, 225, 315 deg (1 and 3, 2 and 4 radially opposite; DESIGN.md),
    anchored at disks 1..5 (disk numbers; disk 6 is the end disk).  The 8 tendon halves
    (bushings 5..12) run from the base to the end plate in pairs 20 deg apart about the four
    axes (Fig. 10(c) is not given; assumed); capstan 1 hauls 5+6 and pays out 9+10, capstan 2
    hauls 11+12 and pays out 7+8 (eq. 45).  Channels: 4 strings, then both capstans, relative.
    """
    L = BELLOWS_LENGTH
    ds = L / BELLOWS_DISKS
    lines: list[String] = []
    if strings:
        for i, (a, d) in enumerate(zip(STRING_ANGLES, string_anchors, strict=True)):
            if not 1 <= d <= BELLOWS_DISKS - 1:
                raise ValueError(f"string_anchors[{i}]: disk must be in 1..5, got {d}")
            lines.append(
                String(
                    ConstantPitch.polar(BELLOWS_STRING_RADIUS, np.deg2rad(a)),
                    d * ds,
                    mount="end",
                    name=f"string{i + 1}",
                )
            )
    Rk = BELLOWS_KINEMATIC_RADIUS
    tendon_angles = BELLOWS_TENDON_ANGLES
    for k, a in tendon_angles.items():
        lines.append(
            String(ConstantPitch.polar(Rk, np.deg2rad(a)), L, name=f"tendon{k}", role="tendon")
        )
    layout = ChannelLayout.build(
        [(ln.name, ln.role) for ln in lines],
        capstans=[
            ("capstan1", ("tendon5", "tendon6"), ("tendon9", "tendon10")),
            ("capstan2", ("tendon11", "tendon12"), ("tendon7", "tendon8")),
        ],
    )
    chans = layout.sensing_channels([ln.name for ln in lines])
    if basis is None:
        basis = (
            ChebyshevBasis(length=L, orders=(3, 3, 0))
            if strings
            else ConstantCurvatureBasis(length=L, orders=(1, 1, 0))
        )
    return SensingModel(basis, lines, channels=chans, **kwargs)
