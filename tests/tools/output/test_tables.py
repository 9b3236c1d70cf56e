"""format_table: words left-aligned, numbers right-aligned, no trailing spaces."""

from __future__ import annotations

from stringsense.tools.output import format_table


def test_columns_of_words_align_left_and_columns_of_numbers_right():
    text = format_table(
        ["what", "measured", "ratio"],
        [["a", "calibrated 3.1 mm", 1.25], ["longer name", "x", "12 %"], ["b", "", "4.4x"]],
    )
    head, rule, *rows = text.splitlines()
    assert head == "what         measured           ratio"
    assert rule == "-----------  -----------------  -----"
    assert rows == [
        "a            calibrated 3.1 mm   1.25",
        "longer name  x                   12 %",
        "b                                4.4x",
    ]
    assert all(ln == ln.rstrip() for ln in text.splitlines())


def test_one_word_makes_a_column_left_aligned():
    text = format_table(["k", "v"], [["a", "1"], ["b", "n/a"], ["c", "10"]])
    assert text.splitlines()[2:] == ["a  1", "b  n/a", "c  10"]
