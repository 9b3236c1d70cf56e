"""Calibration (issue 13): mismatch files, the data CSV, the joint fit on simulated data from a
perturbed virtual robot, refusals, and the first-order sensitivity against MuJoCo runs."""

import copy
import json
import math

import numpy as np
import pytest

from models import RobotSpec, preset
from tools.calibrate import (
    CalibrationData,
    CalibrationRefused,
    calibrate,
    data_csv,
    load_calibration,
    read_data,
    simulate,
    tip_errors,
)
from tools.cli import main
from tools.output import sha256_file
from tools.scenarios.mismatch import DEFAULT_MISMATCH, Mismatch, perturbed_spec

# the acceptance perturbation: radius +0.3 mm, phase +2 deg, bias +-100 um, seeded
ACCEPTANCE = """
seed = 1
radius = { offset = "0.3 mm" }
phase = { offset = "2 deg" }
bias = { offset = "100 um", random_sign = true }
"""


@pytest.fixture(scope="module")
def spec():
    return preset("soft_helical")


@pytest.fixture(scope="module")
def truth(spec):
    return Mismatch.from_toml(ACCEPTANCE).offsets(spec)


@pytest.fixture(scope="module")
def calib_data(spec, truth):
    data, _ = simulate(spec, truth, 20, seed=3)
    return data


@pytest.fixture(scope="module")
def eval_data(spec, truth):
    return simulate(spec, truth, 16, seed=1000)


# ----------------------------------------------------------------------------- mismatch files
def test_mismatch_file_units_seeds_and_kinds(spec):
    mm = Mismatch.from_toml(ACCEPTANCE)
    off = mm.offsets(spec)
    assert off == Mismatch.from_toml(ACCEPTANCE).offsets(spec)  # seeded
    assert off["string1.radius"] == pytest.approx(3e-4)
    assert off["string3.phase"] == pytest.approx(math.radians(2))
    biases = [v for n, v in off.items() if n.endswith(".bias")]
    assert sorted({round(abs(b), 12) for b in biases}) == [1e-4]
    assert {np.sign(b) for b in biases} == {-1.0, 1.0}
    # a constant-pitch tendon moves exactly to polar(R + dR, a + da)
    t1 = spec.lines[0].path
    R, a = math.hypot(t1.rx, t1.ry), math.atan2(t1.ry, t1.rx)
    moved = perturbed_spec(spec, off).lines[0].path
    assert moved.rx == pytest.approx((R + 3e-4) * math.cos(a + math.radians(2)))
    assert moved.ry == pytest.approx((R + 3e-4) * math.sin(a + math.radians(2)))
    other = Mismatch.from_toml(ACCEPTANCE.replace("seed = 1", "seed = 2")).offsets(spec)
    assert [v for n, v in other.items() if n.endswith(".bias")] != biases
    d = Mismatch.load("default")
    assert d.source == "default" and dict(d.kinds)["radius"].sigma == pytest.approx(5e-5)
    assert "radius" in DEFAULT_MISMATCH


@pytest.mark.parametrize(
    "text, match",
    [
        ("radius = { offset = '3 N' }", "radius.offset"),
        ("radiu = { offset = 1e-4 }", "unknown key"),
        ("phase = { offst = 0.1 }", "offst"),
        ("bias = { sigma = -1e-5 }", "sigma"),
        ("seed = -1", "seed"),
        ("bias = { random_sign = 1 }", "random_sign"),
    ],
)
def test_bad_mismatch_files_are_named(text, match):
    with pytest.raises(ValueError, match=match):
        Mismatch.from_toml(text)


def test_anchor_offsets_cannot_be_simulated(spec):
    off = Mismatch.from_toml("anchor = { offset = '1 mm' }").offsets(spec)
    with pytest.raises(ValueError, match="anchor"):
        perturbed_spec(spec, off)


