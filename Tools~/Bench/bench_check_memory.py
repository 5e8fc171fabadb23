"""Peak memory and wall time of gpuanim-check on one big bundle.

Generates a bundle of VERTICES x FRAMES (default 70,000 x 200, one clip: a grid
waving, rgb24, atlas, maxWidth 2048, so 35 rows a frame and a 2000 x 7000 map):
writes the frames as OBJ files and bakes them with the offline command
(.build/bin/gpuanim-bake; the tests' spec encoder only when it is not built),
then runs ``python -m gpuanim BUNDLE -q`` in a child process and prints its
peak RSS (``ru_maxrss`` of that process alone, from ``os.wait4``; a small
process in between starts it, so that this one's memory is not counted) and
wall time, beside the recorded figures of the checker before it held one clip
at a time (commit a9f4810).

The frames and the bundle are cached in the ``--work`` folder (kept, and reused
when they were made with the same size); without ``--work`` a temporary folder
is used and removed at the end. ``--broken`` also checks a copy whose map
was converted as sRGB (every frame fails, and is diagnosed). ``--old-tree DIR``
re-measures the old figures live: DIR (or DIR/Tools~/python) holds the old
``gpuanim`` package, e.g.::

    mkdir -p /tmp/old && git -C REPO archive a9f4810 "Tools~/python" | tar -x -C /tmp/old
    .venv/bin/python "Tools~/Bench/bench_check_memory.py" --work /tmp/mem --old-tree /tmp/old

A benchmark, not a test: it prints figures and asserts nothing (it exits 1
when a check exits otherwise than expected: 0, or 1 for the broken copy).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
PYTHON = ROOT / "Tools~" / "python"
BAKE = ROOT / ".build" / "bin" / "gpuanim-bake"

# The old figures, as recorded: commit a9f4810 (every clip's reference loaded up
# front as float64, several float64 (frames, vertexCount, 3) arrays per clip),
# measured by this script on 2026-12-15 on the default bundle (70,000 x 200, baked
# by gpuanim-bake), on a 2-core, 23 GB machine shared with other work: peak RSS the
# same in every run, wall time the median of 3 runs (14.4 to 15.3 s) and the lower
# of 2 runs for the broken copy (16.1, 16.4 s). Re-measure them with --old-tree.
RECORDED_OLD = [
    {"commit": "a9f4810", "date": "2026-12-15", "what": "", "vertices": 70000, "frames": 200,
     "peak_rss_mib": 2381, "wall_s": 14.8},
    {"commit": "a9f4810", "date": "2026-12-15", "what": ", sRGB-broken copy", "vertices": 70000,
     "frames": 200, "peak_rss_mib": 2381, "wall_s": 16.1},
]


def animation_frame(vertices: int, frame: int, frames: int) -> np.ndarray:
    """One frame of a square-ish grid waving: (vertices, 3) float32."""
    side = int(np.ceil(np.sqrt(vertices)))
    i = np.arange(vertices)
    x, z = (i % side).astype(np.float64), (i // side).astype(np.float64)
    t = frame * (2 * np.pi / frames)
    y = 5.0 * np.sin(0.15 * x + t) * np.cos(0.1 * z - 2 * t)
    return np.stack([x, y, z], axis=1).astype(np.float32)


def write_obj(path: Path, vertices: np.ndarray) -> None:
    """``v`` lines with float32-exact (round-tripping) coordinates."""
    text = "".join("v %.9g %.9g %.9g\n" % (a, b, c)
                   for a, b, c in vertices.astype(np.float32).tolist())
    path.write_text(text)


def build(work: Path, vertices: int, frames: int, max_width: int) -> tuple:
    """The bundle folder in ``work`` (made when missing) and what made it."""
    stamp = {"vertices": vertices, "frames": frames, "maxWidth": max_width,
             "precision": "rgb24", "layout": "atlas", "baked": BAKE.is_file()}
    bundle, stamp_file = work / "bundle", work / "stamp.json"
    made_by = "gpuanim-bake" if BAKE.is_file() else \
        "tests/bundle_factory.py (gpuanim-bake not built)"
    if stamp_file.is_file() and json.loads(stamp_file.read_text()) == stamp and \
            (bundle / "manifest.json").is_file():
        return bundle, made_by + ", cached"
    shutil.rmtree(bundle, ignore_errors=True)
    shutil.rmtree(work / "broken", ignore_errors=True)  # a copy of the old bundle
    stamp_file.unlink(missing_ok=True)
    start = time.perf_counter()
    if BAKE.is_file():
        source = work / "frames" / "Wave"
        shutil.rmtree(source, ignore_errors=True)
        source.mkdir(parents=True)
        for f in range(frames):
            write_obj(source / ("%04d.obj" % f), animation_frame(vertices, f, frames))
        job = work / "memory.job.json"
        job.write_text(json.dumps({"name": "Memory", "precision": "rgb24", "layout": "atlas",
                                   "maxWidth": max_width, "maxHeight": 16384,
                                   "clips": [{"name": "Wave", "length": frames / 60.0,
                                              "loop": True, "frames": "frames/Wave"}]}))
        result = subprocess.run([str(BAKE), str(job), "--out", str(bundle)],
                                capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit(f"bench_check_memory: gpuanim-bake failed:\n{result.stdout}{result.stderr}")
        shutil.rmtree(source, ignore_errors=True)  # the bundle holds copies of the frames
    else:
        sys.path[:0] = [str(PYTHON), str(PYTHON / "tests")]
        from bundle_factory import make_bundle
        positions = np.stack([animation_frame(vertices, f, frames) for f in range(frames)])
        make_bundle(bundle, {"Wave": positions}, "rgb24", "atlas", max_width=max_width,
                    name="Memory")
    stamp_file.write_text(json.dumps(stamp))
    print(f"made the bundle in {time.perf_counter() - start:.1f} s ({made_by})")
    return bundle, made_by


def broken_copy(work: Path, bundle: Path) -> Path:
    """A copy of the bundle (reference files hard-linked) with its map converted as sRGB."""
    broken, done = work / "broken", work / "broken" / "made.txt"
    if done.is_file():
        return broken  # build() removes it with the bundle it was copied from
    shutil.rmtree(broken, ignore_errors=True)
    shutil.copytree(bundle, broken, copy_function=_link_or_copy)
    from PIL import Image
    b = np.arange(256) / 255.0  # each byte read as sRGB, written back as linear
    to_linear = np.round(255.0 * np.where(b <= 0.04045, b / 12.92,
                                          ((b + 0.055) / 1.055) ** 2.4)).astype(np.uint8)
    for path in broken.glob("*.png"):
        texels = to_linear[np.asarray(Image.open(path))]
        path.unlink()  # a link to the good bundle's file: write a new one
        Image.fromarray(texels, "RGB").save(path)
    done.write_text("the map converted as sRGB-to-linear; reference files linked\n")
    return broken


def _link_or_copy(source, target):
    try:
        os.link(source, target)
    except OSError:
        shutil.copy2(source, target)


# Runs the check and reports its peak. A separate small process starts it: a child
# spawned from this one (vfork) would report this process's own peak as its start.
_MEASURE = """
import json, os, subprocess, sys, time
start = time.perf_counter()
child = subprocess.Popen(sys.argv[1:], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
output = child.stdout.read().decode(errors="replace")
_, status, usage = os.wait4(child.pid, 0)
print(json.dumps({"peak_rss_mib": usage.ru_maxrss / 1024.0, "wall_s": time.perf_counter() - start,
                  "exit": os.waitstatus_to_exitcode(status), "output": output.strip()}))
"""


def measure(tree: Path, bundle: Path) -> dict:
    """Runs ``python -m gpuanim BUNDLE -q`` with ``tree`` first on the path; its peak RSS
    (``ru_maxrss`` of that process alone, from ``os.wait4``), wall time, exit and output."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    result = subprocess.run([sys.executable, "-c", _MEASURE, sys.executable, "-m", "gpuanim",
                             str(bundle), "-q"], env=env, cwd=str(tree), capture_output=True,
                            text=True, check=True)
    return json.loads(result.stdout)


