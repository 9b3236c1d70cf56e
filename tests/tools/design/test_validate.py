"""tools.design.validate: the scenario runs on chosen routings, scores beside measured errors."""

import json

from tools.cli import main


def _json(capsys):
    return json.loads(capsys.readouterr().out)


def test_validate_reports_scores_beside_measured_errors(capsys, tmp_path):
    rc = main(
        [
            "design",
            "soft_helical",
            "--samples",
            "8",
            "--anchor-disks",
            "4",
            "5",
            "10",
            "--validate",
            "--limit",
            "2",
            "--no-progress",
            "--json",
            "--out",
            str(tmp_path),
        ]
    )
    assert rc == 0
    doc = _json(capsys)
    v = doc["validate"]
    assert {"best (noise)", "worst non-singular", "robot's routing"} <= set(v)
    for rec in v.values():
        assert rec["configurations"] == 2
        assert rec["measured"]["p_e(s_k)"]["mean"] > 0
    assert v["best (noise)"]["aleph_g_Jlxi"] >= v["worst non-singular"]["aleph_g_Jlxi"]
