"""A tiny bundle *encoder* written from the spec, to make test bundles.

It is independent of the package under test: it encodes, the package decodes
(its oct24 normal encoder too is written here from the spec's "Normal encodings",
apart from gpuanim.normals).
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
    normals: Optional[Dict[str, np.ndarray]] = None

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


def oct24_decode(texels: np.ndarray) -> np.ndarray:
    """The spec's oct24 decoding: (..., 3) bytes -> (..., 3) unit normals (float64)."""
    t = np.asarray(texels, np.int64)
    codes = np.stack([16 * t[..., 0] + (t[..., 1] >> 4), 256 * (t[..., 1] & 15) + t[..., 2]], -1)
    uv = codes * 2.0 / 4095 - 1
    n = np.concatenate([uv, 1 - np.abs(uv).sum(-1, keepdims=True)], -1)
    fold = np.maximum(-n[..., 2:], 0)
    n[..., :2] -= np.where(n[..., :2] >= 0, 1.0, -1.0) * fold
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def oct24_encode(normals: np.ndarray) -> np.ndarray:
    """The spec's oct24 encoding: of the four codes around the exact (u, v), the one whose
    decoded normal is closest; a zero or non-finite normal is written as +z."""
    n = np.asarray(normals, np.float64).reshape(-1, 3)
    length = np.linalg.norm(n, axis=1)
    good = np.isfinite(length) & (length > 0)
    n = np.where(good[:, None], n / np.where(good, length, 1)[:, None], [0.0, 0.0, 1.0])
    sign = lambda a: np.where(a >= 0, 1.0, -1.0)  # noqa: E731  (sign(0) = +1)
    uv = n[:, :2] / np.abs(n).sum(1, keepdims=True)
    below = (1 - np.abs(uv[:, ::-1])) * sign(uv)
    uv = np.where(n[:, 2:] < 0, below, uv)
    low = np.floor((uv + 1) * 4095 / 2).astype(np.int64)
    best, best_dot = np.zeros_like(low), np.full(len(n), -np.inf)
    for du, dv in ((0, 0), (1, 0), (0, 1), (1, 1)):
        code = np.clip(low + [du, dv], 0, 4095)
        texel = np.stack([code[:, 0] >> 4, (code[:, 0] & 15) << 4 | code[:, 1] >> 8,
                          code[:, 1] & 255], 1)
        dot = (oct24_decode(texel) * n).sum(1)
        better = dot > best_dot
        best[better], best_dot[better] = code[better], dot[better]
    u, v = best[:, 0], best[:, 1]
    texels = np.stack([u >> 4, (u & 15) << 4 | v >> 8, v & 255], 1).astype(np.uint8)
    return texels.reshape(np.shape(normals))


def save_png(path: Path, texels: np.ndarray) -> None:
    """Texel-order (H, W, 3) uint8 as a PNG, top row first."""
    Image.fromarray(np.ascontiguousarray(texels[::-1]), "RGB").save(path)


