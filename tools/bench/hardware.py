"""``bench hardware``: the hardware path's acceptance measurements (issue 18):
one live sample's full estimate, numpy against the compiled kernels (``sensing.kernel``);
offline ``estimate`` on a 9,000-sample bag end to end against the one-solve-per-sample loop;
live ``stream`` -> ``estimate`` on loopback at 150 Hz and 1 kHz with rerun logging (loss,
p99 latency, CPU share; the receiver-process form paired with the single-process one); the
faults run (drops, duplicates, reordering, a stuck channel on a redundant robot); and the
calibrate -> estimate round trip through bags.

Register it with ``"hardware": "stringsense.tools.bench.hardware"`` in ``tools.bench.SUITES``.
"""

from __future__ import annotations

import numpy as np
from stringsense.sensing.calibration import POOR_FIT_CHI2
from stringsense.tools.bench.hardware_acceptance import (
    kernel_compile_times,
    live_run,
    offline_speed,
    roundtrip,
    single_sample,
)
from stringsense.tools.output import format_table

from .framework import Goal, Suite

FAULTS = {"drop": 0.05, "duplicate": 0.01, "reorder": 0.01}


def live_pair(rate: float, seconds: float, repeats: int) -> dict:
    """Live runs at ``rate``: the receiver-process form, the single-process one and the
    receiver-process one with ``--busy-poll``, in turn (so that all see the same minutes of a
    shared machine): each form's runs, the medians of their p99 latencies and CPU shares, and
    single / pipelined p99 per pair."""
    runs = {"pipelined": [], "single": [], "busy": []}
    for _ in range(max(1, repeats)):
        runs["pipelined"].append(live_run(rate, seconds))
        runs["single"].append(live_run(rate, seconds, single_process=True))
        runs["busy"].append(live_run(rate, seconds, busy_poll=True))
    out = {"rate": rate, "runs": runs}
    for form, rs in runs.items():
        out[form] = {
            "p99_ms_median": float(np.median([r["latency_ms"]["p99"] for r in rs])),
            "p99_ms": [r["latency_ms"]["p99"] for r in rs],
            "median_ms_median": float(np.median([r["latency_ms"]["median"] for r in rs])),
            "cpu_share_median": float(np.median([r["cpu_share"] for r in rs])),
            "lost_beyond_drops": int(max(r["lost_beyond_drops"] for r in rs)),
        }
    out["single_over_pipelined_p99"] = float(
        np.median(
            [
                s["latency_ms"]["p99"] / p["latency_ms"]["p99"]
                for p, s in zip(runs["pipelined"], runs["single"], strict=True)
            ]
        )
    )
    by = [r.get("cpu_share_by_process") or {} for r in runs["pipelined"]]
    out["pipelined"]["cpu_share_by_process_median"] = {
        k: float(np.median([b[k] for b in by if k in b])) for k in ("receiver", "estimator")
    }
    return out


def roundtrip_goals(rt: dict) -> list[Goal]:
    """The round trips' goals: calibrate's fit fits its data (its reduced chi-square at most
    :data:`POOR_FIT_CHI2`, where calibrate refuses the fit; the bench then measures the fit
    accepted anyway, and this goal is where the refusal shows), and calibrated / exact per
    length model."""
    goals = []
    for name, r in rt.items():
        goals.append(
            Goal(
                f"round trip {name}: calibrate's fit fits its data (reduced chi-square)",
                r["chi2_reduced"],  # the accepted fit's, where calibrate refused it
                POOR_FIT_CHI2,
                "<=",
                "",
                "accuracy",
            )
        )
        accepted = " (poor fit accepted)" if r.get("poor_fit") else ""
        for routing, v in r["length_model"].items():
            goals.append(
                Goal(
                    f"round trip {name} {routing}: calibrated / exact{accepted}",
                    v["calibrated_over_exact"],
                    1.5,
                    "<=",
                )
            )
    return goals


