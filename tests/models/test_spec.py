"""RobotSpec: validation names the field and range; TOML round trip; units."""

import dataclasses

import pytest

from models.presets import PRESETS, preset
from models.spec import (
    ActuationSpec,
    CapstanSpec,
    DiskSpec,
    EncoderSpec,
    LineSpec,
    PathSpec,
    RobotSpec,
    RodSpec,
    StiffnessSpec,
)
from models.units import parse_quantity


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_toml_round_trip(name, tmp_path):
    spec = preset(name)
    path = spec.save(tmp_path / f"{name}.toml")
    back = RobotSpec.load(path)
    assert back.isclose(spec, rel=1e-12)
    assert RobotSpec.from_toml(back.to_toml()) == back  # a written file is a fixed point


def test_units_in_toml():
    spec = preset("soft_helical")
    text = spec.to_toml().replace("length = 0.293", 'length = "293 mm"', 1)
    assert RobotSpec.from_toml(text).length == pytest.approx(0.293)
    assert parse_quantity("x", "63 N*m/deg", "rot_stiffness") == pytest.approx(
        63 * 180 / 3.141592653589793
    )
    assert parse_quantity("x", "200 GPa", "pressure") == 200e9


def test_unknown_keys_and_wrong_units_fail_loudly():
    text = preset("planar").to_toml()
    with pytest.raises(ValueError, match="unknown key"):
        RobotSpec.from_toml(text + "\ncolour = 'red'\n")
    with pytest.raises(ValueError, match=r"RobotSpec\.length.*is a force"):
        RobotSpec.from_toml(text.replace("length = 0.3", 'length = "3 N"', 1))
    with pytest.raises(ValueError, match="unknown unit"):
        RobotSpec.from_toml(text.replace("length = 0.3", 'length = "3 furlong"', 1))
    with pytest.raises(ValueError, match=r"rod.*unknown key"):
        RobotSpec.from_toml(text.replace("[rod]", "[rod]\nstiffness = 3", 1))
    with pytest.raises(ValueError, match="not valid TOML"):
        RobotSpec.from_toml("length = = 3")
    # a length in millimetres written as a bare number is out of range, and says so
    with pytest.raises(ValueError, match=r"RobotSpec\.length: must be in \(0, 10\] m"):
        RobotSpec.from_toml(text.replace("length = 0.3", "length = 300", 1))


# every numeric field of every spec class: one out-of-range value, the message names it
BASE = preset("soft_helical")
CASES = [
    (RodSpec, dict(diameter=0.004, youngs_modulus=75e9), "diameter", 0.0),
    (RodSpec, dict(diameter=0.004, youngs_modulus=75e9), "youngs_modulus", -1.0),
    (RodSpec, dict(diameter=0.004, youngs_modulus=75e9), "poisson", 0.7),
    (RodSpec, dict(diameter=0.004, youngs_modulus=75e9), "density", float("nan")),
    (DiskSpec, dict(radius=0.03, thickness=0.005), "radius", -0.1),
    (DiskSpec, dict(radius=0.03, thickness=0.005), "thickness", 0.0),
    (DiskSpec, dict(radius=0.03, thickness=0.005), "density", -5.0),
    (StiffnessSpec, {}, "bending", -1.0),
    (StiffnessSpec, {}, "torsion", float("inf")),
    (PathSpec, dict(kind="constant", rx=0.01), "rx", 5.0),
    (PathSpec, dict(kind="constant", rx=0.01), "ry", -5.0),
    (PathSpec, dict(kind="helical", radius=0.01), "radius", -0.01),
    (PathSpec, dict(kind="helical", radius=0.01), "twist_rate", 1e9),
    (PathSpec, dict(kind="helical", radius=0.01), "phase", 1e4),
    (LineSpec, dict(name="a", path=PathSpec(rx=0.01), anchor_disk=1), "preload", -1.0),
    (CapstanSpec, dict(name="c", haul=(), payout=()), "radius", 0.0),
    (CapstanSpec, dict(name="c", haul=(), payout=()), "lead", -0.001),
    (CapstanSpec, dict(name="c", haul=(), payout=()), "max_angle", 0.0),
    (CapstanSpec, dict(name="c", haul=(), payout=()), "stiffness", 0.0),
    (CapstanSpec, dict(name="c", haul=(), payout=()), "max_tension", -3.0),
    (CapstanSpec, dict(name="c", haul=(), payout=()), "pretension", -3.0),
    (ActuationSpec, {}, "max_tension", 0.0),
    (EncoderSpec, {}, "radius", 0.0),
    (EncoderSpec, {}, "noise", -1e-6),
    (EncoderSpec, {}, "bias", 2.0),
    (EncoderSpec, {}, "counts", -4),
    (EncoderSpec, {}, "motor_counts", 1.5),
]


