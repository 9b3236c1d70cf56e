"""``stringsense scenario NAME``: run a scenario, print the paper's error table and budget,
write results (JSON + CSV) and optionally a rerun recording, all written whole or not at all."""

from __future__ import annotations

import argparse
from pathlib import Path

from models.presets import PRESETS, preset

from .output import emit, format_table
from .runner import budget_table, error_table, run_scenario, write_outputs
from .scenarios import SCENARIOS, get_scenario


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", help=f"one of {sorted(SCENARIOS)} or a scenario .toml file")
    p.add_argument(
        "--preset",
        default=None,
        help=f"run on this preset instead ({sorted(PRESETS)}; same actuation)",
    )
    p.add_argument(
        "--routing", default=None, help="string routing of the preset, e.g. 'third disk'"
    )
    p.add_argument("--strings", type=int, default=None, help="planar-wrenches: lines 1..4")
    p.add_argument(
        "--noise", type=float, default=None, help="encoder noise std, m; None keeps the preset's"
    )
    p.add_argument("--no-noise", action="store_true", help="read the encoders without noise")
    p.add_argument("--limit", type=int, default=None, help="only the first N configurations")
    p.add_argument("--seed", type=int, default=0, help="encoder noise seed")
    p.add_argument("--save", type=Path, default=None, help="write a rerun recording (.rrd)")
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        help="results path without suffix (default out/<scenario>)",
    )
    p.add_argument("--plot", action="store_true", help="also write error histograms (PNG)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print one JSON document instead")
    p.add_argument(
        "--mismatch",
        default=None,
        help="estimate also on a perturbed geometry: a mismatch TOML file or 'default' "
        "(see tools/mismatch.py); prints exact and mismatched tables side by side",
    )


ROUTINGS = {
    "bellows-sweep": ("end disk", "third disk"),
    "soft-helical-loads": ("end disk", "fourth disk"),
}


def routing_table(docs: list[dict], routings) -> str:
    """Paper Tables IV / VI: one column per routing (and its hole-to-hole model), then the
    actuation-only baseline; mean (max), mm and degrees."""
    k = docs[0]["intermediate_disk"]
    cols = []
    for d, r in zip(docs, routings, strict=True):
        cols += [
            (f"{r} routing", d["errors"]["strings"]),
            (f"{r}, hole-to-hole model", d["errors"]["strings, hole-to-hole"]),
        ]
        cols += [  # the comparison basis with the paper's continuous model
            (f"{r}, {n.removeprefix('strings, ')}", e)
            for n, e in d["errors"].items()
            if n.startswith("strings, ") and "hole-to-hole" not in n
        ]
    if "actuation only" in docs[0]["errors"]:
        cols.append(("w/o passive strings", docs[0]["errors"]["actuation only"]))
    rows = []
    for m in ("p_e(L)", "p_e(s_k)", "theta_e(L)", "theta_e(s_k)"):
        rows.append(
            [m.replace("s_k", f"s_{k}")]
            + [f"{e[m]['mean']:.3g} ({e[m]['max']:.3g})" for _, e in cols]
        )
    return format_table(
        ["mean (max)", *[c for c, _ in cols]],
        rows,
        title="the paper's table: errors in mm and deg, per routing",
    )


def _run_one(sc, args, out: Path, save: Path | None):
    recorder = None
    if save is not None:
        from .recording import Recorder

        recorder = Recorder(save, sc.name)
    try:
        res = run_scenario(
            sc,
            noise=not args.no_noise,
            noise_std=args.noise,
            seed=args.seed,
            limit=args.limit,
            progress=not args.quiet and not args.json,
            recorder=recorder,
        )
    except BaseException:
        if recorder is not None:
            recorder.close(keep=False)
        raise
    files = write_outputs(res, out)
    if recorder is not None:
        files.append(recorder.close())
    if args.plot:
        from .figures import histograms

        files += histograms(res, out, sc.spec.char_length)
    return res, files


