"""Options more than one command takes, defined once: the strings' length model (with the old
``--routing`` flag refused by a message that names the new one) and ``--json``."""

from __future__ import annotations

import argparse

LENGTH_MODELS = ("continuous", "discrete")


def add_json(p: argparse.ArgumentParser) -> None:
    """``--json``: print one JSON document instead of the tables."""
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def add_length_model(p: argparse.ArgumentParser, default: str) -> None:
    """``--length-model continuous|discrete`` (and ``--routing``, refused by check_renamed)."""
    p.add_argument(
        "--length-model",
        choices=LENGTH_MODELS,
        default=default,
        help="the strings' length model: the paper's continuous path or hole to hole",
    )
    p.add_argument("--routing", default=None, help=argparse.SUPPRESS)  # renamed: refused


def check_renamed(args: argparse.Namespace) -> None:
    """Refuse ``--routing`` (renamed ``--length-model``) by a message naming the new flag."""
    if getattr(args, "routing", None) is not None:
        raise ValueError(
            "--routing: renamed --length-model (the strings' length model, continuous or "
            f"discrete): use --length-model {args.routing}"
        )
