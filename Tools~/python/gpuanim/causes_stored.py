"""Candidate causes in the stored values: sRGB conversion, clipping, sampler params, and
texels read in the wrong places (a flipped map, swapped channels or byte files).

Each function takes a failing clip's `ClipData` and returns `Trial`s: the
error once the candidate is undone, against the bound that leaves.
"""

from typing import List

import numpy as np

from .clipdata import BundleData, ClipData
from .decode import levels, stored_units, to_positions
from .maps import png_chunks
from .rules import spec_sampler_params
from .tolerances import FIT_STANDARD_ERRORS
from .trial import Trial


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1 decoding, 0..1 to 0..1."""
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def linear_to_srgb(v: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1 encoding, 0..1 to 0..1."""
    return np.where(v <= 0.0031308, 12.92 * v, 1.055 * np.maximum(v, 0) ** (1 / 2.4) - 0.055)


# What the map holds -> the transfer that undoes it.
SRGB_VARIANTS = {"sRGB-to-linear": linear_to_srgb, "linear-to-sRGB": srgb_to_linear}


def srgb(bundle: BundleData, data: ClipData) -> List[Trial]:
    """The map's bytes went through the sRGB transfer (one way or the other).

    Undo it on every file of the map set, ``b' = 255 T(b / 255)``. A stored
    byte ``c`` stands for anything that rounds to it, so the original lies in
    ``255 T((c -+ 0.5) / 255)``: the fix's bound is that interval's half-width
    (through the decode's weights) plus the original quantization bound.
    """
    m = bundle.manifest
    if m.precision == "half":
        return []
    chunks = sorted({c for name in m.maps[data.clip.map].files
                     for c in png_chunks(m.folder / name) if c in ("sRGB", "gAMA", "iCCP")})
    trials = []
    for held, undo in SRGB_VARIANTS.items():
        fixed, spread = [], []
        for bytes_ in data.texels:
            value = 255.0 * undo(bytes_ / 255.0)
            low = 255.0 * undo(np.maximum(bytes_ - 0.5, 0.0) / 255.0)
            high = 255.0 * undo(np.minimum(bytes_ + 0.5, 255.0) / 255.0)
            fixed.append(value)
            spread.append(np.maximum(value - low, high - value))
        scale = np.asarray(m.scale)
        after = to_positions(m, stored_units(m, fixed))
        text = (f"the map holds {held} converted values: with the transfer undone on its "
                f"bytes it decodes to the reference")
        if chunks:
            text += f" (its PNG carries {', '.join(chunks)})"
        trials.append(Trial("srgb", text, np.abs(after - data.reference),
                            data.bound + stored_units(m, spread) * scale, data.step(),
                            evidence={"mapHolds": held, "colourChunks": chunks}))
    return trials


def clipped(bundle: BundleData, data: ClipData) -> List[Trial]:
    """Reference values beyond the sampler range, stored at 0 or the top value.

    The fix clamps the reference into the range: if the clip then passes,
    the range (the bounds) was too small.
    """
    m = bundle.manifest
    if m.precision == "half":
        return []
    low = np.asarray(m.offset)
    high = low + np.asarray(m.scale)
    ref, units, slack = data.reference, data.units, data.allowance
    below, above = ref < low - slack, ref > high + slack
    outside = int(np.count_nonzero(below | above))
    if not outside:
        return []
    at_limit = int(np.count_nonzero((below & (units == 0)) | (above & (units == 1))))
    beyond = np.maximum(np.max(low - ref, axis=(0, 1)), np.max(ref - high, axis=(0, 1)))
    text = (f"{outside} reference value(s) lie outside the sampler range "
            f"{_vec(low)}..{_vec(high)}, by up to {_vec(np.maximum(beyond, 0))}, and "
            f"{at_limit} of them are stored at 0 or {levels(m)}: the bounds are too small")
    return [Trial("clipped", text, np.abs(data.decoded - np.clip(ref, low, high)),
                  data.bound, data.step(),
                  evidence={"outside": outside, "storedAtLimit": at_limit,
                            "beyond": np.maximum(beyond, 0).tolist()})]


