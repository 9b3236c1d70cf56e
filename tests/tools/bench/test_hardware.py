"""The hardware suite's live figures: the forms run in turn, the medians and the paired
ratio computed from the runs (a fake ``live_run``: the real one needs a quiet machine)."""

from __future__ import annotations

import pytest
import stringsense.tools.bench.hardware as H


def test_live_pair_runs_the_forms_in_turn_and_pairs_the_ratio(monkeypatch):
    calls = []
    p99 = iter([1.0, 4.0, 0.5, 2.0, 2.5, 0.6, 1.5, 2.0, 0.7])  # pipelined, single, busy, ...

    def fake(rate, seconds, **kw):
        calls.append(kw)
        return {
            "latency_ms": {"p99": next(p99), "median": 0.6},
            "cpu_share": 0.9 if kw.get("busy_poll") else 0.5,
            "lost_beyond_drops": 1 if kw.get("single_process") else 0,
            "cpu_share_by_process": {"receiver": 0.4, "estimator": 0.1},
        }

    monkeypatch.setattr(H, "live_run", fake)
    r = H.live_pair(1000.0, 1.0, 3)
    assert calls == [{}, {"single_process": True}, {"busy_poll": True}] * 3
    assert r["pipelined"]["p99_ms"] == [1.0, 2.0, 1.5] and r["pipelined"]["p99_ms_median"] == 1.5
    assert r["single"]["p99_ms_median"] == 2.5 and r["single"]["lost_beyond_drops"] == 1
    assert r["busy"]["cpu_share_median"] == 0.9
    # per pair 4 / 1, 2.5 / 2, 2 / 1.5: the median of the ratios (4/3), not the ratio of the
    # medians (5/3)
    assert r["single_over_pipelined_p99"] == pytest.approx(4 / 3)
    assert r["pipelined"]["cpu_share_by_process_median"] == {"receiver": 0.4, "estimator": 0.1}
    text = H.bench_hardware_text(
        {
            "offline": {"end_to_end_per_s_median": 1e4, "ratio_median": 4.0,
                        "one_by_one_per_s_median": 2500},
            "live": {1000.0: r},
            "faults": {"received": {"missing": 3, "duplicates": 1}, "sent": {"dropped": 3},
                       "flagged_after_stuck": 1.0},
            "roundtrip": {},
        }
    )  # fmt: skip
    assert "p99 1.50 ms (median; runs 1.00, 2.00, 1.50)" in text and "1.33x" in text


def test_a_refused_poor_fit_fails_its_goal_and_says_so_in_the_table():
    """A round trip whose fit calibrate refused as poor: its chi-square goal fails (the
    accepted fit's ratios are still measured and labelled), a good fit's passes."""
    lm = {
        "continuous": {
            "calibrated_over_exact": 1.2,
            "end_disk_mm": {
                k: {"mean": v} for k, v in (("calibrated", 3.4), ("exact", 2.9), ("nominal", 6.7))
            },
        }
    }
    rt = {
        "bellows": {"chi2_reduced": 398.0, "left_out": ["string1.ry"], "length_model": lm,
                    "poor_fit": {"error": "calibrate: poor fit", "chi2_reduced": 398.0}},
        "soft_helical": {"chi2_reduced": 0.4, "left_out": [], "length_model": lm,
                         "poor_fit": None},
    }  # fmt: skip
    goals = {g.name: g.passed for g in H.roundtrip_goals(rt)}
    assert goals == {
        "round trip bellows: calibrate's fit fits its data (reduced chi-square)": False,
        "round trip bellows continuous: calibrated / exact (poor fit accepted)": True,
        "round trip soft_helical: calibrate's fit fits its data (reduced chi-square)": True,
        "round trip soft_helical continuous: calibrated / exact": True,
    }
    text = H.bench_hardware_text(
        {
            "offline": {"end_to_end_per_s_median": 1e4, "ratio_median": 4.0,
                        "one_by_one_per_s_median": 2500},
            "live": {},
            "faults": {"received": {"missing": 3, "duplicates": 1}, "sent": {"dropped": 3},
                       "flagged_after_stuck": 1.0},
            "roundtrip": rt,
        }
    )  # fmt: skip
    assert "calibrate refused the fit as poor (reduced chi-square 398)" in text
    assert text.count("refused the fit as poor") == 1
