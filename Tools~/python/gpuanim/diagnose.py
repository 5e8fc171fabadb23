"""Name the likely cause of a failing clip, from the data.

Every candidate cause is tried on the clip (`gpuanim.causes_stored`,
`gpuanim.causes_layout`): undone where it can be undone (the sRGB transfer,
the clipping, the sampler params, the vertex order), modelled where it cannot
(a half-texel or half-frame blend). A candidate *explains* the failure when
the error left is within the bound the fix leaves for nearly every component
(`EXPLAINED_FRACTION`) and the RMS error falls (`EXPLAINED_GAIN`); failing
that, one that cuts the RMS error `POSSIBLE_GAIN` times is a *possible* cause
if it also brings half the failing components within (`POSSIBLE_SHARE`). The
error size alone names nothing.

Memory: a diagnosis decodes a sample of the failing clip's frames
(`DIAGNOSIS_VERTEX_FRAMES`) and reads that clip's whole reference (float32, as
the check holds it); of the other clips only their first and last frames
(`gpuanim.clipdata.BundleData`).
"""

from dataclasses import dataclass, field
from typing import Any, Dict, List

import numpy as np

from . import causes_layout, causes_stored
from .clipdata import BundleData, ClipData
from .tolerances import EXPLAINED_FRACTION, EXPLAINED_GAIN, POSSIBLE_GAIN, POSSIBLE_SHARE
from .trial import Trial, max_steps, rms_steps, within

# cause -> (title, advice), in the user's words.
CAUSES: Dict[str, tuple] = {
    "vertex-order": ("vertex order mismatch",
                     "re-bake from the mesh the reference frames come from (a reimport can "
                     "reorder vertices), or re-export the reference frames"),
    "srgb": ("map decoded as sRGB",
             "treat the map as linear data: sRGB off on import, no colour conversion on export"),
    "half-texel": ("half-texel shift",
                   "sample texel centres, u = (x + 0.5) / W and v = (y + 0.5) / H, and do not "
                   "resample the map"),
    "half-frame": ("half-frame shift",
                   "sample frame f at t = f * length / frames (looping) or "
                   "f * length / (frames - 1)"),
    "clipped": ("values clipped at 0 or 1 (bounds too small)",
                "bake the bounds over every frame of every clip"),
    "sampler-params": ("wrong sampler params",
                       "write the offset and scale the maps were encoded with (re-bake, or "
                       "re-export the manifest with the maps)"),
    "flipped": ("map flipped vertically",
                "write texel row 0 at the bottom of the texture, as Unity does (PNG row r holds "
                "texel row H - 1 - r); do not flip the image on export or import"),
    "channels": ("red and blue swapped",
                 "write the map as RGB, not BGR (System.Drawing and some image libraries order "
                 "channels BGR)"),
    "hi-lo": ("high and low bytes swapped",
              "list the high-byte file first in maps[].files, then the low-byte file"),
}

# Diagnoses look at most this many vertex-frames of a clip (whole frames, evenly
# spaced): enough to tell the causes apart, and they stay fast on long clips.
DIAGNOSIS_VERTEX_FRAMES = 50_000

CANDIDATES = (causes_layout.vertex_order, causes_stored.srgb, causes_layout.half_texel,
              causes_layout.half_frame, causes_stored.clipped, causes_stored.sampler_params,
              causes_stored.map_order)


@dataclass
class Diagnosis:
    """A cause that fits a failing clip, with the numbers that show it.

    Attributes
    ----------
    cause : str
        A key of `CAUSES`.
    explained : bool
        True: the fix brings the clip within its bound (likely cause); False:
        it only cuts the error (possible cause).
    text : str
        What was found.
    steps_before, steps_after : float
        RMS error in quantization steps before and after the fix.
    max_steps_before, max_steps_after : float
        Largest error in steps before and after.
    within_before, within_after : float
        Fraction of components within the bound before the fix, and within
        the fix's bound after it.
    evidence : dict
        The candidate's own numbers.
    """

    cause: str
    explained: bool
    text: str
    steps_before: float
    steps_after: float
    max_steps_before: float
    max_steps_after: float
    within_before: float
    within_after: float
    evidence: Dict[str, Any] = field(default_factory=dict)
    slack: float = 1.0  # the fix's mean bound over the clip's: 1 exact, 2 half-texel

    @property
    def title(self) -> str:
        return CAUSES[self.cause][0]

    @property
    def advice(self) -> str:
        return CAUSES[self.cause][1]

    def sentence(self, verdict: str = None) -> str:
        """One line: verdict, title, evidence, before and after, advice."""
        verdict = verdict or ("likely cause" if self.explained else "possible cause")
        return (f"{verdict}: {self.title}: {self.text}; that fix takes the RMS error from "
                f"{self.steps_before:.3g} to {self.steps_after:.3g} steps (max "
                f"{self.max_steps_before:.3g} to {self.max_steps_after:.3g}), "
                f"{100 * self.within_after:.1f}% of values within bound. Fix: {self.advice}")


def diagnose_clip(bundle: BundleData, data: ClipData) -> List[Diagnosis]:
    """The causes that fit a failing clip, best first.

    Returns every candidate that explains the failure, ordered by the error
    left; or, when none does, the one possible cause that helps most; or [].
    A long clip is judged on `DIAGNOSIS_VERTEX_FRAMES` of its vertex-frames.
    """
    data = data.sampled(DIAGNOSIS_VERTEX_FRAMES)
    best: Dict[str, tuple] = {}
    for candidate in CANDIDATES:
        for trial in candidate(bundle, data):
            diagnosis = _judge(data, trial)
            # Of a cause's variants: explained first, then one not fitted, then the best.
            key = (not diagnosis.explained, trial.fitted, _rank(diagnosis))
            if trial.cause not in best or key < best[trial.cause][0]:
                best[trial.cause] = (key, diagnosis)
    found = sorted((d for _, d in best.values()), key=_rank)
    explained = [d for d in found if d.explained]
    if explained:
        return explained
    possible = [d for d in found if d.steps_after * POSSIBLE_GAIN <= d.steps_before and
                1.0 - d.within_after <= (1.0 - POSSIBLE_SHARE) * (1.0 - d.within_before)]
    return possible[:1]


def _judge(data: ClipData, trial: Trial) -> Diagnosis:
    before = data.error if trial.before is None else trial.before
    steps_before, steps_after = rms_steps(before, trial.step), rms_steps(trial.error, trial.step)
    # Before the fix, components are judged against the clip's own bound.
    bound_before = data.bound if trial.before is None else trial.bound
    fraction = within(trial.error, trial.bound, data.allowance)
    explained = fraction >= EXPLAINED_FRACTION and \
        steps_after * EXPLAINED_GAIN <= steps_before
    return Diagnosis(cause=trial.cause, explained=explained, text=trial.text,
                     steps_before=steps_before, steps_after=steps_after,
                     max_steps_before=max_steps(before, trial.step),
                     max_steps_after=max_steps(trial.error, trial.step),
                     within_before=within(before, bound_before, data.allowance),
                     within_after=fraction, evidence=trial.evidence,
                     slack=float(np.mean(np.broadcast_to(trial.bound, trial.error.shape)) /
                                 max(float(np.mean(data.bound)), 1e-300)))


def _rank(d: Diagnosis):
    """Explained first; then the fix that leaves the least error, counted against how
    loose its own bound is (two fixes that fit alike: the tighter model wins)."""
    return (not d.explained, d.steps_after / max(d.steps_before, 1e-300) * d.slack)
