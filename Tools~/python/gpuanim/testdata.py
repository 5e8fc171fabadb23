"""Bake jobs from Blender-evaluated animations: OBJ frame folders and a job file.

The test assets (``../shared/testdata/<asset>``) hold ``info.json`` and, per clip,
``<clip>.npz`` with ``positions`` (frames, vertices, 3) float32 sampled over
``[0, length]`` both ends included, ``normals`` of the same shape (unit vertex normals
of each frame) and ``faces`` (triangles, 3). This module writes them in the form
``gpuanim-bake`` reads: by default positions only (``v`` and ``f a b c`` lines);
with normals, a ``vn`` line per vertex as well, ``f a//a b//b c//c`` faces and the
job key ``"normals": true`` (bundle-format.md, "OBJ frames").

Usage::

    python -m gpuanim.testdata ../shared/testdata/Fox /tmp/work --precision rgb24 --layout atlas
    python -m gpuanim.testdata ../shared/testdata/Fox /tmp/work --normals   # with vn lines
    # prints the job file's path; then: gpuanim-bake JOB --out BUNDLE
"""
import argparse
import json
import subprocess
from pathlib import Path
from typing import List, Optional, Union

import numpy as np

from .manifest import LAYOUTS, PRECISIONS

# A clip loops when its last frame is its first again, within this fraction of its
# bounding box's largest extent: the data's evaluators agree within 4e-4 of the box
# between keyframes, and a clip that does not loop ends several percent away.
LOOP_MATCH = 1e-3


def write_obj(path: Path, vertices: np.ndarray, faces: Optional[np.ndarray] = None,
              normals: Optional[np.ndarray] = None) -> None:
    """An OBJ with float32-exact ``v`` lines and 1-based ``f`` lines.

    Parameters
    ----------
    vertices : (n, 3) float
    faces : (m, 3) int, optional
    normals : (n, 3) float, optional
        One per vertex: float32-exact ``vn`` lines after the ``v`` lines, and the
        faces written ``f a//a b//b c//c`` (each corner's normal is its vertex's).
    """
    lines = ["v %.9g %.9g %.9g" % tuple(v) for v in np.asarray(vertices, np.float32)]
    if normals is not None:
        lines += ["vn %.9g %.9g %.9g" % tuple(n) for n in np.asarray(normals, np.float32)]
    if faces is not None:
        corner = "%d//%d" if normals is not None else "%d"
        lines += [" ".join(["f"] + [corner % ((i + 1,) * corner.count("%d")) for i in f])
                  for f in faces]
    Path(path).write_text("\n".join(lines) + "\n")


def load_clips(asset_dir: Path, normals: bool = False) -> List[dict]:
    """The clips of an asset folder, in ``info.json`` order.

    Returns dicts with ``name``, ``length`` (seconds), ``loop``, ``positions``
    (frames, vertices, 3) float32 and ``faces``; with ``normals``, also
    ``normals`` (frames, vertices, 3) float32 from the npz. A looping clip drops
    its last frame, so its frames cover ``[0, length)`` as the bundle spec wants.
    """
    asset_dir = Path(asset_dir)
    info = json.loads((asset_dir / "info.json").read_text())
    clips = []
    for entry in info["clips"]:
        data = np.load(asset_dir / entry["file"])
        positions, faces = data["positions"], data["faces"]
        size = float((positions.max(axis=(0, 1)) - positions.min(axis=(0, 1))).max())
        loop = len(positions) > 1 and bool(np.abs(positions[0] - positions[-1]).max() <= LOOP_MATCH * size)
        if loop:
            positions = positions[:-1]
        clip = {"name": entry["name"], "length": float(entry["length"]), "loop": loop,
                "positions": positions, "faces": faces}
        if normals:
            clip["normals"] = data["normals"][:len(positions)]
        clips.append(clip)
    return clips


