"""Calibration reports and files: the parameter table, the result as text and as a JSON
document, the identifiability text, the calibrated RobotSpec TOML and the encoder-offset
sidecar (``<out>.calibration.toml``)."""

from __future__ import annotations

import math
from pathlib import Path

from models.fileio import atomic_write
from models.perturbation import perturbed_spec
from models.spec import RobotSpec
from sensing.calibration import WEAK_TOL, CalibrationResult
from tools.output import format_table

__all__ = [
    "calibrated_spec",
    "calibration_toml",
    "identifiability_text",
    "load_calibration",
    "parameter_rows",
    "result_doc",
    "result_text",
    "sidecar_path",
    "write_calibration",
]

_SHOW = {"m": (1e3, "mm"), "rad": (180 / math.pi, "deg"), "1": (1e2, "%")}


def parameter_rows(res: CalibrationResult, truth: dict[str, float] | None = None) -> list:
    rows = []
    for name, unit, v, s in zip(res.names, res.units, res.g, res.std, strict=True):
        f, u = _SHOW[unit]
        row = [name, u, f"{f * v:+.4g}", f"{f * s:.3g}"]
        if truth is not None:
            t = truth.get(name, 0.0)
            row += [f"{f * t:+.4g}", f"{(v - t) / s:+.2f}" if s > 0 else "inf"]
        rows.append(row)
    return rows


def identifiability_text(res: CalibrationResult) -> str:
    idt = res.identifiability
    lines = [
        f"identifiability: joint Jacobian rank {idt['joint_rank']} of {idt['joint_columns']} "
        f"columns (condition {idt['joint_condition']:.3g}, columns scaled to unit norm); "
        f"geometry rank {idt['geometry_rank']} of {idt['geometry_parameters']} after "
        f"eliminating the shapes (condition {idt['geometry_condition']:.3g}); every "
        f"configuration's shape rank >= {idt['shape_rank_min']} of {idt['modes']} modes"
    ]
    for grp in idt["hard_to_separate"]:
        terms = ", ".join(f"{v:+.2f} {n}" for n, v in grp["parameters"].items())
        lines.append(f"  hard to separate (normalised sv {grp['singular_value']:.2g}): {terms}")
    if not idt["hard_to_separate"]:
        lines.append(f"  every direction has a normalised singular value >= {WEAK_TOL:g}")
    if idt["undetermined"]:
        lines.append(f"  not determined by these data: {', '.join(idt['undetermined'])}")
    return "\n".join(lines)


def result_text(res: CalibrationResult, truth: dict[str, float] | None = None) -> str:
    headers = ["parameter", "unit", "offset", "std"]
    if truth is not None:
        headers += ["true", "(est - true) / std"]
    t1 = format_table(
        headers,
        parameter_rows(res, truth),
        title=f"calibrated offsets from the nominal robot ({res.routing} length model, "
        f"std scaled by max(1, chi2_red = {res.chi2_reduced:.3g}))",
    )
    rr = res.residuals
    rows = [
        [
            "channels, um",
            f"{1e6 * rr['channels_m']['rms']:.3g}",
            f"{1e6 * rr['channels_m']['max']:.3g}",
        ],
        [
            "tip position, mm",
            f"{1e3 * rr['tip_position_m']['rms']:.3g}",
            f"{1e3 * rr['tip_position_m']['max']:.3g}",
        ],
    ]
    if "tip_angle_rad" in rr:
        a = rr["tip_angle_rad"]
        rows.append(
            ["tip angle, deg", f"{math.degrees(a['rms']):.3g}", f"{math.degrees(a['max']):.3g}"]
        )
    t2 = format_table(["fit residual", "rms", "max"], rows)
    return "\n\n".join([t1, t2, identifiability_text(res)])


def result_doc(res: CalibrationResult) -> dict:
    """The JSON document of a fit; ``message`` is the least-squares solver's own."""
    return {
        "routing": res.routing,
        "parameters": {
            n: {"offset": float(v), "std": float(s), "unit": u}
            for n, u, v, s in zip(res.names, res.units, res.g, res.std, strict=True)
        },
        "chi2_reduced": res.chi2_reduced,
        "residuals": res.residuals,
        "identifiability": res.identifiability,
        "converged": res.converged,
        "message": res.solver_message,
        "function_evaluations": res.nfev,
        "configurations": int(res.C.shape[0]),
    }


def calibrated_spec(spec: RobotSpec, res: CalibrationResult) -> RobotSpec:
    """The nominal ``spec`` with the fitted hole positions (anchors, which the hole-to-hole
    fit has not and a RobotSpec's routing keeps, and encoder offsets are left out)."""
    cal = perturbed_spec(
        spec, {n: v for n, v in res.offsets().items() if not n.endswith(".anchor")}
    )
    return cal.replace(description=(cal.description + " (calibrated)").strip())


def write_calibration(out: Path, spec: RobotSpec, res: CalibrationResult) -> Path:
    """Write the calibrated robot to ``out`` and its sidecar beside it, as a pair (a failing
    sidecar write removes ``out``); returns the sidecar's path.  OSError on a failed write."""
    side = sidecar_path(out)
    text_side, text_cal = calibration_toml(res), calibrated_spec(spec, res).to_toml()
    atomic_write(out, text_cal)
    try:
        atomic_write(side, text_side)
    except BaseException:
        out.unlink(missing_ok=True)  # the pair is written as a unit
        raise
    return side


# ----------------------------------------------------------------------------- the sidecar
# The encoder offsets (bias, scale), which a RobotSpec does not hold, are written beside the
# calibrated robot.  This section is what issue #18 replaces with spec fields.
def sidecar_path(out: Path) -> Path:
    return out.with_name(out.stem + ".calibration.toml")


def calibration_toml(res: CalibrationResult) -> str:
    """The sidecar file: every fitted offset with its std (the encoder's bias and scale are
    not RobotSpec fields; ``sensing.geometry.GeometryLayout.correct`` applies them)."""
    import tomli_w

    doc = {
        "routing": res.routing,
        "chi2_reduced": res.chi2_reduced,
        "parameters": {
            n: {"offset": float(v), "std": float(s), "unit": u}
            for n, u, v, s in zip(res.names, res.units, res.g, res.std, strict=True)
        },
    }
    return tomli_w.dumps(doc)


def load_calibration(path: str | Path) -> dict[str, float]:
    """{parameter name: offset} from a ``*.calibration.toml`` sidecar."""
    import tomllib

    p = Path(path)
    data = tomllib.loads(p.read_text())
    try:
        return {n: float(v["offset"]) for n, v in data["parameters"].items()}
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{p}: not a calibration file ({exc})") from None
