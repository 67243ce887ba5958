"""Bar charts as data for an SVG template: geometry and label text here, every label escaped by the template engine.

The bars lie horizontally, one row per category, so every label has the whole margin left of its bar: it is
wrapped at separators and its row grows with it, never cut and never over its neighbour's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: pixels per character of an 11 px label: wider than the average glyph, so a wrapped line always fits
CHAR_W = 6.5
LINE_H = 13
LABEL_CHARS = 28
TITLE_H = 44  # the title, then the category axis' name as the head of the label column
AXIS_H = 44
BREAKS = " /-_:,."


@dataclass(frozen=True)
class Bar:
    """One bar (its box and where its label and value are written), with its full label and printed value."""

    x: float
    y: float
    length: float
    thickness: float
    label: str
    lines: tuple[str, ...]
    label_x: float
    label_y: float
    value: str
    value_x: float
    value_y: float


@dataclass(frozen=True)
class Tick:
    """A gridline of the value axis and its printed value."""

    x: float
    text: str


@dataclass(frozen=True)
class Chart:
    """A titled bar chart of ``width`` x ``height`` pixels with both axes labelled."""

    title: str
    value_label: str
    category_label: str
    width: int
    height: int
    left: float
    top: float
    plot_width: float
    plot_height: float
    bars: list[Bar]
    ticks: list[Tick]


def format_value(value: float, integer: bool) -> str:
    """A count as a whole number (``4586``), anything else with one decimal (``87.5``)."""
    return f"{round(value):d}" if integer else f"{value:.1f}"


def wrap_label(text: str, width: int = LABEL_CHARS) -> list[str]:
    """``text`` in lines of at most ``width`` characters, broken after a space or one of ``/-_:,.`` where it can
    and inside a longer word only where it must; no character is lost (spaces at a break are dropped)."""
    pieces, start = [], 0
    for i, ch in enumerate(text):
        if ch in BREAKS:
            pieces.append(text[start:i + 1])
            start = i + 1
    pieces.append(text[start:])
    lines, line = [], ""
    for piece in filter(None, pieces):
        if line and len(line) + len(piece.rstrip()) > width:
            lines.append(line.rstrip())
            line = ""
        while len(piece.rstrip()) > width:
            lines.append(piece[:width])
            piece = piece[width:]
        line += piece
    if line.strip() or not lines:
        lines.append(line.rstrip())
    return lines


def nice_ticks(top: float, integer: bool, count: int = 5) -> list[float]:
    """About ``count`` round gridline values (steps of 1, 2 or 5 times a power of ten) from 0 to at least
    ``top``; whole numbers only for counts."""
    top = top if top > 0 else 1.0
    raw = top / count
    magnitude = 10 ** math.floor(math.log10(raw))
    step = next(m * magnitude for m in (1, 2, 5, 10) if m * magnitude >= raw)
    if integer:
        step = max(math.ceil(step), 1)
    return [round(i * step, 10) for i in range(math.ceil(top / step - 1e-9) + 1)]  # no 0.6000000000000001


def bar_chart(labels: list[str], values: list[float], title: str, value_label: str, category_label: str, *,
              integer: bool = False, top: float | None = None, width: int = 720) -> Chart:
    """A bar per label, scaled to ``top`` (default: the largest value), each valued at its end."""
    ticks = nice_ticks(max([top or 0.0, *values]), integer)
    wrapped = [tuple(wrap_label(str(label))) for label in labels]
    printed = [format_value(v, integer) for v in values]
    left = 14 + CHAR_W * max([len(line) for lines in wrapped for line in lines] + [len(category_label)])
    plot_width = width - left - 14 - CHAR_W * max([len(p) for p in printed] or [1])
    bars, y = [], float(TITLE_H)
    for label, lines, v, text in zip(labels, wrapped, values, printed):
        row = max(26, len(lines) * LINE_H + 10)
        thickness = min(18, row - 8)
        centre = y + row / 2
        length = plot_width * max(v, 0) / ticks[-1]
        bars.append(Bar(x=left, y=centre - thickness / 2, length=length, thickness=thickness, label=str(label),
                        lines=lines, label_x=left - 6, label_y=centre + 4 - (len(lines) - 1) * LINE_H / 2,
                        value=text, value_x=left + length + 4, value_y=centre + 4))
        y += row
    scale = [Tick(x=left + plot_width * t / ticks[-1], text=format_value(t, True) if integer else f"{t:g}")
             for t in ticks]
    return Chart(title=title, value_label=value_label, category_label=category_label, width=width,
                 height=round(y + AXIS_H), left=left, top=TITLE_H, plot_width=plot_width, plot_height=y - TITLE_H,
                 bars=bars, ticks=scale)
