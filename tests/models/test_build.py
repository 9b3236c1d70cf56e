"""Building the MuJoCo model: MuJoCo's own log file stays out of the working tree."""

from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def test_mujoco_warnings_do_not_leave_a_log_in_the_working_tree():
    import mujoco

    m = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><freejoint/><geom size=".1"/></body></worldbody></mujoco>'
    )
    d = mujoco.MjData(m)
    before = (Path.cwd() / "MUJOCO_LOG.TXT").exists()
    d.qpos[0] = np.nan
    mujoco.mj_step(m, d)  # MuJoCo warns: bad qpos
    log = Path(mujoco.MjLogConfig.get().logfile)
    assert log.is_absolute() and "Nan" in log.read_text()
    assert (Path.cwd() / "MUJOCO_LOG.TXT").exists() == before
    assert not (ROOT / "MUJOCO_LOG.TXT").exists()
