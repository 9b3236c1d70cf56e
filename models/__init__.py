"""The virtual robot: RobotSpec, presets, MuJoCo model building, statics, the sim adapter.

``spec`` describes a robot once (SI units), ``build`` compiles it with ``mujoco.MjSpec``,
``statics`` finds its stable static equilibria (the ground truth), and ``robot`` wraps it as
commands plus named read-outs (the sensors the estimator sees, the poses it is scored on).
"""

from ._environ import unchanged_environ

with unchanged_environ():  # threadpoolctl sets KMP_DUPLICATE_LIB_OK at its import
    from .presets import PRESETS, preset
    from .robot import Reading, SimulationDiverged, VirtualRobot
    from .spec import RobotSpec
    from .statics import Load, SettleError, SettleResult, SettleStatus, Statics, settle

__all__ = [
    "PRESETS",
    "Load",
    "Reading",
    "RobotSpec",
    "SettleError",
    "SettleResult",
    "SettleStatus",
    "SimulationDiverged",
    "Statics",
    "VirtualRobot",
    "preset",
    "settle",
]
