"""Load a clip's reference frames: one Wavefront OBJ per frame."""

import warnings
from pathlib import Path

import numpy as np

from .errors import BundleError
from .manifest import Clip, Manifest


def frame_file_name(frame: int) -> str:
    """The reference file of a frame: ``0000.obj``, ``0001.obj``, ..."""
    return f"{frame:04d}.obj"


def load_reference(manifest: Manifest, clip: Clip) -> np.ndarray:
    """Load the reference frames of one clip.

    Values are rounded to float32, the precision the maps were baked from.

    Parameters
    ----------
    manifest : Manifest
    clip : Clip

    Returns
    -------
    positions : (frames, vertexCount, 3) float64

    Raises
    ------
    BundleError
        The folder is missing, holds the wrong number of OBJ files, or a file
        is unreadable or has the wrong number of vertices.
    """
    folder = manifest.folder / clip.reference
    if not folder.is_dir():
        raise BundleError(folder, f"reference folder of clip \"{clip.name}\" is missing; "
                                  "re-export the bundle")
    found = sorted(p.name for p in folder.glob("*.obj"))
    if len(found) != clip.frames:
        raise BundleError(folder, f"holds {len(found)} .obj file(s), but clip \"{clip.name}\" "
                                  f"has {clip.frames} frames")
    frames = np.empty((clip.frames, manifest.vertex_count, 3))
    for f in range(clip.frames):
        path = folder / frame_file_name(f)
        if path.name not in found:
            raise BundleError(path, f"reference frame {f} is missing; frames are named "
                                    "0000.obj, 0001.obj, ... in frame order")
        vertices = load_obj_vertices(path)
        if vertices.shape[0] != manifest.vertex_count:
            raise BundleError(path, f"has {vertices.shape[0]} vertices, but manifest.json says "
                                    f"vertexCount {manifest.vertex_count}")
        frames[f] = vertices
    return frames


def load_obj_vertices(path: Path) -> np.ndarray:
    """The ``v`` lines of an OBJ file, in file order.

    Plain files (``v x y z`` lines, optionally ``vn``, ``vt``, ``f``, ``s``,
    comments and one ``o`` or ``g`` line: what the bakers write) take a fast
    path that gives exactly what trimesh gives; anything else goes to trimesh.

    Returns
    -------
    vertices : (n, 3) float64
        Rounded to float32 values.
    """
    vertices = _plain_obj_vertices(path)
    if vertices is None:
        vertices = _trimesh_vertices(path)
    return vertices.astype(np.float32).astype(np.float64)


def _trimesh_vertices(path: Path) -> np.ndarray:
    import trimesh

    try:
        geometry = trimesh.load(path, process=False, maintain_order=True, force="mesh")
        vertices = np.asarray(geometry.vertices, dtype=np.float64)
        if len(vertices) == 0:
            # force="mesh" drops a point-only OBJ's vertices; unforced, trimesh
            # returns it as a PointCloud (or an empty Scene).
            geometry = trimesh.load(path, process=False, maintain_order=True)
            vertices = np.asarray(getattr(geometry, "vertices", np.empty((0, 3))))
    except Exception as e:  # trimesh raises many types for a bad file
        raise BundleError(path, f"cannot read this OBJ ({type(e).__name__}: {e})") from None
    return vertices.reshape(-1, 3)


def _plain_obj_vertices(path: Path):
    """(n, 3) float64 of a plain OBJ, parsed as trimesh parses it; None otherwise.

    trimesh (``process=False, maintain_order=True``) reads every ``v`` line
    with ``numpy.fromstring(..., sep=" ")`` and keeps file order; this does
    the same for files with nothing it might treat differently: only ``v``,
    ``vn``, ``vt``, ``f``, ``s``, comment and blank lines and at most one
    ``o`` or ``g`` line; no tabs, line continuations or non-ASCII text; 3
    numbers a ``v`` line. Faces are not read: the spec says the check ignores
    them (trimesh refuses a file whose faces index past its vertices; this
    reads it). tests/test_reference.py holds it to trimesh's result.
    """
    try:
        text = Path(path).read_bytes()
    except OSError:
        return None
    if b"\r" in text:
        text = text.replace(b"\r\n", b"\n")
    if any(c in text for c in (b"\\", b"\r", b"\t")):
        return None
    buf = np.frombuffer(text, np.uint8)
    starts = np.concatenate([[0], np.flatnonzero(buf == _NEWLINE) + 1])  # line starts
    padded = np.concatenate([buf, np.full(3, _NEWLINE, np.uint8)])
    first, second, third = padded[starts], padded[starts + 1], padded[starts + 2]
    blank_or_comment = (first == _NEWLINE) | (first == ord("#"))
    statement = np.isin(first, _STATEMENTS) & (second == _SPACE)
    normal_or_uv = (first == ord("v")) & np.isin(second, _VN_VT) & (third == _SPACE)
    objects = np.isin(first, _OBJECTS) & (second == _SPACE)
    vertex = (first == ord("v")) & (second == _SPACE)
    if not np.all(blank_or_comment | statement | normal_or_uv) or objects.sum() > 1 \
            or not vertex.any():
        return None
    # The runs of consecutive v lines, joined; a "v " after a newline starts a line.
    edges = np.diff(np.concatenate([[0], vertex.astype(np.int8), [0]]))
    ends = np.concatenate([starts, [len(text)]])
    runs = zip(ends[np.flatnonzero(edges == 1)], ends[np.flatnonzero(edges == -1)])
    block = b"\n" + b"\n".join(text[a:b] for a, b in runs)
    first_line = block[1:block.find(b"\n", 1) if b"\n" in block[1:] else None]
    # trimesh turns "+e" and "-e" into "e" before it parses.
    if len(first_line.split()) != 4 or b"e" in block and (b"+e" in block or b"-e" in block):
        return None
    try:
        with warnings.catch_warnings():
            # fromstring warns, and stops, at text that is not a number.
            warnings.simplefilter("error", DeprecationWarning)
            values = np.fromstring(block.replace(b"\nv ", b"\n  ").decode("ascii"), sep=" ")
    except (UnicodeDecodeError, ValueError, DeprecationWarning):
        return None
    rows = int(vertex.sum())
    return values.reshape(-1, 3) if values.size == 3 * rows else None


_NEWLINE, _SPACE = ord("\n"), ord(" ")
_STATEMENTS = np.frombuffer(b"vfsog", np.uint8)
_OBJECTS = np.frombuffer(b"og", np.uint8)
_VN_VT = np.frombuffer(b"nt", np.uint8)
