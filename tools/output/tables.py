"""Tables for people and JSON for scripts: :func:`format_table`, :func:`to_json`, :func:`emit`."""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np


def _default(o: Any):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def to_json(doc: Any) -> str:
    return json.dumps(doc, indent=2, default=_default, allow_nan=True)


def format_table(headers: Sequence[str], rows: Sequence[Sequence[Any]], title: str = "") -> str:
    """A plain aligned text table: the first column and every column of words left-aligned,
    columns of numbers right-aligned (so that their digits line up).

    Hand-written (20 lines) rather than rich or tabulate: the tables must stay plain ASCII
    that pastes into the README and diffs cleanly in a log, and neither is a dependency."""
    cells = [[str(h) for h in headers]] + [[_fmt(v) for v in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    right = [i > 0 and all(_numeric(r[i]) for r in cells[1:] if r[i]) for i in range(len(headers))]

    def line(r: Sequence[str]) -> str:
        return "  ".join(
            c.rjust(w) if ri else c.ljust(w) for c, w, ri in zip(r, widths, right, strict=True)
        ).rstrip()

    lines = [title] if title else []
    lines.append(line(cells[0]))
    lines.append("  ".join("-" * w for w in widths))
    lines += [line(r) for r in cells[1:]]
    return "\n".join(lines)


def _numeric(cell: str) -> bool:
    """A cell that reads as one number (1,234, -0.5, 3e-4, 12 %, 4.4x, nan)."""
    t = cell.strip().replace(",", "").removesuffix("%").removesuffix("x").strip()
    try:
        float(t)
    except ValueError:
        return False
    return True


def _fmt(v: Any) -> str:
    if isinstance(v, float | np.floating):
        a = abs(float(v))
        if a == 0:
            return "0"
        if a >= 1e5 or a < 1e-3:
            return f"{v:.3g}"
        return f"{v:.4g}"
    return str(v)


def emit(doc: dict, text: str, as_json: bool) -> None:
    """Print the human table or, with --json, only the JSON document on stdout."""
    if as_json:
        sys.stdout.write(to_json(doc) + "\n")
    else:
        sys.stdout.write(text + "\n")
    sys.stdout.flush()