# ----------------------------------------------------------------------------- data files
def test_data_csv_round_trip_and_bad_files(tmp_path, spec, calib_data):
    names = calib_data.names
    assert names == [ch.name for ch in spec.channels()]
    p = tmp_path / "d.csv"
    p.write_text(data_csv(calib_data))
    back = read_data(p, names, position_only=False)
    np.testing.assert_array_equal(back.Y, calib_data.Y)
    np.testing.assert_allclose(back.Q, calib_data.Q, atol=1e-15)
    lines = p.read_text().splitlines()
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join([lines[0].replace("string2", "stringX"), *lines[1:]]))
    with pytest.raises(ValueError, match=r"missing column\(s\) \['string2'\].*unknown column"):
        read_data(bad, names, False)
    cells = lines[3].split(",")
    cells[2] = "nan"
    bad.write_text("\n".join([*lines[:3], ",".join(cells), *lines[4:]]))
    with pytest.raises(ValueError, match="row 4, column string3"):
        read_data(bad, names, False)
    no_q = tmp_path / "noq.csv"
    no_q.write_text(data_csv(CalibrationData(names, calib_data.Y, calib_data.P, None)))
    with pytest.raises(ValueError, match="tip_qw"):
        read_data(no_q, names, False)
    assert read_data(no_q, names, position_only=True).Q is None


def test_cli_refuses_bad_data_and_writes_nothing(tmp_path, spec, calib_data, capsys):
    few = CalibrationData(calib_data.names, calib_data.Y[:3], calib_data.P[:3], calib_data.Q[:3])
    d = tmp_path / "few.csv"
    d.write_text(data_csv(few))
    out = tmp_path / "cal.toml"
    assert main(["calibrate", "soft_helical", str(d), "--out", str(out)]) == 2
    assert "need at least" in capsys.readouterr().err
    # a robot whose channels do not match the data's
    d.write_text(data_csv(calib_data))
    assert main(["calibrate", "planar", str(d), "--out", str(out)]) == 2
    assert "missing column" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == [d]


# ----------------------------------------------------------------------------- the fit
def test_calibration_meets_the_acceptance_on_a_smaller_set(spec, truth, calib_data, eval_data):
    res = calibrate(spec, calib_data)
    assert res.converged
    assert res.identifiability["joint_rank"] == res.identifiability["joint_columns"]
    z = _z(res, truth)
    assert np.all(np.abs(z) < 3.0), dict(zip(res.names, np.round(z, 2), strict=True))
    ev, poses = eval_data
    for routing in ("continuous", "discrete"):
        exact = tip_errors(spec, truth, ev, poses, routing).mean()
        calibrated = tip_errors(spec, res.offsets(), ev, poses, routing).mean()
        nominal = tip_errors(spec, {}, ev, poses, routing).mean()
        assert calibrated <= 1.5 * exact, (routing, calibrated, exact)
        assert nominal > 3 * calibrated  # the perturbation mattered, and calibration fixed it


