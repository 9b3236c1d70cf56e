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
    """A plain aligned text table.

    Hand-written (20 lines) rather than rich or tabulate: the tables must stay plain ASCII
    that pastes into the README and diffs cleanly in a log, and neither is a dependency."""
    cells = [[str(h) for h in headers]] + [[_fmt(v) for v in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    lines = []
    if title:
        lines.append(title)
    lines.append(
        "  ".join(
            c.ljust(w) if i == 0 else c.rjust(w)
            for i, (c, w) in enumerate(zip(cells[0], widths, strict=True))
        )
    )
    lines.append("  ".join("-" * w for w in widths))
    for r in cells[1:]:
        lines.append(
            "  ".join(
                c.ljust(w) if i == 0 else c.rjust(w)
                for i, (c, w) in enumerate(zip(r, widths, strict=True))
            )
        )
    return "\n".join(lines)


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
