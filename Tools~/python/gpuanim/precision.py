"""The precision table: measured error and memory figures of checked bundles, as markdown.

`measure` turns a checked bundle (`gpuanim.check.check_bundle`) into the figures
of one row of the manual's precision table; `precision_row` and `life_size_row`
format them with fixed rules, so that a table in the docs can be compared, cell
for cell, with a fresh measurement (`find_blocks`, `block_problems`).

Definitions (every error is an absolute difference per axis, in model units,
between a decoded position and its reference frame):

- *max error*: the largest error over every clip, frame, vertex and axis;
- *mean error*: the mean error over every clip's frames, vertices and axes
  together, so each clip weighs by its frame count (every frame has the same
  vertices);
- *extent*: the largest side of the bounding box of every reference frame of
  every clip;
- *texture memory*: over the map sets, width x height x bytes per texel of each
  file (3 for an ``RGB24`` file, 8 for ``RGBAHalf``; ``rgb24x2`` has two files);
- *life size*: errors scaled as if the model's length (the largest side of the
  bounding box of the first reference frame of the first clip) were
  `LIFE_SIZE_MM`.

In the docs a measured table sits between two markers, ``<!-- measured:KIND -->``
and ``<!-- /measured -->``, with KIND ``precision`` or ``fox-life-size``. Its
header may be translated; its data rows are the formatter's rows.
"""

import re
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from .check import BundleReport
from .manifest import PRECISIONS, Manifest
from .reference import load_reference

BYTES_PER_TEXEL = {"RGB24": 3, "RGBAHalf": 8}  # per file of a map set
MIB = 1 << 20
LIFE_SIZE_MM = 1000.0  # the life-size table: the model scaled to 1.0 m long
ERROR_DIGITS = 3       # significant digits of errors, extents and ratios
MEMORY_DIGITS = 2      # significant digits of texture memory, in MiB

PRECISION_KIND, LIFE_SIZE_KIND = "precision", "fox-life-size"
PRECISION_HEADER = ("asset", "precision", "extent (units)", "max error", "mean error",
                    "max error / extent", "texture memory")
LIFE_SIZE_HEADER = ("precision", "max error (mm)", "mean error (mm)")
# Per kind, the column that names the asset a row belongs to (None: one asset only).
KEY_COLUMN = {PRECISION_KIND: 0, LIFE_SIZE_KIND: None}
END_MARKER = "<!-- /measured -->"
_OPEN = re.compile(r"^<!--\s*measured:([A-Za-z0-9_-]+)\s*-->$")
_SEPARATOR_CELL = re.compile(r"^:?-+:?$")

Row = Tuple[str, ...]


@dataclass(frozen=True)
class Figures:
    """The measured figures of one bundle.

    Attributes
    ----------
    asset : str
        The manifest's ``name``.
    precision : str
    extent : float
        Largest side of the bounding box of every reference frame, model units.
    max_error : float
        Largest error over every clip, frame, vertex and axis, model units.
    mean_error : float
        Mean error over every clip's frames, vertices and axes, model units.
    texture_bytes : int
        Bytes of every map file's texels.
    length : float
        Largest side of the bounding box of the first reference frame of the
        first clip, model units (the model's length, for `life_size_row`).
    """

    asset: str
    precision: str
    extent: float
    max_error: float
    mean_error: float
    texture_bytes: int
    length: float

    @property
    def relative_error(self) -> float:
        """``max_error / extent`` (0 for a model that does not move or has no size)."""
        return self.max_error / self.extent if self.extent > 0 else 0.0

    @property
    def texture_mib(self) -> float:
        return self.texture_bytes / MIB


def measure(report: BundleReport, manifest: Optional[Manifest] = None) -> Figures:
    """The precision table's figures of one checked bundle.

    Parameters
    ----------
    report : BundleReport
        As `gpuanim.check.check_bundle` returns.
    manifest : Manifest, optional
        The bundle's manifest; ``report.manifest`` by default. Its reference
        frames are read again for the extent and the length.

    Returns
    -------
    figures : Figures
    """
    m = manifest if manifest is not None else report.manifest
    if not report.clips:
        raise ValueError(f"{m.name}: the bundle has no clips to measure")
    frames = np.array([c.frames for c in report.clips], dtype=np.float64)
    means = np.array([np.mean(c.mean_error) for c in report.clips])
    low, high = np.full(3, np.inf), np.full(3, -np.inf)
    length = 0.0
    for index, clip in enumerate(m.clips):
        reference = load_reference(m, clip)
        low = np.minimum(low, reference.min(axis=(0, 1)))
        high = np.maximum(high, reference.max(axis=(0, 1)))
        if index == 0:
            length = float(np.ptp(reference[0].astype(np.float64), axis=0).max())
    return Figures(asset=m.name, precision=m.precision, extent=float((high - low).max()),
                   max_error=float(max(np.max(c.max_error) for c in report.clips)),
                   mean_error=float(np.sum(frames * means) / np.sum(frames)),
                   texture_bytes=texture_bytes(m), length=length)