def sampler_params(bundle: BundleData, data: ClipData) -> List[Trial]:
    """The maps were encoded with other sampler params than the manifest's.

    Refit ``p = u * scale + offset`` per axis by least squares on the stored
    values ``u``; the fix's bound is the quantization bound of the fitted
    scale plus `FIT_STANDARD_ERRORS` standard errors of the fitted line.
    """
    m = bundle.manifest
    if m.precision == "half":
        return []
    u = data.units.reshape(-1, 3)
    p = data.reference.reshape(-1, 3)
    n = len(u)
    offset, scale = np.array(m.offset), np.array(m.scale)
    spread = np.zeros_like(u)
    for axis in range(3):
        du = u[:, axis] - u[:, axis].mean()
        sxx = float(du @ du)
        if sxx > 0:
            scale[axis] = float(du @ (p[:, axis] - p[:, axis].mean())) / sxx
        offset[axis] = float(np.mean(p[:, axis] - u[:, axis] * scale[axis]))
        residual = p[:, axis] - (u[:, axis] * scale[axis] + offset[axis])
        sigma = np.sqrt(float(residual @ residual) / max(n - 2, 1))
        spread[:, axis] = sigma * np.sqrt(1.0 / n + (du * du / sxx if sxx > 0 else 0.0))
    trials = _bounds_params(m, data)
    if np.allclose(offset, m.offset, rtol=0, atol=data.allowance) and \
            np.allclose(scale, m.scale, rtol=0, atol=data.allowance):
        return trials  # the manifest's params are already the best fit
    after = to_positions(m, data.units, offset, scale)
    # The fitted scale's quantization bound, widened by the fit's own uncertainty.
    bound = 0.5 * np.abs(scale) / levels(m) + \
        FIT_STANDARD_ERRORS * spread.reshape(data.reference.shape)
    text = (f"refit by least squares, the maps decode with offset {_vec(offset)} scale "
            f"{_vec(scale)}; the manifest says offset {_vec(m.offset)} scale {_vec(m.scale)}")
    return trials + [Trial("sampler-params", text, np.abs(after - data.reference), bound,
                           data.step(), evidence={"offsetFound": offset.tolist(),
                                                  "scaleFound": scale.tolist(),
                                                  "from": "least-squares fit"},
                           fitted=True)]


def _bounds_params(m, data: ClipData) -> List[Trial]:
    """The params the spec's formula gives for the manifest's bounds, where they differ."""
    offset, scale = spec_sampler_params(m)
    if np.array_equal(offset, m.offset) and np.array_equal(scale, m.scale):
        return []
    after = to_positions(m, data.units, offset, scale)
    bound = np.broadcast_to(0.5 * scale / levels(m), data.reference.shape)
    text = (f"decoded with the params the bounds give, offset {_vec(offset)} scale "
            f"{_vec(scale)}, instead of the manifest's offset {_vec(m.offset)} scale "
            f"{_vec(m.scale)}")
    return [Trial("sampler-params", text, np.abs(after - data.reference), bound, data.step(),
                  evidence={"offsetFound": offset.tolist(), "scaleFound": scale.tolist(),
                            "from": "bounds"})]


def _vec(values) -> str:
    return "[" + ", ".join(f"{float(v):.6g}" for v in values) + "]"


def map_order(bundle: BundleData, data: ClipData) -> List[Trial]:
    """The map's texels hold the right values in the wrong places or channels.

    Three faults of image code around a bake, each undone by reading the map the
    other way and decoding again, with the clip's own bound:

    - ``flipped``: rows upside down (texel row ``y`` holds row ``H - 1 - y``):
      PNG stores rows top first, Unity's textures bottom first;
    - ``channels``: red and blue swapped (BGR image libraries, System.Drawing);
    - ``hi-lo``: ``rgb24x2``'s high and low byte files swapped.
    """
    m = bundle.manifest
    maps = bundle.maps[data.clip.map]
    height = m.maps[data.clip.map].height
    y, x = data.address
    flipped = [np.asarray(file[height - 1 - y, x[None, :], :3], np.float64) for file in maps]
    variants = [("flipped", flipped, "the map is upside down: read with its rows flipped "
                                     "(texel row y as row H - 1 - y) it decodes to the reference"),
                ("channels", [t[..., ::-1] for t in data.texels],
                 "the map's red and blue channels are swapped (BGR): read as RGB it decodes to "
                 "the reference")]
    if len(data.texels) == 2:
        variants.append(("hi-lo", data.texels[::-1], "the high- and low-byte files of the map "
                                                      "set are swapped: read the other way round "
                                                      "they decode to the reference"))
    trials = []
    for cause, texels, text in variants:
        after = to_positions(m, stored_units(m, texels))
        trials.append(Trial(cause, text, np.abs(after - data.reference), data.bound, data.step()))
    return trials
