"""tools.design.shapes: the settled shapes' exact lengths are the robot's own."""

import numpy as np

from models import VirtualRobot, preset
from sensing.design import piecewise_lengths


def test_piecewise_lengths_equal_the_robots_continuous_lengths():
    """The aliasing score's exact lengths on a settled shape are the runner's (independent
    implementation in models.robot)."""
    spec = preset("soft_helical")
    robot = VirtualRobot(spec)
    robot.actuate(tensions=[200.0, 25.0, 25.0, 25.0])
    robot.apply_load(force=(0, 10, 0), moment=(0, 0, 2.0), disk=10)
    robot.settle()
    ref = robot.continuous_lengths()
    lines = spec.sensing_lines()
    got = piecewise_lengths(lines, robot.info.boundaries, robot.element_curvature(), spec.length)
    assert np.allclose(got, [ref[ln.name] for ln in lines], atol=1e-12)
