"""A candidate fix for a failing clip, and how well it fits the data."""

from dataclasses import dataclass, field
from typing import Any, Dict, Optional

import numpy as np


@dataclass
class Trial:
    """The error that is left once one candidate cause is undone (or modelled).

    Attributes
    ----------
    cause : str
        A key of `gpuanim.diagnose.CAUSES`.
    text : str
        What the candidate found, with its numbers, in the user's words.
    error : (...) float
        The error left: ``|fixed decode - reference|``, or ``|decode - the
        decode this fault would give|``.
    bound : (...) float
        What the fix leaves allowed per component (the quantization bound,
        widened where the fix itself loses precision); the noise allowance is
        added on top. Broadcasts against ``error``.
    step : (...) float
        The clip's quantization step for the same components, to express
        errors in steps.
    before : (...) float, optional
        The error before the fix on the same components, when ``error``
        covers a sample only; None: the whole clip.
    evidence : dict
        JSON-ready numbers behind ``text``.
    fitted : bool
        The fix was fitted to this data (a least-squares refit); of two fixes
        of one cause that both explain a clip, the one not fitted is shown.
    """

    cause: str
    text: str
    error: np.ndarray
    bound: np.ndarray
    step: np.ndarray
    before: Optional[np.ndarray] = None
    evidence: Dict[str, Any] = field(default_factory=dict)
    fitted: bool = False


def rms_steps(error: np.ndarray, step: np.ndarray) -> float:
    """Root-mean-square of ``error / step`` (infinite errors count as infinite)."""
    ratio = np.asarray(error) / step
    return float(np.sqrt(np.mean(np.square(ratio)))) if ratio.size else 0.0


def max_steps(error: np.ndarray, step: np.ndarray) -> float:
    ratio = np.asarray(error) / step
    return float(ratio.max()) if ratio.size else 0.0


def within(error: np.ndarray, bound: np.ndarray, allowance: float) -> float:
    """Fraction of components with ``error <= bound + allowance``."""
    ok = np.asarray(error) <= np.asarray(bound) + allowance
    return float(np.mean(ok)) if ok.size else 1.0
