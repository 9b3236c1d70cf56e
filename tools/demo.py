"""``stringsense demo``: the default job, Section VI's ``soft-helical-loads`` scenario on the
``soft_helical`` preset, with its rerun recording (``out/soft-helical-loads.rrd``).

It is ``stringsense scenario soft-helical-loads --save out/soft-helical-loads.rrd``; see
:mod:`tools.scenario_cmd` for the tables it prints.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from . import scenario_cmd


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--limit", type=int, default=None, help="only the first N configurations")
    p.add_argument(
        "--out",
        type=Path,
        default=Path("out") / "soft-helical-loads",
        help="results path without suffix",
    )
    p.add_argument(
        "--save", type=Path, default=Path("out") / "soft-helical-loads.rrd", help="rerun recording"
    )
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
        limit=args.limit,
        seed=0,
        save=args.save,
        out=args.out,
        plot=False,
        quiet=args.quiet,
        json=args.json,
    )
    return scenario_cmd.run(ns)