@pytest.mark.parametrize("cls, base, fieldname, bad", CASES)
def test_every_field_is_range_checked(cls, base, fieldname, bad):
    with pytest.raises(ValueError, match=rf"{cls.__name__}\.{fieldname}"):
        cls(**{**base, fieldname: bad})


def test_every_range_field_has_a_case():
    covered = {(c.__name__, f) for c, _, f, _ in CASES}
    for cls in (
        RodSpec,
        DiskSpec,
        StiffnessSpec,
        PathSpec,
        LineSpec,
        CapstanSpec,
        ActuationSpec,
        EncoderSpec,
    ):
        for f in dataclasses.fields(cls):
            if "range" in f.metadata:
                assert (cls.__name__, f.name) in covered, (cls.__name__, f.name)


@pytest.mark.parametrize(
    "changes, match",
    [
        (dict(length=-0.1), r"RobotSpec\.length"),
        (dict(elements=0), r"RobotSpec\.elements"),
        (dict(damping_time=0.0), r"RobotSpec\.damping_time"),
        (dict(char_length=0.0), r"RobotSpec\.char_length"),
        (dict(torsion="floppy"), r"RobotSpec\.torsion"),
        (dict(disks=(0.1, 0.05, 0.293)), r"RobotSpec\.disks"),
        (dict(disks=(0.1, 0.2)), r"end disk"),
        (dict(disk=None), r"RobotSpec\.disk"),
        (dict(disk=DiskSpec(radius=0.0375, thickness=0.05)), r"DiskSpec\.thickness"),
    ],
)
def test_robot_level_checks(changes, match):
    with pytest.raises(ValueError, match=match):
        BASE.replace(**changes)


def test_line_checks():
    ln = BASE.lines[0]
    with pytest.raises(ValueError, match=r"anchor_disk.*\[1, 10\]"):
        BASE.replace(lines=(dataclasses.replace(ln, anchor_disk=11), *BASE.lines[1:]))
    with pytest.raises(ValueError, match="anchor_disk"):
        BASE.replace(lines=(dataclasses.replace(ln, anchor_disk=0), *BASE.lines[1:]))
    with pytest.raises(ValueError, match="outside the disks"):
        far = dataclasses.replace(ln, path=PathSpec(rx=0.05))
        BASE.replace(lines=(far, *BASE.lines[1:]))
    with pytest.raises(ValueError, match="unique"):
        BASE.replace(lines=(ln, ln))
    with pytest.raises(ValueError, match="pitch radius"):
        PathSpec(kind="constant", rx=0.0, ry=0.0)
    with pytest.raises(ValueError, match="mount"):
        LineSpec(name="a", path=PathSpec(rx=0.01), anchor_disk=1, mount="side")
    with pytest.raises(ValueError, match="orders"):
        BASE.replace(torsion="stiff")  # a stiff segment has no z modes
    with pytest.raises(ValueError, match="capstans"):
        ActuationSpec(mode="capstan")


def test_unknown_preset_lists_valid_names():
    with pytest.raises(ValueError, match=r"bellows.*planar.*soft_helical"):
        preset("octopus")


def test_basis_jumps_in_toml_with_units_and_range_checked():
    spec = preset("soft_helical")
    text = spec.to_toml()
    i = text.index("jumps = [")
    j = text.index("]", i)
    text = text[:i] + 'jumps = ["205.1 mm"]' + text[j + 1 :]
    back = RobotSpec.from_toml(text)
    assert back.basis.jumps == pytest.approx((0.2051,))
    assert back.sensing_model().m == 8
    bad = dataclasses.replace(spec.basis, jumps=(0.4,))
    with pytest.raises(ValueError, match=r"BasisSpec\.jumps.*\(0, L = 0\.293\)"):
        spec.replace(basis=bad)
