"""Quantities in TOML robot files: a bare number is SI; a string carries its unit.

``"293 mm"``, ``"63 N*m/deg"``, ``"200 GPa"``.  A unit of the wrong kind for the field (a force
where a length belongs) or an unknown unit is an error naming the field.
"""

from __future__ import annotations

import math
import re

# unit -> (dimension, factor to SI)
UNITS: dict[str, tuple[str, float]] = {
    "m": ("length", 1.0),
    "cm": ("length", 1e-2),
    "mm": ("length", 1e-3),
    "um": ("length", 1e-6),
    "\u00b5m": ("length", 1e-6),  # micro sign, as keyboards type it
    "\u03bcm": ("length", 1e-6),  # Greek mu, what NFKC makes of the micro sign
    "rad": ("angle", 1.0),
    "deg": ("angle", math.pi / 180),
    "mrad": ("angle", 1e-3),
    "N": ("force", 1.0),
    "mN": ("force", 1e-3),
    "kN": ("force", 1e3),
    "Pa": ("pressure", 1.0),
    "kPa": ("pressure", 1e3),
    "MPa": ("pressure", 1e6),
    "GPa": ("pressure", 1e9),
    "kg": ("mass", 1.0),
    "g": ("mass", 1e-3),
    "kg/m^3": ("density", 1.0),
    "g/cm^3": ("density", 1e3),
    "N*m": ("moment", 1.0),
    "N*mm": ("moment", 1e-3),
    "N*m/rad": ("rot_stiffness", 1.0),
    "N*m/deg": ("rot_stiffness", 180 / math.pi),
    "N*m^2": ("rigidity", 1.0),
    "N/m": ("lin_stiffness", 1.0),
    "N*s/m": ("lin_damping", 1.0),
    "s": ("time", 1.0),
    "ms": ("time", 1e-3),
    "rad/m": ("twist_rate", 1.0),
    "deg/m": ("twist_rate", math.pi / 180),
    "1/m": ("curvature", 1.0),
    "m/s^2": ("acceleration", 1.0),
    "1": ("dimensionless", 1.0),
    "%": ("dimensionless", 1e-2),
}

#: the one display table: SI unit -> the unit a person reads it in.  Results stay SI; tables,
#: messages and sensitivities convert here (a gain error of 1e-3 is shown as 0.1 %).
DISPLAY: dict[str, str] = {"m": "mm", "rad": "deg", "1": "%"}
# SI -> display factors, written so that 1e3 * x is what the tables have always printed
_PER_SI = {"mm": 1e3, "deg": 180 / math.pi, "%": 1e2}


def display_unit(si_unit: str) -> str:
    """The display unit of an SI unit ("m" -> "mm"); an unknown one is named."""
    if si_unit not in DISPLAY:
        raise ValueError(f"unit: no display unit for {si_unit!r}; known: {sorted(DISPLAY)}")
    return DISPLAY[si_unit]


def to_display(value, si_unit: str):
    """``value`` (SI, scalar or array) in its display unit (m -> mm, rad -> deg, 1 -> %)."""
    return _PER_SI[display_unit(si_unit)] * value


def display_step(si_unit: str) -> float:
    """The SI size of one display unit (1 mm = 1e-3 m, 1 deg, 1 % = 1e-2), from the parse
    table :data:`UNITS`: what a sensitivity "per unit" is per."""
    return UNITS[display_unit(si_unit)][1]


# units a message writes a quantity in, largest first (no cm: people write mm)
_WRITE = {
    "length": ("m", "mm", "um"),
    "angle": ("rad", "deg"),
    "force": ("kN", "N", "mN"),
    "moment": ("N*m", "N*mm"),
    "mass": ("kg", "g"),
    "time": ("s", "ms"),
}


def format_quantity(value: float, dimension: str) -> str:
    """``value`` (SI) as a person writes it: ``-9.999999999999999e-06`` m -> ``-10 um``,
    0.002 -> ``2 mm``; angles in deg; 4 significant digits at most."""
    v = float(value)
    if dimension == "angle":
        return f"{math.degrees(v):.4g} deg"
    units = _WRITE.get(dimension)
    if units is None or not math.isfinite(v) or v == 0:
        si = next((u for u, (d, f) in UNITS.items() if d == dimension and f == 1.0), "")
        return f"{v:.4g} {si}".strip()
    for u in units:
        x = v / UNITS[u][1]
        if abs(float(f"{x:.4g}")) >= 1:
            return f"{x:.4g} {u}"
    return f"{v / UNITS[units[-1]][1]:.4g} {units[-1]}"


_QTY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S*)\s*$")


def _a(dimension: str) -> str:
    word = dimension.replace("_", " ")
    if word == "dimensionless":
        return "a dimensionless number"
    return f"{'an' if word[0] in 'aeiou' else 'a'} {word}"


def units_of(dimension: str) -> list[str]:
    """The units of one dimension, in the table's order (e.g. length: m, cm, mm, um, ...)."""
    return [u for u, (d, _) in UNITS.items() if d == dimension]


def quantity_type(flag: str, dimension: str):
    """An argparse ``type=`` for a command-line quantity: a bare number is SI, a string
    carries its unit as in robot files (``10um``, ``"10 um"``); errors name the units."""
    import argparse

    def convert(text: str) -> float:
        try:
            return float(text)
        except ValueError:
            pass
        try:
            return parse_quantity(flag, text, dimension)
        except ValueError as exc:  # argparse prefixes "argument FLAG:"
            raise argparse.ArgumentTypeError(str(exc).removeprefix(f"{flag}: ")) from None

    convert.__name__ = dimension  # argparse's fallback message says "invalid <name> value"
    return convert


def parse_quantity(field: str, value, dimension: str) -> float:
    """SI value of ``value`` for a field of the given dimension; errors name the field."""
    if isinstance(value, bool):
        raise ValueError(
            f"{field}: expected {_a(dimension)} (a number or '<number> <unit>'), got a bool"
        )
    if isinstance(value, int | float):
        return float(value)
    if not isinstance(value, str):
        raise ValueError(
            f"{field}: expected {_a(dimension)} (a number or '<number> <unit>'), got "
            f"{type(value).__name__} {value!r}"
        )
    m = _QTY.match(value)
    if not m:
        raise ValueError(f"{field}: cannot read {value!r} as '<number> <unit>'")
    number, unit = float(m.group(1)), m.group(2) or "1"
    allowed = units_of(dimension)
    if unit not in UNITS:
        raise ValueError(
            f"{field}: unknown unit {unit!r} in {value!r}; {_a(dimension)} takes {allowed}"
        )
    dim, factor = UNITS[unit]
    if dim != dimension:
        raise ValueError(
            f"{field}: {value!r} is {_a(dim)}, but this field is {_a(dimension)} (units: {allowed})"
        )
    return number * factor
