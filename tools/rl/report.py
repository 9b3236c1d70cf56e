"""The baselines' table and learning curves (written by ``stringsense baselines``)."""

from __future__ import annotations

from pathlib import Path


def write_report(out: Path, docs: Path | None) -> None:
    print(f"report of {out}: not written yet")