def texture_bytes(manifest: Manifest) -> int:
    """Width x height x bytes per texel of every file of every map set."""
    return sum(s.width * s.height * BYTES_PER_TEXEL[s.texture_format] * len(s.files)
               for s in manifest.maps)


def significant(value: float, digits: int = ERROR_DIGITS) -> str:
    """``value`` to ``digits`` significant digits, positional, trailing zeros kept.

    Rounds the shortest decimal text of the float half up: ``0.34002 -> "0.340"``,
    ``0.0013231 -> "0.00132"``, ``0.03125 -> "0.0313"``, ``173.4 -> "173"``,
    ``1234.5 -> "1230"``, ``0 -> "0"``.
    """
    value = float(value)
    if value == 0:
        return "0"
    if not np.isfinite(value):
        return str(value)
    exact = Decimal(repr(value))
    for _ in range(2):  # twice when rounding carries into a new digit (0.09996 -> 0.100)
        rounded = exact.quantize(Decimal(1).scaleb(exact.adjusted() - digits + 1),
                                 rounding=ROUND_HALF_UP)
        if rounded.adjusted() == exact.adjusted():
            break
        exact = rounded
    return format(rounded, "f")


def format_mib(nbytes: int) -> str:
    """Bytes as MiB to `MEMORY_DIGITS` significant digits: ``1648512 -> "1.6 MiB"``."""
    return f"{significant(nbytes / MIB, MEMORY_DIGITS)} MiB"


def precision_row(figures: Figures) -> Row:
    """The cells of one precision-table row (see `PRECISION_HEADER`)."""
    return (figures.asset, f"`{figures.precision}`", significant(figures.extent),
            significant(figures.max_error), significant(figures.mean_error),
            significant(figures.relative_error), format_mib(figures.texture_bytes))


def life_size_row(figures: Figures, size_mm: float = LIFE_SIZE_MM) -> Row:
    """The cells of one life-size row (see `LIFE_SIZE_HEADER`): errors in millimetres
    for the model scaled to ``size_mm`` long (its `Figures.length`)."""
    factor = size_mm / figures.length if figures.length > 0 else 0.0
    return (f"`{figures.precision}`", significant(figures.max_error * factor),
            significant(figures.mean_error * factor))


def markdown_row(cells: Sequence[str]) -> str:
    """``| a | b |``"""
    return "| " + " | ".join(cells) + " |"


def markdown_table(header: Sequence[str], rows: Iterable[Sequence[str]]) -> str:
    """A header, a ``|---|`` separator and the rows, one line each."""
    lines = [markdown_row(header), "|" + "---|" * len(header)]
    return "\n".join(lines + [markdown_row(r) for r in rows])


def marked_block(kind: str, table: str) -> str:
    """A table between the markers that `find_blocks` reads."""
    return f"<!-- measured:{kind} -->\n{table}\n{END_MARKER}"


def precision_rows(figures: Iterable[Figures]) -> List[Row]:
    """Rows in asset order as given, precisions in `PRECISIONS` order."""
    figures = list(figures)
    assets = list(dict.fromkeys(f.asset for f in figures))
    order = {p: i for i, p in enumerate(PRECISIONS)}
    figures.sort(key=lambda f: (assets.index(f.asset), order.get(f.precision, len(order))))
    return [precision_row(f) for f in figures]


def life_size_rows(figures: Iterable[Figures], asset: str = "Fox") -> List[Row]:
    """The life-size rows of one asset, precisions in `PRECISIONS` order."""
    order = {p: i for i, p in enumerate(PRECISIONS)}
    chosen = sorted((f for f in figures if f.asset == asset),
                    key=lambda f: order.get(f.precision, len(order)))
    return [life_size_row(f) for f in chosen]


