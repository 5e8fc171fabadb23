"""Normals in one RGB24 texel: 24-bit octahedral (12 bits per coordinate).

The checker's own implementation, kept apart from the baker's (``Runtime/Core/NormalOct24.cs``) on
purpose: it is the oracle the bake is checked against. Layout of a texel, ``u`` and ``v`` the two
12-bit codes (0 .. 4095 for -1 .. 1)::

    R = u >> 4,  G = (u & 15) << 4 | v >> 8,  B = v & 255
"""

import numpy as np

MAX_CODE = 4095
# The bound the bake and the checker hold decoded normals to, in degrees.
BOUND_DEGREES = 0.0586


def to_octahedron(n: np.ndarray) -> np.ndarray:
    """(..., 3) unit vectors -> (..., 2) octahedral coordinates in -1 .. 1."""
    n = np.asarray(n, dtype=np.float64)
    p = n[..., :2] / np.abs(n).sum(-1, keepdims=True)
    sign = np.where(p >= 0.0, 1.0, -1.0)
    folded = (1.0 - np.abs(p[..., ::-1])) * sign
    return np.where((n[..., 2] < 0.0)[..., None], folded, p)


def from_octahedron(p: np.ndarray) -> np.ndarray:
    """(..., 2) octahedral coordinates -> (..., 3) unit vectors."""
    p = np.asarray(p, dtype=np.float64)
    z = 1.0 - np.abs(p[..., 0]) - np.abs(p[..., 1])
    fold = np.maximum(-z, 0.0)[..., None]
    xy = p - np.where(p >= 0.0, fold, -fold)
    n = np.concatenate([xy, z[..., None]], -1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def decode(texels: np.ndarray) -> np.ndarray:
    """(..., 3) uint8 texels -> (..., 3) unit normals."""
    t = np.asarray(texels).astype(np.int64)
    u = (t[..., 0] << 4) | (t[..., 1] >> 4)
    v = ((t[..., 1] & 15) << 8) | t[..., 2]
    return from_octahedron(np.stack([u, v], -1) * (2.0 / MAX_CODE) - 1.0)


def encode(normals: np.ndarray) -> np.ndarray:
    """(..., 3) vectors -> (..., 3) uint8 texels, each the best of the four grid points around it."""
    n = np.asarray(normals, dtype=np.float64)
    length = np.linalg.norm(n, axis=-1, keepdims=True)
    bad = ~(np.isfinite(length) & (length > 0.0))
    n = np.where(bad, np.array([0.0, 0.0, 1.0]), n / np.where(bad, 1.0, length))
    base = np.floor((to_octahedron(n) * 0.5 + 0.5) * MAX_CODE).astype(np.int64)
    best_cos = np.full(n.shape[:-1], -np.inf)
    best = np.zeros(base.shape, dtype=np.int64)
    for du in (0, 1):
        for dv in (0, 1):
            code = np.clip(base + np.array([du, dv]), 0, MAX_CODE)
            cos = (from_octahedron(code * (2.0 / MAX_CODE) - 1.0) * n).sum(-1)
            take = cos > best_cos
            best = np.where(take[..., None], code, best)
            best_cos = np.where(take, cos, best_cos)
    u, v = best[..., 0], best[..., 1]
    return np.stack([u >> 4, ((u & 15) << 4) | (v >> 8), v & 255], -1).astype(np.uint8)


def angle_degrees(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle between (..., 3) vectors, exact at tiny angles (atan2 of cross and dot)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), (a * b).sum(-1)))
