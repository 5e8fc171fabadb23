"""The bundle's manifest.json: a small model and a strict loader.

The loader checks everything a decoder relies on (types, enumerations, map and
clip consistency, the layout's row stacking) so that later stages can index
without further checks. See Documentation~/bundle-format.md.
"""

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Tuple, Union

from ._fields import Fields
from .errors import BundleError

FORMAT = "gpuanim-bundle"
FORMAT_VERSIONS = (1,)
PRECISIONS = ("rgb24", "rgb24-axis", "rgb24x2", "half")
LAYOUTS = ("per-clip", "atlas")
# Texture format and file count each precision stores its map set in.
MAP_KIND = {"rgb24": ("RGB24", 1), "rgb24-axis": ("RGB24", 1),
            "rgb24x2": ("RGB24", 2), "half": ("RGBAHalf", 1)}
MAX_MAP_SIZE = 16384  # Unity's texture size limit; the baker refuses bigger


@dataclass(frozen=True)
class MapSet:
    """One map set: one texture file, or two (high bytes, low bytes) in rgb24x2."""

    name: str
    width: int
    height: int
    texture_format: str
    files: Tuple[str, ...]


@dataclass(frozen=True)
class Clip:
    """One clip's entry in the clip table."""

    name: str
    map: int
    first_row: int
    frames: int
    rows_per_frame: int
    length: float
    loop: bool
    reference: str


@dataclass(frozen=True)
class Manifest:
    """A validated manifest.

    ``offset``, ``scale``, ``bounds_min`` and ``bounds_max`` are the float32
    values the baker wrote, held as Python floats: each a 3-tuple (x, y, z).
    """

    path: Path
    name: str
    vertex_count: int
    precision: str
    layout: str
    offset: Tuple[float, float, float]
    scale: Tuple[float, float, float]
    bounds_min: Tuple[float, float, float]
    bounds_max: Tuple[float, float, float]
    maps: Tuple[MapSet, ...]
    clips: Tuple[Clip, ...]
    source: Dict[str, Any]
    settings: Dict[str, Any]

    @property
    def folder(self) -> Path:
        """The bundle folder, which file names in the manifest are relative to."""
        return self.path.parent


def manifest_path(bundle: Union[str, Path]) -> Path:
    """The manifest of a bundle given as its folder or as the manifest file."""
    bundle = Path(bundle)
    return bundle if bundle.suffix == ".json" else bundle / "manifest.json"


def load_manifest(bundle: Union[str, Path]) -> Manifest:
    """Load and validate a bundle's manifest.json.

    Parameters
    ----------
    bundle : str or Path
        The bundle folder, or its manifest.json.

    Returns
    -------
    manifest : Manifest

    Raises
    ------
    BundleError
        The file is missing, is not valid JSON, or breaks the bundle format.
    """
    path = manifest_path(bundle)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise BundleError(path, "no manifest.json here; is this a bundle folder?") from None
    except (OSError, UnicodeDecodeError) as e:
        raise BundleError(path, f"cannot read the manifest ({e})") from None
    try:
        document = json.loads(text)
    except json.JSONDecodeError as e:
        raise BundleError(path, f"not valid JSON (line {e.lineno} column {e.colno}: "
                                f"{e.msg}); re-export the bundle") from None
    return _parse(Fields(path, document))


def _parse(top: Fields) -> Manifest:
    fmt = top.get("format")
    if fmt != FORMAT:
        raise top.error(f"\"format\" is {json.dumps(fmt)}; a bundle manifest has "
                        f"\"format\": \"{FORMAT}\"")
    version = top.integer("formatVersion")
    if version not in FORMAT_VERSIONS:
        raise top.error(f"formatVersion {version} is not known to this checker (it reads "
                        f"{', '.join(map(str, FORMAT_VERSIONS))}); update gpuanim")
    precision = _choice(top, "precision", PRECISIONS)
    sampler = top.child("samplerParams")
    offset, scale = sampler.vector3("offset"), sampler.vector3("scale")
    _check_sampler_params(sampler, precision, offset, scale)
    bounds = top.child("bounds")
    manifest = Manifest(
        path=top.path, name=top.string("name"),
        vertex_count=top.integer("vertexCount", minimum=1),
        precision=precision, layout=_choice(top, "layout", LAYOUTS),
        offset=offset, scale=scale,
        bounds_min=bounds.vector3("min"), bounds_max=bounds.vector3("max"),
        maps=tuple(_map_set(Fields(top.path, m, f"maps[{i}]"), precision)
                   for i, m in enumerate(top.array("maps"))),
        clips=tuple(_clip(Fields(top.path, c, f"clips[{i}]"))
                    for i, c in enumerate(top.array("clips"))),
        source=top.child("source").obj, settings=top.child("settings").obj)
    if any(lo > hi for lo, hi in zip(manifest.bounds_min, manifest.bounds_max)):
        raise top.error("bounds.min is above bounds.max on some axis; write the "
                        "animation's bounds over every frame")
    _check_clips(top, manifest)
    return manifest


