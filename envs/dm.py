"""The dm_control twins: each task as a ``dm_control.rl.control.Environment``.

``load("TipReach", seed=0, observation="sensors")`` builds the same Physics and Task as
``gymnasium.make("stringsense/TipReach-v0", ...)``; with the same seed (``reset(seed=0)`` on
the Gymnasium side) and the same actions both return the same observations and rewards.
"""

from __future__ import annotations

from dm_control.rl import control

from .core import TASKS, build

# episode lengths in control steps, shared with the Gymnasium registrations
EPISODE_STEPS = {"TipReach": 250, "ShapeTrack": 300}


def load(
    task: str, seed: int | None = None, episode_steps: int | None = None, **options
) -> control.Environment:
    """A dm_env Environment of ``task`` ("TipReach" or "ShapeTrack"), options as the gym env;
    ``episode_steps`` control steps per episode (default as the Gymnasium registration)."""
    if task not in TASKS:
        raise ValueError(f"task: must be one of {sorted(TASKS)}, got {task!r}")
    steps = EPISODE_STEPS[task] if episode_steps is None else episode_steps
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
        raise ValueError(f"episode_steps: must be an integer >= 1, got {episode_steps!r}")
    physics, t, n_sub = build(task, seed=seed, **options)
    dt = physics.robot.model.opt.timestep
    return control.Environment(
        physics,
        t,
        time_limit=steps * n_sub * dt * (1 - 1e-9),
        n_sub_steps=n_sub,
    )
