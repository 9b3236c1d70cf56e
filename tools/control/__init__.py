"""Closed-loop control on the envs: example controllers (:mod:`.policies`), their seeded
evaluation and study (:mod:`.evaluate`), and rerun recording of episodes (:mod:`.recording`)."""

from .evaluate import evaluate, study
from .policies import POLICIES, RR_ENV_IDS, ResolvedRate, make_env, run_episode

__all__ = ["POLICIES", "RR_ENV_IDS", "ResolvedRate", "evaluate", "make_env", "run_episode", "study"]
