"""Check a clip's decoded normals against its reference frames' normals, by angle.

A bundle with a normal stream stores one normal texture per map set, read at the
positions' texel address with a point fetch (bundle-format.md, "Normal
encodings"). Each texel is decoded by the checker's own oct24 decoder
(`gpuanim.normals`) and compared with the reference frame's ``vn`` normal,
normalized: a clip fails when any angle exceeds the encoding's bound plus
`NORMAL_SLACK_DEGREES`.

The diagnoses of `gpuanim.diagnose` cover positions only. For a failing normal
clip two causes are tried here, on a sample of its frames: a normal map flipped
vertically (its rows read as ``H - 1 - y``) and one whose bytes went through the
sRGB transfer (either way; modelled on the encoded reference normals, since the
packed 12-bit codes do not survive the conversion to be undone).
"""

from dataclasses import dataclass, field
from typing import List, Tuple

import numpy as np

from . import normals as oct24
from .causes_stored import linear_to_srgb, srgb_to_linear
from .clipdata import frames_per_chunk
from .manifest import Clip, Manifest
from .tolerances import EXPLAINED_FRACTION, NORMAL_SLACK_DEGREES

# The bound of each normal encoding, in degrees (bundle-format.md, "Normal encodings").
NORMAL_BOUNDS = {"oct24": oct24.BOUND_DEGREES}
# Normal causes look at most this many vertex-frames of a clip (evenly spaced frames).
CAUSE_VERTEX_FRAMES = 50_000
# cause -> (title, advice); the titles of gpuanim.diagnose.CAUSES, for the normal map.
NORMAL_CAUSES = {
    "flipped": ("normal map flipped vertically",
                "write texel row 0 at the bottom of the texture, as Unity does (PNG row r holds "
                "texel row H - 1 - r); do not flip the image on export or import"),
    "srgb": ("normal map converted as sRGB",
             "treat the normal map as linear data: sRGB off on import, no colour conversion "
             "on export"),
}


@dataclass
class NormalCause:
    """A cause that explains a clip's normal errors.

    ``within``: the share of the sampled vertex-frames that the cause accounts for.
    """

    cause: str
    title: str
    advice: str
    text: str
    within: float


@dataclass
class NormalReport:
    """How far one clip's decoded normals are from its reference frames' normals.

    Attributes
    ----------
    encoding : str
        The normal stream's encoding (``oct24``).
    bound, slack : float
        The encoding's bound and the float slack added to it, in degrees.
    max_angle, mean_angle : float
        Largest and mean angle between decoded and reference normals, degrees.
    passed : bool
        ``max_angle <= bound + slack``.
    worst : (int, int)
        Frame and vertex of the largest angle (the first of equal ones).
    worst_value : ((3,), (3,)) float tuples
        The decoded normal there, and the reference normal, normalized.
    frame_max_angle : (frames,) float64
        The largest angle of each frame, degrees.
    causes : list of NormalCause
        For a failing clip, the causes that explain it (`normal_causes`).
    """

    encoding: str
    bound: float
    slack: float
    max_angle: float
    mean_angle: float
    passed: bool
    worst: Tuple[int, int]
    worst_value: Tuple[Tuple[float, float, float], Tuple[float, float, float]]
    frame_max_angle: np.ndarray
    causes: List[NormalCause] = field(default_factory=list)

    @property
    def limit(self) -> float:
        """The largest angle that passes: bound plus slack."""
        return self.bound + self.slack


def clip_normal_texels(manifest: Manifest, texture: np.ndarray, clip: Clip,
                       frames: slice = None, flipped: bool = False) -> np.ndarray:
    """(frames, vertexCount, 3) uint8: the normal texels of a clip's vertices.

    The texel address of the positions (`gpuanim.decode.texel_address`): a frame's
    ``rowsPerFrame`` rows, end to end, hold its vertices in order. ``flipped``
    reads texel row ``y`` from row ``H - 1 - y`` (a map flipped vertically).
    """
    width = texture.shape[1]
    end = clip.first_row + clip.frames * clip.rows_per_frame
    rows = texture[::-1] if flipped else texture
    block = rows[clip.first_row:end].reshape(clip.frames, clip.rows_per_frame * width, 3)
    if frames is not None:
        block = block[frames]
    return block[:, :manifest.vertex_count]


