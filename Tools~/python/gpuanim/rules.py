"""Spec rules a decoder does not need but a correct bundle keeps.

The manifest loader (`gpuanim.manifest`) and the map reader (`gpuanim.maps`)
refuse what makes a bundle undecodable (exit 2). The rules here look at a
bundle that decodes and report, as `Finding`s, what breaks the spec anyway
(``fail``: the check fails) or is worth a note (``note``).
"""

import json
import math
import unicodedata
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from .findings import FAIL, NOTE, Finding
from .manifest import ENCODINGS, NORMAL_ENCODINGS, PRECISIONS, Clip, Manifest
from .maps import png_chunks
from .reference import frame_file_name
from .tolerances import BOUNDS_RELATIVE

RULES: Dict[str, str] = {
    "layout": "map width and rowsPerFrame follow the layout rule for settings.maxWidth; no map is taller than settings.maxHeight, and an atlas starts another map set only for a clip that does not fit",
    "sampler-params": "samplerParams follow the precision's formula from the bounds",
    "bounds": "bounds are those of the reference frames over every clip",
    "colour-chunks": "PNG maps carry no gAMA, sRGB, cHRM or iCCP chunk",
    "padding": "texels no vertex uses hold zeros",
    "half-alpha": "RGBAHalf texels a vertex uses have alpha 1",
    "file-names": "map and reference names follow the spec's naming (note only)",
    "frame-count": "a Unity-made clip has the Unity baker's power-of-two frame count (note only)",
    "far-vertices": "no reference coordinate lies more than 100 sizes from its clip's middle "
                    "(a note when settings.allowFarVertices is true)",
}

OFFLINE_TOOL = "gpuanim-bake"  # source.tool of the offline command; anything else: Unity-made
COLOUR_CHUNKS = ("gAMA", "sRGB", "cHRM", "iCCP")
MODE_TOKENS = {name: ENCODINGS[name].token for name in PRECISIONS}
# A normal texture is named as its set's position texture, with NormalMap_<token> for
# AnimMap_<mode> (bundle-format.md, "File names").
NORMAL_TOKENS = {name: ENCODINGS[name].token for name in NORMAL_ENCODINGS}
# The spec's far-vertex rule: a coordinate more than this many sizes from its
# axis's middle is far (bundle-format.md, "Far vertices"; FarVertices.Limit in C#).
FAR_SIZES = 100.0
# The far-vertex scan converts at most this many vertex-frames to float64 at a time.
_FAR_CHUNK_VERTEX_FRAMES = 1 << 16


def manifest_rules(m: Manifest) -> List[Finding]:
    """Rules on the manifest alone: layout, sampler params, names, frame counts."""
    return _layout(m) + _sampler_params(m) + _file_names(m) + _frame_counts(m)


def map_rules(m: Manifest, maps: Sequence[Tuple[np.ndarray, ...]],
              normal_maps: Sequence[Optional[np.ndarray]] = None) -> List[Finding]:
    """Rules on the loaded maps: colour chunks, padding texels, half alpha.

    ``normal_maps``: the normal texture of each map set (`gpuanim.maps.load_normal_maps`),
    held to the same colour-chunk and padding rules; None for a bundle without normals.
    """
    found = []
    for index, map_set in enumerate(m.maps):
        normal = normal_maps[index] if normal_maps is not None else None
        names = list(map_set.files)
        if map_set.normal is not None and normal is not None:
            names += list(map_set.normal.files)
        for name in names:
            if name.lower().endswith(".png"):
                chunks = sorted(set(png_chunks(m.folder / name)) & set(COLOUR_CHUNKS))
                if chunks:
                    found.append(Finding("colour-chunks", FAIL, m.folder / name,
                                         f"carries {', '.join(chunks)}: a viewer or importer may "
                                         "colour-convert the map; write it without them"))
        found += _padding(m, index, maps[index])
        if map_set.normal is not None and normal is not None:
            found += _padding(m, index, (normal,), map_set.normal.files)
        found += _half_alpha(m, index, maps[index])
    return found


