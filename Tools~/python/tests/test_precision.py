"""The precision table's formatter and the docs' marked-block parser (no test data needed).

The docs test that compares the real tables with a fresh measurement is in
test_real_bundles.py.
"""

import pytest

from gpuanim import precision as p
from gpuanim.check import check_bundle

FOX = [p.Figures("Fox", "rgb24", 173.41507, 0.3400279213400381, 0.16844510737827928,
                 1728 * 318 * 3, 163.26538),
       p.Figures("Fox", "rgb24x2", 173.41507, 0.001323062567564648, 0.00039507211162430605,
                 1728 * 318 * 6, 163.26538),
       p.Figures("Fox", "half", 173.41507, 0.03125, 0.004329716643217119,
                 1728 * 318 * 8, 163.26538)]
CUBE = [p.Figures("Cube", "rgb24", 2.0, 0.00390625, 0.000301, 24 * 252 * 3, 2.0)]


@pytest.mark.parametrize("value, digits, text", [
    (0.3400279, 3, "0.340"), (0.001323062, 3, "0.00132"), (0.03125, 3, "0.0313"),
    (173.41507, 3, "173"), (1234.5, 3, "1230"), (0.099996, 3, "0.100"), (0.0, 3, "0"),
    (7.63e-06, 3, "0.00000763"), (1.5720, 2, "1.6"), (0.0094, 2, "0.0094"), (2.0, 3, "2.00"),
])
def test_significant_digits(value, digits, text):
    assert p.significant(value, digits) == text


def test_memory_in_mib():
    assert p.format_mib(1728 * 318 * 3) == "1.6 MiB"
    assert p.format_mib(1728 * 318 * 8) == "4.2 MiB"
    assert p.format_mib(10 * 330 * 3) == "0.0094 MiB"


def test_rows_are_formatted_with_fixed_rules():
    assert p.precision_row(FOX[0]) == ("Fox", "`rgb24`", "173", "0.340", "0.168", "0.00196",
                                       "1.6 MiB")
    assert p.precision_row(FOX[1])[3:] == ("0.00132", "0.000395", "0.00000763", "3.1 MiB")
    # Life size: errors for a fox 1.0 m long (163.3 units), in millimetres.
    assert p.life_size_row(FOX[0]) == ("`rgb24`", "2.08", "1.03")
    assert p.markdown_row(p.precision_row(FOX[0])) == \
        "| Fox | `rgb24` | 173 | 0.340 | 0.168 | 0.00196 | 1.6 MiB |"


def test_rows_follow_the_precision_order():
    shuffled = [FOX[2], CUBE[0], FOX[0], FOX[1]]
    assert [r[:2] for r in p.precision_rows(shuffled)] == \
        [("Fox", "`rgb24`"), ("Fox", "`rgb24x2`"), ("Fox", "`half`"), ("Cube", "`rgb24`")]
    assert [r[0] for r in p.life_size_rows(shuffled)] == ["`rgb24`", "`rgb24x2`", "`half`"]


def test_measure_a_checked_bundle(bundle):
    made = bundle("rgb24x2", "atlas")
    report = check_bundle(made.path)
    figures = p.measure(report)
    m = report.manifest
    assert (figures.asset, figures.precision) == (m.name, "rgb24x2")
    assert figures.texture_bytes == sum(s.width * s.height * 6 for s in m.maps)
    assert figures.extent == pytest.approx(max(h - l for l, h in zip(m.bounds_min, m.bounds_max)))
    assert figures.max_error == max(c.max_error.max() for c in report.clips)
    # The mean over every component of every clip: clips weigh by their frames.
    total = sum(c.frames * c.mean_error.mean() for c in report.clips)
    assert figures.mean_error == pytest.approx(total / sum(c.frames for c in report.clips))
    assert 0 < figures.length <= figures.extent


def _document(rows, kind="precision", header=p.PRECISION_HEADER):
    table = p.markdown_table(header, rows)
    return f"# Title\n\nSome prose.\n\n{p.marked_block(kind, table)}\n\nMore prose.\n"


def test_parser_reads_only_data_rows_of_marked_blocks():
    rows = p.precision_rows(FOX)
    text = "| not | marked |\n|---|---|\n| a | b |\n\n" + _document(rows) + \
        _document(p.life_size_rows(FOX), "fox-life-size", p.LIFE_SIZE_HEADER)
    blocks = p.find_blocks(text)
    assert [b.kind for b in blocks] == ["precision", "fox-life-size"]
    assert blocks[0].rows == rows
    assert blocks[1].rows == p.life_size_rows(FOX)
    assert blocks[0].line == 9


def test_parser_takes_a_translated_header_and_aligned_separator():
    rows = p.precision_rows(FOX)
    text = ("<!-- measured:precision -->\n| 资源 | 精度 | 范围 | 最大误差 | 平均误差 | 比例 | 显存 |\n"
            "|:---|:---:|---:|---|---|---|---|\n" + "\n".join(p.markdown_row(r) for r in rows)
            + "\n<!-- /measured -->\n")
    (block,) = p.find_blocks(text)
    assert block.rows == rows
    assert p.block_problems(block, rows, complete=True) == []


@pytest.mark.parametrize("text, message", [
    ("<!-- measured:precision -->\n| a |\n", "not closed"),
    ("<!-- measured:precision -->\n<!-- measured:precision -->\n<!-- /measured -->\n",
     "inside"),
    ("<!-- /measured -->\n", "closes no block"),
])
def test_parser_refuses_broken_markers(text, message):
    with pytest.raises(ValueError, match=message):
        p.find_blocks(text)


def test_a_fresh_block_passes():
    expected = p.precision_rows(FOX + CUBE)
    (block,) = p.find_blocks(_document(expected))
    assert p.block_problems(block, expected, complete=True) == []


def test_a_changed_number_fails():
    expected = p.precision_rows(FOX)
    text = _document(expected).replace("| 0.168 |", "| 0.169 |")
    (block,) = p.find_blocks(text)
    problems = p.block_problems(block, expected)
    assert any("differs" in s and "0.169" in s and "measured:" in s for s in problems), problems
    assert any("missing" in s and "0.168" in s for s in problems), problems


def test_a_subset_must_hold_every_row_of_the_assets_it_names():
    expected = p.precision_rows(FOX + CUBE)
    fox_only = [r for r in expected if r[0] == "Fox"]
    (block,) = p.find_blocks(_document(fox_only))
    assert p.block_problems(block, expected) == []  # README: Fox only
    assert any("missing" in s and "Cube" in s
               for s in p.block_problems(block, expected, complete=True))
    (partial,) = p.find_blocks(_document(fox_only[:-1]))
    assert any("missing" in s and "`half`" in s for s in p.block_problems(partial, expected))


def test_repeated_unknown_and_empty_blocks_fail():
    expected = p.precision_rows(FOX)
    (repeated,) = p.find_blocks(_document(expected + expected[:1]))
    assert any("repeated" in s for s in p.block_problems(repeated, expected))
    (unknown,) = p.find_blocks(_document(expected, "speed"))
    assert any("unknown kind" in s for s in p.block_problems(unknown, expected))
    (empty,) = p.find_blocks(_document([]))
    assert any("no data rows" in s for s in p.block_problems(empty, expected))


def test_life_size_blocks_are_always_complete():
    expected = p.life_size_rows(FOX)
    (block,) = p.find_blocks(_document(expected[:1], "fox-life-size", p.LIFE_SIZE_HEADER))
    assert sum("missing" in s for s in p.block_problems(block, expected)) == 2
