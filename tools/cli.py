"""The ``stringsense`` command line.  Every subcommand is registered in :data:`COMMANDS`."""

from __future__ import annotations

import argparse
import importlib
import sys
from importlib.metadata import PackageNotFoundError, version

# name -> (module under tools, one-line help).  A module gives add_arguments(p) and run(args).
COMMANDS: dict[str, tuple[str, str]] = {
    "demo": ("tools.demo", "run the default job on the default preset and print its table"),
    "scenario": ("tools.scenario_cmd", "run a shape-sensing scenario and print the paper's tables"),
    "bench": ("tools.bench", "run a benchmark suite and print medians beside their baselines"),
    "export-models": ("tools.export_models", "write the presets' MuJoCo folders (models/<preset>)"),
    "control": ("tools.control", "closed-loop control of a stringsense env; success and tip error"),
}


def _version() -> str:
    try:
        return version("stringsense")
    except PackageNotFoundError:  # running from a source tree that is not installed
        return "unknown"


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="stringsense",
        description="Shape sensing of continuum robots with string encoders: a virtual testbed.",
    )
    parser.add_argument("--version", action="version", version=f"stringsense {_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, (module, help_text) in COMMANDS.items():
        p = sub.add_parser(
            name,
            help=help_text,
            description=help_text,
            formatter_class=argparse.ArgumentDefaultsHelpFormatter,
        )
        importlib.import_module(module).add_arguments(p)
        p.set_defaults(_module=module)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(importlib.import_module(args._module).run(args) or 0)
    except (ValueError, RuntimeError) as exc:
        print(f"stringsense {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
