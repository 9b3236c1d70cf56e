"""Command-line problems a newcomer met running the README (cli-polish brief items 1-12): each
refusal exits 2 with a message that names the argument and what is allowed; --help says
what the commands accept."""

from __future__ import annotations

import argparse
import json
import re
import shlex
from pathlib import Path

import pytest

import envs
from models.units import UNITS, parse_quantity, quantity_type, units_of
from tools.calibrate import resolve_params
from tools.cli import build_parser, main
from tools.scenarios.mismatch import Mismatch


def run_cli(argv: list[str], capsys) -> tuple[int, str, str]:
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse: usage error or --help
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def refused(argv: list[str], capsys, *words: str) -> str:
    code, _, err = run_cli(argv, capsys)
    assert code == 2, f"{argv}: exit {code}, stderr {err!r}"
    assert "Traceback" not in err
    for w in words:
        assert w in err, f"{argv}: {w!r} not in {err!r}"
    return err


def help_text(command: str, capsys) -> str:
    code, out, _ = run_cli([command, "--help"], capsys)
    assert code == 0
    return " ".join(out.split())  # argparse wraps lines


# ----------------------------------------------------------------------------- 1: control --env
@pytest.mark.parametrize("env_id", ["stringsense/TipReach-v1", "TipReach-v0", "CartPole-v1"])
@pytest.mark.parametrize("policy", ["estimate-rr", "random"])
def test_control_unknown_env_lists_the_registered_ids(env_id, policy, capsys):
    err = refused(
        ["control", "--env", env_id, "--policy", policy, "--episodes", "1", "--no-progress"],
        capsys,
        f"--env: unknown environment {env_id!r}; registered: ",
    )
    for registered in envs.ENV_IDS:
        assert repr(registered) in err
    assert "gymnasium" not in err and "NotFound" not in err


def test_control_resolved_rate_on_another_env_names_the_ids_it_controls(capsys):
    refused(
        ["control", "--env", "stringsense/ShapeTrack-v0", "--episodes", "1", "--no-progress"],
        capsys,
        "--env: the resolved-rate policies control ['stringsense/TipReach-v0']",
        "--policy random",
    )


def test_control_help_says_which_ids_each_policy_takes(capsys):
    text = help_text("control", capsys)
    for registered in envs.ENV_IDS:
        assert registered in text
    assert "the resolved-rate policies control only ['stringsense/TipReach-v0']" in text


