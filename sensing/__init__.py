"""The paper's shape-sensing kinematics: pure numpy/scipy, vectorised.

Orekhov, Ahronovich, Simaan, "Lie group formulation and sensitivity analysis for shape sensing
of variable curvature continuum robots with general string encoder routing", IEEE T-RO 2023.
"""

from .basis import (
    BASES,
    ChebyshevBasis,
    ConstantCurvatureBasis,
    LegendreBasis,
    ModalBasis,
    MonomialBasis,
    make_basis,
)
from .conditioning import (
    AdmissibleWorkspace,
    disk_collision_radius,
    global_noise_amplification,
    noise_amplification,
    task_jacobian,
)
from .design import (
    DesignSpace,
    RoutingFamily,
    score_aliasing,
    score_noise,
)
from .metrics import (
    angle_error,
    normalized_error,
    position_error,
    position_error_percent,
    summarize,
)
from .model import (
    Channel,
    SensingModel,
    SolveResult,
    differential_pair,
    line_channel,
)
from .paths import ConstantPitch, CustomPath, Helical, Path, String

__all__ = [
    "BASES",
    "AdmissibleWorkspace",
    "Channel",
    "ChebyshevBasis",
    "ConstantCurvatureBasis",
    "ConstantPitch",
    "CustomPath",
    "DesignSpace",
    "Helical",
    "LegendreBasis",
    "ModalBasis",
    "MonomialBasis",
    "Path",
    "RoutingFamily",
    "SensingModel",
    "SolveResult",
    "String",
    "angle_error",
    "differential_pair",
    "disk_collision_radius",
    "global_noise_amplification",
    "line_channel",
    "make_basis",
    "noise_amplification",
    "normalized_error",
    "position_error",
    "position_error_percent",
    "score_aliasing",
    "score_noise",
    "summarize",
    "task_jacobian",
]
