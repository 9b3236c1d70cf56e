"""Hostile inputs, second audit (issue 10): `stringsense design` and `stringsense control`
options, ``sensing.design``'s constructors and helpers, the envs' constructor options,
``envs.dm.load``, ``env.step`` actions, ``reset`` and ``compute_reward``.  Every bad input is
refused with a message naming the argument and what is allowed (exit 2 and no traceback on
the command line, ``ValueError`` in the API), before any work and with nothing written; each
group has valid neighbours that must still pass, so a check that refuses everything fails."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import envs  # noqa: F401  (registers the ids)
from envs import dm
from models import preset
from models.spec import BasisSpec
from sensing.basis import ChebyshevBasis
from sensing.design import (
    DesignSpace,
    RoutingFamily,
    check_epsilon,
    chunks,
    pareto_front,
    planar_aleph,
    planar_design,
)
from tests.tools.cli_helpers import files_under, refused
from tools.cli import main

NAN, INF = math.nan, math.inf
SMALL = ["--samples", "4", "--no-progress"]  # bellows, 4 configurations: ~0.3 s a sweep


# ----------------------------------------------------------------------------- design CLI
DESIGN_CASES = [
    (["--target-disk", "0"], ["--target-disk", "1..6"]),
    (["--target-disk", "99"], ["--target-disk", "off the segment"]),
    (["--target-disk", "-1"], ["--target-disk"]),
    (["--target-disk", "x"], ["--target-disk"]),
    (["--samples", "0"], ["--samples", ">= 1"]),
    (["--samples", "-3"], ["--samples"]),
    (["--samples", "2.5"], ["--samples"]),
    (["--epsilon", "nan"], ["epsilon", "> 0"]),
    (["--epsilon", "-1"], ["epsilon"]),
    (["--epsilon", "inf"], ["epsilon"]),
    (["--epsilon", "0"], ["epsilon"]),
    (["--score", "x"], ["--score", "noise"]),
    (["--top", "0"], ["--top", ">= 1"]),
    (["--top", "-1"], ["--top"]),
    (["--basis", "x"], ["--basis", "paper"]),
    (["--apply", "-1"], ["--apply", "[0, 624]"]),
    (["--apply", "99999"], ["--apply", "[0, 624]"]),
    (["--apply", "1.5"], ["--apply"]),
    (["--anchor-disks", "0"], ["--anchor-disks", "1..5"]),
    (["--anchor-disks", "99"], ["--anchor-disks"]),
    (["--anchor-disks", "-1"], ["--anchor-disks"]),
    (["--radii", "-0.01"], ["--radii", "> 0 m"]),
    (["--radii", "0"], ["--radii"]),
    (["--radii", "nan"], ["--radii"]),
    (["--radii", "inf"], ["radii", "finite"]),
    (["--radii", "10"], ["admissible configurations"]),
    (["--twist-rates", "nan"], ["twist_rate", "finite"]),
    (["--twist-rates", "inf"], ["twist_rate"]),
    (["--twist-rates", "1e9"], ["singular", "--twist-rates"]),  # every design singular
    (["--shapes", "0", "--score", "aliasing"], ["--shapes", ">= 1"]),
    (["--shapes", "-1", "--score", "both"], ["--shapes"]),
    (["--shapes", "4"], ["--shapes", "--score aliasing"]),  # ignored by the noise score
    (["--loads", "bellows-sweep"], ["--loads", "--score aliasing"]),
    (["--loads", "nosuch", "--score", "aliasing"], ["--loads", "nosuch"]),
    (["--alias-top", "-1"], ["--alias-top", ">= 0"]),
    (["--seed", "-1"], ["--seed", ">= 0"]),
    (["--limit", "3"], ["--limit", "--validate"]),  # would be silently ignored
    (["--validate-configs", "3"], ["--validate-configs", "--validate"]),
    (["--validate-scenario", "bellows-sweep"], ["--validate-scenario", "--validate"]),
    (["--validate", "--limit", "0"], ["--limit", ">= 1"]),
    (["--validate", "--limit", "-1"], ["--limit"]),
    (["--validate", "--validate-configs", "0"], ["--validate-configs", ">= 1"]),
    (["--validate", "--validate-configs", "-2"], ["--validate-configs"]),
    (["--validate", "--validate-scenario", "nosuch"], ["--validate-scenario", "nosuch"]),
    (["--workers", "0"], ["--workers", ">= 1"]),
    (["--workers", "-1"], ["--workers"]),
    (["--workers", "2", "--scheduler", "x:1"], ["--workers", "--scheduler", "not both"]),
    (["--scheduler", "x:1", "--connect-timeout", "-1"], ["--connect-timeout", "> 0"]),
    (["--scheduler", "x:1", "--connect-timeout", "nan"], ["--connect-timeout"]),
    (["--scheduler", "x:1", "--connect-timeout", "0"], ["--connect-timeout"]),
    (["--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "0.3"], ["--scheduler", "reach"]),
    (["--nosuch"], ["unrecognized"]),
    (["--target-disk", "3", "3"], ["--target-disk", "repeat"]),
    (["--anchor-disks", "2", "2"], ["--anchor-disks", "repeat"]),
    (["--radii", "0.01", "0.01"], ["--radii", "repeat"]),
    (["--twist-rates", "1", "1"], ["--twist-rates", "repeat"]),
    (["--anchor-disks", "2"], ["singular"]),  # one anchor for every string: all singular
]


@pytest.mark.parametrize("extra,words", DESIGN_CASES, ids=lambda v: " ".join(v)[:40])
def test_design_refuses(extra, words, tmp_path, capsys):
    out = tmp_path / "out"
    refused(["design", "bellows", *SMALL, "--out", str(out), *extra], capsys, *words)
    assert files_under(tmp_path) == []


def test_design_refuses_robot_files(tmp_path, capsys):
    out = ["--out", str(tmp_path / "o")]
    refused(["design", "nosuch", *SMALL, *out], capsys, "robot", "nosuch")
    refused(["design", str(tmp_path / "none.toml"), *SMALL, *out], capsys, "does not exist")
    (tmp_path / "afile").write_text("x")
    refused(["design", str(tmp_path / "afile"), *SMALL, *out], capsys, "robot", ".toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("this is = not [ toml")
    refused(["design", str(bad), *SMALL, *out], capsys, "bad.toml")
    spec = preset("bellows")
    rest = [ln for ln in spec.lines if ln.role != "string"]
    nostr = spec.replace(name="nostr", lines=rest, basis=BasisSpec("chebyshev", (1, 0, 0)))
    refused(["design", str(nostr.save(tmp_path / "nostr.toml")), *SMALL, *out], capsys, "string")
    assert not (tmp_path / "o").exists()


def test_design_reads_scenario_files_first(tmp_path, capsys):
    """A missing or broken --loads/--validate-scenario file is named before any sweep."""
    bad = tmp_path / "bad.toml"
    bad.write_text("robot = 3\n[[steps]]\nrepeat = -1\n")
    out = ["--out", str(tmp_path / "o")]
    for opt, extra in (
        ("--loads", ["--score", "aliasing"]),
        ("--validate-scenario", ["--validate"]),
    ):
        for f in (tmp_path / "none.toml", bad):
            refused(["design", "bellows", *SMALL, *out, *extra, opt, str(f)], capsys, opt)
    assert not (tmp_path / "o").exists()


def test_design_out_must_be_a_folder(tmp_path, capsys):
    f = tmp_path / "afile"
    f.write_text("x")
    for out in (f, f / "sub"):
        refused(["design", "bellows", *SMALL, "--out", str(out)], capsys, "--out", "is a file")
    assert files_under(tmp_path) == [f] and f.read_text() == "x"


def test_design_valid_neighbours(tmp_path, capsys):
    """One string (fewer than the preset's), --samples 1, --apply at the top of the range and
    --validate-configs with --validate are accepted: the checks above refuse only bad input."""
    spec = preset("bellows")
    strings = [ln for ln in spec.lines if ln.role == "string"]
    rest = [ln for ln in spec.lines if ln.role != "string"]
    one = spec.replace(
        name="onestr", lines=rest + strings[:1], basis=BasisSpec("chebyshev", (1, 1, 0))
    )
    f = one.save(tmp_path / "onestr.toml")
    assert main(["design", str(f), *SMALL, "--out", str(tmp_path / "a"), "--apply", "0"]) == 0
    assert (tmp_path / "a" / "summary.json").is_file()
    out = tmp_path / "b"
    assert main(["design", "bellows", "--samples", "1", "--no-progress", "--out", str(out)]) == 0
    assert main(["design", "bellows", *SMALL, "--out", str(out), "--apply", "624"]) == 0
    capsys.readouterr()


# ----------------------------------------------------------------------------- control CLI
CONTROL_CASES = [
    (["--episodes", "0"], ["--episodes", ">= 1"]),
    (["--episodes", "-1"], ["--episodes"]),
    (["--episodes", "x"], ["--episodes"]),
    (["--seed", "-1"], ["--seed", ">= 0"]),
    (["--seed", "1.5"], ["--seed"]),
    (["--disturbance", "-1"], ["disturbance", ">= 0 N"]),
    (["--disturbance", "nan"], ["disturbance"]),
    (["--disturbance", "inf"], ["disturbance"]),
    (["--noise", "-1"], ["noise", ">= 0"]),
    (["--noise", "abc"], ["--noise"]),
    (["--noise", "1 N"], ["--noise", "length"]),
    (["--noise", "nan um"], ["--noise"]),
    (["--dynamics", "x"], ["--dynamics", "quasistatic"]),
    (["--env", "x"], ["--env", "registered"]),
    (["--env", "stringsense/ShapeTrack-v0"], ["--env", "--policy"]),
    (["--policy", "x"], ["--policy"]),
    (["--save", "{tmp}"], ["--save", ".rrd"]),  # a folder
    (["--save", "{tmp}/run.txt"], ["--save", ".rrd"]),
    (["--save", "{tmp}/afile/x.rrd"], ["--save", "is not a directory"]),
    (["--save", "{tmp}/dir.rrd"], ["--save", "is a directory"]),
    (["--save", "/proc/x.rrd"], ["--save", "cannot write", "takes no new file"]),
    (["--table", "--disturbance", "1"], ["--table", "--disturbance"]),  # would be ignored
    (["--table", "--noise", "10 um"], ["--table", "--noise"]),
    (["--table", "--save", "{tmp}/x.rrd"], ["--table", "--save"]),
]


@pytest.mark.parametrize("extra,words", CONTROL_CASES, ids=lambda v: " ".join(v)[:40])
def test_control_refuses(extra, words, tmp_path, capsys):
    (tmp_path / "afile").write_text("x")
    (tmp_path / "dir.rrd").mkdir()
    argv = ["control", "--no-progress", "--episodes", "1"]
    refused(argv + [a.replace("{tmp}", str(tmp_path)) for a in extra], capsys, *words)
    assert files_under(tmp_path) == [tmp_path / "afile"]


# ----------------------------------------------------------------------------- env options
P = {"preset": "bellows"}
ENV_OPTION_CASES = [
    ({"preset": "x"}, "preset"),
    ({"preset": 1}, "preset"),
    ({"preset": None}, "preset"),
    ({"preset": "/nonexistent/robot.toml"}, "preset"),
    ({"observation": "x"}, "observation"),
    ({"observation": None}, "observation"),
    ({"control_hz": 0}, "control_hz"),
    ({"control_hz": -1}, "control_hz"),
    ({"control_hz": NAN}, "control_hz"),
    ({"control_hz": INF}, "control_hz"),
    ({"control_hz": "50"}, "control_hz"),
    ({"control_hz": True}, "control_hz"),  # True would read as 1 Hz
    ({"control_hz": 7}, "control_hz"),  # does not divide the physics rate
    ({"control_hz": 1e9}, "control_hz"),
    ({"noise": -1}, "noise"),
    ({"noise": NAN}, "noise"),
    ({"noise": INF}, "noise"),
    ({"noise": "10 um"}, "noise"),
    ({"noise": True}, "noise"),
    ({"disturbance": NAN}, "disturbance"),
    ({"disturbance": -1}, "disturbance"),
    ({"disturbance": INF}, "disturbance"),
    ({"disturbance": "2"}, "disturbance"),
    ({"disturbance": True}, "disturbance"),
    ({"dynamics": "x"}, "dynamics"),
    ({"model": "x"}, "model"),
    ({"info_estimate": 1}, "info_estimate"),  # 1 == True: refused by type
    ({"info_estimate": "yes"}, "info_estimate"),
    ({"render_mode": "x"}, "render_mode"),
    ({"width": 0}, "width"),
    ({"height": 1.5}, "height"),
    ({"width": True}, "width"),
    ({"foo": 1}, "foo"),
]


@pytest.mark.filterwarnings("ignore::UserWarning")  # gymnasium warns of unknown render modes
@pytest.mark.parametrize("opts,word", ENV_OPTION_CASES, ids=str)
@pytest.mark.parametrize("env_id", ["stringsense/TipReach-v0", "stringsense/ShapeTrack-v0"])
def test_env_options_refused(env_id, opts, word):
    with pytest.raises(ValueError, match=word):
        gym.make(env_id, **{**P, **opts})


def test_goal_env_needs_the_estimator():
    with pytest.raises(ValueError, match="info_estimate"):
        gym.make("stringsense/TipReachGoal-v0", info_estimate=False, **P)


DM_CASES = [
    ("x", {}, "task"),
    ("TipReach", {"episode_steps": 0}, "episode_steps"),
    ("TipReach", {"episode_steps": -1}, "episode_steps"),
    ("TipReach", {"episode_steps": 2.5}, "episode_steps"),
    ("TipReach", {"episode_steps": True}, "episode_steps"),
    ("TipReach", {"seed": -1}, "seed"),
    ("TipReach", {"seed": 2.5}, "seed"),
    ("TipReach", {"seed": "a"}, "seed"),
    ("TipReach", {"seed": True}, "seed"),
    ("TipReach", {"preset": "x"}, "preset"),
    ("ShapeTrack", {"control_hz": 0}, "control_hz"),
    ("ShapeTrack", {"noise": NAN}, "noise"),
    ("TipReach", {"foo": 1}, "foo"),
]


@pytest.mark.parametrize("task,opts,word", DM_CASES, ids=str)
def test_dm_load_refused(task, opts, word):
    with pytest.raises(ValueError, match=word):
        dm.load(task, **{**P, **opts})


def test_env_option_valid_neighbours():
    """Numbers that are numbers still work: numpy scalars, an int rate, 0 noise and force."""
    env = gym.make(
        "stringsense/TipReach-v0",
        control_hz=np.float64(100.0),
        noise=0,
        disturbance=np.int64(0),
        info_estimate=False,
        **P,
    )
    assert env.unwrapped.n_sub_steps == 20
    env.close()
    assert dm.load("TipReach", seed=np.int64(3), episode_steps=2, **P).reset().first()


# ----------------------------------------------------------------------------- step, reset
@pytest.fixture(scope="module")
def reach():
    env = gym.make("stringsense/TipReach-v0", **P).unwrapped
    yield env
    env.close()


K = 2  # bellows: two capstans
STEP_CASES = [
    ("short", np.zeros(K - 1), "shape"),
    ("long", np.zeros(K + 1), "shape"),
    ("empty", np.zeros(0), "shape"),
    ("nan", np.full(K, NAN), "finite"),
    ("inf", np.full(K, INF), "finite"),
    ("-inf", np.array([0.0, -INF]), "finite"),
    ("int", 0, "shape"),
    ("bool", True, "real numbers"),
    ("bool array", np.zeros(K, bool), "real numbers"),
    ("bool list", [True] * K, "real numbers"),
    ("complex", np.zeros(K, complex), "real numbers"),
    ("str", "a", "real numbers"),
    ("str array", np.array(["a"] * K), "real numbers"),
    ("None", None, "real numbers"),
    ("objects", [None] * K, "real numbers"),
    ("0-d", np.array(0.5), "shape"),
    ("ragged", [[0.0], [0.0, 1.0]], "real numbers"),
]


@pytest.mark.parametrize("name,action,word", STEP_CASES, ids=[c[0] for c in STEP_CASES])
def test_step_refuses(reach, name, action, word):
    reach.reset(seed=0)
    before = reach.physics.data.time
    with pytest.raises(ValueError, match=f"action.*{word}|{word}.*action"):
        reach.step(action)
    assert reach.physics.data.time == before  # nothing stepped


def test_step_valid_neighbours(reach):
    """A list, an int array and a (1, k) row are actions; out-of-range is clipped, counted."""
    reach.reset(seed=0)
    for a in ([0.0] * K, np.zeros(K, int), np.zeros((1, K)), np.full(K, 5.0)):
        reach.step(a)
    assert reach._info()["clipped_steps"] == 1


def test_step_before_reset():
    env = gym.make("stringsense/TipReach-v0", **P).unwrapped
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(K))
    env.close()


@pytest.mark.parametrize(
    "kw,exc,word",
    [
        ({"seed": -1}, gym.error.Error, "Seed"),
        ({"seed": 2.5}, gym.error.Error, "Seed"),
        ({"seed": "a"}, gym.error.Error, "Seed"),
        ({"options": {"x": 1}}, ValueError, "options"),
        ({"options": 1}, ValueError, "options"),
    ],
    ids=str,
)
def test_reset_refuses(reach, kw, exc, word):
    with pytest.raises(exc, match=word):
        reach.reset(**kw)


def test_reset_valid_options(reach):
    for opts in (None, {}):
        obs, _ = reach.reset(seed=1, options=opts)
        assert reach.observation_space.contains(obs)


# ----------------------------------------------------------------------------- compute_reward
@pytest.fixture(scope="module")
def goal():
    env = gym.make("stringsense/TipReachGoal-v0", **P).unwrapped
    env.reset(seed=0)
    yield env
    env.close()


z3 = np.zeros(3)
REWARD_CASES = [
    ("(2,)", np.zeros(2), z3, "achieved_goal"),
    ("desired (2,)", z3, np.zeros(2), "desired_goal"),
    ("(3, 4)", np.zeros((3, 4)), np.zeros((3, 4)), "achieved_goal"),
    ("(4,3) vs (5,3)", np.zeros((4, 3)), np.zeros((5, 3)), "broadcast"),
    ("nan", np.full(3, NAN), z3, "finite"),
    ("inf desired", z3, np.array([0, INF, 0]), "finite"),
    ("str", "a", z3, "achieved_goal"),
    ("scalar", 0.0, z3, "achieved_goal"),
    ("None", z3, None, "desired_goal"),
]


@pytest.mark.parametrize("name,a,d,word", REWARD_CASES, ids=[c[0] for c in REWARD_CASES])
def test_compute_reward_refuses(goal, name, a, d, word):
    with pytest.raises(ValueError, match=word):
        goal.compute_reward(a, d, {})


def test_compute_reward_valid(goal):
    """Batched (4, 3) against one (3,) goal: (4,) rewards, the reward at 0 distance the max."""
    r = goal.compute_reward(np.zeros((4, 3)), z3, {})
    assert r.shape == (4,) and np.all(r == r[0])
    far = goal.compute_reward(np.array([1.0, 0, 0]), z3, {})
    assert far < r[0]


# ----------------------------------------------------------------------------- sensing.design
def family(**kw) -> RoutingFamily:
    return RoutingFamily(**{"angles": (0.0,), "anchors": (0.1,), "radii": (0.01,), **kw})


FAMILY_CASES = [
    ({"angles": ()}, "angles"),
    ({"angles": (NAN,)}, "angles"),
    ({"angles": (INF,)}, "angles"),
    ({"angles": ("a",)}, "angles"),
    ({"angles": 0.0}, "angles"),
    ({"angles": None}, "angles"),
    ({"angles": (True,)}, "angles"),
    ({"anchors": ()}, "anchors"),
    ({"anchors": (NAN,)}, "anchors"),
    ({"anchors": ("a",)}, "anchors"),
    ({"anchors": 0.1}, "anchors"),
    ({"anchors": ((0.1,), 0.2)}, "anchors"),
    ({"radii": ()}, "radii"),
    ({"radii": None}, "radii"),
    ({"radii": (NAN,)}, "radii"),
    ({"radii": (INF,)}, "radii"),
    ({"radii": (0.0,)}, "radii"),
    ({"radii": ((0.01,), (0.02,))}, "radii"),
    ({"radii": ((),)}, "radii"),
    ({"radii": np.full((2, 2), 0.01)}, "radii"),
    ({"twist_rates": ()}, "twist_rates"),
    ({"twist_rates": (NAN,)}, "twist_rates"),
    ({"twist_rates": (INF,)}, "twist_rates"),
    ({"twist_rates": ("a",)}, "twist_rates"),
    ({"senses": ()}, "senses"),
    ({"senses": (0,)}, "senses"),
    ({"senses": (True,)}, "senses"),
    ({"mount": "x"}, "mount"),
]


@pytest.mark.parametrize("kw,word", FAMILY_CASES, ids=str)
def test_routing_family_refuses(kw, word):
    with pytest.raises(ValueError, match=word):
        family(**kw)


def test_routing_family_valid_neighbours():
    """Negative radii (the opposite side, eq. 38), numpy arrays and per-slot tuples are fine."""
    f = family(angles=np.array([0.0, 1.0]), radii=((-0.01, 0.02), (0.01,)), twist_rates=(0, 2))
    assert f.n_designs == 2 * 2 * 1 and f.radii[0] == (-0.01, 0.02)


BASIS = ChebyshevBasis(0.2, (2, 2, 0))
SPACE_CASES = [
    ({"anchors": (0.0,)}, "anchors"),
    ({"anchors": (-0.1,)}, "anchors"),
    ({"anchors": (0.3,)}, "anchors"),  # beyond L = 0.2 m
    ({"anchors": (0.2,), "mount": "end"}, "anchors"),
]


@pytest.mark.parametrize("kw,word", SPACE_CASES, ids=str)
def test_design_space_refuses_anchors_off_the_segment(kw, word):
    with pytest.raises(ValueError, match=word):
        DesignSpace(BASIS, family(**kw))


def test_design_space_refuses_wrong_types_and_numbers():
    with pytest.raises(ValueError, match="basis"):
        DesignSpace(None, family())
    with pytest.raises(ValueError, match="family"):
        DesignSpace(BASIS, None)
    ds = DesignSpace(BASIS, family(anchors=(0.1, 0.2)))
    assert ds.n_designs == 2 and DesignSpace(BASIS, family(anchors=(0.2,))).n_designs == 1
    for bad in ([-1], [2], [1.5], [NAN], ["a"], [[0, 1]]):
        with pytest.raises(ValueError, match="designs"):
            ds.decode(np.array(bad))
    for bad in (-1, 2, 1.5):
        with pytest.raises(ValueError, match="designs"):
            ds.model(bad)
    assert ds.model(1).n_channels == 1


def test_design_helpers_refuse():
    for n, size in ((10, 0), (10, -1), (-1, 2)):
        with pytest.raises(ValueError, match=r"chunk size|n:"):
            chunks(n, size)
    assert [c.tolist() for c in chunks(5, 2)] == [[0, 1], [2, 3], [4]]
    for eps in (NAN, -1.0, 0.0, INF, "1", True):
        with pytest.raises(ValueError, match="epsilon"):
            check_epsilon(eps)
    assert check_epsilon(1) == 1.0
    with pytest.raises(ValueError, match="objectives"):
        pareto_front(np.zeros(3), np.zeros(4))
    with pytest.raises(ValueError, match="objectives"):
        pareto_front()
    with pytest.raises(ValueError, match="objectives"):
        pareto_front(np.zeros((2, 2)))
    assert pareto_front(np.array([1.0, 0.0]), np.array([0.0, 1.0])).tolist() == [1, 0]
    with pytest.raises(ValueError, match="radii, anchors"):
        planar_aleph(np.zeros(3), np.zeros(2))
    for kw, word in (({"p": 0}, "p:"), ({"p": -1}, "p:"), ({"p": 2, "length": -1.0}, "length")):
        with pytest.raises(ValueError, match=word):
            planar_design(**kw)
    with pytest.raises(ValueError, match="disks"):
        planar_design(2, 0.3, disks=0)
