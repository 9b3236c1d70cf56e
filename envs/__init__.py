"""Gymnasium environments (and their dm_control twins) for control on sensed shape.

``import envs`` registers::

    stringsense/TipReach-v0      bring the end disk to a reachable target (Box observation)
    stringsense/ShapeTrack-v0    follow a time-varying target shape with every disk
    stringsense/TipReachGoal-v0  TipReach as a goal env (Dict observation, compute_reward)

``envs.dm.load("TipReach", seed=..., **options)`` gives the same task as a dm_env.
"""

from __future__ import annotations

import os

if "MUJOCO_GL" not in os.environ and not os.environ.get("DISPLAY"):
    os.environ["MUJOCO_GL"] = "egl"  # headless rendering (mujoco.Renderer), before mujoco loads

import gymnasium as gym

from .dm import EPISODE_STEPS

ENV_IDS = {
    "stringsense/TipReach-v0": ("envs.gym_envs:TipReachEnv", EPISODE_STEPS["TipReach"]),
    "stringsense/ShapeTrack-v0": ("envs.gym_envs:ShapeTrackEnv", EPISODE_STEPS["ShapeTrack"]),
    "stringsense/TipReachGoal-v0": ("envs.gym_envs:TipReachGoalEnv", EPISODE_STEPS["TipReach"]),
}


def register_all() -> None:
    """Register every id (idempotent)."""
    for env_id, (entry, steps) in ENV_IDS.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry, max_episode_steps=steps)


register_all()

__all__ = ["ENV_IDS", "register_all"]
