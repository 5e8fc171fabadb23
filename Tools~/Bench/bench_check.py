"""Check time of gpuanim-check on one big bundle, with a breakdown.

Builds a bundle of VERTICES x FRAMES (default 10000 x 256: a 100 x 100 grid
waving, rgb24, atlas, so 5 rows a frame at maxWidth 2048) in a temporary
folder, with the offline baker when it is built (.build/bin/gpuanim-bake) and
else with the tests' spec encoder; then times the whole check and its parts:
reading the reference OBJs (fast path, and trimesh for comparison), loading
the maps, decoding and comparing (a chunk of frames at a time, as the check
does), the spec rules (the far-vertex rule apart), the diagnosis of a broken
copy (its map converted as sRGB) and the report pictures. A benchmark, not a
test: it prints figures and asserts nothing. For the check's peak memory see
bench_check_memory.py.

Usage::

    .venv/bin/python "Tools~/Bench/bench_check.py" [VERTICES FRAMES]
"""
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
PYTHON = ROOT / "Tools~" / "python"
sys.path[:0] = [str(PYTHON), str(PYTHON / "tests")]
BAKE = ROOT / ".build" / "bin" / "gpuanim-bake"

from gpuanim.check import check_bundle, compare  # noqa: E402
from gpuanim.clipdata import ClipData  # noqa: E402
from gpuanim.manifest import load_manifest  # noqa: E402
from gpuanim.maps import load_maps  # noqa: E402
from gpuanim.pictures import write_pictures  # noqa: E402
from gpuanim.reference import _trimesh_vertices, load_reference  # noqa: E402
from gpuanim.rules import (ReferenceBounds, far_vertex_rules, manifest_rules,  # noqa: E402
                           map_rules, reference_rules)
from gpuanim.testdata import write_obj  # noqa: E402


def animation(vertices: int, frames: int):
    """A square-ish grid waving: positions (frames, vertices, 3) float32, faces (m, 3)."""
    side = int(np.ceil(np.sqrt(vertices)))
    i = np.arange(vertices)
    x, z = (i % side).astype(np.float64), (i // side).astype(np.float64)
    t = np.arange(frames)[:, None] * (2 * np.pi / frames)
    y = 5.0 * np.sin(0.15 * x + t) * np.cos(0.1 * z - 2 * t)
    positions = np.stack([np.broadcast_to(x, y.shape), y, np.broadcast_to(z, y.shape)], axis=2)
    grid = np.arange(side * side).reshape(side, side)
    a, b = grid[:-1, :-1].ravel(), grid[:-1, 1:].ravel()
    c, d = grid[1:, :-1].ravel(), grid[1:, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([b, d, c], 1)])
    return positions.astype(np.float32), faces[np.all(faces < vertices, axis=1)]


def build(folder: Path, vertices: int, frames: int) -> str:
    """Writes the bundle at folder/bundle; returns which encoder made it."""
    positions, faces = animation(vertices, frames)
    if BAKE.is_file():
        source = folder / "frames" / "Wave"
        source.mkdir(parents=True)
        for f, frame in enumerate(positions):
            write_obj(source / ("%04d.obj" % f), frame, faces)
        job = folder / "bench.job.json"
        job.write_text(json.dumps({"name": "Bench", "precision": "rgb24", "layout": "atlas",
                                   "clips": [{"name": "Wave", "length": frames / 60.0,
                                              "loop": True, "frames": "frames/Wave"}]}))
        subprocess.run([str(BAKE), str(job), "--out", str(folder / "bundle")], check=True,
                       capture_output=True)
        return "gpuanim-bake"
    from bundle_factory import make_bundle
    make_bundle(folder / "bundle", {"Wave": positions}, "rgb24", "atlas", faces=faces)
    return "tests/bundle_factory.py (gpuanim-bake not built)"


def timed(fn, runs=2):
    best, result = float("inf"), None
    for _ in range(runs):
        start = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - start)
    return best, result


def main(argv):
    vertices, frames = (int(argv[0]), int(argv[1])) if len(argv) == 2 else (10000, 256)
    work = Path(tempfile.mkdtemp(prefix="gpuanim-bench-check."))
    try:
        made_by = build(work, vertices, frames)
        bundle = work / "bundle"
        whole, report = timed(lambda: check_bundle(bundle))
        m = load_manifest(bundle)
        rows = [("check_bundle, whole", whole)]
        t_maps, maps = timed(lambda: load_maps(m))
        t_ref, refs = timed(lambda: [load_reference(m, c) for c in m.clips])
        folder = bundle / m.clips[0].reference
        t_trimesh, _ = timed(lambda: [_trimesh_vertices(p) for p in sorted(folder.glob("*.obj"))],
                             runs=1)
        def fresh():  # ClipData caches its decode: a new one for every run
            return [ClipData(m, maps, c, r) for c, r in zip(m.clips, refs)]

        def bounds():
            found = ReferenceBounds()
            for r in refs:
                found.add(r)
            return found
        # The check decodes a chunk of frames at a time: so does this.
        t_decode, _ = timed(lambda: [part.decoded for d in fresh() for part in d.chunks()])
        t_compare = timed(lambda: [compare(d) for d in fresh()])[0] - t_decode
        t_rules, _ = timed(lambda: manifest_rules(m) + map_rules(m, maps) +
                           reference_rules(m, bounds()))
        t_far, _ = timed(lambda: [far_vertex_rules(m, c, r) for c, r in zip(m.clips, refs)])
        rows += [("  load maps (PNG)", t_maps), ("  load reference OBJs (fast path)", t_ref),
                 ("  decode", t_decode), ("  compare (after decode)", t_compare),
                 ("  spec rules (bounds from the frames)", t_rules),
                 ("  far-vertex rule", t_far),
                 ("reference OBJs through trimesh instead", t_trimesh)]
        broken = work / "srgb"
        shutil.copytree(bundle, broken)
        from breakers import srgb_map
        from bundle_factory import FakeBundle
        srgb_map(FakeBundle(broken, {}, {}))
        t_broken, failed = timed(lambda: check_bundle(broken))
        causes = [d.cause for c in failed.clips for d in c.diagnoses]
        rows += [(f"check_bundle, broken copy (diagnosed: {', '.join(causes) or 'nothing'})",
                  t_broken), ("  of which diagnosis (broken - whole)", t_broken - whole)]
        t_pictures, written = timed(lambda: write_pictures(report, work / "report"))
        rows.append((f"report pictures ({len(written)} files)", t_pictures))
        print(f"gpuanim-check, {vertices} vertices x {frames} frames, best of 2 runs "
              f"({m.maps[0].width} x {m.maps[0].height} texels, {m.precision}, made by {made_by}, "
              f"passed: {report.passed})")
        for label, seconds in rows:
            print(f"{label:<62} {seconds:8.3f} s")
        share = t_ref / whole
        print(f"reference OBJ loading is {100 * share:.0f}% of the check; through trimesh it "
              f"would take {t_trimesh:.2f} s ({t_trimesh / t_ref:.1f}x the fast path)")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main(sys.argv[1:])
