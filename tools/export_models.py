"""``stringsense export-models``: write (or check) the menagerie-style preset folders."""

from __future__ import annotations

import argparse
from pathlib import Path

from models.export import MODELS_DIR, export, stale
from models.presets import PRESETS

from .output import emit


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, default=MODELS_DIR, help="folder to write the presets to")
    p.add_argument("--preset", action="append", choices=sorted(PRESETS), help="only these presets")
    p.add_argument("--check", action="store_true", help="only report stale files; exit 1 if any")
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def run(args: argparse.Namespace) -> int:
    if args.check:
        bad = stale(args.out, args.preset)
        text = "up to date" if not bad else "stale: " + ", ".join(bad)
        emit({"stale": bad}, text, args.json)
        return 1 if bad else 0
    written = export(args.out, args.preset)
    emit({"written": [str(p) for p in written]}, "\n".join(str(p) for p in written), args.json)
    return 0
