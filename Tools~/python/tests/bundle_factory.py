"""A tiny bundle *encoder* written from the spec, to make test bundles.

It is independent of the package under test: it encodes, the package decodes.
"""

import json
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, Optional, Tuple

import numpy as np
from PIL import Image

from gpuanim.testdata import write_obj  # noqa: F401  (re-exported for the tests)

MODE = {"rgb24": ["RGB24"], "rgb24-axis": ["RGB24Axis"],
        "rgb24x2": ["RGB24x2_Hi", "RGB24x2_Lo"], "half": ["RGBAHalf"]}


@dataclass
class FakeBundle:
    """A bundle written by `make_bundle`.

    Attributes
    ----------
    path : Path
        The bundle folder.
    positions : dict of str to (frames, vertices, 3) float32
        The reference positions per clip.
    decoded : dict of str to (frames, vertices, 3) float64
        What an exact decoder returns, per clip.
    """

    path: Path
    positions: Dict[str, np.ndarray]
    decoded: Dict[str, np.ndarray]

    @property
    def manifest_path(self) -> Path:
        return self.path / "manifest.json"

    def manifest(self) -> dict:
        return json.loads(self.manifest_path.read_text())

    def edit_manifest(self, edit: Callable[[dict], None]) -> None:
        document = self.manifest()
        edit(document)
        self.manifest_path.write_text(json.dumps(document, indent=1))

    def true_error(self, clip: str) -> np.ndarray:
        """(frames, vertices, 3) float64: |exact decode - reference|."""
        return np.abs(self.decoded[clip] - self.positions[clip].astype(np.float64))


def f32(value) -> float:
    """A float32 value as JSON writes it: the shortest text that round-trips."""
    return float(str(np.float32(value)))


def wrap(vertex_count: int, max_width: int):
    """(width, rows per frame) of the spec's layout rule."""
    if vertex_count <= max_width:
        return vertex_count, 1
    rows = math.ceil(vertex_count / max_width)
    return math.ceil(vertex_count / rows), rows


def sampler_params(lo: np.ndarray, hi: np.ndarray, precision: str):
    """(offset, scale), both (3,) float32, computed in float32 as the C# baker does."""
    size = hi - lo
    if precision == "rgb24":
        s = size.max()
        return ((lo + hi) / np.float32(2) - np.float32(0.5) * s).astype(np.float32), \
            np.full(3, s, np.float32)
    if precision == "half":
        return np.zeros(3, np.float32), np.ones(3, np.float32)
    return lo.copy(), size.astype(np.float32)


def encode(positions: np.ndarray, offset, scale, precision: str):
    """Encode positions; returns (texel channels list, exact decode)."""
    p = positions.astype(np.float64)
    if precision == "half":
        h = p.astype(np.float16)
        rgba = np.concatenate([h, np.ones(h.shape[:-1] + (1,), np.float16)], axis=-1)
        return [rgba], h.astype(np.float64)
    top = 65535 if precision == "rgb24x2" else 255
    offset, scale = offset.astype(np.float64), scale.astype(np.float64)
    safe = np.where(scale > 0, scale, 1.0)
    unit = np.where(scale > 0, (p - offset) / safe, 0.0)
    q = np.clip(np.floor(unit * top + 0.5), 0, top).astype(np.int64)  # halves away from 0
    decoded = q / top * scale + offset
    if precision == "rgb24x2":
        return [(q >> 8).astype(np.uint8), (q & 255).astype(np.uint8)], decoded
    return [q.astype(np.uint8)], decoded


def save_png(path: Path, texels: np.ndarray) -> None:
    """Texel-order (H, W, 3) uint8 as a PNG, top row first."""
    Image.fromarray(np.ascontiguousarray(texels[::-1]), "RGB").save(path)


