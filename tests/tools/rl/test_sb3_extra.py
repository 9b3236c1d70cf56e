"""Stable-Baselines3 on the envs: runs only with the optional extra ``.[rl]`` installed
(torch is ~3 GB, never a test dependency); without it this module is reported as skipped.

Both checks run in a subprocess: this pytest process may have mapped Mesa's EGL for the
render tests, and torch beside Mesa's LLVM is the crash of issue 17 (the project itself
must not cause it, the test run may)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

pytest.importorskip("stable_baselines3", reason="the optional extra rl is not installed")

CODE = r"""
import json, os, tempfile, warnings
from pathlib import Path
import envs
import gymnasium as gym
import torch
from stable_baselines3.common.env_checker import check_env

torch.set_num_threads(1)
checked = []
for env_id in sorted(envs.ENV_IDS):
    for obs in ("sensors", "estimate", "privileged"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # SB3's advice on unbounded Box observations
            check_env(gym.make(env_id, observation=obs).unwrapped, warn=True)
        checked.append(f"{env_id}:{obs}")
from tools.rl import baselines
baselines.CURVE_SEEDS = baselines.CURVE_SEEDS[:2]
baselines.FINAL_SEEDS = baselines.FINAL_SEEDS[:3]
out = Path(tempfile.mkdtemp())
# 400 steps, gradient steps (and HER relabelling) after the first 250-step episode
r = baselines.train("sac-her-goal", 0, out, steps=400, log=lambda m: None, learning_starts=260)
files = sorted(p.name for p in (out / "sac-her-goal-s0").iterdir())
print(json.dumps({"checked": checked, "result": r["final"], "steps": r["budget"],
                  "share": r["env_share"], "files": files, "best": r["best"]}))
"""


def test_sb3_check_env_and_a_short_sac_her_run():
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "DISPLAY")}
    out = subprocess.run(
        [sys.executable, "-c", CODE], env=env, capture_output=True, text=True, timeout=900
    )
    assert out.returncode == 0, out.stderr[-3000:]
    doc = json.loads(out.stdout.strip().splitlines()[-1])
    assert len(doc["checked"]) == 9  # three ids, three observation modes
    assert doc["steps"] == 400 and doc["result"]["episodes"] == 3
    assert 0.0 <= doc["result"]["success_rate"] <= 1.0
    assert 0.0 < doc["share"] < 1.0
    assert {"result.json", "model.zip", "monitor.csv", "vecnormalize.pkl"} <= set(doc["files"])
    # one curve point (at 400 steps): it is the best checkpoint, scored on the final seeds
    assert doc["best"]["steps"] == 400 and doc["best"]["final"]["episodes"] == 3
    assert {"best_model.zip", "best_vecnormalize.pkl"} <= set(doc["files"])
