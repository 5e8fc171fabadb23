"""The OBJ frame reader contract: every case of Tools~/testcases/obj-frames.json.

The same table is run through gpuanim-bake's C# reader (Tests/), so both
commands accept and refuse the same files with the same messages
(Documentation~/bundle-format.md, "OBJ frames").
"""

import base64
import json
from pathlib import Path

import numpy as np
import pytest

from gpuanim import BundleError
from gpuanim.reference import _exact_vertices, _fast_vertices, load_obj_vertices

TABLE = Path(__file__).resolve().parents[2] / "testcases" / "obj-frames.json"
CASES = json.loads(TABLE.read_text(encoding="utf-8"))["cases"]


def _bytes(case) -> bytes:
    return case["text"].encode("utf-8") if "text" in case else base64.b64decode(case["base64"])


def test_table_is_well_formed():
    names = [c["name"] for c in CASES]
    assert len(names) == len(set(names)) and len(names) >= 40
    for case in CASES:
        assert ("text" in case) != ("base64" in case), case["name"]
        assert ("vertices" in case) != ("error" in case), case["name"]


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_case(tmp_path, case):
    path = tmp_path / "0000.obj"
    path.write_bytes(_bytes(case))
    if "vertices" in case:
        vertices = load_obj_vertices(path)
        expected = np.array(case["vertices"], np.float64).astype(np.float32)
        assert vertices.dtype == np.float32 and vertices.shape == expected.shape
        # float32-exact, the sign of zero included.
        assert np.array_equal(vertices.view(np.uint32), expected.view(np.uint32)), vertices
        return
    with pytest.raises(BundleError) as info:
        load_obj_vertices(path)
    error = info.value
    line, message = case["error"]["line"], case["error"]["message"]
    assert (error.line, error.message) == (line, message)
    assert error.path == path
    where = str(path) if line is None else f"{path}:{line}"
    assert str(error) == f"{where}: {message}"


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_both_paths_agree(tmp_path, case):
    """The vectorised path reads a file exactly as the line-by-line one, or leaves it."""
    data = _bytes(case)
    fast = _fast_vertices(data)
    try:
        exact = _exact_vertices(tmp_path / "f.obj", data)
    except BundleError:
        assert fast is None, "the fast path read a file the contract refuses"
        return
    if fast is not None:
        assert np.array_equal(fast.view(np.uint32), exact.view(np.uint32))


def test_common_files_take_the_fast_path():
    """Files as the bakers and Blender write them do not go line by line."""
    fast = {c["name"] for c in CASES if "vertices" in c and _fast_vertices(_bytes(c)) is not None}
    assert {"plain", "CRLF", "UTF-8 BOM", "Blender export", "tabs between numbers",
            "unused vertices with mtllib", "w coordinate", "exponents and signs"} <= fast


def test_values_round_through_the_nearest_double(tmp_path):
    # 1 + 2**-24 + 1e-29: its nearest double is the float32 midpoint 1 + 2**-24,
    # which rounds to even (1.0); rounded straight to float32 it would be above 1.
    path = tmp_path / "f.obj"
    path.write_text("v 1.00000005960464477539062500001 0 0\n")
    assert load_obj_vertices(path)[0, 0] == np.float32(1.0)
    path.write_text(" v 1.00000005960464477539062500001 0 0\n")  # the line-by-line path
    assert load_obj_vertices(path)[0, 0] == np.float32(1.0)


@pytest.mark.parametrize("fmt", ["%.9g", "%.17g", "%.3f", "%.7e", "%r"])
def test_many_values_both_paths(tmp_path, rng, fmt):
    values = np.concatenate([rng.normal(size=(300, 3)) * 10.0 ** rng.integers(-30, 30, (300, 1)),
                             rng.uniform(-1e3, 1e3, (300, 3))])
    values = values.tolist()
    text = "".join("v " + " ".join(fmt % x for x in row) + "\n" for row in values)
    fast = _fast_vertices(text.encode())
    exact = _exact_vertices(tmp_path / "f.obj", text.encode())
    expected = np.array([[np.float32(float(fmt % x)) for x in row] for row in values])
    assert fast is not None
    assert np.array_equal(fast, expected) and np.array_equal(exact, expected)


@pytest.mark.parametrize("text, line, message", [
    ("v 0 0 0\nv 0 0 0 nan\n", 2, "vertex 1 has the coordinate 'nan', which is not finite"),
    ("v 0 0 0 1e39\n", 1, "vertex 0 has the coordinate '1e39', beyond the float range"),
    ("v 0 0 0\n\n# c\nv 1 2 3\nv 4 5\n", 5, "a 'v' line needs three coordinates"),
    ("v 0 0 0\nv 1 2 3\fv 4 5 6\n", 2, "cannot read the coordinate '3\fv' as a number"),
])
def test_faults_past_the_position_and_line_numbers(tmp_path, text, line, message):
    """Every token after v is checked, and the line counts every line end."""
    path = tmp_path / "f.obj"
    path.write_bytes(text.encode())
    with pytest.raises(BundleError) as info:
        load_obj_vertices(path)
    assert info.value.line == line and info.value.message.startswith(message)
