"""Check a bundle: decode every clip and compare it with its reference frames."""

from dataclasses import dataclass
from pathlib import Path
from typing import List, Tuple, Union

import numpy as np

from .decode import decode_clip, noise_allowance, quantization_bound
from .manifest import Manifest, load_manifest
from .maps import load_maps
from .reference import load_reference


@dataclass
class ClipReport:
    """How far one clip's decoded positions are from its reference frames.

    Attributes
    ----------
    name : str
    frames : int
    max_error, mean_error : (3,) float64
        Largest and mean absolute error per axis, in model units.
    max_steps : float
        Largest error in quantization steps (``error / (2 * bound)``, so the
        bound is 0.5); an axis with a zero step counts 0 while its error is
        within the noise allowance, infinity otherwise.
    bound : float
        The quantization bound in model units, the largest over axes (and over
        components in ``half``, where it varies with the value).
    allowance : float
        The float-noise allowance added to the bound.
    passed : bool
        Every component's error is within its bound plus the allowance.
    frame_max_error : (frames,) float64
        Largest error over the vertices and axes of each frame.
    worst : (int, int, int)
        Frame, vertex and axis of the component furthest over (or least under)
        its bound.
    """

    name: str
    frames: int
    max_error: np.ndarray
    mean_error: np.ndarray
    max_steps: float
    bound: float
    allowance: float
    passed: bool
    frame_max_error: np.ndarray
    worst: Tuple[int, int, int]


@dataclass
class BundleReport:
    """The result of `check_bundle`: the manifest and one report per clip."""

    path: Path
    manifest: Manifest
    clips: List[ClipReport]

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.clips)


def check_bundle(path: Union[str, Path]) -> BundleReport:
    """Decode every clip of a bundle and compare it with its reference frames.

    Parameters
    ----------
    path : str or Path
        The bundle folder, or its manifest.json.

    Returns
    -------
    report : BundleReport

    Raises
    ------
    BundleError
        The bundle cannot be checked (missing, malformed or inconsistent files).
    """
    manifest = load_manifest(path)
    maps = load_maps(manifest)
    allowance = noise_allowance(manifest)
    clips = [compare_clip(manifest, clip.name, decode_clip(manifest, maps, clip),
                          load_reference(manifest, clip), allowance)
             for clip in manifest.clips]
    return BundleReport(path=manifest.folder, manifest=manifest, clips=clips)


def compare_clip(manifest: Manifest, name: str, decoded: np.ndarray,
                 reference: np.ndarray, allowance: float) -> ClipReport:
    """Compare decoded positions with the reference.

    Parameters
    ----------
    manifest : Manifest
    name : str
        The clip's name.
    decoded, reference : (frames, vertexCount, 3) float
    allowance : float
        Float-noise allowance in model units.

    Returns
    -------
    report : ClipReport
    """
    error = np.abs(decoded - reference)
    error[np.isnan(error)] = np.inf  # a NaN texel is as wrong as can be
    bound = np.broadcast_to(quantization_bound(manifest, reference), error.shape)
    step = 2.0 * bound
    with np.errstate(divide="ignore", invalid="ignore"):
        steps = np.where(step > 0, error / step, np.where(error <= allowance, 0.0, np.inf))
    excess = error - bound
    worst = np.unravel_index(int(np.argmax(excess)), error.shape)
    return ClipReport(
        name=name, frames=error.shape[0],
        max_error=error.max(axis=(0, 1)), mean_error=error.mean(axis=(0, 1)),
        max_steps=float(steps.max()), bound=float(bound.max()), allowance=allowance,
        passed=bool(np.all(error <= bound + allowance)),
        frame_max_error=error.max(axis=(1, 2)),
        worst=tuple(int(i) for i in worst))
