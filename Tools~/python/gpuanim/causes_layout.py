"""Candidate causes in where values sit: vertex order, half-texel and half-frame shifts.

Each function takes a failing clip's `ClipData` and returns `Trial`s: the
error once the candidate is undone (or its fault modelled), against the bound
that leaves.
"""

from typing import List

import numpy as np

from .clipdata import BundleData, ClipData
from .decode import quantization_bound, stored_units, to_positions
from .tolerances import MATCH_FRAMES, MATCH_VERTICES
from .trial import Trial

# Nearest-neighbour search memory: at most this many distances at a time.
_DISTANCES_AT_ONCE = 4_000_000


def vertex_order(bundle: BundleData, data: ClipData) -> List[Trial]:
    """The maps hold the vertices in another order than the reference.

    Each sampled decoded vertex is matched to the reference vertex whose path
    over a few frames is nearest; the fix decodes every frame with that
    order. Vertices that coincide (seams) match either way at no cost.
    """
    frames, vertices = data.reference.shape[:2]
    if vertices < 2:
        return []
    sample = np.unique(np.linspace(0, vertices - 1, min(vertices, MATCH_VERTICES)).astype(int))
    picked = np.unique(np.linspace(0, frames - 1, min(frames, MATCH_FRAMES)).astype(int))
    # Paths as (vertices, 3 * frames) rows, centred to keep the distances exact.
    ref = data.reference[picked].transpose(1, 0, 2).reshape(vertices, -1)
    centre = ref.mean(axis=0)
    ref = ref - centre
    dec = data.decoded[picked][:, sample].transpose(1, 0, 2).reshape(len(sample), -1) - centre
    if not np.all(np.isfinite(dec)):
        return []
    ref_norm = np.einsum("ij,ij->i", ref, ref)
    match = np.empty(len(sample), dtype=int)
    best = np.empty(len(sample))
    chunk = max(1, _DISTANCES_AT_ONCE // vertices)
    for start in range(0, len(sample), chunk):
        part = dec[start:start + chunk]
        distance = ref_norm[None, :] - 2.0 * part @ ref.T  # + |part|^2, the same per row
        match[start:start + chunk] = np.argmin(distance, axis=1)
        best[start:start + chunk] = distance[np.arange(len(part)), match[start:start + chunk]]
    own = ref_norm[sample] - 2.0 * np.einsum("ij,ij->i", dec, ref[sample])
    tiny = 1e-9 * (float(ref_norm.max()) + 1.0)
    moved = (match != sample) & (best < own - tiny)
    if not moved.any():
        return []
    after = np.abs(data.decoded[:, sample] - data.reference[:, match])
    bound = np.broadcast_to(quantization_bound(bundle.manifest, data.reference[:, match]),
                            after.shape)
    share = float(moved.mean())
    text = (f"matched by their paths over {len(picked)} frame(s), {int(moved.sum())} of "
            f"{len(sample)} sampled vertices ({100 * share:.0f}%) belong to another reference "
            "vertex: the maps and the reference frames order the vertices differently")
    return [Trial("vertex-order", text, after, bound, data.step(bound),
                  before=data.error[:, sample],
                  evidence={"sampled": int(len(sample)), "moved": int(moved.sum()),
                            "movedFraction": share, "framesCompared": int(len(picked))})]


# (dx, dy) of the neighbour a texel is blended with, and the words for it.
SHIFTS = {(1, 0): "the next column (vertex)", (-1, 0): "the previous column (vertex)",
          (0, 1): "the next row", (0, -1): "the previous row",
          (1, 1): "the next column and row", (-1, -1): "the previous column and row",
          (1, -1): "the next column and previous row", (-1, 1): "the previous column and next row"}


def half_texel(bundle: BundleData, data: ClipData) -> List[Trial]:
    """The map was sampled half a texel off its centres: texels blend with neighbours.

    Models the fault: the exact encoding of the reference (every clip of the
    map set, padding zeros) is averaged with its neighbour column and/or row,
    clamped at the edges; the data is compared with that. The fix's bound is
    the original bound plus the re-rounding of the blend (half a unit of each
    file's byte).
    """
    m = bundle.manifest
    height, width = m.maps[data.clip.map].height, m.maps[data.clip.map].width
    y, x = data.address
    x = np.broadcast_to(x[None, :], y.shape)
    # Only the rows the taps read: the clip's own and the ones beside them.
    rows = np.unique(np.concatenate([y.ravel(), np.clip(y - 1, 0, height - 1).ravel(),
                                     np.clip(y + 1, 0, height - 1).ravel()]))
    ideal = bundle.ideal_rows(data, rows)
    rounding = stored_units(m, [np.full(3, 0.5)] * len(data.texels)) * (
        1.0 if m.precision == "half" else np.asarray(m.scale))
    trials = []
    for (dx, dy), words in SHIFTS.items():
        if (dx and width == 1) or (dy and height == 1):
            continue
        xs = [x] + ([np.clip(x + dx, 0, width - 1)] if dx else [])
        ys = [y] + ([np.clip(y + dy, 0, height - 1)] if dy else [])
        taps = [ideal[np.searchsorted(rows, b), a] for b in ys for a in xs]
        model = to_positions(m, np.mean(taps, axis=0))
        if m.precision == "half":
            bound = 2.0 * quantization_bound(m, np.max(np.abs(taps), axis=0))
        else:
            bound = data.bound + rounding
        text = (f"each texel holds the average of itself and {words}, as when the map is "
                "sampled or resampled at texel corners, not centres")
        if dy and not dx and data.clip.rows_per_frame == 1:
            text += " (with one row a frame, rows are frames: a half-frame blend looks alike)"
        trials.append(Trial("half-texel", text, np.abs(data.decoded - model), bound,
                            data.step(), evidence={"dx": dx, "dy": dy}))
    return trials


def half_frame(bundle: BundleData, data: ClipData) -> List[Trial]:
    """The frames were sampled half a frame step late (or early).

    Models the fault: each reference frame averaged with the next (or the
    previous) one, wrapping in a looping clip and holding the end pose
    otherwise; the data is compared with that, against the quantization bound.
    """
    ref = data.full_reference
    frames = len(ref)
    if frames < 2:
        return []
    trials = []
    for step, words in ((1, "late"), (-1, "early")):
        index = data.frames + step
        index = index % frames if data.clip.loop else np.clip(index, 0, frames - 1)
        model = 0.5 * (data.reference + ref[index])
        bound = np.broadcast_to(quantization_bound(bundle.manifest, model), model.shape)
        text = (f"each frame is the average of reference frames f and f{step:+d}: the clip "
                f"was sampled half a frame {words}")
        trials.append(Trial("half-frame", text, np.abs(data.decoded - model), bound,
                            data.step(), evidence={"frames": step / 2}))
    return trials
