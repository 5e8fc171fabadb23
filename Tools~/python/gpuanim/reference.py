"""Load a clip's reference frames: one Wavefront OBJ per frame, with normals (``vn``
lines) when the bundle has a normal stream.

The OBJ reader follows the contract of Documentation~/bundle-format.md,
"OBJ frames", which gpuanim-bake's reader follows as well: both accept and
refuse the same files with the same messages (the shared table of cases is
``Tools~/testcases/obj-frames.json``, tests/test_obj_contract.py runs it).
"""

import re
import warnings
from pathlib import Path
from typing import List, Optional, Tuple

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
# ... and of normal lines (rule 6), read only when normals are asked for.
NORMAL_TOO_FEW = "a 'vn' line needs three coordinates"
NORMAL_NOT_FINITE = ("normal {vertex} has the coordinate '{text}', which is not finite; fix the "
                     "mesh's normals")
NORMAL_BEYOND_FLOAT = ("normal {vertex} has the coordinate '{text}', beyond the float range "
                       "(±3.4e38); fix the mesh's normals")
NORMAL_ZERO = "normal {vertex} has zero length; fix the mesh's normals"
NORMAL_COUNT = ("the file has {normals} normals ('vn' lines) for {vertices} vertices; write one "
                "normal per vertex, in vertex order")
NO_NORMALS = ("the file has no normals ('vn' lines); export the frames with normals, or bake "
              "without them")

