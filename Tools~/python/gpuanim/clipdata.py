"""One clip's arrays, decoded on demand: what the comparison and the diagnoses read."""

from functools import cached_property
from typing import List, Sequence, Tuple

import numpy as np

from .decode import (clip_texels, noise_allowance, quantization_bound, stored_units,
                     texel_address, to_positions, to_units)
from .manifest import Clip, Manifest


class ClipData:
    """A clip of a loaded bundle: its reference frames and, on first use, its decode.

    Parameters
    ----------
    manifest : Manifest
    maps : sequence of tuple of ndarray
        Every map set, as `gpuanim.maps.load_maps` returns.
    clip : Clip
    reference : (frames, vertexCount, 3) float64
    """

    def __init__(self, manifest: Manifest, maps: Sequence[Tuple[np.ndarray, ...]],
                 clip: Clip, reference: np.ndarray):
        self.manifest, self.maps, self.clip, self.reference = manifest, maps, clip, reference
        self.allowance = noise_allowance(manifest)
        # Which of the clip's frames these arrays hold, and the whole clip's reference.
        self.frames = np.arange(len(reference))
        self.full_reference = reference

    def sampled(self, vertex_frames: int) -> "ClipData":
        """The same clip with at most ``vertex_frames / vertexCount`` frames (at least 2),
        evenly spaced; itself when it is small enough."""
        count = max(2, vertex_frames // max(self.manifest.vertex_count, 1))
        if count >= len(self.frames):
            return self
        pick = np.unique(np.linspace(0, len(self.frames) - 1, count).astype(int))
        part = ClipData(self.manifest, self.maps, self.clip, self.reference[pick])
        part.frames, part.full_reference = self.frames[pick], self.full_reference
        return part

    @cached_property
    def address(self) -> Tuple[np.ndarray, np.ndarray]:
        """``(y, x)``: (frames, vertexCount) rows and (vertexCount,) columns."""
        y, x = texel_address(self.manifest, self.clip)
        return y[self.frames], x

    @cached_property
    def texels(self) -> List[np.ndarray]:
        """(frames, vertexCount, 3) float64 per map file: bytes, or half values."""
        whole = len(self.frames) == self.clip.frames
        return clip_texels(self.manifest, self.maps, self.clip, None if whole else self.frames)

    @cached_property
    def units(self) -> np.ndarray:
        """(frames, vertexCount, 3) float64: stored 0..1 values (positions in half)."""
        return stored_units(self.manifest, self.texels)

    @cached_property
    def decoded(self) -> np.ndarray:
        """(frames, vertexCount, 3) float64: the spec decoder's positions."""
        return to_positions(self.manifest, self.units)

    @cached_property
    def error(self) -> np.ndarray:
        """(frames, vertexCount, 3) float64: ``|decoded - reference|``, NaN as infinity."""
        error = np.abs(self.decoded - self.reference)
        error[np.isnan(error)] = np.inf  # a NaN texel is as wrong as can be
        return error

    @cached_property
    def compact_bound(self) -> np.ndarray:
        """The quantization bound: (3,) per axis, or (frames, vertexCount, 3) in half."""
        return quantization_bound(self.manifest, self.reference)

    @cached_property
    def bound(self) -> np.ndarray:
        """(frames, vertexCount, 3) float64 broadcast view: the quantization bound."""
        return np.broadcast_to(self.compact_bound, self.reference.shape)

    @cached_property
    def steps(self) -> np.ndarray:
        """(frames, vertexCount, 3) float64: the error in quantization steps.

        ``error / (2 * bound)``; on an axis with a zero step, 0 while the error
        is within the noise allowance and infinity otherwise.
        """
        step = 2.0 * self.compact_bound
        with np.errstate(divide="ignore", invalid="ignore"):
            steps = self.error / step
        if np.any(step == 0):
            steps = np.where(step > 0, steps, np.where(self.error <= self.allowance, 0.0, np.inf))
        return steps

    def step(self, bound: np.ndarray = None) -> np.ndarray:
        """The unit errors are measured in: the quantization step ``2 * bound``.

        An axis with a zero step (scale 0) uses the noise allowance instead,
        so that a ratio is always finite.
        """
        if bound is None:
            if "_step" not in self.__dict__:
                self.__dict__["_step"] = self.step(self.bound)
            return self.__dict__["_step"]
        return np.maximum(2.0 * bound, max(self.allowance, np.finfo(float).tiny))

    def release(self) -> None:
        """Drop the decoded arrays (the reference stays); they are rebuilt on use."""
        for name in ("texels", "units", "decoded", "error", "compact_bound", "bound", "steps",
                     "_step"):
            self.__dict__.pop(name, None)


class BundleData:
    """Every clip of a loaded bundle, and the map-wide arrays diagnoses share.

    Parameters
    ----------
    manifest : Manifest
    maps : sequence of tuple of ndarray
    clips : list of ClipData
        In clip-table order.
    """

    def __init__(self, manifest: Manifest, maps: Sequence[Tuple[np.ndarray, ...]],
                 clips: List[ClipData]):
        self.manifest, self.maps, self.clips = manifest, maps, clips

    def ideal_units(self, around: ClipData) -> np.ndarray:
        """(H, W, 3) float64: the map set of a clip as an exact encoder would store it.

        The reference frames' unrounded stored values (`to_units`) at their
        texels, padding texels 0 as the spec has them; filled only where a
        texel of ``around`` (its frames, sampled or not) or a neighbour of one
        can be: those frames and the ones beside them, and the end frames of
        the clips it shares the map with. Elsewhere 0.
        """
        index = around.clip.map
        map_set = self.manifest.maps[index]
        ideal = np.zeros((map_set.height, map_set.width, 3))
        for data in self.clips:
            if data.clip.map != index:
                continue
            last = data.clip.frames - 1
            if data.clip == around.clip:
                frames = np.concatenate([around.frames - 1, around.frames, around.frames + 1])
            else:
                frames = np.array([0, last])
            frames = np.unique(np.clip(frames, 0, last))
            y, x = texel_address(self.manifest, data.clip)
            ideal[y[frames], x[None, :]] = to_units(self.manifest, data.full_reference[frames])
        return ideal