class ReferenceBounds:
    """The running bounds of the reference frames, clip after clip: all that the
    ``bounds`` rule needs of them (`add` each clip's frames, then `reference_rules`)."""

    def __init__(self):
        self.low, self.high = np.full(3, np.inf), np.full(3, -np.inf)

    def add(self, reference: np.ndarray) -> None:
        """Widen the bounds by a clip's (frames, vertexCount, 3) reference frames."""
        self.low = np.minimum(self.low, reference.min(axis=(0, 1)).astype(np.float64))
        self.high = np.maximum(self.high, reference.max(axis=(0, 1)).astype(np.float64))


def reference_rules(m: Manifest, bounds: ReferenceBounds) -> List[Finding]:
    """The manifest's bounds against those of the reference frames of every clip.

    Parameters
    ----------
    m : Manifest
    bounds : ReferenceBounds
        Every clip's reference frames added.
    """
    low, high = bounds.low, bounds.high
    tolerance = BOUNDS_RELATIVE * max(_magnitude(m), float(np.abs([low, high]).max()))
    found = []
    if np.any(low < np.array(m.bounds_min) - tolerance) or \
            np.any(high > np.array(m.bounds_max) + tolerance):
        found.append(Finding("bounds", FAIL, m.path,
                             f"bounds {_box(m.bounds_min, m.bounds_max)} do not hold the reference "
                             f"frames, which span {_box(low, high)}; values beyond are clipped: "
                             "bake the bounds over every frame of every clip"))
    elif np.any(low > np.array(m.bounds_min) + tolerance) or \
            np.any(high < np.array(m.bounds_max) - tolerance):
        found.append(Finding("bounds", FAIL, m.path,
                             f"bounds {_box(m.bounds_min, m.bounds_max)} are wider than the "
                             f"reference frames, which span {_box(low, high)}; precision is lost: "
                             "bake the bounds of the frames"))
    return found


@dataclass
class FarCoordinates:
    """What the far-vertex rule finds in one clip's reference frames.

    Attributes
    ----------
    middle : (3,) float64
        Per axis, ``(Q1 + Q3) / 2`` of the clip's coordinates on that axis.
    size : float
        ``S``, the largest ``Q3 - Q1`` over the axes.
    count : int
        Far coordinates: more than `FAR_SIZES` x ``S`` from their axis's middle
        (none when ``S`` is 0).
    first : (int, int, int) or None
        Frame, vertex and axis of the first far coordinate, in that order.
    value : float
        Its value (a float32 value); NaN when none is far.
    largest : float
        The largest distance from the middle over every coordinate, in sizes
        (0 when ``S`` is 0).
    """

    middle: np.ndarray
    size: float
    count: int
    first: Optional[Tuple[int, int, int]]
    value: float
    largest: float

    @property
    def sizes(self) -> float:
        """How many sizes the first far coordinate is from its axis's middle."""
        if self.first is None:
            return 0.0
        return abs(self.value - float(self.middle[self.first[2]])) / self.size


