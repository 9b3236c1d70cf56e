"""tools.design.problem: a design written back as a RobotSpec round-trips through TOML."""

import pytest

from models import RobotSpec, preset
from tools.design import apply_design, build_problem


def test_apply_design_round_trips_through_toml(tmp_path):
    spec = preset("soft_helical")
    problem = build_problem(spec, "soft_helical", samples=4, anchor_disks=(3, 7))
    new = apply_design(problem, problem.space.n_designs - 1)
    path = new.save(tmp_path / "x.toml")
    back = RobotSpec.load(path)
    s = [ln for ln in back.lines if ln.role == "string"]
    assert [ln.anchor_disk for ln in s] == [7, 7, 7, 7]
    w = problem.space.family.twist_rates[0]
    assert all(ln.path.twist_rate == pytest.approx(-w) for ln in s)  # the second sense
    assert back.basis.orders == (3, 3, 2)
    with pytest.raises(ValueError, match=r"design: must be in \[0, "):
        apply_design(problem, 10**6)