def _choice(fields: Fields, key: str, allowed: Tuple[str, ...]) -> str:
    value = fields.get(key)
    if value not in allowed:
        raise fields.error(f"\"{fields.name(key)}\" is {json.dumps(value)}; it must be one "
                           f"of {', '.join(allowed)}")
    return value


def _check_sampler_params(fields: Fields, precision, offset, scale) -> None:
    if any(s < 0 for s in scale):
        raise fields.error(f"samplerParams.scale {list(scale)} has a negative axis; "
                           "scale is the size of the bounds (>= 0)")
    if precision == "rgb24" and len(set(scale)) != 1:
        raise fields.error(f"samplerParams.scale {list(scale)} differs between axes, but "
                           "rgb24 uses one scale s on all three; use rgb24-axis for "
                           "per-axis scales")
    if precision == "half" and (offset != (0, 0, 0) or scale != (1, 1, 1)):
        raise fields.error("half stores positions directly: samplerParams must be offset "
                           f"[0,0,0] and scale [1,1,1], not {list(offset)} and {list(scale)}")


def _map_set(fields: Fields, precision: str) -> MapSet:
    texture_format = _choice(fields, "textureFormat", ("RGB24", "RGBAHalf"))
    expected_format, count = MAP_KIND[precision]
    if texture_format != expected_format:
        raise fields.error(f"{fields.where}.textureFormat is {texture_format}, but precision "
                           f"{precision} stores {expected_format} maps")
    files = fields.array("files")
    if len(files) != count or not all(isinstance(f, str) and f for f in files):
        raise fields.error(f"{fields.where}.files must be {count} file name(s) for "
                           f"precision {precision}" +
                           (" (high bytes first, then low bytes)" if count == 2 else "") +
                           f", not {json.dumps(files)}")
    if any(os.path.isabs(f) for f in files):
        raise fields.error(f"{fields.where}.files must be relative to the bundle folder")
    return MapSet(name=fields.string("name"),
                  width=fields.integer("width", 1, MAX_MAP_SIZE),
                  height=fields.integer("height", 1, MAX_MAP_SIZE),
                  texture_format=texture_format, files=tuple(files))


def _clip(fields: Fields) -> Clip:
    return Clip(name=fields.string("name"), map=fields.integer("map"),
                first_row=fields.integer("firstRow"),
                frames=fields.integer("frames", minimum=1),
                rows_per_frame=fields.integer("rowsPerFrame", minimum=1),
                length=fields.number("length", positive=True),
                loop=fields.boolean("loop"), reference=fields.string("reference"))


def _check_clips(top: Fields, manifest: Manifest) -> None:
    """Clip names, map indices, rows, and the layout's stacking rule."""
    names = [c.name for c in manifest.clips]
    for i, clip in enumerate(manifest.clips):
        where = f"clips[{i}] \"{clip.name}\""
        if names.index(clip.name) != i:
            raise top.error(f"{where}: clip name is used twice; clip names must be unique")
        if clip.map >= len(manifest.maps):
            raise top.error(f"{where}: map {clip.map} does not exist ({len(manifest.maps)} "
                            f"map set(s)); use an index 0..{len(manifest.maps) - 1}")
        map_set = manifest.maps[clip.map]
        if clip.rows_per_frame * map_set.width < manifest.vertex_count:
            raise top.error(f"{where}: {clip.rows_per_frame} row(s) of {map_set.width} "
                            f"texels cannot hold {manifest.vertex_count} vertices; fix "
                            "rowsPerFrame or the map width")
        end = clip.first_row + clip.frames * clip.rows_per_frame
        if end > map_set.height:
            raise top.error(f"{where}: rows {clip.first_row}..{end - 1} go beyond map "
                            f"\"{map_set.name}\", which is {map_set.height} rows high")
    _check_layout(top, manifest)


def _check_layout(top: Fields, manifest: Manifest) -> None:
    rows = [c.frames * c.rows_per_frame for c in manifest.clips]
    if manifest.layout == "per-clip":
        if len(manifest.maps) != len(manifest.clips) or \
                sorted(c.map for c in manifest.clips) != list(range(len(manifest.maps))):
            raise top.error("per-clip layout needs one map set per clip, each used by "
                            "exactly one clip")
        for clip, n in zip(manifest.clips, rows):
            if clip.first_row != 0 or manifest.maps[clip.map].height != n:
                raise top.error(f"clip \"{clip.name}\": in per-clip layout firstRow is 0 and "
                                f"the map is frames * rowsPerFrame = {n} rows high")
        return
    if len(manifest.maps) != 1:
        raise top.error(f"atlas layout has one map set, not {len(manifest.maps)}")
    start = 0
    for clip, n in zip(manifest.clips, rows):
        if clip.first_row != start:
            raise top.error(f"clip \"{clip.name}\": in atlas layout clips stack bottom-up "
                            f"in clip-table order, so its firstRow must be {start}, not "
                            f"{clip.first_row}")
        start += n
    if manifest.maps[0].height != start:
        raise top.error(f"atlas map \"{manifest.maps[0].name}\" is {manifest.maps[0].height} "
                        f"rows high; its clips take {start}")
