"""Load map sets into texel-order arrays (index ``[y, x]``, row 0 at the bottom)."""

import struct
import zlib
from contextlib import contextmanager
from pathlib import Path
from typing import List, Optional, Tuple

import numpy as np
from PIL import Image

from .errors import BundleError
from .manifest import MAX_MAP_SIZE, Manifest, MapSet, bundle_path

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
PNG_COLOUR_TYPES = {0: "greyscale", 2: "RGB", 3: "palette", 4: "greyscale+alpha", 6: "RGBA"}
# What Pillow (and zlib under it) raise for a damaged file.
_DECODE_ERRORS = (OSError, SyntaxError, ValueError, EOFError, zlib.error)


def load_maps(manifest: Manifest) -> List[Tuple[np.ndarray, ...]]:
    """Load every map set of a bundle.

    Parameters
    ----------
    manifest : Manifest

    Returns
    -------
    maps : list of tuple of ndarray
        One tuple per ``manifest.maps`` entry, one array per file, in texel
        order: ``(H, W, 3) uint8`` for RGB24 (alpha dropped), ``(H, W, 4)
        float16`` for RGBAHalf.

    Raises
    ------
    BundleError
        A file is missing, unreadable, of the wrong kind or of the wrong size,
        or leads out of the bundle folder through a link.
    """
    for map_set in manifest.maps:
        for i, name in enumerate(map_set.files):
            bundle_path(manifest, name, map_set.position.key_path(f"files[{i}]"))
    return [load_map_set(manifest.folder, m) for m in manifest.maps]


def load_normal_maps(manifest: Manifest) -> List[Optional[np.ndarray]]:
    """Load the normal texture of every map set (bundles with a normal stream).

    Returns
    -------
    maps : list of (H, W, 3) uint8 or None
        One per ``manifest.maps`` entry, in texel order (alpha dropped); None
        for every map set of a bundle without a normal stream.

    Raises
    ------
    BundleError
        As `load_maps`, for the normal textures' files.
    """
    found = []
    for map_set in manifest.maps:
        texture = map_set.normal
        if texture is None:
            found.append(None)
            continue
        bundle_path(manifest, texture.files[0], texture.key_path("files[0]"))
        # The texture in the form load_map_set reads: its name, format and file, the set's size.
        (texels,) = load_map_set(manifest.folder, MapSet(
            texture.name, map_set.width, map_set.height, texture.texture_format, texture.files))
        found.append(texels)
    return found


def load_map_set(folder: Path, map_set: MapSet) -> Tuple[np.ndarray, ...]:
    """Load the file(s) of one map set; see `load_maps` (which checks that they are
    inside the bundle folder)."""
    paths = [Path(folder) / name for name in map_set.files]
    for path in paths:
        if path.is_dir():
            raise BundleError(path, f"map file of \"{map_set.name}\" is a folder, not a "
                                    "file; re-export the bundle")
        if not path.is_file():
            raise BundleError(path, f"map file of \"{map_set.name}\" is missing; "
                                    "re-export the bundle")
    if map_set.texture_format == "RGBAHalf":
        return tuple(_read_npy(p, map_set) for p in paths)
    return tuple(_read_png(p, map_set) for p in paths)


def _read_png(path: Path, map_set: MapSet) -> np.ndarray:
    """An 8-bit RGB(A) PNG as ``(H, W, 3) uint8``, rows flipped to texel order."""
    try:
        with open(path, "rb") as f:
            header = f.read(33)
    except OSError as e:
        raise BundleError(path, f"cannot read this file ({e.strerror or e}); check that it "
                                "is readable") from None
    # Signature, IHDR length and type, then width, height, bit depth, colour type.
    if len(header) < 33 or header[:8] != PNG_SIGNATURE or header[12:16] != b"IHDR":
        raise BundleError(path, "not a PNG file (bad signature or header); re-export the map")
    width, height, depth, colour = struct.unpack(">IIBB", header[16:26])
    if depth != 8 or colour not in (2, 6):
        kind = PNG_COLOUR_TYPES.get(colour, f"colour type {colour}")
        article = "an" if str(depth).startswith("8") or depth in (11, 18) else "a"
        raise BundleError(path, f"is {article} {depth}-bit {kind} PNG; maps must be 8-bit RGB "
                                "or RGBA (colour type 2 or 6)")
    _check_size(path, (width, height), map_set)
    try:
        # verify() checks every chunk's CRC through IEND, which load() does not.
        with _size_limit(), Image.open(path) as image:
            image.verify()
        with _size_limit(), Image.open(path) as image:
            image.load()
            texels = np.asarray(image.convert("RGB") if image.mode == "RGBA" else image)
    except _DECODE_ERRORS as e:
        raise BundleError(path, f"PNG is damaged or truncated ({e}); re-export the map") from None
    if texels.dtype != np.uint8 or texels.shape != (height, width, 3):
        raise BundleError(path, f"decodes to {texels.dtype} {texels.shape}, not 8-bit RGB")
    # PNG rows run top first: PNG row r is texel row H - 1 - r.
    return np.ascontiguousarray(texels[::-1])


def _read_npy(path: Path, map_set: MapSet) -> np.ndarray:
    """An RGBAHalf ``.npy`` as ``(H, W, 4) float16``, already in texel order."""
    try:
        texels = np.load(path, allow_pickle=False)
    except _DECODE_ERRORS as e:
        raise BundleError(path, f"not a readable .npy file ({e}); re-export the map") from None
    if not isinstance(texels, np.ndarray) or texels.dtype.str != "<f2":
        raise BundleError(path, f"holds {getattr(texels, 'dtype', type(texels).__name__)}; "
                                "RGBAHalf maps are little-endian float16 (<f2)")
    if texels.ndim != 3 or texels.shape[2] != 4:
        raise BundleError(path, f"has shape {texels.shape}; RGBAHalf maps are (H, W, 4)")
    _check_size(path, (texels.shape[1], texels.shape[0]), map_set)
    return texels


def _check_size(path: Path, size: Tuple[int, int], map_set: MapSet) -> None:
    if size != (map_set.width, map_set.height):
        raise BundleError(path, f"is {size[0]}x{size[1]} texels, but manifest.json says map "
                                f"\"{map_set.name}\" is {map_set.width}x{map_set.height}")


@contextmanager
def _size_limit():
    # The size is already checked against the manifest (at most 16384 square),
    # so Pillow's decompression-bomb guard must not refuse a legal map.
    saved = Image.MAX_IMAGE_PIXELS
    if saved is not None and saved < MAX_MAP_SIZE * MAX_MAP_SIZE:
        Image.MAX_IMAGE_PIXELS = MAX_MAP_SIZE * MAX_MAP_SIZE
    try:
        yield
    finally:
        Image.MAX_IMAGE_PIXELS = saved


def png_chunks(path: Path) -> List[str]:
    """The chunk types of a PNG file, in file order, up to IEND (data skipped).

    Returns an empty list for a file that is not a PNG; `load_map_set` is the
    place that reports that.
    """
    types = []
    with open(path, "rb") as f:
        if f.read(8) != PNG_SIGNATURE:
            return types
        while True:
            header = f.read(8)
            if len(header) < 8:
                return types
            length, kind = struct.unpack(">I4s", header)
            types.append(kind.decode("latin-1"))
            if kind == b"IEND":
                return types
            f.seek(length + 4, 1)  # data and CRC
