"""Learning baselines on the envs (Stable-Baselines3, the optional extra ``.[rl]``).

Nothing here imports torch or stable_baselines3 at import time: ``stringsense baselines``
is registered with the other commands, and the extra is only needed when it runs."""