def make_bundle(folder: Path, clips: Dict[str, np.ndarray], precision: str = "rgb24",
                layout: str = "per-clip", max_width: int = 2048, name: str = "Test",
                loop: bool = True, faces: Optional[np.ndarray] = None,
                bounds: Optional[Tuple[np.ndarray, np.ndarray]] = None,
                reference: Optional[Dict[str, np.ndarray]] = None) -> FakeBundle:
    """Bake clips of positions into a bundle folder, per the spec.

    Parameters
    ----------
    folder : Path
        Created; the bundle is written into it.
    clips : dict of str to (frames, vertices, 3) float
        Clip name to positions, in clip-table order.
    bounds : ((3,), (3,)) float, optional
        Bounds to bake with instead of the positions' own (too small ones clip).
    reference : dict of str to (frames, vertices, 3) float, optional
        Reference frames to write instead of ``clips`` (a bake of other data).
    """
    folder.mkdir(parents=True, exist_ok=True)
    clips = {k: np.asarray(v, np.float32) for k, v in clips.items()}
    stacked = np.concatenate([c.reshape(-1, 3) for c in clips.values()])
    lo, hi = stacked.min(axis=0), stacked.max(axis=0)
    if bounds is not None:
        lo, hi = (np.asarray(b, np.float32) for b in bounds)
    offset, scale = sampler_params(lo, hi, precision)
    vertex_count = next(iter(clips.values())).shape[1]
    width, rows = wrap(vertex_count, max_width)
    channels = 4 if precision == "half" else 3
    dtype = np.float16 if precision == "half" else np.uint8

    groups = [[c] for c in clips] if layout == "per-clip" else [list(clips)]
    maps, table, decoded = [], [], {}
    for index, group in enumerate(groups):
        height = sum(clips[c].shape[0] * rows for c in group)
        textures = [np.zeros((height, width, channels), dtype) for _ in MODE[precision]]
        first = 0
        for clip in group:
            stored, decoded[clip] = encode(clips[clip], offset, scale, precision)
            frames = clips[clip].shape[0]
            for texture, values in zip(textures, stored):
                padded = np.zeros((frames, rows * width, channels), dtype)
                padded[:, :vertex_count] = values
                texture[first:first + frames * rows] = padded.reshape(frames * rows, width,
                                                                      channels)
            table.append({"name": clip, "map": index, "firstRow": first, "frames": frames,
                          "rowsPerFrame": rows, "length": f32(frames / 30.0), "loop": loop,
                          "reference": f"reference/{_safe(clip)}"})
            first += frames * rows
        base = f"{_safe(name)}_{'Atlas' if layout == 'atlas' else _safe(group[0])}_AnimMap_"
        files = []
        for texture, mode in zip(textures, MODE[precision]):
            if precision == "half":
                files.append(base + mode + ".npy")
                np.save(folder / files[-1], texture.astype("<f2"))
            else:
                files.append(base + mode + ".png")
                save_png(folder / files[-1], texture)
        maps.append({"name": base + MODE[precision][0].split("_")[0], "width": width,
                     "height": height,
                     "textureFormat": "RGBAHalf" if precision == "half" else "RGB24",
                     "files": files})

    for entry in table:
        ref = folder / entry["reference"]
        ref.mkdir(parents=True, exist_ok=True)
        written = clips if reference is None else reference
        for f, frame in enumerate(np.asarray(written[entry["name"]], np.float32)):
            write_obj(ref / f"{f:04d}.obj", frame, faces)
    manifest = {
        "format": "gpuanim-bundle", "formatVersion": 1, "name": name,
        "vertexCount": vertex_count, "precision": precision, "layout": layout,
        "samplerParams": {"offset": [f32(v) for v in offset], "scale": [f32(v) for v in scale]},
        "bounds": {"min": [f32(v) for v in lo], "max": [f32(v) for v in hi]},
        "maps": maps, "clips": table,
        "source": {"tool": "bundle_factory", "toolVersion": "0", "input": "test"},
        "settings": {"maxWidth": max_width}}
    (folder / "manifest.json").write_text(json.dumps(manifest, indent=1))
    positions = clips if reference is None else \
        {k: np.asarray(v, np.float32) for k, v in reference.items()}
    return FakeBundle(folder, positions, decoded)


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]", "_", name)


def random_clips(rng: np.random.Generator, vertices: int = 37, frames=(5, 3),
                 extent: float = 10.0) -> Dict[str, np.ndarray]:
    """Random animated positions: clips "Walk", "Run", ... of uniform noise."""
    names = ["Walk", "Run", "Jump", "Idle"]
    centre = np.array([1.0, -2.0, 3.0])
    return {names[i]: (centre + rng.uniform(-extent, extent, (n, vertices, 3)) *
                       np.array([1.0, 0.5, 0.25])).astype(np.float32)
            for i, n in enumerate(frames)}
