"""24-bit octahedral normals: the checker's oracle (gpuanim.normals) against its bound, and the
texel table Tools~/testcases/normal-oct24.json that the baker's encoder (Runtime/Core/NormalOct24.cs)
is held to as well (Tools~/BakeTests/NormalOct24ContractTests.cs).

Regenerate the table with ``PYTHONPATH=. python tests/test_normals.py`` from Tools~/python (only when the format
itself changes: the table is the contract)."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from gpuanim import normals

TABLE = Path(__file__).resolve().parents[2] / "testcases" / "normal-oct24.json"


def fibonacci_sphere(count: int) -> np.ndarray:
    i = np.arange(count) + 0.5
    z = 1.0 - 2.0 * i / count
    r = np.sqrt(1.0 - z * z)
    phi = np.pi * (3.0 - np.sqrt(5.0)) * np.arange(count)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], -1)


def test_round_trip_is_within_the_bound_over_the_sphere():
    n = np.concatenate([fibonacci_sphere(1_000_000),
                        np.random.default_rng(3).normal(size=(1_000_000, 3))])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    worst = normals.angle_degrees(normals.decode(normals.encode(n)), n).max()
    print(f"24-bit octahedral: worst {worst:.5f} deg over {len(n)} directions (bound {normals.BOUND_DEGREES})")
    assert worst <= normals.BOUND_DEGREES
    assert worst < 0.041, "the precise encoding (best of four grid points), not plain rounding (0.0589)"


def test_every_texel_decodes_to_a_unit_vector():
    r, g, b = np.meshgrid(np.arange(0, 256, 3), np.arange(256), np.arange(0, 256, 5), indexing="ij")
    n = normals.decode(np.stack([r, g, b], -1).astype(np.uint8))
    assert np.allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-12)


def test_degenerate_vectors_encode_as_plus_z():
    texels = normals.encode(np.array([[0.0, 0.0, 0.0], [np.nan, 0.0, 1.0], [np.inf, 0.0, 0.0]]))
    assert (normals.decode(texels)[:, 2] > 0.99999).all()


def make_table() -> dict:
    axes = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1],
                     [1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1], [0.3, -0.2, -1e-12], [-1, 1e-9, -1e-9]],
                    dtype=np.float64)
    rng = np.random.default_rng(2026)
    vectors = np.concatenate([axes, rng.normal(size=(52, 3))])
    vectors /= np.linalg.norm(vectors, axis=1, keepdims=True)
    texels = normals.encode(vectors)
    return {"about": "24-bit octahedral normals: unit vector -> RGB24 texel (R, G, B); "
                     "see Runtime/Core/NormalOct24.cs and Tools~/python/gpuanim/normals.py",
            "cases": [{"normal": [float(c) for c in v], "texel": [int(c) for c in t]}
                      for v, t in zip(vectors, texels)]}


@pytest.fixture(scope="module")
def table():
    assert TABLE.is_file(), f"{TABLE} is missing; regenerate it: python tests/test_normals.py"
    return json.loads(TABLE.read_text(encoding="utf-8"))["cases"]


def test_the_table_is_what_the_oracle_encodes(table):
    vectors = np.array([c["normal"] for c in table])
    expected = np.array([c["texel"] for c in table], dtype=np.uint8)
    assert len(table) >= 64
    assert (normals.encode(vectors) == expected).all()
    assert (normals.angle_degrees(normals.decode(expected), vectors) <= normals.BOUND_DEGREES).all()


if __name__ == "__main__":
    t = make_table()
    lines = ",\n".join("  " + json.dumps(c) for c in t["cases"])
    TABLE.write_text('{\n "about": %s,\n "cases": [\n%s\n ]\n}\n' % (json.dumps(t["about"]), lines), encoding="utf-8")
    sys.exit(0)
