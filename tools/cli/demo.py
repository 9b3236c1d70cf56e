"""``stringsense demo``: the default job, Section VI's ``soft-helical-loads`` scenario on the
``soft_helical`` preset, both routings, with rerun recordings in the run folder.

It runs all 480 configurations per routing (about 16 s on the 2-core development machine:
the statics of ``models.statics`` settle one in a few ms); ``--quick`` runs every 8th (60 per
routing: all 8 bend directions and all 12 tip wrenches).  It is ``stringsense scenario
soft-helical-loads --save --out out/demo``; see :mod:`tools.cli.scenario` for the tables it
prints.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from . import scenario as scenario_cmd

DEFAULT_EVERY = 8  # --quick


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--quick", action="store_true", help="every 8th configuration (default: all 480)"
    )
    p.add_argument("--full", action="store_true", help=argparse.SUPPRESS)  # the old default
    p.add_argument("--limit", type=int, default=None, help="only the first N configurations")
    p.add_argument("--out", type=Path, default=Path("out") / "demo", help="run folder")
    p.add_argument("--no-save", action="store_true", help="no rerun recordings")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print one JSON document instead")


def run(args: argparse.Namespace) -> int:
    ns = argparse.Namespace(
        name="soft-helical-loads",
        preset=None,
        routing=None,
        strings=None,
        noise=None,
        no_noise=False,
        every=DEFAULT_EVERY if args.quick and not args.full else 1,
        limit=args.limit,
        seed=0,
        save=None if args.no_save else scenario_cmd.IN_RUN_FOLDER,
        out=args.out,
        plot=False,
        quiet=args.quiet,
        json=args.json,
    )
    return scenario_cmd.run(ns)
