"""Check a bundle: the spec rules, then every clip's decode against its reference frames."""

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Tuple, Union

import numpy as np

from .clipdata import BundleData, ClipData
from .diagnose import Diagnosis, diagnose_clip
from .findings import Finding
from .manifest import Manifest, load_manifest
from .maps import load_maps
from .reference import load_reference
from .rules import manifest_rules, map_rules, reference_rules

# Frames of each clip kept for the report's silhouettes: the worst and these
# evenly spaced ones.
PREVIEW_FRAMES = 3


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
    frame_mean_steps : (frames,) float64
        Mean error of each frame, in quantization steps.
    frame_max_steps : (frames,) float64
        Largest error of each frame, in quantization steps.
    diagnoses : list of Diagnosis
        Causes that fit, best first; empty for a clip that passes.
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
    frame_mean_steps: np.ndarray = None
    frame_max_steps: np.ndarray = None
    diagnoses: List[Diagnosis] = field(default_factory=list)


@dataclass
class Preview:
    """A few frames of one clip, decoded and reference, for the silhouettes.

    ``frames`` : (k,) int; ``decoded``, ``reference`` : (k, vertexCount, 3).
    """

    clip: str
    frames: np.ndarray
    decoded: np.ndarray
    reference: np.ndarray
    steps: np.ndarray  # (k,) largest error of each frame, in steps
    over: np.ndarray   # (k, vertexCount) bool: the vertex is over its bound


@dataclass
class BundleReport:
    """The result of `check_bundle`.

    Attributes
    ----------
    path : Path
        The bundle folder.
    manifest : Manifest
    clips : list of ClipReport
        In clip-table order.
    findings : list of Finding
        Spec rules that failed, and notes.
    texel_steps : list of (H, W) float32
        Per map set, the largest error (in steps) of the vertex at each texel
        over its axes; NaN where no vertex is.
    previews : list of Preview
        Per clip, a few frames for the report's silhouettes.
    maps : list of tuple of ndarray
        The loaded maps (see `gpuanim.maps.load_maps`), for the report.
    """

    path: Path
    manifest: Manifest
    clips: List[ClipReport]
    findings: List[Finding] = field(default_factory=list)
    texel_steps: List[np.ndarray] = field(default_factory=list)
    previews: List[Preview] = field(default_factory=list)
    maps: list = field(default_factory=list, repr=False)

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.clips) and not any(f.failed for f in self.findings)

    def causes(self) -> Dict[str, List[Tuple[str, Diagnosis]]]:
        """Cause -> [(clip name, its diagnosis)], in order of first appearance."""
        found: Dict[str, List[Tuple[str, Diagnosis]]] = {}
        for clip in self.clips:
            for d in clip.diagnoses:
                found.setdefault(d.cause, []).append((clip.name, d))
        return found


def check_bundle(path: Union[str, Path]) -> BundleReport:
    """Check a bundle: spec rules, decode and compare every clip, diagnose failures.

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
    clips = [ClipData(manifest, maps, clip, load_reference(manifest, clip))
             for clip in manifest.clips]
    bundle = BundleData(manifest, maps, clips)
    findings = manifest_rules(manifest) + map_rules(manifest, maps) + \
        reference_rules(manifest, [c.reference for c in clips])
    texel_steps = [np.full((m.height, m.width), np.nan, np.float32) for m in manifest.maps]
    reports, previews = [], []
    for data in clips:
        report = compare(data)
        if not report.passed:
            report.diagnoses = diagnose_clip(bundle, data)
        y, x = data.address
        texel_steps[data.clip.map][y, x[None, :]] = data.steps.max(axis=2)
        previews.append(_preview(data, report))
        reports.append(report)
        data.release()
    return BundleReport(path=manifest.folder, manifest=manifest, clips=reports,
                        findings=findings, texel_steps=texel_steps, previews=previews,
                        maps=maps)


def compare(data: ClipData) -> ClipReport:
    """Compare one clip's decode with its reference.

    Parameters
    ----------
    data : ClipData

    Returns
    -------
    report : ClipReport
    """
    error, steps = data.error, data.steps
    excess = error - data.compact_bound
    worst = np.unravel_index(int(np.argmax(excess)), error.shape)
    frame_max_steps = steps.max(axis=(1, 2))
    return ClipReport(
        name=data.clip.name, frames=error.shape[0],
        max_error=error.max(axis=(0, 1)), mean_error=error.mean(axis=(0, 1)),
        max_steps=float(frame_max_steps.max()), bound=float(data.compact_bound.max()),
        allowance=data.allowance, passed=bool(excess[worst] <= data.allowance),
        frame_max_error=error.max(axis=(1, 2)), worst=tuple(int(i) for i in worst),
        frame_mean_steps=steps.mean(axis=(1, 2)), frame_max_steps=frame_max_steps)


def _preview(data: ClipData, report: ClipReport) -> Preview:
    frames = report.frames
    chosen = set(np.linspace(0, frames - 1, min(frames, PREVIEW_FRAMES)).astype(int).tolist())
    chosen.add(int(np.argmax(report.frame_max_steps)))
    chosen = np.array(sorted(chosen))
    over = np.any(data.error[chosen] > data.bound[chosen] + data.allowance, axis=2)
    return Preview(clip=report.name, frames=chosen, decoded=data.decoded[chosen].copy(),
                   reference=data.reference[chosen].copy(),
                   steps=report.frame_max_steps[chosen], over=over)
