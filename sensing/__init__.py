"""The paper's shape-sensing kinematics: pure numpy/scipy, vectorised.

Orekhov, Ahronovich, Simaan, "Lie group formulation and sensitivity analysis for shape sensing
of variable curvature continuum robots with general string encoder routing", IEEE T-RO 2023.

Modules: ``lie`` (SE(3), eq. 2-3, 21-22), ``basis`` (eq. 4, 6-9), ``paths`` (eq. 10-11, 51),
``magnus`` (eq. 5), ``channels`` (eq. 45), ``model`` (the measurement model, eq. 12-13, 18-20),
``estimation`` (eq. 16), ``conditioning`` (eq. 14-15, 23-33), ``metrics`` (eq. 37, 49-50),
``paper`` (the paper's segments).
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
from .channels import Channel, ChannelLayout, LayoutChannel, differential_pair, line_channel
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
from .estimation import BatchSolveResult, SolveResult, SolveStatus
from .geometry import (
    GeometryLayout,
    GeometryParameter,
    line_geometry_jacobian,
    tip_sensitivity,
)
from .metrics import (
    angle_error,
    normalized_error,
    position_error,
    position_error_percent,
    summarize,
)
from .model import SensingModel
from .paths import ConstantPitch, CustomPath, Helical, LinePath, String

__all__ = [
    "BASES",
    "AdmissibleWorkspace",
    "BatchSolveResult",
    "Channel",
    "ChannelLayout",
    "ChebyshevBasis",
    "ConstantCurvatureBasis",
    "ConstantPitch",
    "CustomPath",
    "DesignSpace",
    "GeometryLayout",
    "GeometryParameter",
    "Helical",
    "LayoutChannel",
    "LegendreBasis",
    "LinePath",
    "ModalBasis",
    "MonomialBasis",
    "RoutingFamily",
    "SensingModel",
    "SolveResult",
    "SolveStatus",
    "String",
    "angle_error",
    "differential_pair",
    "disk_collision_radius",
    "global_noise_amplification",
    "line_channel",
    "line_geometry_jacobian",
    "make_basis",
    "noise_amplification",
    "normalized_error",
    "position_error",
    "position_error_percent",
    "score_aliasing",
    "score_noise",
    "summarize",
    "task_jacobian",
    "tip_sensitivity",
]
