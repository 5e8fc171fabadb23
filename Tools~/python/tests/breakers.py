"""Deliberately broken bundles, each with one known fault, made independently of the package.

Every function makes (or edits) a bundle of `random_clips` so that exactly
one thing is wrong, the way it goes wrong in practice.
"""

from pathlib import Path
from typing import Dict

import numpy as np
from PIL import Image

from bundle_factory import FakeBundle, make_bundle


def shuffled_vertices(folder: Path, clips: Dict[str, np.ndarray], rng, precision="rgb24",
                      **kw) -> FakeBundle:
    """Maps baked from a reordered mesh (a reimport), reference frames in the old order."""
    order = rng.permutation(next(iter(clips.values())).shape[1])
    return make_bundle(folder, {k: v[:, order] for k, v in clips.items()}, precision,
                       reference=clips, **kw)


def half_frame(folder: Path, clips: Dict[str, np.ndarray], precision="rgb24",
               **kw) -> FakeBundle:
    """Maps baked half a frame late: each frame the average of f and f + 1 (looping)."""
    late = {k: 0.5 * (v.astype(np.float64) + np.roll(v, -1, axis=0)) for k, v in clips.items()}
    return make_bundle(folder, late, precision, reference=clips, **kw)


def clipped(folder: Path, clips: Dict[str, np.ndarray], precision="rgb24-axis",
            shrink=0.15, **kw) -> FakeBundle:
    """Bounds too small (taken from part of the animation): values beyond them clip."""
    stacked = np.concatenate([c.reshape(-1, 3) for c in clips.values()])
    lo, hi = stacked.min(axis=0), stacked.max(axis=0)
    margin = shrink * (hi - lo)
    return make_bundle(folder, clips, precision, bounds=(lo + margin, hi - margin), **kw)


def srgb_map(bundle: FakeBundle, direction="to-linear") -> None:
    """Every PNG map colour-converted: read as sRGB and written back as linear (or back)."""
    for path in bundle.path.glob("*.png"):
        b = np.asarray(Image.open(path)).astype(np.float64) / 255.0
        if direction == "to-linear":
            v = np.where(b <= 0.04045, b / 12.92, ((b + 0.055) / 1.055) ** 2.4)
        else:
            v = np.where(b <= 0.0031308, 12.92 * b, 1.055 * b ** (1 / 2.4) - 0.055)
        Image.fromarray(np.round(v * 255.0).astype(np.uint8), "RGB").save(path)


def half_texel(bundle: FakeBundle, dx=1, dy=0) -> None:
    """Every PNG map resampled half a texel off: each texel the average with a neighbour.

    dx: +1 blends with the next column (x + 1), dy: +1 with the next texel row
    (y + 1, which is the PNG row above); both: the four texels bilinear filtering
    at a texel corner averages. Edges clamp.
    """
    for path in bundle.path.glob("*.png"):
        texels = np.asarray(Image.open(path)).astype(np.int64)[::-1]  # texel order
        h, w = texels.shape[:2]
        ys = [np.arange(h)] + ([np.clip(np.arange(h) + dy, 0, h - 1)] if dy else [])
        xs = [np.arange(w)] + ([np.clip(np.arange(w) + dx, 0, w - 1)] if dx else [])
        taps = [texels[y][:, x] for y in ys for x in xs]
        blended = (sum(taps) + len(taps) // 2) // len(taps)
        Image.fromarray(blended[::-1].astype(np.uint8), "RGB").save(path)


def wrong_scale(bundle: FakeBundle, factor=1.01) -> None:
    """The manifest's sampler scale off by a factor (a hand-edited or stale manifest)."""
    bundle.edit_manifest(lambda d: d["samplerParams"].update(
        scale=[s * factor for s in d["samplerParams"]["scale"]]))


def flipped_map(bundle: FakeBundle) -> None:
    """Every map file upside down: rows written top first (a PNG written without the flip)."""
    for name in [f for m in bundle.manifest()["maps"] for f in m["files"]]:
        path = bundle.path / name
        if path.suffix == ".npy":
            np.save(path, np.load(path)[::-1])
        else:
            Image.fromarray(np.asarray(Image.open(path))[::-1]).save(path)


def bgr_map(bundle: FakeBundle) -> None:
    """Every PNG map with red and blue swapped (a BGR image library)."""
    for path in bundle.path.glob("*.png"):
        Image.fromarray(np.ascontiguousarray(np.asarray(Image.open(path).convert("RGB"))[..., ::-1])).save(path)


def swapped_hi_lo(bundle: FakeBundle) -> None:
    """rgb24x2: the high- and low-byte files exchanged."""
    for m in bundle.manifest()["maps"]:
        hi, lo = (bundle.path / f for f in m["files"])
        tmp = hi.with_suffix(".tmp")
        hi.rename(tmp)
        lo.rename(hi)
        tmp.rename(lo)
