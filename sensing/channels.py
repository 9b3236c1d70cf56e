"""Measurement channels and the channel layout of a robot (Section V-B, eq. 45).

What a robot reports need not be single line lengths: a capstan measures a combination of
lines (the differential loops of eq. 45).  A :class:`Channel` is a row of weights over the
model's lines; a ``relative`` channel reports the change from the straight configuration, as a
motor encoder zeroed at home does.

:class:`ChannelLayout` owns the order of a robot's channels, "every string, then every
tendon (tension mode) or every capstan (capstan mode)", and, for each channel, its name, kind,
unit and the lines it measures.  The spec, the virtual robot, the estimator and the runner all
take the order from here.  It lives in ``sensing`` (not ``models``) because the estimator
needs it and ``sensing`` imports nothing above it; it is built from plain line names and roles.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

KINDS = ("string", "tendon", "capstan")
UNITS = {
    "string": "m (path length)",
    "tendon": "m (path length)",
    "capstan": "m (loop displacement from home, eq. 45)",
}


@dataclass(frozen=True)
class Channel:
    """One measurement: ``sum_i weights[i] * l_i`` (minus its straight value if relative)."""

    weights: tuple[tuple[int, float], ...]
    relative: bool = False
    name: str = ""


def line_channel(i: int, name: str = "", relative: bool = False) -> Channel:
    """The length of line i on its own."""
    return Channel(((i, 1.0),), relative=relative, name=name)


def differential_pair(
    plus: Sequence[int], minus: Sequence[int], name: str = "", relative: bool = True
) -> Channel:
    """Capstan channel of eq. 45: half the difference of the two loop halves.

    A capstan that hauls in loop ``plus`` by d pays out loop ``minus`` by d, so
    Delta(sum plus) = -Delta(sum minus) = l_theta; both equations are used at once by
    l_theta = (Delta sum(plus) - Delta sum(minus)) / 2.
    """
    w = [(int(i), 0.5) for i in plus] + [(int(i), -0.5) for i in minus]
    return Channel(tuple(w), relative=relative, name=name)


@dataclass(frozen=True)
class LayoutChannel:
    """One channel of a layout: ``kind`` in ("string", "tendon", "capstan"); ``plus`` are the
    lines it measures (for a capstan the columns of its hauled loops) and ``minus`` the
    columns of its paid-out loops (capstans only)."""

    name: str
    kind: str
    plus: tuple[str, ...]
    minus: tuple[str, ...] = ()

    @property
    def unit(self) -> str:
        return UNITS[self.kind]

    @property
    def lines(self) -> tuple[str, ...]:
        """Every line this channel measures."""
        return self.plus + self.minus

    @property
    def relative(self) -> bool:
        """A capstan reports the change from home (its encoder is zeroed straight)."""
        return self.kind == "capstan"


@dataclass(frozen=True)
class ChannelLayout:
    """The channels a robot reports, in order: strings, then tendons or capstans.

    Build it with :meth:`build`; ``channels`` is that order.  ``sensing_channels`` turns it
    into the estimator's :class:`Channel` rows, ``values`` computes the channels from line
    lengths (the virtual robot's true readings), ``indices`` selects channels by kind.
    """

    channels: tuple[LayoutChannel, ...]

    @classmethod
    def build(
        cls,
        lines: Sequence[tuple[str, str]],
        capstans: Sequence[tuple[str, Sequence[str], Sequence[str]]] | None = None,
        use_strings: bool = True,
    ) -> ChannelLayout:
        """lines: (name, role) per routed line, role "string" or "tendon", in the spec's
        order; capstans: None in tension mode (each tendon is a channel), else (name, hauled
        line names, paid-out line names) per capstan; use_strings=False leaves strings out."""
        if not isinstance(use_strings, bool):
            raise ValueError(f"use_strings: must be True or False, got {use_strings!r}")
        if isinstance(lines, str):
            raise ValueError(f"lines: expected (name, role) pairs, got {lines!r}")
        for i, entry in enumerate(lines):
            if isinstance(entry, str) or len(entry) != 2:
                raise ValueError(f"lines[{i}]: expected a (name, role) pair, got {entry!r}")
            name, role = entry
            if not isinstance(name, str) or not name:
                raise ValueError(f"lines[{i}]: the name must be a non-empty string, got {name!r}")
            if role not in ("string", "tendon"):
                raise ValueError(f"lines[{i}] ({name}): role must be 'string' or 'tendon'")
        all_names = [n for n, _ in lines]
        dup = sorted({n for n in all_names if all_names.count(n) > 1})
        if dup:
            raise ValueError(f"lines: repeated line name(s) {dup}")
        names = set(all_names)
        out = []
        if use_strings:
            out += [LayoutChannel(n, "string", (n,)) for n, role in lines if role == "string"]
        if capstans is None:
            out += [LayoutChannel(n, "tendon", (n,)) for n, role in lines if role == "tendon"]
        else:
            taken = {ch.name for ch in out}
            for k, entry in enumerate(capstans):
                if isinstance(entry, str) or len(entry) != 3:
                    raise ValueError(
                        f"capstans[{k}]: expected (name, hauled lines, paid-out lines), got "
                        f"{entry!r}"
                    )
                name, plus, minus = entry
                if not isinstance(name, str) or not name:
                    raise ValueError(f"capstans[{k}]: the name must be a non-empty string")
                if name in taken:
                    raise ValueError(f"capstans ({name}): the channel name {name!r} is taken")
                taken.add(name)
                for label, group in (("plus (hauled)", plus), ("minus (paid out)", minus)):
                    if isinstance(group, str):  # "loop5_6" is one line, not its letters
                        raise ValueError(
                            f"capstans ({name}): {label} must be a list of line names, got "
                            f"{group!r}"
                        )
                if not plus and not minus:
                    raise ValueError(f"capstans ({name}): measures no line")
                for ln in (*plus, *minus):
                    if ln not in names:
                        raise ValueError(f"capstans ({name}): unknown line {ln!r}")
                both = sorted(set(plus) & set(minus))
                if both:  # hauled and paid out at once: it cancels from the channel
                    raise ValueError(f"capstans ({name}): line(s) {both} both hauled and paid out")
                out.append(LayoutChannel(name, "capstan", tuple(plus), tuple(minus)))
        return cls(tuple(out))

    def __len__(self) -> int:
        return len(self.channels)

    @property
    def names(self) -> list[str]:
        return [ch.name for ch in self.channels]

    @property
    def kinds(self) -> list[str]:
        return [ch.kind for ch in self.channels]

    def indices(self, *kinds: str) -> np.ndarray:
        """Positions of the channels of the given kinds (in layout order): (k,) int."""
        bad = [k for k in kinds if k not in KINDS]
        if bad:
            raise ValueError(f"kinds: unknown channel kind(s) {bad}; allowed {KINDS}")
        return np.array([i for i, ch in enumerate(self.channels) if ch.kind in kinds], dtype=int)

    def select(self, *kinds: str) -> ChannelLayout:
        """The sub-layout of the given kinds, order kept."""
        return ChannelLayout(tuple(self.channels[i] for i in self.indices(*kinds)))

    def sensing_channels(self, line_names: Sequence[str]) -> list[Channel]:
        """The estimator's channel rows over a model whose lines are ``line_names``."""
        if isinstance(line_names, str):
            raise ValueError(f"line_names: expected a list of line names, got {line_names!r}")
        idx = {n: i for i, n in enumerate(line_names)}
        out = []
        for ch in self.channels:
            missing = [ln for ln in ch.lines if ln not in idx]
            if missing:
                raise ValueError(f"line_names: channel {ch.name!r} measures unknown {missing}")
            if ch.kind == "capstan":
                out.append(
                    differential_pair(
                        [idx[ln] for ln in ch.plus], [idx[ln] for ln in ch.minus], name=ch.name
                    )
                )
            else:
                out.append(line_channel(idx[ch.plus[0]], ch.name))
        return out

    def values(
        self, lengths: Mapping[str, float], home: Mapping[str, float] | None = None
    ) -> np.ndarray:
        """Channel values (n,) m from line lengths (m) by name; ``home`` are the lengths the
        relative (capstan) channels are zeroed at, needed when there are capstans."""

        def get(table: Mapping[str, float], field: str, ln: str, ch: str) -> float:
            # a KeyError or a NaN here would not say which length is missing or bad
            if ln not in table:
                raise ValueError(f"{field}: no length for line {ln!r} (channel {ch!r})")
            v = table[ln]
            if isinstance(v, bool) or not isinstance(v, int | float | np.floating | np.integer):
                raise ValueError(f"{field}[{ln!r}]: expected a length in m, got {v!r}")
            if not np.isfinite(v):
                raise ValueError(f"{field}[{ln!r}]: must be finite, got {v}")
            return float(v)

        out = np.empty(len(self.channels))
        for k, ch in enumerate(self.channels):
            if not ch.relative:
                out[k] = get(lengths, "lengths", ch.plus[0], ch.name)
                continue
            if home is None:
                raise ValueError(f"home: channel {ch.name!r} is relative and needs home lengths")
            d = {
                ln: get(lengths, "lengths", ln, ch.name) - get(home, "home", ln, ch.name)
                for ln in ch.lines
            }
            out[k] = 0.5 * (sum(d[ln] for ln in ch.plus) - sum(d[ln] for ln in ch.minus))
        return out

    def markdown(self) -> str:
        """The layout as a Markdown table (the README shows the presets' layouts)."""
        rows = [
            "| # | channel | kind | unit | lines (+ hauled / - paid out) |",
            "|---|---|---|---|---|",
        ]
        for i, ch in enumerate(self.channels):
            lines = ", ".join(ch.plus)
            if ch.minus:
                lines = f"+ {lines}; - {', '.join(ch.minus)}"
            rows.append(f"| {i} | {ch.name} | {ch.kind} | {ch.unit} | {lines} |")
        return "\n".join(rows)
