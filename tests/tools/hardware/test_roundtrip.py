"""The issue's round trip through the real commands, small: a perturbed "true" soft_helical
(radius, phase, encoder bias) writes a calibration and a test bag with ``scenario --bag``;
``calibrate`` reads the bag and writes one robot file; ``estimate`` with that file alone is
within 1.5x of the exact robot's end-disk error on the same samples, the nominal is not."""

from __future__ import annotations

import pytest
from stringsense.models.spec import RobotSpec
from stringsense.tools.bench.hardware_acceptance import roundtrip


def test_calibrate_from_a_bag_then_estimate_with_the_robot_file_alone(tmp_path):
    doc = roundtrip("soft_helical", tmp_path, n_cal=20, n_test=4, hold=0.3)
    cal = RobotSpec.load(tmp_path / "CAL.toml")
    assert cal.calibrated and cal.calibration.configs == 20  # held configurations averaged
    assert cal.calibration.data == "calbag" and len(cal.calibration.data_sha256) == 64
    assert doc["max_abs_z"] < 3.5  # the true offsets within the reported std
    for routing, r in doc["length_model"].items():
        assert r["samples"] >= 8, routing
        assert r["calibrated_over_exact"] <= 1.5, (routing, r)
        assert r["nominal_over_exact"] > 3.0, (routing, r)


def test_calibrate_as_advised_leaves_out_what_a_refusal_names(tmp_path, monkeypatch):
    """The bellows round trip follows calibrate's refusal as a user would: run it again
    without the parameters it named; a second refusal adds to them; other failures raise."""
    import json as _json

    import stringsense.tools.cli as cli
    from stringsense.tools.bench import hardware_acceptance as acceptance

    calls = []
    answers = [
        (2, {"error": "cannot determine", "undetermined": ["string1.ry"]}),
        (2, {"error": "cannot determine", "undetermined": ["string2.rx", "string1.ry"]}),
        (0, {"configurations": 7}),
    ]

    def fake_main(argv):
        calls.append(next(a for a in argv if a.startswith("--params=")))
        code, doc = answers[len(calls) - 1]
        print(_json.dumps(doc))
        return code

    monkeypatch.setattr(cli, "main", fake_main)
    doc, left = acceptance._calibrate_as_advised("bellows", tmp_path, "default,-tendon*")
    assert doc == {"configurations": 7} and left == ["string1.ry", "string2.rx"]
    assert calls == [
        "--params=default,-tendon*",
        "--params=default,-tendon*,-string1.ry",
        "--params=default,-tendon*,-string1.ry,-string2.rx",
    ]
    monkeypatch.setattr(cli, "main", lambda argv: print("{}") or 1)
    with pytest.raises(RuntimeError, match="exit 1"):
        acceptance._calibrate_as_advised("bellows", tmp_path, None)


def test_a_poor_fit_refusal_is_kept_and_the_fit_measured_as_accepted(tmp_path, monkeypatch):
    """calibrate's exit 3 (the model does not fit the data) is a result, not an error: the
    refusal's words and chi-square are kept beside the fit written with --accept-poor-fit;
    an --accept-poor-fit run that does not say it accepted a poor fit raises."""
    import json as _json

    import stringsense.tools.cli as cli
    from stringsense.tools.bench import hardware_acceptance as acceptance

    calls = []

    def fake_main(argv, accepted=True):
        calls.append(argv)
        if "--accept-poor-fit" in argv:
            print(_json.dumps({"configurations": 9, "accepted_poor_fit": accepted}))
            return 0
        print(_json.dumps({"error": "calibrate: poor fit", "chi2_reduced": 398.0}))
        return 3

    monkeypatch.setattr(cli, "main", fake_main)
    doc, left = acceptance._calibrate_as_advised("bellows", tmp_path, "default,-tendon*")
    assert left == [] and doc["configurations"] == 9
    assert doc["poor_fit"] == {"error": "calibrate: poor fit", "chi2_reduced": 398.0}
    assert [("--accept-poor-fit" in a) for a in calls] == [False, True]
    assert "--params=default,-tendon*" in calls[1]
    monkeypatch.setattr(cli, "main", lambda argv: fake_main(argv, accepted=False))
    with pytest.raises(RuntimeError, match="accepted as fine"):
        acceptance._calibrate_as_advised("bellows", tmp_path, None)