def _figures(figures: dict, vertex_frames: int) -> str:
    mib = figures["peak_rss_mib"]
    return (f"peak RSS {mib:6.0f} MiB  wall {figures['wall_s']:5.1f} s  "
            f"({mib * 2**20 / vertex_frames:3.0f} bytes a vertex-frame)")


def python_tree(folder: Path) -> Path:
    """The folder holding a ``gpuanim`` package: ``folder`` or its Tools~/python."""
    for candidate in (folder, folder / "Tools~" / "python"):
        if (candidate / "gpuanim" / "__init__.py").is_file():
            return candidate
    sys.exit(f"bench_check_memory: {folder} holds no gpuanim package (nor Tools~/python/gpuanim)")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vertices", type=int, default=70000)
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--max-width", type=int, default=2048)
    parser.add_argument("--work", type=Path, help="folder that caches the frames and the bundle "
                        "(kept); default: a temporary folder, removed at the end")
    parser.add_argument("--broken", action="store_true",
                        help="also check a copy with its map converted as sRGB (fails, diagnosed)")
    parser.add_argument("--old-tree", type=Path,
                        help="a folder with the old gpuanim package, to re-measure it live")
    args = parser.parse_args(argv)
    work = args.work or Path(tempfile.mkdtemp(prefix="gpuanim-bench-memory."))
    work.mkdir(parents=True, exist_ok=True)
    try:
        bundle, made_by = build(work, args.vertices, args.frames, args.max_width)
        manifest = json.loads((bundle / "manifest.json").read_text())
        map_set = manifest["maps"][0]
        vertex_frames = args.vertices * args.frames
        print(f"gpuanim-check, {args.vertices} vertices x {args.frames} frames, one clip "
              f"({map_set['width']} x {map_set['height']} texels, "
              f"{manifest['clips'][0]['rowsPerFrame']} rows a frame, {manifest['precision']}, "
              f"made by {made_by})")
        runs = [("this tree", python_tree(PYTHON), bundle, 0)]
        if args.old_tree:
            runs.append(("old tree " + str(args.old_tree), python_tree(args.old_tree), bundle, 0))
        if args.broken:
            broken = broken_copy(work, bundle)
            runs += [(label + ", sRGB-broken copy", tree, broken, 1)
                     for label, tree, _, _ in list(runs)]
        failed = False
        for label, tree, checked, expected in runs:
            figures = measure(tree, checked)
            failed = failed or figures["exit"] != expected
            summary = (figures["output"].splitlines() or ["(no output)"])[-1]
            print(f"{label:<52} {_figures(figures, vertex_frames)}  exit {figures['exit']}: "
                  f"{summary}")
            if figures["exit"] != expected:
                print(figures["output"])
        for old in RECORDED_OLD:
            if old["what"] and not args.broken:
                continue
            same = (old["vertices"], old["frames"]) == (args.vertices, args.frames)
            label = f"recorded at {old['commit']} on {old['date']}{old['what']}"
            print(f"{label:<52} {_figures(old, old['vertices'] * old['frames'])}  "
                  f"({old['vertices']} x {old['frames']}"
                  f"{'' if same else ', not the size of this run'}; --old-tree re-measures)")
        return 1 if failed else 0
    finally:
        if args.work is None:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
