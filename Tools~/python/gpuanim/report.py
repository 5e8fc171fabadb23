"""Present a BundleReport: a text table, or a JSON-ready dict."""

import math
from typing import Any, Dict, List

from .check import BundleReport, ClipReport

COLUMNS = ("clip", "frames", "max error", "mean error", "max steps", "bound", "result")


def format_table(report: BundleReport) -> str:
    """The report as a text table: a header line, one row per clip, a summary."""
    m = report.manifest
    lines = [f"bundle {m.name} ({report.path}): precision {m.precision}, "
             f"layout {m.layout}, {m.vertex_count} vertices, {len(m.clips)} clip(s)"]
    rows = [COLUMNS] + [_row(c) for c in report.clips]
    widths = [max(len(r[i]) for r in rows) for i in range(len(COLUMNS))]
    for row in rows:
        cells = [row[0].ljust(widths[0])]
        cells += [cell.rjust(w) for cell, w in zip(row[1:-1], widths[1:-1])]
        lines.append("  ".join(cells + [row[-1]]))
    passed = sum(c.passed for c in report.clips)
    allowance = report.clips[0].allowance if report.clips else 0.0
    lines.append(f"{'PASS' if report.passed else 'FAIL'}: {passed} of {len(report.clips)} "
                 f"clip(s) within bound + noise allowance {allowance:.3e}")
    return "\n".join(lines)


def _row(clip: ClipReport) -> List[str]:
    return [clip.name, str(clip.frames), f"{clip.max_error.max():.3e}",
            f"{clip.mean_error.mean():.3e}", f"{clip.max_steps:.3f}",
            f"{clip.bound:.3e}", "PASS" if clip.passed else "FAIL"]


def report_dict(report: BundleReport) -> Dict[str, Any]:
    """The report as plain JSON types; non-finite numbers become null."""
    m = report.manifest
    return {"path": str(report.path), "name": m.name, "precision": m.precision,
            "layout": m.layout, "vertexCount": m.vertex_count, "passed": report.passed,
            "clips": [_clip_dict(c) for c in report.clips]}


def _clip_dict(clip: ClipReport) -> Dict[str, Any]:
    return {"name": clip.name, "frames": clip.frames, "passed": clip.passed,
            "maxError": _numbers(clip.max_error), "meanError": _numbers(clip.mean_error),
            "maxSteps": _number(clip.max_steps), "bound": _number(clip.bound),
            "allowance": _number(clip.allowance),
            "worst": dict(zip(("frame", "vertex", "axis"), clip.worst)),
            "frameMaxError": _numbers(clip.frame_max_error)}


def _numbers(values) -> List[Any]:
    return [_number(v) for v in values]


def _number(value) -> Any:
    value = float(value)
    return value if math.isfinite(value) else None
