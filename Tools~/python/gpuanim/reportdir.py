"""The --report folder: one sub-folder of pictures per bundle, and an index.html."""

import html
import os
import re
from pathlib import Path
from typing import Any, Dict, List, Optional, Set

from .errors import BundleError
from .rules import sanitize

# Marks an index.html as ours: a re-run may replace it, a foreign one is refused.
GENERATOR = "<meta name='generator' content='gpuanim-check'>"
_MARK = re.compile(rb"""<meta\s+name=["']generator["']\s+content=["']gpuanim-check["']""")
# How far into an index.html the mark is looked for.
MARK_WITHIN = 4096
# What the page says in place of the lit picture (pictures.lit_sheet) for a bundle without normals.
NO_LIT_PICTURE = ("No lit picture: this bundle stores no normals. Bake it with normals (job key "
                  "\"normals\": true, or the bake window's Normals option) for one.")


def check_report_folder(root: Path) -> Optional[BundleError]:
    """Why ``--report root`` must not be written, or None when it may.

    A new folder, or an existing one without ``index.html``, or with an
    ``index.html`` gpuanim-check wrote (it carries `GENERATOR`), may be
    written; any other ``index.html`` is someone else's and is not replaced.
    """
    root = Path(root)
    index = root / "index.html"
    if not root.is_dir() or not os.path.lexists(index):
        return None  # a new folder (or a file there, which mkdir reports)
    advice = ("nothing was written; choose a new or empty --report folder, or remove the "
              "file")
    if index.is_symlink() or not index.is_file():
        return BundleError(index, f"is not a gpuanim-check report page (it is a "
                                  f"{'link' if index.is_symlink() else 'folder'}); {advice}")
    try:
        with open(index, "rb") as f:
            head = f.read(MARK_WITHIN)
    except OSError as e:
        return BundleError(index, f"cannot be read ({e.strerror or e}) to tell whether "
                                  f"gpuanim-check wrote it; {advice}")
    if not _MARK.search(head):
        return BundleError(index, f"was not written by gpuanim-check; {advice}")
    return None


def bundle_folder(root: Path, bundle: Path, used: Set[str]) -> Path:
    """A sub-folder of ``root`` for a bundle, named after its folder, unique in ``used``."""
    base = sanitize(Path(bundle).resolve().name if Path(bundle).name else "bundle")
    name, n = base, 2
    while name.lower() in used:
        name, n = f"{base}-{n}", n + 1
    used.add(name.lower())
    return Path(root) / name


def write_index(root: Path, bundles: List[Dict[str, Any]], summary: str) -> Path:
    """Write ``root/index.html``: the summary, then each bundle's verdict, causes and pictures.

    Parameters
    ----------
    bundles : list of dict
        As `gpuanim.report.report_dict` returns (or ``{"path", "error"}`` for an
        unusable bundle), with ``pictures`` paths relative to ``root``.
    summary : str
        The command's summary line.
    """
    e = html.escape
    parts = ["<!doctype html><meta charset='utf-8'>" + GENERATOR +
             "<title>gpuanim-check report</title>",
             "<style>body{font:14px sans-serif;margin:20px}img{max-width:100%;border:1px solid "
             "#ccc;margin:4px 0}.pass{color:#14823c}.fail{color:#c81e1e}li{margin:3px 0}"
             "</style>", f"<h1>gpuanim-check</h1><p>{e(summary)}</p>"]
    for b in bundles:
        if "error" in b:
            parts.append(f"<h2 class='fail'>unusable: {e(b['path'])}</h2><p>{e(b['error'])}</p>")
            continue
        css = "pass" if b["passed"] else "fail"
        parts.append(f"<h2 class='{css}'>{e(b['name'])}: {b['status']}</h2>"
                     f"<p>{e(b['path'])}: {e(b['precision'])}, {e(b['layout'])}, "
                     f"{b['vertexCount']} vertices</p><ul>")
        for d in b["diagnoses"]:
            verdict = "likely cause" if d["explained"] else "possible cause"
            parts.append(f"<li><b>{verdict}: {e(d['title'])}</b> ({e(', '.join(d['clips']))}): "
                         f"{e(d['text'])}; RMS error {d['stepsBefore']:.3g} &rarr; "
                         f"{d['stepsAfter']:.3g} steps. <i>Fix: {e(d['advice'])}</i></li>")
        for c in b["clips"]:
            n = c.get("normals")
            if n is None:
                continue
            w = n["worst"]
            verdict = "within" if n["passed"] else "beyond"
            causes = "".join(f"; likely cause: {e(x['title'])}. <i>Fix: {e(x['advice'])}</i>"
                             for x in n["causes"])
            parts.append(f"<li class='{'' if n['passed'] else 'fail'}'>normals of "
                         f"{e(c['name'])}: largest angle {w['angle']:.4g}&deg; at frame "
                         f"{w['frame']}, vertex {w['vertex']} ({e(w['file'])}), {verdict} the "
                         f"bound {n['bound']:g}&deg; + {n['slack']:g}&deg;{causes}</li>")
        for f in b["findings"]:
            kind = "spec" if f["severity"] == "fail" else "note"
            parts.append(f"<li class='{'fail' if kind == 'spec' else ''}'>{kind} "
                         f"[{e(f['rule'])}]: {e(f['message'])}</li>")
        parts.append("</ul>")
        parts += [f"<div><img src='{e(p)}' alt='{e(p)}'></div>" for p in b.get("pictures", [])]
        if "pictures" in b and "normals" not in b:
            parts.append(f"<p class='nolit'>{e(NO_LIT_PICTURE)}</p>")
    path = Path(root) / "index.html"
    # Through a temporary file: a failed write (a full disk) leaves the old page
    # or none, never a half one that a re-run would take for someone else's.
    partial = path.with_name(".index.html.partial")
    try:
        partial.write_text("\n".join(parts) + "\n", encoding="utf-8")
        os.replace(partial, path)
    except OSError as e:
        try:
            partial.unlink(missing_ok=True)
        except OSError:
            pass
        raise OSError(e.errno, e.strerror or str(e), str(path)) from e
    return path