# ----------------------------------------------------------------------------- 2: --save path
def test_scenario_wrote_line_gives_outside_recordings_by_their_path(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = ["scenario", "soft-helical-loads", "--routing", "end disk", "--limit", "1"]
    code, out, err = run_cli([*argv, "--save", "run.rrd", "--quiet"], capsys)
    assert code == 0, err
    assert (tmp_path / "run.rrd").is_file()
    wrote = next(ln for ln in out.splitlines() if ln.startswith("wrote "))
    folder, listed = wrote.split(": ", 1)
    names = listed.split(", ")
    assert str((tmp_path / "run.rrd").resolve()) in names  # not a bare "run.rrd"
    assert "run.rrd" not in names
    run_dir = tmp_path / folder.split()[1].rstrip("/")
    for n in names:  # the rest are in the run folder, by name
        if n != str((tmp_path / "run.rrd").resolve()):
            assert (run_dir / n).is_file(), n
    assert not (run_dir / "run.rrd").exists()


# ----------------------------------------------------------------------------- 3, 6: perturb files
def test_perturb_missing_file_names_perturb(tmp_path, capsys):
    err = refused(
        [
            "calibrate",
            "--simulate",
            "soft_helical",
            "--perturb",
            str(tmp_path / "nosuch.toml"),
            "--out",
            str(tmp_path / "x.csv"),
        ],
        capsys,
        "--perturb: ",
        "is not a file",
    )
    assert "--mismatch" not in err


@pytest.mark.parametrize(
    "body, key",
    [
        ("radius = { offset = 0.3 }", "radius.offset"),  # 0.3 m: off the 37.5 mm disks
        ("radius = { sigma = 0.3 }", "radius.sigma"),
        ("phase = { offset = '1 deg' }\nrx = { offset = 0.05 }", "rx.offset"),
    ],
)
def test_mismatch_off_the_disks_names_file_and_key(body, key, tmp_path, capsys):
    from models import preset

    f = tmp_path / "pert.toml"
    f.write_text(body + "\n")
    with pytest.raises(ValueError) as e:
        Mismatch.load(f, "--perturb").offsets(preset("soft_helical"), check=True)
    assert str(e.value).startswith(f"pert.toml: {key}: "), str(e.value)
    assert "a bare number is in m" in str(e.value)
    out = tmp_path / "x.csv"
    err = refused(
        ["calibrate", "--simulate", "soft_helical", "--perturb", str(f), "--out", str(out)],
        capsys,
        f"pert.toml: {key}: ",
    )
    assert "error: pert.toml" in err
    assert not out.exists()
    # the scenario side-by-side run refuses the same file the same way
    refused(
        ["scenario", "soft-helical-loads", "--mismatch", str(f), "--limit", "1", "--quiet"],
        capsys,
        f"pert.toml: {key}: ",
    )


def test_mismatch_in_millimetres_still_passes(tmp_path):
    from models import preset

    spec = preset("soft_helical")
    off = Mismatch.from_toml('radius = { offset = "0.3 mm" }', "pert.toml").offsets(spec)
    assert off["string1.radius"] == pytest.approx(3e-4)


# ----------------------------------------------------------------------- 4, 5, 11, 12: calibrate
@pytest.fixture(scope="module")
def nominal_csv(tmp_path_factory) -> tuple[Path, str]:
    """A position-only data set of soft_helical without --perturb (20 configurations)."""
    d = tmp_path_factory.mktemp("polish")
    csv = d / "nom.csv"
    code = main(
        [
            *("calibrate", "--simulate", "soft_helical", "--configs", "20"),
            *("--out", str(csv), "--position-only", "--json"),
        ]
    )
    assert code == 0
    return csv


def test_simulate_without_perturb_says_the_data_are_nominal(tmp_path, capsys):
    out = tmp_path / "d.csv"
    code, text, _ = run_cli(
        ["calibrate", "--simulate", "planar", "--configs", "2", "--out", str(out)], capsys
    )
    assert code == 0 and out.is_file()
    assert "note: no perturbation" in text and "nominal geometry" in text
    code, text, _ = run_cli(
        ["calibrate", "--simulate", "planar", "--configs", "2", "--out", str(out), "--json"],
        capsys,
    )
    assert "nominal geometry" in json.loads(text)["note"]
    sim = ["calibrate", "--simulate", "planar", "--configs", "2", "--out", str(out)]
    code, text, _ = run_cli(
        [*sim, "--perturb", "default"],
        capsys,
    )
    assert code == 0 and "note: no perturbation" not in text
    assert "nominal geometry" in help_text("calibrate", capsys)  # --help says so too


def test_calibrate_without_out_says_it_is_required(nominal_csv, capsys):
    refused(
        ["calibrate", "soft_helical", str(nominal_csv)],
        capsys,
        "--out: required: where to write the calibrated robot (.toml)",
    )
    refused(
        ["calibrate", "--simulate", "planar", "--configs", "1"],
        capsys,
        "--out: required: where to write the simulated data set (.csv)",
    )


def test_refusal_suggests_an_exclusion_that_works(nominal_csv, tmp_path, capsys):
    out = tmp_path / "cal.toml"
    base = ["calibrate", "soft_helical", str(nominal_csv), "--out", str(out), "--position-only"]
    err = refused(base, capsys, "cannot determine", "leave them out with --params '")
    assert not out.exists()
    suggested = re.search(r"--params ('[^']*')", err).group(1)
    params = shlex.split(suggested)[0]
    dropped = [e[1:] for e in params.split(",") if e.startswith("-")]
    assert dropped and all(d in err.split("; leave")[0] for d in dropped)
    code, text, err2 = run_cli([*base, "--params", params, "--json"], capsys)
    assert code == 0, err2
    fitted = set(json.loads(text)["parameters"])
    assert fitted and not fitted & set(dropped)
    assert out.is_file()


def test_json_refusal_is_one_document_on_stdout(nominal_csv, tmp_path, capsys):
    out = tmp_path / "cal.toml"
    argv = ["calibrate", "soft_helical", str(nominal_csv), "--out", str(out)]
    code, text, err = run_cli([*argv, "--position-only", "--json"], capsys)
    assert code == 2 and err == ""
    doc = json.loads(text)
    assert set(doc) == {"error", "undetermined"}
    assert doc["undetermined"] and all(n in doc["error"] for n in doc["undetermined"])
    assert not out.exists()
    # an argument error stays plain text on stderr
    code, text, err = run_cli(
        [*argv, "--json", "--tracker-sigma", "-1 mm", "--position-only"], capsys
    )
    assert code == 2 and text == "" and "--tracker-sigma" in err


def test_params_exclusions_resolve_against_the_model():
    from models import preset

    model = preset("soft_helical").sensing_model()
    default = resolve_params(model, None)
    assert resolve_params(model, ["default"]) == default
    assert resolve_params(model, ["radius", "phase", "rx", "ry", "bias"]) == default
    less = resolve_params(model, ["default", "-string1.radius", "-*.bias"])
    assert "string1.radius" not in less and not [n for n in less if n.endswith(".bias")]
    assert set(less) < set(default)
    assert resolve_params(model, ["-string1.radius"]) == [
        n for n in default if n != "string1.radius"
    ]
    with pytest.raises(ValueError, match="'nosuch' matches no parameter"):
        resolve_params(model, ["default", "-nosuch"])
    with pytest.raises(ValueError, match="leaves no parameter"):
        resolve_params(model, ["bias", "-*.bias"])


def test_calibrate_help_documents_the_exclusion_form(capsys):
    text = help_text("calibrate", capsys)
    assert "-ENTRY leaves out what ENTRY matches" in text and "'default'" in text


# ----------------------------------------------------------------------------- 7, 10: units
@pytest.mark.parametrize(
    "value, dim, unit", [("250 mmm", "length", "mmm"), ("75 Gpa", "pressure", "Gpa")]
)
def test_unknown_unit_lists_the_dimensions_units(value, dim, unit):
    with pytest.raises(ValueError) as e:
        parse_quantity("length", value, dim)
    msg = str(e.value)
    assert f"unknown unit {unit!r}" in msg
    assert str(units_of(dim)) in msg
    assert "GPa" in units_of("pressure") and "mm" in units_of("length")


@pytest.mark.parametrize("text", ["10 µm", "10 μm", "10um", "10 um", "0.01 mm"])
def test_micrometres_in_every_spelling(text):
    assert parse_quantity("noise", text, "length") == pytest.approx(1e-5)
    assert quantity_type("--noise", "length")(text) == pytest.approx(1e-5)
    assert UNITS["µm"] == UNITS["um"]


def test_command_line_bare_number_is_si():
    convert = quantity_type("--noise", "length")
    assert convert("1e-5") == pytest.approx(1e-5)
    with pytest.raises(argparse.ArgumentTypeError, match="unknown unit 'mmm'"):
        convert("1 mmm")


def test_scenario_noise_takes_units(capsys):
    p = build_parser()
    for text in ("10um", "10 um", "1e-5"):
        assert p.parse_args(["scenario", "x", "--noise", text]).noise == pytest.approx(1e-5)
    assert p.parse_args(["control", "--noise", "30 um"]).noise == pytest.approx(3e-5)
    err = refused(["scenario", "soft-helical-loads", "--noise", "10 mmm"], capsys, "--noise")
    assert "unknown unit 'mmm'" in err and "'um'" in err
    refused(["scenario", "soft-helical-loads", "--noise", "10 N"], capsys, "--noise", "a force")


# ----------------------------------------------------------------------------- 8, 9: argparse
def test_subcommand_typo_prints_the_subcommands_usage(capsys):
    err = refused(["demo", "--qiuck"], capsys, "usage: stringsense demo", "--qiuck")
    assert "stringsense demo: error: unrecognized arguments: --qiuck" in err
    refused(["calibrate", "--nosuch"], capsys, "usage: stringsense calibrate")
    refused(["nosuch"], capsys, "usage: stringsense ", "invalid choice")


def test_help_does_not_repeat_defaults(capsys):
    from tools.cli import COMMANDS

    for command in COMMANDS:
        text = help_text(command, capsys)
        assert "(default: None)" not in text, command
        assert "(default: False)" not in text, command
        assert not re.search(r"default[^()]*\) \(default: ", text), command
    text = help_text("control", capsys)
    assert "(default: 10)" in text  # a default the help does not state is still added
    assert "(default: the spec's)" in text