def unit(normals: np.ndarray) -> np.ndarray:
    """(..., 3) float64 unit vectors of nonzero (float32) normals."""
    n = np.asarray(normals, dtype=np.float64)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def angles(decoded: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """(...) degrees between decoded unit normals and reference normals; NaN as 180."""
    angle = oct24.angle_degrees(decoded, unit(reference))
    angle[np.isnan(angle)] = 180.0
    return angle


def compare_normals(manifest: Manifest, texture: np.ndarray, clip: Clip,
                    reference: np.ndarray, chunk_vertex_frames: int = None) -> NormalReport:
    """Compare one clip's decoded normals with its reference normals, a chunk of frames
    at a time (`gpuanim.clipdata.CHUNK_VERTEX_FRAMES` vertex-frames at most).

    Parameters
    ----------
    manifest : Manifest
        A bundle with a normal stream (``manifest.normals``).
    texture : (H, W, 3) uint8
        The normal texture of the clip's map set (`gpuanim.maps.load_normal_maps`).
    clip : Clip
    reference : (frames, vertexCount, 3) float
        The reference frames' normals, as read (not normalized).

    Returns
    -------
    report : NormalReport
    """
    bound = NORMAL_BOUNDS[manifest.normals]
    vertices = manifest.vertex_count
    size = frames_per_chunk(vertices, chunk_vertex_frames)
    total, worst, worst_angle, worst_value = 0.0, (0, 0), -np.inf, None
    frame_max = []
    for start in range(0, clip.frames, size):
        frames = slice(start, min(start + size, clip.frames))
        decoded = oct24.decode(clip_normal_texels(manifest, texture, clip, frames))
        angle = angles(decoded, reference[frames])
        at = int(np.argmax(angle))
        if angle.flat[at] > worst_angle:  # the first of equal ones, as argmax
            worst_angle = float(angle.flat[at])
            f, v = np.unravel_index(at, angle.shape)
            worst = (start + int(f), int(v))
            worst_value = (tuple(float(c) for c in decoded[f, v]),
                           tuple(float(c) for c in unit(reference[start + int(f), int(v)])))
        total += float(angle.sum())
        frame_max.append(angle.max(axis=1))
        del decoded, angle
    return NormalReport(
        encoding=manifest.normals, bound=bound, slack=NORMAL_SLACK_DEGREES,
        max_angle=worst_angle, mean_angle=total / (clip.frames * vertices),
        passed=bool(worst_angle <= bound + NORMAL_SLACK_DEGREES), worst=worst,
        worst_value=worst_value, frame_max_angle=np.concatenate(frame_max))


def normal_causes(manifest: Manifest, texture: np.ndarray, clip: Clip,
                  reference: np.ndarray) -> List[NormalCause]:
    """The causes that explain a failing clip's normals, on a sample of its frames.

    A cause explains the clip when, with it undone (the flip) or modelled (the
    sRGB transfer, on the reference normals as the spec's encoder stores them),
    at least `EXPLAINED_FRACTION` of the sampled vertex-frames fit.
    """
    limit = NORMAL_BOUNDS[manifest.normals] + NORMAL_SLACK_DEGREES
    count = max(2, CAUSE_VERTEX_FRAMES // max(manifest.vertex_count, 1))
    frames = np.unique(np.linspace(0, clip.frames - 1, min(count, clip.frames)).astype(int))
    ref = np.asarray(reference[frames], dtype=np.float64)
    found = []
    flipped = oct24.decode(clip_normal_texels(manifest, texture, clip, frames, flipped=True))
    within = float(np.mean(angles(flipped, ref) <= limit))
    if within >= EXPLAINED_FRACTION:
        found.append(_cause("flipped", "with its rows read bottom-up the normal map decodes to "
                                       "the reference normals", within))
    stored = clip_normal_texels(manifest, texture, clip, frames)
    encoded = oct24.encode(ref) / 255.0
    for held, transfer in (("sRGB-to-linear", srgb_to_linear), ("linear-to-sRGB",
                                                                linear_to_srgb)):
        converted = np.clip(np.floor(255.0 * transfer(encoded) + 0.5), 0, 255)
        within = float(np.mean(np.all(converted == stored, axis=-1)))
        if within >= EXPLAINED_FRACTION:
            found.append(_cause("srgb", f"the normal map holds {held} converted bytes: the "
                                        "reference normals, encoded and so converted, are its "
                                        "texels", within))
    return found


def _cause(cause: str, text: str, within: float) -> NormalCause:
    title, advice = NORMAL_CAUSES[cause]
    return NormalCause(cause, title, advice, f"{text} ({within:.1%} of the sampled normals)",
                       within)