def make_bundle(folder: Path, clips: Dict[str, np.ndarray], precision: str = "rgb24",
                layout: str = "per-clip", max_width: int = 2048, name: str = "Test",
                loop: bool = True, faces: Optional[np.ndarray] = None,
                bounds: Optional[Tuple[np.ndarray, np.ndarray]] = None,
                reference: Optional[Dict[str, np.ndarray]] = None,
                normals: Optional[Dict[str, np.ndarray]] = None,
                version: Optional[int] = None) -> FakeBundle:
    """Bake clips of positions (and normals) into a bundle folder, per the spec.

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
    normals : dict of str to (frames, vertices, 3) float, optional
        Per clip, its normals: stored as an ``oct24`` normal stream and written
        as ``vn`` lines of the reference frames (with ``f a//a`` faces). A
        bundle with normals is a version 2 bundle.
    version : int, optional
        The manifest's formatVersion: 1 (the default without normals) or 2.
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

    version = version or (2 if normals is not None else 1)
    if normals is not None:
        normals = {k: np.asarray(v, np.float32) for k, v in normals.items()}
    groups = [[c] for c in clips] if layout == "per-clip" else [list(clips)]
    maps, table, decoded = [], [], {}
    for index, group in enumerate(groups):
        height = sum(clips[c].shape[0] * rows for c in group)
        textures = [np.zeros((height, width, channels), dtype) for _ in MODE[precision]]
        normal_texture = np.zeros((height, width, 3), np.uint8)
        first = 0
        for clip in group:
            stored, decoded[clip] = encode(clips[clip], offset, scale, precision)
            frames = clips[clip].shape[0]
            if normals is not None:
                stored_normals = oct24_encode(normals[clip])
                textures_and_values = [(normal_texture, stored_normals)]
            else:
                textures_and_values = []
            for texture, values in list(zip(textures, stored)) + textures_and_values:
                depth = texture.shape[-1]
                padded = np.zeros((frames, rows * width, depth), texture.dtype)
                padded[:, :vertex_count] = values
                texture[first:first + frames * rows] = padded.reshape(frames * rows, width,
                                                                      depth)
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
        position = {"name": base + MODE[precision][0].split("_")[0],
                    "textureFormat": "RGBAHalf" if precision == "half" else "RGB24",
                    "files": files}
        if version == 1:
            maps.append({"name": position["name"], "width": width, "height": height,
                         "textureFormat": position["textureFormat"], "files": files})
            continue
        entries = [dict(stream="position", **position)]
        if normals is not None:
            normal_name = base.replace("_AnimMap_", "_NormalMap_") + "Oct24"
            save_png(folder / (normal_name + ".png"), normal_texture)
            entries.append({"stream": "normal", "name": normal_name, "textureFormat": "RGB24",
                            "files": [normal_name + ".png"]})
        maps.append({"width": width, "height": height, "textures": entries})

    for entry in table:
        ref = folder / entry["reference"]
        ref.mkdir(parents=True, exist_ok=True)
        written = clips if reference is None else reference
        for f, frame in enumerate(np.asarray(written[entry["name"]], np.float32)):
            frame_normals = None if normals is None else normals[entry["name"]][f]
            write_obj(ref / f"{f:04d}.obj", frame, faces, normals=frame_normals)
    manifest = {
        "format": "gpuanim-bundle", "formatVersion": version, "name": name,
        "vertexCount": vertex_count, "precision": precision, "layout": layout,
        "samplerParams": {"offset": [f32(v) for v in offset], "scale": [f32(v) for v in scale]},
        "bounds": {"min": [f32(v) for v in lo], "max": [f32(v) for v in hi]},
        "maps": maps, "clips": table,
        "source": {"tool": "bundle_factory", "toolVersion": "0", "input": "test"},
        "settings": {"maxWidth": max_width}}
    if version != 1:
        del manifest["precision"]
        manifest = {k: manifest[k] for k in ("format", "formatVersion", "name", "vertexCount")} | \
            {"streams": [{"semantic": "position", "encoding": precision}] +
             ([{"semantic": "normal", "encoding": "oct24"}] if normals is not None else [])} | \
            {k: v for k, v in manifest.items() if k not in ("format", "formatVersion", "name",
                                                             "vertexCount")}
    (folder / "manifest.json").write_text(json.dumps(manifest, indent=1))
    positions = clips if reference is None else \
        {k: np.asarray(v, np.float32) for k, v in reference.items()}
    return FakeBundle(folder, positions, decoded, normals)


def random_normals(rng: np.random.Generator, clips: Dict[str, np.ndarray]) -> Dict[str, np.ndarray]:
    """Random unit normals (float32) of the shape of each clip's positions."""
    found = {}
    for name, positions in clips.items():
        n = rng.normal(size=positions.shape)
        found[name] = (n / np.linalg.norm(n, axis=-1, keepdims=True)).astype(np.float32)
    return found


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