@dataclass
class Block:
    """One marked table found in a markdown file.

    ``line`` is the 1-based line of the opening marker; ``rows`` the data rows'
    cells (header and separator rows left out).
    """

    path: Optional[Path]
    kind: str
    line: int
    rows: List[Row]

    def where(self) -> str:
        return f"{self.path or '<text>'}:{self.line} ({self.kind})"


def split_row(line: str) -> Row:
    """The stripped cells of a markdown table line (``\\|`` stays in its cell)."""
    text = line.strip()
    if text.startswith("|"):
        text = text[1:]
    if text.endswith("|") and not text.endswith("\\|"):
        text = text[:-1]
    return tuple(cell.strip() for cell in re.split(r"(?<!\\)\|", text))


def _is_separator(line: str) -> bool:
    cells = split_row(line)
    return line.strip().startswith("|") and all(_SEPARATOR_CELL.match(c) for c in cells)


def find_blocks(text: str, path: Optional[Path] = None) -> List[Block]:
    """Every marked table of a markdown text, in order.

    Between ``<!-- measured:KIND -->`` and ``<!-- /measured -->`` (each on a line
    of its own), the lines that start with ``|`` are table lines; a table line
    followed by a separator (``|---|``) is a header, and the separator itself is
    left out too.

    Raises
    ------
    ValueError
        A block is not closed, a block opens inside another, or a closing marker
        has no block.
    """
    blocks: List[Block] = []
    current: Optional[Block] = None
    lines: List[str] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        opened = _OPEN.match(line)
        if opened:
            if current is not None:
                raise ValueError(f"{path or '<text>'}:{number}: a measured block opens inside "
                                 f"the one opened on line {current.line}")
            current, lines = Block(path, opened.group(1), number, []), []
        elif line == END_MARKER:
            if current is None:
                raise ValueError(f"{path or '<text>'}:{number}: {END_MARKER} closes no block")
            table = [t for t in lines if t.startswith("|")]
            current.rows = [split_row(t) for i, t in enumerate(table)
                            if not _is_separator(t)
                            and not (i + 1 < len(table) and _is_separator(table[i + 1]))]
            blocks.append(current)
            current = None
        elif current is not None:
            lines.append(line)
    if current is not None:
        raise ValueError(f"{path or '<text>'}:{current.line}: measured block "
                         f"\"{current.kind}\" is not closed with {END_MARKER}")
    return blocks


def block_problems(block: Block, expected: Sequence[Row], complete: bool = False) -> List[str]:
    """What is wrong with a marked table against the freshly formatted rows.

    Every data row must equal an expected row cell for cell, no row may repeat,
    and no expected row may be missing: with ``complete``, none at all; without,
    none of the assets the block names (rows whose key cell, `KEY_COLUMN`, is that
    asset's; a kind without a key column is always complete). Order is not checked.

    Returns
    -------
    problems : list of str
        One sentence each; empty when the block is right.
    """
    if block.kind not in KEY_COLUMN:
        return [f"{block.where()}: unknown kind; known: {', '.join(KEY_COLUMN)}"]
    key = KEY_COLUMN[block.kind]
    wanted = set(map(tuple, expected))
    problems, seen = [], set()
    for row in block.rows:
        if row in seen:
            problems.append(f"{block.where()}: row repeated: {markdown_row(row)}")
        seen.add(row)
        if row not in wanted:
            prefix = 1 if key is None else 2  # the asset and precision cells
            near = [e for e in expected if tuple(e[:prefix]) == row[:prefix]]
            hint = f"; measured: {markdown_row(near[0])}" if near else ""
            problems.append(f"{block.where()}: row differs from the measurement: "
                            f"{markdown_row(row)}{hint}")
    if complete or key is None:
        required = list(expected)
    else:
        named = {row[key] for row in block.rows if len(row) > key}
        required = [e for e in expected if e[key] in named]
    for row in required:
        if tuple(row) not in seen:
            problems.append(f"{block.where()}: row missing: {markdown_row(row)}")
    if not block.rows:
        problems.append(f"{block.where()}: the block holds no data rows")
    return problems


def expected_rows(figures: Iterable[Figures]) -> Dict[str, List[Row]]:
    """Kind -> the rows a marked block of that kind holds."""
    figures = list(figures)
    return {PRECISION_KIND: precision_rows(figures), LIFE_SIZE_KIND: life_size_rows(figures)}
