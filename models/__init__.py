"""The virtual robot: RobotSpec, presets, MuJoCo model building, the sim adapter."""

from .presets import PRESETS, preset
from .robot import SettleError, SettleResult, SimulationDiverged, VirtualRobot
from .spec import RobotSpec

__all__ = [
    "PRESETS",
    "RobotSpec",
    "SettleError",
    "SettleResult",
    "SimulationDiverged",
    "VirtualRobot",
    "preset",
]
