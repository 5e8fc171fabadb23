"""Encode throughput: the C# core against numpy doing the same encode, in one run.

Both encode the same synthetic animation (VERTICES x FRAMES, default 10000 x 256) into
atlas texel data for every precision mode and report vertex-frames per second; the ratio
is core / numpy. A benchmark, not a test: it prints figures and asserts nothing.

Usage::

    .venv/bin/python "Tools~/Bench/bench_encode.py" [VERTICES FRAMES]
"""
import os
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BENCH = os.path.join(ROOT, ".build", "bin", "gpuanim-bench-encode")


def frames(vertices, count):
    """The synthetic animation EncodeBench.cs makes: (frames, vertices, 3) float32."""
    i = np.arange(3 * vertices, dtype=np.float64)
    f = np.arange(count, dtype=np.float64)[:, None]
    return (np.sin(0.001 * i + 0.05 * f) * 50.0).astype(np.float32).reshape(count, vertices, 3)


def encode(positions, precision):
    """Texel data of a one-clip atlas, like PositionEncoder: list of uint8 / float16 arrays."""
    if precision == "half":
        rgba = np.ones(positions.shape[:2] + (4,), np.float16)
        rgba[..., :3] = positions
        return [rgba]
    lo, hi = positions.min(axis=(0, 1)).astype(np.float64), positions.max(axis=(0, 1)).astype(np.float64)
    size = hi - lo
    if precision == "rgb24":
        s = size.max()
        offset, scale = (lo + hi) / 2 - 0.5 * s, np.full(3, s)
    else:
        offset, scale = lo, size
    levels = 65535 if precision == "rgb24x2" else 255
    safe = np.where(scale > 0, scale, 1.0)
    t = np.clip((positions - offset.astype(np.float32)) / safe.astype(np.float32), 0.0, 1.0)
    q = np.minimum(np.floor(t * levels + 0.5), levels)
    if precision == "rgb24x2":
        q = q.astype(np.uint16)
        return [(q >> 8).astype(np.uint8), (q & 255).astype(np.uint8)]
    return [q.astype(np.uint8)]


def best_of(runs, fn):
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def main(argv):
    vertices, count = (int(argv[0]), int(argv[1])) if len(argv) == 2 else (10000, 256)
    if not os.path.exists(BENCH):
        sys.exit("bench_encode: %s is missing; run bash .ci/setup first" % BENCH)
    out = subprocess.run([BENCH, str(vertices), str(count)], check=True, capture_output=True, text=True).stdout
    core = {line.split()[0]: float(line.split()[3]) for line in out.splitlines() if line.strip()}
    positions = frames(vertices, count)
    print("encode throughput, %d vertices x %d frames (vertex-frames per second)" % (vertices, count))
    print("%-11s %14s %14s %8s" % ("precision", "C# core", "numpy", "ratio"))
    for precision in ("rgb24", "rgb24-axis", "rgb24x2", "half"):
        encode(positions, precision)
        seconds = best_of(3, lambda: encode(positions, precision))
        numpy_rate = vertices * count / seconds
        print("%-11s %14.3g %14.3g %8.2f" % (precision, core[precision], numpy_rate, core[precision] / numpy_rate))


if __name__ == "__main__":
    main(sys.argv[1:])