def bench_hardware(repeats: int = 3, quick: bool = False) -> dict:
    seconds = 10.0 if quick else 60.0
    one = single_sample(samples=500 if quick else 2000, repeats=max(3, min(repeats, 7)))
    one.update(kernel_compile_times())
    off = offline_speed(seconds=seconds, repeats=max(1, min(repeats, 5)))
    live = {rate: live_pair(rate, 5.0 if quick else 20.0, repeats) for rate in (150.0, 1000.0)}
    faults = live_run(
        150.0, 5.0 if quick else 20.0, robot="redundant", faults=FAULTS, stuck="string2@2.0"
    )
    rt = {
        name: roundtrip(
            name,
            # bellows: 120 configurations; its fit leaves out what the data cannot determine
            # (the refusal's advice, followed as a user would: _calibrate_as_advised)
            n_cal=20 if name == "soft_helical" else 120,
            n_test=5 if quick else 30,
            params=None if name == "soft_helical" else "default,-tendon*",
        )
        for name in (("soft_helical",) if quick else ("soft_helical", "bellows"))
    }
    goals = [
        Goal(
            "one live sample's full estimate + packing, compiled (median)",
            one["compiled_us_median"],
            200.0,
            "<=",
            "us",
            "absolute",
        ),
        Goal(
            "one live sample: numpy / compiled (median of paired ratios)",
            one["numpy_over_compiled"],
            1.0,
            ">=",
        ),
        Goal(
            "offline estimate, samples/s end to end (median)",
            off["end_to_end_per_s_median"],
            14e3,  # issue 28: stays at today's 14,250/s with the compiled live route
            ">=",
            "1/s",
            "absolute",
        ),
        Goal(
            "offline estimate / one solve per sample (median of paired ratios)",
            off["ratio_median"],
            1.0,
            ">=",
        ),
    ]
    for rate, r in live.items():
        p = r["pipelined"]
        goals.append(
            Goal(
                f"live {rate:.0f} Hz: samples lost beyond drops (either form)",
                max(p["lost_beyond_drops"], r["single"]["lost_beyond_drops"]),
                0,
                "<=",
                "",
                "accuracy",
            )
        )
        goals.append(
            Goal(
                f"live {rate:.0f} Hz: p99 latency with rerun (median of runs)",
                p["p99_ms_median"],
                1.0,  # issue 28: the compiled single-sample estimate gives the margin
                "<=",
                "ms",
                "absolute",
            )
        )
        goals.append(
            Goal(
                f"live {rate:.0f} Hz: single-process / receiver-process p99 (median)",
                r["single_over_pipelined_p99"],
                1.0,
                ">=",
            )
        )
    rx, tx = faults["received"], faults["sent"]
    goals += [
        Goal(
            "faults: every drop counted (missing - dropped)",
            rx["missing"] - tx["dropped"],
            0,
            "<=",
            "",
            "accuracy",
        ),
        Goal(
            "faults: stuck channel flagged, share",
            faults["flagged_after_stuck"],
            0.9,
            ">=",
            "",
            "accuracy",
        ),
    ]
    goals += roundtrip_goals(rt)
    return {
        "suite": "hardware",
        "goals": goals,
        "single_sample": one,
        "offline": off,
        "live": live,
        "faults": faults,
        "roundtrip": rt,
    }


def bench_hardware_text(doc: dict) -> str:
    off = doc["offline"]
    rows = []
    one = doc.get("single_sample")
    if one:
        rows.append(
            [
                f"one live sample, {one['robot']}: estimate + pack",
                f"compiled {one['compiled_us_median']:.0f} us (median; "
                f"{', '.join(one['compiled_parts'])}), numpy {one['numpy_us_median']:.0f} us",
                f"{one['numpy_over_compiled']:.1f}x; compile {one['compile_s']:.1f} s once, "
                f"cached load {one['cached_load_s']:.2f} s",
            ]
        )
    rows += [
        [
            "offline, 60 s bag at 150 Hz",
            f"{off['end_to_end_per_s_median']:,.0f} samples/s (median)",
            f"{off['ratio_median']:.1f}x one solve per sample "
            f"({off['one_by_one_per_s_median']:,.0f}/s)",
        ]
    ]
    for rate, r in doc["live"].items():
        p, s1 = r["pipelined"], r["single"]
        by = p["cpu_share_by_process_median"]
        rows.append(
            [
                f"live {float(rate):.0f} Hz, rerun on, {len(p['p99_ms'])} runs",
                f"lost {p['lost_beyond_drops']}, p99 {p['p99_ms_median']:.2f} ms (median; "
                f"runs {', '.join(f'{v:.2f}' for v in p['p99_ms'])}), CPU "
                f"{100 * p['cpu_share_median']:.0f} % of a core (receiver "
                f"{100 * by['receiver']:.0f}, logger {100 * by['estimator']:.0f})",
                f"single process: p99 {s1['p99_ms_median']:.2f} ms, "
                f"{r['single_over_pipelined_p99']:.2f}x; busy-poll: p99 "
                f"{r['busy']['p99_ms_median']:.2f} ms, CPU "
                f"{100 * r['busy']['cpu_share_median']:.0f} %",
            ]
        )
    f = doc["faults"]
    rows.append(
        [
            "faults 5 % drop, 1 % dup + reorder",
            f"missing {f['received']['missing']} (sent dropped {f['sent']['dropped']}), "
            f"duplicates {f['received']['duplicates']}",
            f"stuck channel flagged {100 * f['flagged_after_stuck']:.0f} %",
        ]
    )
    for name, r in doc["roundtrip"].items():
        for routing, v in r["length_model"].items():
            mm = v["end_disk_mm"]
            rows.append(
                [
                    f"round trip {name} ({routing})",
                    f"calibrated {mm['calibrated']['mean']:.3f} mm, exact "
                    f"{mm['exact']['mean']:.3f}, nominal {mm['nominal']['mean']:.3f}",
                    f"{v['calibrated_over_exact']:.2f}x exact"
                    + (f" (left out {', '.join(r['left_out'])})" if r.get("left_out") else "")
                    + (
                        f"; calibrate refused the fit as poor (reduced chi-square "
                        f"{r['poor_fit']['chi2_reduced']:.3g}), accepted to measure it"
                        if r.get("poor_fit")
                        else ""
                    ),
                ]
            )
    return format_table(["what", "measured", "against"], rows)


SUITE = Suite(bench_hardware, bench_hardware_text)