def test_cli_calibrate_writes_the_robot_and_its_encoder_offsets(tmp_path, calib_data, truth):
    """One complete robot file (issue 18): geometry moved, encoder offsets set as the lines'
    fields, and the provenance table; no sidecar."""
    d = tmp_path / "data.csv"
    d.write_text(data_csv(calib_data))
    out = tmp_path / "cal.toml"
    assert main(["calibrate", "soft_helical", str(d), "--out", str(out), "--json"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cal.toml", "data.csv"]
    cal = RobotSpec.load(out)
    prov = cal.calibration
    fitted = {p.name: p for p in prov.parameters}
    s3 = next(ln for ln in cal.lines if ln.name == "string3").path
    nominal = next(ln for ln in preset("soft_helical").lines if ln.name == "string3").path
    p = fitted["string3.radius"]
    assert s3.radius - nominal.radius == pytest.approx(p.offset)
    assert abs(p.offset - truth["string3.radius"]) < 3 * p.std
    t1 = next(ln for ln in cal.lines if ln.name == "tendon1")
    assert t1.bias == pytest.approx(fitted["tendon1.bias"].offset) and t1.bias != 0.0
    assert prov.configs == calib_data.n_configs and prov.routing == "discrete"
    assert prov.data == "data.csv" and prov.data_sha256 == sha256_file(d)
    assert prov.chi2_reduced > 0 and prov.date.startswith("20") and prov.code_version
    assert load_calibration(out) == {n: q.offset for n, q in fitted.items()}


def _z(res, truth):
    """(estimate - truth) / reported std per parameter."""
    true = np.array([truth.get(n, 0.0) for n in res.names])
    return (res.g - true) / res.std


def test_unseparable_parameters_are_refused_by_name(spec, calib_data):
    """Twenty copies of one configuration: a radius and its channel's bias act alike."""
    one = CalibrationData(
        calib_data.names,
        np.repeat(calib_data.Y[:1], 20, axis=0),
        np.repeat(calib_data.P[:1], 20, axis=0),
        np.repeat(calib_data.Q[:1], 20, axis=0),
    )
    with pytest.raises(CalibrationRefused) as e:
        calibrate(spec, one, params=["string1.radius", "string1.bias", "tendon1.bias"])
    assert "string1.radius" in str(e.value) and "string1.bias" in str(e.value)
    assert "tendon1.bias" not in e.value.report["undetermined"]


def test_position_only_reports_identifiability_honestly(spec, calib_data, truth):
    pos = copy.copy(calib_data)
    pos.Q = None
    with pytest.raises(CalibrationRefused) as e:
        calibrate(spec, pos)  # every hole position: a position tracker cannot pin them all
    assert e.value.report["undetermined"]
    res = calibrate(spec, pos, params=["string*.bias", "string*.radius"])
    z = _z(res, truth)
    assert res.identifiability["geometry_rank"] == len(res.names)
    assert np.all(np.isfinite(z))


# ----------------------------------------------------------------------------- sensitivity
def test_first_order_sensitivity_agrees_with_mujoco_runs(capsys):
    """Small offsets of every kind: the Jacobians' predicted end-disk displacement of the
    estimate agrees with the measured one within 20 %."""
    from tools.scenarios import get_scenario
    from tools.scenarios.mismatch import run_mismatch

    sc = get_scenario("soft-helical-loads", routing="end disk")
    sc.steps = sc.steps[::60][:6]
    small = Mismatch.from_toml(
        "seed = 4\nradius = { sigma = '5 um' }\nphase = { sigma = '0.01 deg' }\n"
        "bias = { sigma = '1 um' }\nscale = { sigma = 1e-4 }"
    )
    doc = run_mismatch(sc, small, progress=False)
    assert doc["settled"] >= 4
    for label, chk in doc["first_order_check"].items():
        assert chk["measured_mm"] > 0
        assert abs(chk["predicted_mm"] / chk["measured_mm"] - 1) < 0.2, (label, chk)
    rows = doc["sensitivity"]["continuous"]["per_parameter"]
    assert {r["parameter"] for r in rows} >= {"string1.radius", "tendon1.rx", "string1.scale"}
    assert all(r["p_e_mm"]["mean"] >= 0 for r in rows)


def test_cli_simulate_writes_the_documented_columns(tmp_path, spec, capsys):
    pert = tmp_path / "p.toml"
    pert.write_text(ACCEPTANCE)
    out = tmp_path / "d.csv"
    args = ["calibrate", "--simulate", "soft_helical", "--perturb", str(pert), "--configs", "3"]
    assert main([*args, "--out", str(tmp_path / "d.txt")]) == 2  # not a .csv: nothing written
    assert main([*args, "--out", str(out), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["true_offsets"]["string1.radius"] == pytest.approx(3e-4)
    header = out.read_text().splitlines()[0].split(",")
    assert header == [ch.name for ch in spec.channels()] + [
        "tip_x", "tip_y", "tip_z", "tip_qw", "tip_qx", "tip_qy", "tip_qz",
    ]  # fmt: skip
    data = read_data(out, header[:-7], position_only=False)
    assert data.n_configs == 3
    assert np.all(np.abs(data.P[:, 2]) > 0.2)  # the tip is about L above the base
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d.csv", "p.toml"]


def test_scenario_mismatch_prints_both_tables(capsys):
    args = ["scenario", "soft-helical-loads", "--routing", "end disk", "--limit", "1"]
    assert main([*args, "--mismatch", "default", "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "continuous, exact" in text and "continuous, mismatch" in text
    assert "hole-to-hole, mismatch" in text and "first-order sensitivity" in text
    assert main([*args, "--mismatch", "nosuch.toml"]) == 2
    assert "nosuch.toml" in capsys.readouterr().err


def test_bench_calibration_is_a_registered_suite(capsys):
    from tools.bench import SUITES

    assert "calibration" in SUITES
    # --quick (12 configurations) is not the acceptance run: its goals are reported, not enforced
    assert main(["bench", "calibration", "--quick", "--json", "--no-fail"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["calibration_configurations"] == 12 and doc["evaluation_configurations"] == 8
    (run,) = doc["runs"]
    for r in ("continuous", "discrete"):
        assert doc["nominal_mm"][r]["mean"] > 5 * doc["exact_mm"][r]["mean"]
        assert (
            0 < run["ratio_to_exact"][r] < 3
        )  # 12 configurations: looser than the 20 of the issue