def write_frames(asset_dir: Path, root: Path, clips: Optional[List[dict]] = None,
                 normals: bool = False) -> List[dict]:
    """Writes every clip's frames to ``root/frames/<asset>/<clip>/0000.obj ...``.

    ``normals``: with a ``vn`` line per vertex (the clips' ``normals``; `load_clips`
    with normals), in ``root/frames-normals/...`` so both kinds of frames can sit
    under one root. Returns the job's clip entries, with ``frames`` relative to ``root``.
    """
    asset_dir, root = Path(asset_dir), Path(root)
    entries = []
    for clip in clips if clips is not None else load_clips(asset_dir, normals):
        if normals and "normals" not in clip:
            raise ValueError(f"clip {clip['name']!r} has no normals: load it with "
                             "load_clips(asset, normals=True)")
        folder = root / ("frames-normals" if normals else "frames") / asset_dir.name / clip["name"]
        folder.mkdir(parents=True, exist_ok=True)
        for f, frame in enumerate(clip["positions"]):
            write_obj(folder / ("%04d.obj" % f), frame, clip["faces"],
                      clip["normals"][f] if normals else None)
        entries.append({"name": clip["name"], "length": clip["length"], "loop": clip["loop"],
                        "frames": folder.relative_to(root).as_posix()})
    return entries


def write_job(root: Path, name: str, entries: List[dict], precision: str = "rgb24",
              layout: str = "atlas", max_width: int = 2048,
              normals: Union[bool, str, None] = None) -> Path:
    """Writes ``root/<name>.<precision>.<layout>.<max_width>.job.json`` and returns its path.

    ``normals``: the job key ``"normals"`` (true for the default encoding, or an
    encoding's name), written only when given, with ``.normals`` (or ``.<encoding>``)
    before ``.job.json``; the frames must then have ``vn`` lines (`write_frames`).
    """
    stem = "%s.%s.%s.%d" % (name, precision, layout, max_width)
    job = {"name": name, "precision": precision, "layout": layout, "maxWidth": max_width}
    if normals not in (None, False):
        stem += ".normals" if normals is True else "." + str(normals)
        job["normals"] = normals
    path = Path(root) / (stem + ".job.json")
    job["clips"] = entries
    path.write_text(json.dumps(job, indent=1))
    return path


def bake(tool: Path, job: Path, out: Path) -> Path:
    """Runs gpuanim-bake (``tool``) on ``job`` into ``out`` (its parent is created) and returns
    ``out``; raises RuntimeError with the command's error output when it fails."""
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    result = subprocess.run([str(tool), str(job), "--out", str(out)], capture_output=True, text=True, timeout=300)
    if result.returncode != 0:
        raise RuntimeError(f"gpuanim-bake failed on {job}:\n{result.stderr}")
    return Path(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m gpuanim.testdata",
                                     description="Write a bake job (OBJ frames + job file) for a test asset.")
    parser.add_argument("asset", type=Path, help="asset folder with info.json and <clip>.npz")
    parser.add_argument("root", type=Path, help="folder for the frames and the job file")
    parser.add_argument("--precision", default="rgb24", choices=PRECISIONS)
    parser.add_argument("--layout", default="atlas", choices=LAYOUTS)
    parser.add_argument("--max-width", type=int, default=2048)
    parser.add_argument("--normals", nargs="?", const=True, default=None, metavar="ENCODING",
                        help="write a vn line per vertex from the npz normals and the job key "
                             "\"normals\" (true, or ENCODING when given, e.g. oct24)")
    args = parser.parse_args(argv)
    if not (args.asset / "info.json").is_file():
        parser.exit(2, "gpuanim.testdata: error: %s: no info.json; pass an asset folder of the test data\n" % args.asset)
    args.root.mkdir(parents=True, exist_ok=True)
    entries = write_frames(args.asset, args.root, normals=args.normals is not None)
    print(write_job(args.root, args.asset.name, entries, args.precision, args.layout, args.max_width,
                    args.normals))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
