"""The design tool's progress bars: tqdm on stderr (the JSON document goes to stdout)."""

from __future__ import annotations

import sys


def progress_bar(total: int, desc: str, enabled: bool):
    """A bar of ``total`` steps named ``desc``; ``enabled`` False gives a silent one."""
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, file=sys.stderr, disable=not enabled, leave=False)
