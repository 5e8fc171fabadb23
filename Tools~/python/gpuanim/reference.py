"""Load a clip's reference frames: one Wavefront OBJ per frame."""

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

    Returns
    -------
    vertices : (n, 3) float64
        Rounded to float32 values.
    """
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
    vertices = vertices.reshape(-1, 3)
    return vertices.astype(np.float32).astype(np.float64)
