"""The virtual robot: RobotSpec, presets, MuJoCo model building, the sim adapter."""
