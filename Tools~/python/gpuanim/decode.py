"""Decode a clip's positions from its maps, and the error bounds to judge them."""

from typing import List, Sequence, Tuple

import numpy as np

from .manifest import Clip, Manifest
from .tolerances import NOISE_RELATIVE

# Largest stored value of an 8-bit channel and of rgb24x2's 16-bit pair.
BYTE_MAX = 255
PAIR_MAX = 65535
# float16: 10 stored mantissa bits; normal numbers from 2**-14; above that
# every binade [2**e, 2**(e+1)) has spacing 2**(e-10), below it 2**-24.
HALF_MANTISSA_BITS = 10
HALF_MIN_NORMAL_EXP = -14


def texel_address(manifest: Manifest, clip: Clip,
                  frames: np.ndarray = None) -> Tuple[np.ndarray, np.ndarray]:
    """The texel of every vertex of every frame of a clip.

    Parameters
    ----------
    frames : (k,) int, optional
        Only these frames of the clip (every frame by default).

    Returns
    -------
    y : (frames, vertexCount) int
        Texel row, ``firstRow + f * rowsPerFrame + floor(v / W)``.
    x : (vertexCount,) int
        Texel column, ``v mod W``; the same in every frame.
    """
    width = manifest.maps[clip.map].width
    vertex = np.arange(manifest.vertex_count)
    frame = np.arange(clip.frames) if frames is None else np.asarray(frames)
    y = clip.first_row + frame[:, None] * clip.rows_per_frame + (vertex // width)[None, :]
    return y, vertex % width


def decode_clip(manifest: Manifest, maps: Sequence[Tuple[np.ndarray, ...]],
                clip: Clip) -> np.ndarray:
    """Decode one clip's positions the way the spec's decoder does.

    Parameters
    ----------
    manifest : Manifest
    maps : sequence of tuple of ndarray
        Every map set in texel order, as returned by `gpuanim.maps.load_maps`.
    clip : Clip
        One of ``manifest.clips``.

    Returns
    -------
    positions : (frames, vertexCount, 3) float64
        Model-space positions.
    """
    return to_positions(manifest, stored_units(manifest, clip_texels(manifest, maps, clip)))


def clip_texels(manifest: Manifest, maps: Sequence[Tuple[np.ndarray, ...]],
                clip: Clip, frames: np.ndarray = None) -> List[np.ndarray]:
    """The RGB texels of a clip's vertices, one array per map file.

    The texels `texel_address` gives, read as whole rows: a frame's
    ``rowsPerFrame`` rows, end to end, hold its vertices in order.

    Parameters
    ----------
    frames : (k,) int or slice, optional
        Only these frames of the clip.

    Returns
    -------
    texels : list of (frames, vertexCount, 3) float64
        Stored bytes (0..255) for RGB24 files, values for RGBAHalf.
    """
    width = manifest.maps[clip.map].width
    end = clip.first_row + clip.frames * clip.rows_per_frame
    texels = []
    for m in maps[clip.map]:
        # Whole rows first (a view of a loaded map), channels last: slicing the
        # channels of an RGBA map first would copy the clip's every texel.
        block = m[clip.first_row:end].reshape(clip.frames, clip.rows_per_frame * width, -1)
        if frames is not None:
            block = block[frames]
        texels.append(block[:, :manifest.vertex_count, :3].astype(np.float64))
    return texels


def stored_units(manifest: Manifest, texels: Sequence[np.ndarray]) -> np.ndarray:
    """Combine the texels of a map set's files into stored values.

    Parameters
    ----------
    texels : sequence of (..., 3) float
        One array per file, as `clip_texels` returns (any shape).

    Returns
    -------
    units : (..., 3) float64
        The stored 0..1 value of each component for the byte precisions
        (``b / 255``, or ``(256 hi + lo) / 65535`` in rgb24x2); the
        position itself in ``half``.
    """
    if manifest.precision == "half":
        return np.asarray(texels[0], dtype=np.float64)
    if manifest.precision == "rgb24x2":
        high, low = texels
        return (256.0 * high + low) / PAIR_MAX
    return np.asarray(texels[0], dtype=np.float64) / BYTE_MAX


def to_positions(manifest: Manifest, units: np.ndarray,
                 offset=None, scale=None) -> np.ndarray:
    """Model-space positions of stored values: ``units * scale + offset``.

    Parameters
    ----------
    units : (..., 3) float
        As `stored_units` returns.
    offset, scale : (3,) float, optional
        Sampler params to use instead of the manifest's.

    Returns
    -------
    positions : (..., 3) float64
        ``units`` unchanged in ``half``.
    """
    if manifest.precision == "half":
        return np.asarray(units, dtype=np.float64)
    offset = np.asarray(manifest.offset if offset is None else offset, dtype=np.float64)
    scale = np.asarray(manifest.scale if scale is None else scale, dtype=np.float64)
    return units * scale + offset


def to_units(manifest: Manifest, positions: np.ndarray) -> np.ndarray:
    """The exact (unrounded) stored values of positions: the encoder before rounding.

    Parameters
    ----------
    positions : (..., 3) float

    Returns
    -------
    units : (..., 3) float64
        ``(p - offset) / scale`` clamped to 0..1 (0 on an axis of scale 0)
        for the byte precisions; ``positions`` in ``half``.
    """
    p = np.asarray(positions, dtype=np.float64)
    if manifest.precision == "half":
        return p
    offset = np.asarray(manifest.offset, dtype=np.float64)
    scale = np.asarray(manifest.scale, dtype=np.float64)
    safe = np.where(scale > 0, scale, 1.0)
    return np.where(scale > 0, np.clip((p - offset) / safe, 0.0, 1.0), 0.0)


def levels(manifest: Manifest) -> int:
    """The largest stored integer: 255, 65535 in rgb24x2 (0 in half: no integers)."""
    return {"rgb24x2": PAIR_MAX, "half": 0}.get(manifest.precision, BYTE_MAX)


def quantization_bound(manifest: Manifest, reference: np.ndarray) -> np.ndarray:
    """The largest error the precision's rounding allows, per component.

    Parameters
    ----------
    manifest : Manifest
    reference : (..., 3) float
        The positions that were encoded.

    Returns
    -------
    bound : (3,) or (..., 3) float64
        Per axis for the byte precisions ((3,), broadcasts against
        ``reference``); per component for ``half`` (the shape of ``reference``).
    """
    scale = np.asarray(manifest.scale, dtype=np.float64)
    if manifest.precision == "half":
        return half_bound(reference)
    if manifest.precision == "rgb24x2":
        return 0.5 * scale / PAIR_MAX
    return 0.5 * scale / BYTE_MAX


def half_bound(values: np.ndarray) -> np.ndarray:
    """Half the float16 spacing in the binade of each exact value.

    The binade is taken from the value itself, not from its float16 rounding:
    a value just below ``2**e`` may round up to ``2**e``, and its error is then
    at most half the spacing *below* ``2**e``, i.e. half of
    ``np.spacing(np.float16(value))``. Values beyond float16's range get the
    top binade's bound (they round to infinity and fail).

    Parameters
    ----------
    values : (...) float

    Returns
    -------
    bound : (...) float64
    """
    magnitude = np.abs(np.asarray(values, dtype=np.float64))
    _, exponent = np.frexp(magnitude)  # magnitude = m * 2**exponent, 0.5 <= m < 1
    binade = np.where(magnitude < 2.0 ** HALF_MIN_NORMAL_EXP, HALF_MIN_NORMAL_EXP,
                      np.minimum(exponent - 1, 15))
    return np.ldexp(0.5, binade - HALF_MANTISSA_BITS)


def noise_allowance(manifest: Manifest) -> float:
    """Float-noise allowance added to the bound: ``1e-6 * m``.

    ``m`` is the largest coordinate magnitude in the manifest's bounds.
    """
    extent = np.abs(np.concatenate([manifest.bounds_min, manifest.bounds_max]))
    return NOISE_RELATIVE * float(extent.max())
