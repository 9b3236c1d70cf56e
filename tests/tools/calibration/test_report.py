"""tools.calibration.report: the result as text and JSON, the calibrated RobotSpec and its
sidecar written as a pair, and the sidecar read back."""

from __future__ import annotations

import pytest

from models import RobotSpec, preset
from tools.calibration import report
from tools.calibration.report import (
    load_calibration,
    parameter_rows,
    result_doc,
    result_text,
    sidecar_path,
    write_calibration,
)


def test_text_and_document(calib_result):
    res = calib_result
    text = result_text(res)
    assert "hole-to-hole" not in text and "discrete length model" in text
    assert all(n in text for n in res.names) and "identifiability: joint Jacobian rank" in text
    truth = {"string1.radius": 3e-4}
    rows = parameter_rows(res, truth)
    assert len(rows) == len(res.names) and all(len(r) == 6 for r in rows)
    doc = result_doc(res)
    assert list(doc) == [
        "routing",
        "parameters",
        "chi2_reduced",
        "residuals",
        "identifiability",
        "converged",
        "message",
        "function_evaluations",
        "configurations",
    ]
    assert doc["converged"] is True and doc["message"] == res.solver_message
    assert "std" not in doc["identifiability"]


def test_calibrated_robot_and_sidecar_are_written_as_a_pair(tmp_path, calib_result, monkeypatch):
    spec = preset("soft_helical")
    out = tmp_path / "cal.toml"
    side = write_calibration(out, spec, calib_result)
    assert side == sidecar_path(out) == tmp_path / "cal.calibration.toml"
    assert RobotSpec.load(out).description.endswith("(calibrated)")
    assert load_calibration(side) == pytest.approx(calib_result.offsets())
    with pytest.raises(ValueError, match="not a calibration file"):
        load_calibration(out)
    # the sidecar's write fails: the robot file is removed too
    real = report.atomic_write
    calls = []

    def fail_second(path, text):
        calls.append(path)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        real(path, text)

    monkeypatch.setattr(report, "atomic_write", fail_second)
    out2 = tmp_path / "again.toml"
    with pytest.raises(OSError):
        write_calibration(out2, spec, calib_result)
    assert not out2.exists() and not sidecar_path(out2).exists()