def run(args: argparse.Namespace) -> int:
    kwargs = {}
    if args.routing is not None:
        kwargs["routing"] = args.routing
    if args.strings is not None:
        kwargs["strings"] = args.strings
    if args.limit is not None and args.limit < 1:
        raise ValueError(f"--limit: must be >= 1, got {args.limit}")
    if args.save is not None and args.save.suffix != ".rrd":
        raise ValueError(f"--save: a rerun recording ends in .rrd, got {args.save}")
    sweep = args.name == "planar-wrenches" and args.strings is None
    routings = ROUTINGS.get(args.name) if args.routing is None else None
    if sweep:  # Fig. 7: the same wrenches with 1, 2, 3 and 4 strings
        scenarios = [get_scenario(args.name, strings=p) for p in (1, 2, 3, 4)]
    elif routings:  # the paper's tables compare both optimised routings
        scenarios = [get_scenario(args.name, routing=r) for r in routings]
    else:
        try:
            scenarios = [get_scenario(args.name, **kwargs)]
        except TypeError:
            raise ValueError(f"{args.name}: does not take {sorted(kwargs)}") from None
    if args.preset is not None:
        spec = preset(args.preset)
        sc = scenarios[0]
        if spec.actuation.mode != sc.spec.actuation.mode or len(spec.lines) != len(sc.spec.lines):
            raise ValueError(f"--preset: {args.preset} is not actuated like {sc.spec.name}")
        sc.spec = spec
    if getattr(args, "mismatch", None) is not None:  # issue 13: a side-by-side mismatch run
        from .mismatch import Mismatch, mismatch_text, run_mismatch

        mm = Mismatch.load(args.mismatch)
        docs = []
        for sc in scenarios:
            docs.append(
                run_mismatch(
                    sc,
                    mm,
                    noise=not args.no_noise,
                    noise_std=args.noise,
                    seed=args.seed,
                    limit=args.limit,
                    progress=not args.quiet and not args.json,
                )
            )
        out_doc = docs[0] if len(docs) == 1 else {"runs": docs}
        emit(out_doc, "\n\n".join(mismatch_text(d) for d in docs), args.json)
        return 0
    base = args.out or Path("out") / scenarios[0].name
    docs, texts, files = [], [], []
    for k, sc in enumerate(scenarios):
        suffix = (
            f"_p{k + 1}" if sweep else (f"_{routings[k].replace(' ', '_')}" if routings else "")
        )
        save = None
        if args.save is not None:
            save = args.save.with_name(args.save.stem + suffix + ".rrd")
        res, f = _run_one(sc, args, Path(str(base) + suffix), save)
        files += f
        doc = res.to_doc()
        docs.append(doc)
        texts += [
            error_table(res),
            budget_table(res),
            f"estimation {doc['estimation_ms_mean']:.3f} ms per configuration; "
            f"skipped {[s['index'] for s in res.skipped]}",
        ]
    out_doc = docs[0] if len(docs) == 1 else {"runs": docs}
    if routings:
        texts.append(routing_table(docs, routings))
    if sweep:
        from .figures import FIG7, strings_sweep

        means = {k + 1: d["errors"]["strings"]["p_e(L) %L"]["mean"] for k, d in enumerate(docs)}
        rows = [(p, means[p], FIG7[p]) for p in sorted(means)]
        texts.append(
            format_table(
                ["strings p", "mean tip error % of L", "paper Fig. 7"],
                rows,
                title="tip error against the number of strings",
            )
        )
        out_doc["fig7"] = {str(p): {"testbed": means[p], "paper": FIG7[p]} for p in means}
        if args.plot:
            files.append(strings_sweep(means, base))
    out_doc["files"] = [str(f) for f in files]
    texts.append("wrote " + ", ".join(out_doc["files"]))
    emit(out_doc, "\n\n".join(texts), args.json)
    return 0
