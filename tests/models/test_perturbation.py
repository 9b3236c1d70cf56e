"""models.perturbation: mismatch files (units, seeds, kinds), bad files named, and what a
perturbed RobotSpec cannot carry (split from the calibration tests)."""

import math

import numpy as np
import pytest

from models import preset
from models.perturbation import DEFAULT_MISMATCH, Mismatch, perturbed_spec
from tests.tools.calibration.acceptance import ACCEPTANCE


@pytest.fixture(scope="module")
def spec():
    return preset("soft_helical")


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
