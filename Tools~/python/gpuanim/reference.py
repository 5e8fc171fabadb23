"""Load a clip's reference frames: one Wavefront OBJ per frame.

The OBJ reader follows the contract of Documentation~/bundle-format.md,
"OBJ frames", which gpuanim-bake's reader follows as well: both accept and
refuse the same files with the same messages (the shared table of cases is
``Tools~/testcases/obj-frames.json``, tests/test_obj_contract.py runs it).
"""

import re
import warnings
from pathlib import Path
from typing import List, Optional

import numpy as np

from .errors import BundleError
from .manifest import Clip, Manifest, bundle_path, relative_field

# The contract's messages (bundle-format.md, "OBJ frames").
NOT_A_NUMBER = "cannot read the coordinate '{text}' as a number"
TOO_FEW = "a 'v' line needs three coordinates"
NOT_FINITE = ("vertex {vertex} has the coordinate '{text}', which is not finite; fix the mesh "
              "or the animation so every position is finite")
BEYOND_FLOAT = ("vertex {vertex} has the coordinate '{text}', beyond the float range "
                "(±3.4e38); fix the mesh or scale the model down")
NO_VERTICES = "the file has no vertices ('v' lines); is it an OBJ frame?"

BOM = b"\xef\xbb\xbf"
# A number: ASCII [+-]?(D+[.D*]|.D+)([eE][+-]?D+)?
_NUMBER = re.compile(rb"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_NON_FINITE = re.compile(rb"[+-]?(?:nan|inf|infinity)", re.IGNORECASE)
_LINE_END = re.compile(rb"\r\n|\r|\n")
_BLANKS = re.compile(rb"[ \t]+")
# Every byte the vertex lines of a well-formed file hold, once "v" is blanked.
_NUMBER_BYTES = b"0123456789+-.eE \n"
_NEWLINE, _SPACE, _V = ord("\n"), ord(" "), ord("v")


def frame_file_name(frame: int) -> str:
    """The reference file of a frame: ``0000.obj``, ``0001.obj``, ..."""
    return f"{frame:04d}.obj"


def load_reference(manifest: Manifest, clip: Clip) -> np.ndarray:
    """Load the reference frames of one clip.

    Values are float32, the precision the maps were baked from.

    Parameters
    ----------
    manifest : Manifest
    clip : Clip

    Returns
    -------
    positions : (frames, vertexCount, 3) float32

    Raises
    ------
    BundleError
        The folder is missing or leads out of the bundle, holds the wrong
        number of OBJ files, or a file leads out of the bundle, breaks the OBJ
        contract or has the wrong number of vertices.
    """
    field = relative_field(manifest, clip)
    folder = bundle_path(manifest, clip.reference, field)
    if not folder.is_dir():
        if folder.exists():
            raise BundleError(folder, f"reference folder of clip \"{clip.name}\" is a file, "
                                      "not a folder; re-export the bundle")
        raise BundleError(folder, f"reference folder of clip \"{clip.name}\" is missing; "
                                  "re-export the bundle")
    found = sorted(p.name for p in folder.glob("*.obj"))
    if len(found) != clip.frames:
        raise BundleError(folder, f"holds {len(found)} .obj file(s), but clip \"{clip.name}\" "
                                  f"has {clip.frames} frames")
    found = set(found)
    frames = np.empty((clip.frames, manifest.vertex_count, 3), np.float32)
    for f in range(clip.frames):
        path = folder / frame_file_name(f)
        if path.name not in found:
            raise BundleError(path, f"reference frame {f} is missing; frames are named "
                                    "0000.obj, 0001.obj, ... in frame order")
        if path.is_symlink():  # the folder is inside: only a link can lead out
            bundle_path(manifest, f"{clip.reference.rstrip('/')}/{path.name}", field)
        vertices = load_obj_vertices(path)
        if vertices.shape[0] != manifest.vertex_count:
            raise BundleError(path, f"has {vertices.shape[0]} vertices, but manifest.json says "
                                    f"vertexCount {manifest.vertex_count}")
        frames[f] = vertices
    return frames


def load_obj_vertices(path: Path) -> np.ndarray:
    """The vertices of an OBJ frame, read by the contract of bundle-format.md, "OBJ frames".

    Every ``v`` line is a vertex, in file order, used by a face or not; every
    other line (faces, normals, ``mtllib``, ``usemtl``, ...) is ignored. A
    UTF-8 byte-order mark is skipped; lines end at LF, CRLF or CR; spaces and
    tabs separate tokens. Each number is read as the nearest double, then
    rounded to float32.

    This reader does not fall back to trimesh: trimesh drops vertices no face
    uses in a file with ``mtllib``/``usemtl``, reads tab-separated and
    BOM-prefixed files differently, and fails on faces past the vertices, so
    it would break the contract (and disagree with gpuanim-bake).

    A well-formed file takes a vectorised path (numpy over the file's bytes);
    any file it is not sure of goes to an exact line-by-line reader, which
    reads it or finds and words its first fault.

    Returns
    -------
    vertices : (n, 3) float32
        n >= 1.

    Raises
    ------
    BundleError
        The file cannot be read, or breaks the contract: ``FILE:LINE:
        MESSAGE`` with the contract's message (``error.line`` is the line,
        None for a file with no vertex line).
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except IsADirectoryError:
        raise BundleError(path, "is a folder, not an OBJ file; re-export the bundle") from None
    except OSError as e:
        raise BundleError(path, f"cannot read this file ({e.strerror or e}); check that it "
                                "is readable") from None
    vertices = _fast_vertices(data)
    return vertices if vertices is not None else _exact_vertices(path, data)


def _fast_vertices(data: bytes, doubles: bool = False) -> Optional[np.ndarray]:
    """(n, 3) float32 of a well-formed file, exactly as `_exact_vertices` reads it;
    None for a file it is not sure of (which may still be good). ``doubles``:
    the nearest doubles instead, before the rounding to float32."""
    if data.startswith(BOM):
        data = data[len(BOM):]
    if b"\r" in data:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    if b"\t" in data:
        data = data.replace(b"\t", b" ")  # tabs and spaces both separate tokens
    buf = np.frombuffer(data, np.uint8)
    starts = np.concatenate([[0], np.flatnonzero(buf == _NEWLINE) + 1])
    padded = np.concatenate([buf, np.full(2, _NEWLINE, np.uint8)])
    first, second = padded[starts], padded[starts + 1]
    if np.any(first == _SPACE):
        return None  # leading blanks: the exact reader finds the first token
    vertex = (first == _V) & ((second == _SPACE) | (second == _NEWLINE))
    if not vertex.any():
        return None
    # The runs of consecutive v lines, joined; each starts after a newline.
    edges = np.diff(np.concatenate([[0], vertex.astype(np.int8), [0]]))
    ends = np.concatenate([starts, [len(data) + 1]]) - 1  # line ends, past the newline
    runs = zip(starts[np.flatnonzero(edges == 1)], ends[np.flatnonzero(edges == -1)])
    block = b"\n" + b"\n".join(data[a:b] for a, b in runs) + b"\n"
    block = block.replace(b"\nv", b"\n ")
    if block.translate(None, _NUMBER_BYTES):
        return None  # a byte no number holds (letters of nan, inf, 0x, ...)
    chars = np.frombuffer(block, np.uint8)
    blank = chars <= _SPACE  # only " " and "\n" are left at or below the space
    token_starts = blank[:-1] > blank[1:]  # a blank, then not: a token at i + 1
    newlines = np.flatnonzero(chars == _NEWLINE)
    counts = np.add.reduceat(token_starts, newlines[:-1], dtype=np.int64)
    if len(counts) != int(vertex.sum()) or counts.min() < 3:
        return None
    total = int(counts.sum())
    try:
        with warnings.catch_warnings():
            # numpy < 2 warns, and stops, at text that is not a number; numpy 2 raises.
            warnings.simplefilter("error", DeprecationWarning)
            values = np.fromstring(block.decode("ascii"), sep=" ")
    except (ValueError, DeprecationWarning):
        return None
    # One number for each token: no token was read as two, none failed.
    if values.size != total:
        return None
    with np.errstate(over="ignore", invalid="ignore"):
        rounded = values.astype(np.float32)
    if not np.isfinite(rounded).all():
        return None
    values = values if doubles else rounded
    if total == 3 * len(counts):
        return values.reshape(-1, 3)
    first_token = np.concatenate([[0], np.cumsum(counts)[:-1]])
    return values[first_token[:, None] + np.arange(3)]


def _exact_vertices(path: Path, data: bytes) -> np.ndarray:
    """The contract, line by line: the vertices, or BundleError at the first fault."""
    if data.startswith(BOM):
        data = data[len(BOM):]
    rows: List[List[float]] = []
    for number, line in enumerate(_LINE_END.split(data), start=1):
        tokens = _BLANKS.split(line.strip(b" \t"))
        if tokens[0] != b"v":
            continue
        vertex = len(rows)
        values = []
        for token in tokens[1:]:
            text = token.decode("utf-8", errors="replace")
            if _NON_FINITE.fullmatch(token):
                raise BundleError(path, NOT_FINITE.format(vertex=vertex, text=text), number)
            if not _NUMBER.fullmatch(token):
                raise BundleError(path, NOT_A_NUMBER.format(text=text), number)
            with np.errstate(over="ignore"):
                value = np.float32(float(token))
            if not np.isfinite(value):
                raise BundleError(path, BEYOND_FLOAT.format(vertex=vertex, text=text), number)
            values.append(value)
        if len(values) < 3:
            raise BundleError(path, TOO_FEW, number)
        rows.append(values[:3])
    if not rows:
        raise BundleError(path, NO_VERTICES)
    return np.array(rows, np.float32)


# Kept for the comparison in tests/test_real_bundles.py and Tools~/Bench: the
# reader above never calls trimesh.
def _plain_obj_vertices(path: Path) -> Optional[np.ndarray]:
    """(n, 3) float64 of a well-formed file by the vectorised path, before the rounding
    to float32 (what trimesh gives for such a file); None otherwise."""
    return _fast_vertices(Path(path).read_bytes(), doubles=True)


def _trimesh_vertices(path: Path) -> np.ndarray:
    """(n, 3) float64 as trimesh reads the file (for comparisons only; see above)."""
    import trimesh

    geometry = trimesh.load(path, process=False, maintain_order=True, force="mesh")
    vertices = np.asarray(geometry.vertices, dtype=np.float64)
    if len(vertices) == 0:
        geometry = trimesh.load(path, process=False, maintain_order=True)
        vertices = np.asarray(getattr(geometry, "vertices", np.empty((0, 3))))
    return vertices.reshape(-1, 3)