BOM = b"\xef\xbb\xbf"
# A number: ASCII [+-]?(D+[.D*]|.D+)([eE][+-]?D+)?
_NUMBER = re.compile(rb"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_NON_FINITE = re.compile(rb"[+-]?(?:nan|inf|infinity)", re.IGNORECASE)
_LINE_END = re.compile(rb"\r\n|\r|\n")
_BLANKS = re.compile(rb"[ \t]+")
# Every byte the vertex lines of a well-formed file hold, once "v" is blanked.
_NUMBER_BYTES = b"0123456789+-.eE \n"
_NEWLINE, _SPACE, _V, _N = ord("\n"), ord(" "), ord("v"), ord("n")


def frame_file_name(frame: int) -> str:
    """The reference file of a frame: ``0000.obj``, ``0001.obj``, ..."""
    return f"{frame:04d}.obj"


def load_reference(manifest: Manifest, clip: Clip) -> np.ndarray:
    """Load the reference frames of one clip: their positions.

    Values are float32, the precision the maps were baked from. For a bundle
    with a normal stream the frames are read with their normals (which must
    be there, `load_reference_frames`), and the normals are dropped.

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
    return load_reference_frames(manifest, clip)[0]


def load_reference_frames(manifest: Manifest, clip: Clip, normals: Optional[bool] = None
                          ) -> Tuple[np.ndarray, Optional[np.ndarray]]:
    """Load the reference frames of one clip: positions and, when asked, normals.

    Parameters
    ----------
    manifest : Manifest
    clip : Clip
    normals : bool, optional
        Read the frames' normals (``vn`` lines, OBJ frames rule 6): every frame
        must then have one per vertex. By default, when the bundle has a normal
        stream (``manifest.normals``).

    Returns
    -------
    positions : (frames, vertexCount, 3) float32
    normals : (frames, vertexCount, 3) float32 or None
        The normals as the files hold them (not normalized); None when not asked.

    Raises
    ------
    BundleError
        As `load_reference`; also a frame whose normals break rule 6.
    """
    if normals is None:
        normals = manifest.normals is not None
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
    frame_normals = np.empty_like(frames) if normals else None
    for f in range(clip.frames):
        path = folder / frame_file_name(f)
        if path.name not in found:
            raise BundleError(path, f"reference frame {f} is missing; frames are named "
                                    "0000.obj, 0001.obj, ... in frame order")
        if path.is_symlink():  # the folder is inside: only a link can lead out
            bundle_path(manifest, f"{clip.reference.rstrip('/')}/{path.name}", field)
        vertices, read = load_obj_frame(path, normals)
        if vertices.shape[0] != manifest.vertex_count:
            raise BundleError(path, f"has {vertices.shape[0]} vertices, but manifest.json says "
                                    f"vertexCount {manifest.vertex_count}")
        frames[f] = vertices
        if normals:
            frame_normals[f] = read  # as many as vertices: the reader holds them to that
    return frames, frame_normals


def load_obj_vertices(path: Path) -> np.ndarray:
    """The vertices of an OBJ frame, read by the contract of bundle-format.md, "OBJ frames".

    Normal lines are ignored (rule 6, a reader not asked for normals); see
    `load_obj_frame` for a reader that asks.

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
    return load_obj_frame(path)[0]


def load_obj_frame(path: Path, normals: bool = False) -> Tuple[np.ndarray, Optional[np.ndarray]]:
    """An OBJ frame's vertices and, when asked, its normals (OBJ frames, rule 6).

    Asked for normals, the reader reads every ``vn`` line by rules 3 and 4
    (the first three numbers are the normal, more are allowed) and refuses a
    file with none, with a count other than its vertices' or with a normal of
    zero length (all three numbers zero once rounded to float32), with the
    contract's messages; faults are reported in file order, line faults
    first. Not asked, it ignores ``vn`` lines, as `load_obj_vertices`.

    Returns
    -------
    vertices : (n, 3) float32
    normals : (n, 3) float32 or None
        As the file holds them, not normalized; None when not asked.

    Raises
    ------
    BundleError
        As `load_obj_vertices`, and for the normals' faults.
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except IsADirectoryError:
        raise BundleError(path, "is a folder, not an OBJ file; re-export the bundle") from None
    except OSError as e:
        raise BundleError(path, f"cannot read this file ({e.strerror or e}); check that it "
                                "is readable") from None
    if not normals:
        vertices = _fast_vertices(data)
        return (vertices if vertices is not None else _exact_frame(path, data)[0]), None
    fast = _fast_frame(data)
    return fast if fast is not None else _exact_frame(path, data, normals=True)


def _plain_text(data: bytes) -> bytes:
    """The file's text with the BOM skipped, every line end a LF and tabs as spaces."""
    if data.startswith(BOM):
        data = data[len(BOM):]
    if b"\r" in data:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    if b"\t" in data:
        data = data.replace(b"\t", b" ")  # tabs and spaces both separate tokens
    return data


def _fast_vertices(data: bytes, doubles: bool = False) -> Optional[np.ndarray]:
    """(n, 3) float32 of a well-formed file, exactly as `_exact_vertices` reads it;
    None for a file it is not sure of (which may still be good). ``doubles``:
    the nearest doubles instead, before the rounding to float32."""
    return _fast_rows(_plain_text(data), b"v", doubles)


def _fast_frame(data: bytes) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """(vertices, normals), each (n, 3) float32, of a well-formed file with one good normal
    per vertex, exactly as `_exact_frame` reads it asked for normals; None otherwise."""
    data = _plain_text(data)
    vertices = _fast_rows(data, b"v")
    if vertices is None:
        return None
    normals = _fast_rows(data, b"vn")
    if normals is None or len(normals) != len(vertices) or \
            np.any(np.all(normals == 0, axis=1)):
        return None  # the exact reader words the fault
    return vertices, normals


def _fast_rows(data: bytes, tag: bytes, doubles: bool = False) -> Optional[np.ndarray]:
    """The first three numbers of every line whose first token is ``tag`` (``v`` or
    ``vn``), of text `_plain_text` gave; None when not sure (see `_fast_vertices`)."""
    buf = np.frombuffer(data, np.uint8)
    starts = np.concatenate([[0], np.flatnonzero(buf == _NEWLINE) + 1])
    padded = np.concatenate([buf, np.full(3, _NEWLINE, np.uint8)])
    first, second = padded[starts], padded[starts + 1]
    if np.any(first == _SPACE):
        return None  # leading blanks: the exact reader finds the first token
    if tag == b"v":
        after = second
        vertex = first == _V
    else:
        after = padded[starts + 2]
        vertex = (first == _V) & (second == _N)
    vertex &= (after == _SPACE) | (after == _NEWLINE)
    if not vertex.any():
        return None
    # The runs of consecutive tagged lines, joined; each starts after a newline.
    edges = np.diff(np.concatenate([[0], vertex.astype(np.int8), [0]]))
    ends = np.concatenate([starts, [len(data) + 1]]) - 1  # line ends, past the newline
    runs = zip(starts[np.flatnonzero(edges == 1)], ends[np.flatnonzero(edges == -1)])
    block = b"\n" + b"\n".join(data[a:b] for a, b in runs) + b"\n"
    block = block.replace(b"\n" + tag, b"\n" + b" " * len(tag))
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
    return _exact_frame(path, data)[0]


# Per kind of line: its messages (not finite, beyond float32, fewer than three).
_VERTEX_MESSAGES = (NOT_FINITE, BEYOND_FLOAT, TOO_FEW)
_NORMAL_MESSAGES = (NORMAL_NOT_FINITE, NORMAL_BEYOND_FLOAT, NORMAL_TOO_FEW)


def _exact_frame(path: Path, data: bytes, normals: bool = False
                 ) -> Tuple[np.ndarray, Optional[np.ndarray]]:
    """The contract, line by line: (vertices, normals or None), or BundleError at the
    first fault (line faults in file order, then the file's as a whole)."""
    if data.startswith(BOM):
        data = data[len(BOM):]
    rows: List[List[float]] = []
    normal_rows: List[List[float]] = []
    for number, line in enumerate(_LINE_END.split(data), start=1):
        tokens = _BLANKS.split(line.strip(b" \t"))
        if tokens[0] == b"v":
            into, messages = rows, _VERTEX_MESSAGES
        elif tokens[0] == b"vn" and normals:
            into, messages = normal_rows, _NORMAL_MESSAGES
        else:
            continue
        index = len(into)
        not_finite, beyond_float, too_few = messages
        values = []
        for token in tokens[1:]:
            text = token.decode("utf-8", errors="replace")
            if _NON_FINITE.fullmatch(token):
                raise BundleError(path, not_finite.format(vertex=index, text=text), number)
            if not _NUMBER.fullmatch(token):
                raise BundleError(path, NOT_A_NUMBER.format(text=text), number)
            with np.errstate(over="ignore"):
                value = np.float32(float(token))
            if not np.isfinite(value):
                raise BundleError(path, beyond_float.format(vertex=index, text=text), number)
            values.append(value)
        if len(values) < 3:
            raise BundleError(path, too_few, number)
        if into is normal_rows and not any(values[:3]):
            raise BundleError(path, NORMAL_ZERO.format(vertex=index), number)
        into.append(values[:3])
    if not rows:
        raise BundleError(path, NO_VERTICES)
    if not normals:
        return np.array(rows, np.float32), None
    if not normal_rows:
        raise BundleError(path, NO_NORMALS)
    if len(normal_rows) != len(rows):
        raise BundleError(path, NORMAL_COUNT.format(normals=len(normal_rows), vertices=len(rows)))
    return np.array(rows, np.float32), np.array(normal_rows, np.float32)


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
