"""The --report folder: one sub-folder of pictures per bundle, and an index.html."""

import html
from pathlib import Path
from typing import Any, Dict, List, Set

from .rules import sanitize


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
    parts = ["<!doctype html><meta charset='utf-8'><title>gpuanim-check report</title>",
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
        for f in b["findings"]:
            kind = "spec" if f["severity"] == "fail" else "note"
            parts.append(f"<li class='{'fail' if kind == 'spec' else ''}'>{kind} "
                         f"[{e(f['rule'])}]: {e(f['message'])}</li>")
        parts.append("</ul>")
        parts += [f"<div><img src='{e(p)}' alt='{e(p)}'></div>" for p in b.get("pictures", [])]
    path = Path(root) / "index.html"
    path.write_text("\n".join(parts) + "\n", encoding="utf-8")
    return path
