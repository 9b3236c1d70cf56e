import numpy as np
import pytest


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


@pytest.fixture(autouse=True, scope="session")
def _mujoco_log_outside_the_repo(tmp_path_factory):
    """MuJoCo appends its warnings to MUJOCO_LOG.TXT in the working directory; during the
    tests they go to a temporary folder instead (issue 10 item 18)."""
    import mujoco

    cfg = mujoco.MjLogConfig.get()
    old = cfg.logfile
    cfg.logfile = str(tmp_path_factory.mktemp("mujoco") / "MUJOCO_LOG.TXT")
    cfg.set()
    yield
    cfg.logfile = old
    cfg.set()