def far_coordinates(reference: np.ndarray) -> FarCoordinates:
    """The spec's far-vertex rule over one clip's reference frames.

    For each axis, ``Q1`` and ``Q3`` are the coordinates of 0-based ranks
    ``floor((n - 1) / 4)`` and ``floor(3 (n - 1) / 4)`` of the clip's ``n``
    sorted coordinates on it (``n`` = frames x vertexCount); the middle is
    ``(Q1 + Q3) / 2``, the size ``S`` the largest ``Q3 - Q1``; a coordinate is
    far when ``|p - middle| > 100 S``, in float64 (as the C# baker computes it).

    Parameters
    ----------
    reference : (frames, vertexCount, 3) float
    """
    frames, vertices = reference.shape[:2]
    n = frames * vertices
    ranks = sorted({(n - 1) // 4, 3 * (n - 1) // 4})
    q1, q3 = np.empty(3), np.empty(3)
    for axis in range(3):
        values = np.array(reference[..., axis]).ravel()  # a copy, partitioned in place
        values.partition(ranks)
        q1[axis], q3[axis] = values[ranks[0]], values[ranks[-1]]
        del values
    middle = (q1 + q3) / 2.0
    size = float(np.max(q3 - q1))
    if not size > 0:
        return FarCoordinates(middle, size, 0, None, float("nan"), 0.0)
    limit = FAR_SIZES * size
    count, first, value, largest = 0, None, float("nan"), 0.0
    step = max(1, _FAR_CHUNK_VERTEX_FRAMES // max(vertices, 1))
    for start in range(0, frames, step):
        distance = reference[start:start + step].astype(np.float64)
        distance -= middle
        np.abs(distance, out=distance)
        largest = max(largest, float(distance.max()) / size)
        far = distance > limit
        found = int(np.count_nonzero(far))
        if found and first is None:
            f, v, a = np.unravel_index(int(np.argmax(far)), far.shape)
            first = (start + int(f), int(v), int(a))
            value = float(reference[first])
        count += found
        del distance, far  # before the next chunk's
    return FarCoordinates(middle, size, count, first, value, largest)


def far_vertex_rules(m: Manifest, clip: Clip, reference: np.ndarray) -> List[Finding]:
    """The far-vertex rule on one clip's reference frames: a fail naming the first far
    coordinate's file, vertex and value; a note when ``settings.allowFarVertices`` is true."""
    far = far_coordinates(reference)
    if far.first is None:
        return []
    frame, vertex, axis = far.first
    allowed = m.settings.get("allowFarVertices") is True
    name = "xyz"[axis]
    path = m.folder / clip.reference / frame_file_name(frame)
    text = (f"vertex {vertex} has {name} = {_float32(far.value)}, {far.sizes:.3g} sizes from "
            f"the clip's middle (the middle of {name} is {far.middle[axis]:.7g}; the size, the "
            f"largest interquartile range of the axes, is {far.size:.7g}); clip "
            f"\"{clip.name}\" has {far.count} coordinate(s) more than {FAR_SIZES:g} sizes from "
            "the middle")
    if allowed:
        return [Finding("far-vertices", NOTE, path,
                        text + "; the bake was told to keep far vertices "
                        "(settings.allowFarVertices), so every other vertex is stored with "
                        "the step these bounds give")]
    return [Finding("far-vertices", FAIL, path,
                    text + ": a far vertex stretches the bounds, and with them the quantization "
                    "step of every other vertex; fix the mesh or the animation (a vertex with no "
                    "bone weights, a broken export), or bake with --allow-far-vertices if it is "
                    "meant")]


def spec_sampler_params(m: Manifest) -> Tuple[np.ndarray, np.ndarray]:
    """(offset, scale), each (3,) float64 of float32 values: the spec's formula on the bounds."""
    low, high = np.array(m.bounds_min), np.array(m.bounds_max)
    size = high - low
    if m.precision == "half":
        return np.zeros(3), np.ones(3)
    if m.precision == "rgb24":
        s = size.max()
        return _f32((low + high) * 0.5 - 0.5 * s), _f32(np.full(3, s))
    return _f32(low), _f32(size)


def _layout(m: Manifest) -> List[Finding]:
    max_width = m.settings.get("maxWidth")
    if not isinstance(max_width, int) or isinstance(max_width, bool) or max_width < 1:
        return [Finding("layout", FAIL, m.path, f"settings.maxWidth is {'missing' if 'maxWidth' not in m.settings else json.dumps(max_width)}; the baker "
                        "writes the positive integer it laid the maps out for")]
    rows = 1 if m.vertex_count <= max_width else math.ceil(m.vertex_count / max_width)
    width = math.ceil(m.vertex_count / rows)
    bad = [c for c in m.clips if c.rows_per_frame != rows or m.maps[c.map].width != width]
    if bad:
        c = bad[0]
        return [Finding("layout", FAIL, m.path,
                        f"clip \"{c.name}\" has rowsPerFrame {c.rows_per_frame} in a map "
                        f"{m.maps[c.map].width} wide; {m.vertex_count} vertices with maxWidth "
                        f"{max_width} take {rows} row(s) of {width} texels")]
    return _max_height(m)


def _max_height(m: Manifest) -> List[Finding]:
    """No map taller than settings.maxHeight (when the bake wrote it), and an atlas that
    continues in another map set only where the next clip would not fit."""
    max_height = m.settings.get("maxHeight")
    if max_height is None:
        return []
    if not isinstance(max_height, int) or isinstance(max_height, bool) or max_height < 1:
        return [Finding("layout", FAIL, m.path, f"settings.maxHeight is {json.dumps(max_height)}; "
                        "the baker writes the positive integer it laid the maps out for")]
    tall = [map_set for map_set in m.maps if map_set.height > max_height]
    if tall:
        return [Finding("layout", FAIL, m.path, f"map \"{tall[0].name}\" is {tall[0].height} rows "
                        f"high, more than settings.maxHeight {max_height}")]
    if m.layout != "atlas":
        return []
    for before, clip in zip(m.clips, m.clips[1:]):
        fits = m.maps[before.map].height + clip.frames * clip.rows_per_frame <= max_height
        if clip.map != before.map and fits:
            return [Finding("layout", FAIL, m.path, f"clip \"{clip.name}\" starts map set "
                            f"{clip.map}, but it fits under maxHeight {max_height} in map set "
                            f"{before.map}, which the atlas fills first")]
    return []


def _sampler_params(m: Manifest) -> List[Finding]:
    offset, scale = spec_sampler_params(m)
    tolerance = BOUNDS_RELATIVE * _magnitude(m)
    if np.all(np.abs(np.array(m.offset) - offset) <= tolerance) and \
            np.all(np.abs(np.array(m.scale) - scale) <= tolerance):
        return []
    return [Finding("sampler-params", FAIL, m.path,
                    f"samplerParams offset {_vec(m.offset)} scale {_vec(m.scale)} do not follow "
                    f"the bounds: {m.precision} gives offset {_vec(offset)} scale {_vec(scale)}")]


def _file_names(m: Manifest) -> List[Finding]:
    found = []
    for clip in m.clips:
        map_set = m.maps[clip.map]
        part = (f"Atlas{clip.map + 1 if clip.map else ''}" if m.layout == "atlas"
                else sanitize(clip.name))
        name = f"{sanitize(m.name)}_{part}_AnimMap_{MODE_TOKENS[m.precision]}"
        files = ((name + "_Hi.png", name + "_Lo.png") if m.precision == "rgb24x2"
                 else (name + (".npy" if m.precision == "half" else ".png"),))
        if map_set.name != name or map_set.files != files:
            found.append(Finding("file-names", NOTE, m.path,
                                 f"map \"{map_set.name}\" ({', '.join(map_set.files)}): the spec "
                                 f"names it \"{name}\" ({', '.join(files)})"))
        normal = map_set.normal
        if normal is not None and m.normals in NORMAL_TOKENS:
            expected = (name[:-len(f"AnimMap_{MODE_TOKENS[m.precision]}")] +
                        f"NormalMap_{NORMAL_TOKENS[m.normals]}")
            if normal.name != expected or normal.files != (expected + ".png",):
                found.append(Finding("file-names", NOTE, m.path,
                                     f"normal map \"{normal.name}\" ({', '.join(normal.files)}): "
                                     f"the spec names it \"{expected}\" ({expected}.png)"))
        if clip.reference.rstrip("/") != "reference/" + sanitize(clip.name):
            found.append(Finding("file-names", NOTE, m.path,
                                 f"clip \"{clip.name}\": reference folder \"{clip.reference}\"; "
                                 f"the spec names it \"reference/{sanitize(clip.name)}\""))
    return list(dict.fromkeys(found))


def _frame_counts(m: Manifest) -> List[Finding]:
    if m.source.get("tool") == OFFLINE_TOOL:
        return []  # the offline command takes the frames it is given
    rate = m.settings.get("sampleRate")
    if isinstance(rate, (int, float)) and not isinstance(rate, bool) and rate > 0:
        expected = {c.name: max(closest_power_of_two(int(math.floor(rate * c.length))),
                                1 if c.loop else 2) for c in m.clips}
        odd = [f"{c.name} ({c.frames}, not {expected[c.name]})" for c in m.clips
               if c.frames != expected[c.name]]
        rule = (f"the Unity baker gives ClosestPowerOfTwo(floor({rate:g} x length)) "
                "frames, at least 1 (2 for a clip that does not loop)")
    else:
        odd = [f"{c.name} ({c.frames})" for c in m.clips if c.frames & (c.frames - 1)]
        rule = "the Unity baker picks power-of-two frame counts"
    if not odd:
        return []
    return [Finding("frame-count", NOTE, m.path,
                    f"clip frame count(s) {', '.join(odd)}: {rule}; source.tool is "
                    f"{m.source.get('tool')!r}, so was it baked another way?")]


def _padding(m: Manifest, index: int, files: Sequence[np.ndarray],
             names: Sequence[str] = None) -> List[Finding]:
    """Padding texels of one texture of a map set (its files' ``names``, the position
    texture's by default)."""
    names = m.maps[index].files if names is None else names
    width = m.maps[index].width
    found = []
    for clip in (c for c in m.clips if c.map == index):
        used = m.vertex_count - (clip.rows_per_frame - 1) * width
        if used == width:
            continue
        # The last row of every frame: where its vertices end and padding starts.
        rows = clip.first_row + (np.arange(clip.frames) + 1) * clip.rows_per_frame - 1
        for name, texels in zip(names, files):
            pad = texels[rows, used:]
            dirty = np.argwhere(np.any(pad != 0, axis=-1))
            if len(dirty):
                f, x = dirty[0]
                found.append(Finding("padding", FAIL, m.folder / name,
                                     f"{len(dirty)} padding texel(s) of clip \"{clip.name}\" are "
                                     f"not zero (first: x {used + x}, y {rows[f]}); texels no "
                                     "vertex uses hold zeros"))
    return found


def _half_alpha(m: Manifest, index: int, files: Sequence[np.ndarray]) -> List[Finding]:
    if m.precision != "half":
        return []
    width = m.maps[index].width
    bad = 0
    for clip in (c for c in m.clips if c.map == index):
        # A frame's rows end to end hold its vertices in order (see texel_address).
        rows = files[0][clip.first_row:clip.first_row + clip.frames * clip.rows_per_frame]
        alpha = rows.reshape(clip.frames, clip.rows_per_frame * width, -1)[:, :m.vertex_count, 3]
        bad += int(np.count_nonzero(alpha != 1))
    if not bad:
        return []
    return [Finding("half-alpha", FAIL, m.folder / m.maps[index].files[0],
                    f"{bad} texel(s) a vertex uses have alpha other than 1; RGBAHalf maps store "
                    "the position with alpha 1")]


# Unicode categories OutputNames.Sanitize keeps: letters, combining marks and decimal digits.
NAME_CATEGORIES = {"Lu", "Ll", "Lt", "Lm", "Lo", "Mn", "Mc", "Nd"}


def sanitize(name: str) -> str:
    """A name as the baker writes it in file names (OutputNames.Sanitize): letters and digits of
    any script, with their combining marks, and ``_ - .`` stay; every other character
    becomes ``_``."""
    safe = "".join(c if c in "_-." or unicodedata.category(c) in NAME_CATEGORIES else "_"
                   for c in (name or "_"))
    return safe.replace(".", "_") if not safe.strip(".") else safe


def closest_power_of_two(value: int) -> int:
    """Unity's Mathf.ClosestPowerOfTwo: ties go to the larger power, 0 stays 0."""
    if value <= 0:
        return 0
    lower = 1 << (value.bit_length() - 1)
    return lower if value - lower < 2 * lower - value else 2 * lower


def _magnitude(m: Manifest) -> float:
    return float(np.abs(np.concatenate([m.bounds_min, m.bounds_max])).max())


def _f32(values) -> np.ndarray:
    return np.asarray(values, dtype=np.float64).astype(np.float32).astype(np.float64)


def _float32(value: float) -> str:
    """A float32 value in the shortest text that reads back as it: ``1e+30``, ``7.25``."""
    return str(np.float32(value))


def _vec(values) -> str:
    return "[" + ", ".join(f"{float(v):.7g}" for v in values) + "]"


def _box(low, high) -> str:
    return f"{_vec(low)}..{_vec(high)}"
