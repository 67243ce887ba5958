"""The dashboard's charts and field lists, and the demo's plot: integer counts, whole labels that do not overlap,
labelled axes, no Python repr, a legend over no bar and a value over every bar."""

import pytest

from leapad_service.dashboard.charts import CHAR_W, LINE_H, bar_chart, format_value, nice_ticks, wrap_label
from leapad_service.dashboard.present import fields, readable
from leapad_service.pipelines.demo_report import figure, lift, route_row, seed_row
from leapad_service.schemas import RunSummary


def test_counts_print_as_whole_numbers_and_scores_with_one_decimal():
    assert format_value(4586.0, integer=True) == "4586"
    assert format_value(87.46, integer=False) == "87.5"
    chart = bar_chart(["analytic", "reflection"], [4586.0, 12.0], "t", "samples", "source", integer=True)
    assert [b.value for b in chart.bars] == ["4586", "12"]
    assert all("." not in t.text for t in chart.ticks)


@pytest.mark.parametrize("text", ["reflection", "demo/heuristic-before-seed0", "2026-12-14 reflection",
                                  "experiments/reflection/train0/round1-after-reflection-in-sample",
                                  "x" * 70, "a b  c", ""])
def test_a_wrapped_label_keeps_every_character_within_the_width(text):
    lines = wrap_label(text, width=12)
    assert all(len(line) <= 12 for line in lines)
    assert "".join(lines).replace(" ", "") == text.replace(" ", "")


def test_labels_break_at_separators_before_inside_a_word():
    assert wrap_label("demo/heuristic-after", width=15) == ["demo/heuristic-", "after"]
    assert wrap_label("reflection", width=28) == ["reflection"]


def test_ticks_are_round_and_cover_the_largest_value():
    assert nice_ticks(4586, integer=True) == [0, 1000, 2000, 3000, 4000, 5000]
    assert nice_ticks(3, integer=True) == [0, 1, 2, 3]
    assert nice_ticks(100, integer=False) == [0, 20, 40, 60, 80, 100]
    assert nice_ticks(0.7, integer=False) == [0, 0.2, 0.4, 0.6, 0.8]
    assert nice_ticks(0, integer=True)[-1] >= 1


def test_bars_have_room_for_their_whole_labels_and_never_overlap():
    labels = ["experiments/reflection/train0/round1-after-reflection-in-sample", "sumo", "demo/always-ac"]
    chart = bar_chart(labels, [40.0, 100.0, 35.2], "DS per run", "Driving Score", "run", top=100.0)
    assert chart.value_label and chart.category_label
    assert chart.left - 6 - CHAR_W * len("run") >= 0 and chart.bars[0].y >= chart.top  # its name heads the labels
    for bar, label in zip(chart.bars, labels):
        assert "".join(bar.lines).replace(" ", "") == label.replace(" ", "") and bar.label == label
        assert bar.label_x - CHAR_W * max(len(line) for line in bar.lines) >= 0
    for above, below in zip(chart.bars, chart.bars[1:]):
        assert above.y + above.thickness <= below.y
        # an 11 px line reaches about 9 px above its baseline and 3 px below
        assert above.label_y + (len(above.lines) - 1) * LINE_H + 3 <= below.label_y - 9
    assert chart.bars[1].length == pytest.approx(chart.plot_width)  # 100 of 100
    assert max(b.value_x + CHAR_W * len(b.value) for b in chart.bars) <= chart.width
    assert chart.height >= chart.bars[-1].y + chart.bars[-1].thickness + 30


def test_a_job_result_reads_as_fields_without_python_repr():
    result = {"samples": [3, 17], "key_frame": 12.5, "corrections": 2, "note": None, "nested": {"a_b": [1.0, True]}}
    got = {f.name: f for f in fields(result)}
    assert got["samples"].links == (("#3", "/admin/memory/3"), ("#17", "/admin/memory/17"))
    assert got["key frame"].text == "12.5" and got["corrections"].text == "2" and got["note"].text == "-"
    assert got["nested"].text == "a b: 1, yes"
    assert fields(None) == [] and readable([]) == "none"
    assert not any(ch in f.text for f in got.values() for ch in "{}[]'")


def _summary(ds: float, std: float = 1.0) -> RunSummary:
    return RunSummary(cases=10, scored=10, failed=0, ds_mean=ds, ds_std=std, rc_mean=100.0, is_mean=ds)


def test_the_demo_plot_has_its_legend_off_the_bars_and_a_value_on_every_bar():
    rows = [route_row("sumo", _summary(100.0), "sumo/results.md"), route_row("always-ac", _summary(35.2, 20), "a"),
            seed_row("heuristic", [_summary(80), _summary(90)], "h", "System I")]
    lifts = [lift("in-sample: the corrected routes", [_summary(60), _summary(70)], [_summary(95), _summary(98)]),
             lift("held-out: routes no reflection touched", [_summary(80), _summary(84)], [_summary(90), _summary(92)])]
    fig = figure(rows, lifts)
    renderer = fig.canvas.get_renderer()
    left, right = fig.axes
    legend = right.get_legend().get_window_extent(renderer)
    for ax in (left, right):
        for bar in ax.patches:
            assert not legend.overlaps(bar.get_window_extent(renderer))
    assert sorted(t.get_text() for t in right.texts) == sorted(["65.0", "96.5", "82.0", "91.0"])
    assert sorted(t.get_text() for t in left.texts) == sorted(["100.0", "35.2", "85.0"])
    assert right.get_ylabel() == left.get_ylabel() == "Driving Score"
