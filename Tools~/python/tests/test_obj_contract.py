"""The OBJ frame reader contract: every case of Tools~/testcases/obj-frames.json.

The same table is run through gpuanim-bake's C# reader (Tests/), so both
commands accept and refuse the same files with the same messages
(Documentation~/bundle-format.md, "OBJ frames").

A case is ``{"name", "text" | "base64", "vertices" | "error"}`` and, optionally,
``"normals" | "normalsError"``:

- ``text`` is written as UTF-8, ``base64`` holds the exact bytes;
- ``vertices`` (list of [x, y, z], each rounded to float32) or ``error``
  (``{"line": N or null, "message": ...}``, the message after ``FILE:LINE: `` or,
  for a null line, ``FILE: ``) is what a reader **not asked for normals** gives;
- ``normals`` (list of [x, y, z], rounded to float32, as written: not
  normalized) or ``normalsError`` (as ``error``) is what a reader **asked for
  normals** gives (rule 6); with ``normals`` it reads the case's ``vertices``
  too. A case without either is not read with normals asked.
"""

import base64
import json
from pathlib import Path

import numpy as np
import pytest

from gpuanim import BundleError
from gpuanim.reference import (_exact_frame, _exact_vertices, _fast_frame, _fast_vertices,
                               load_obj_frame, load_obj_vertices)

TABLE = Path(__file__).resolve().parents[2] / "testcases" / "obj-frames.json"
CASES = json.loads(TABLE.read_text(encoding="utf-8"))["cases"]
NORMAL_CASES = [c for c in CASES if "normals" in c or "normalsError" in c]


def _bytes(case) -> bytes:
    return case["text"].encode("utf-8") if "text" in case else base64.b64decode(case["base64"])


def test_table_is_well_formed():
    names = [c["name"] for c in CASES]
    assert len(names) == len(set(names)) and len(names) >= 40
    keys = {"name", "text", "base64", "vertices", "error", "normals", "normalsError"}
    for case in CASES:
        assert set(case) <= keys, case["name"]
        assert ("text" in case) != ("base64" in case), case["name"]
        assert ("vertices" in case) != ("error" in case), case["name"]
        assert not ("normals" in case and "normalsError" in case), case["name"]
        if "normals" in case:  # read with normals, the vertices are read too
            assert "vertices" in case and len(case["normals"]) == len(case["vertices"])
    # Every kind of normal case the contract has (rule 6 and the messages' table).
    assert len(NORMAL_CASES) >= 15
    messages = " ".join(c["normalsError"]["message"] for c in NORMAL_CASES
                        if "normalsError" in c)
    for words in ("normals ('vn' lines) for", "has zero length", "which is not finite",
                  "beyond the float range", "a 'vn' line needs three coordinates",
                  "as a number", "the file has no normals", "the file has no vertices"):
        assert words in messages, words


def _check_error(error: BundleError, path: Path, expected: dict) -> None:
    line, message = expected["line"], expected["message"]
    assert (error.line, error.message) == (line, message)
    assert error.path == path
    where = str(path) if line is None else f"{path}:{line}"
    assert str(error) == f"{where}: {message}"


def _float32(values) -> np.ndarray:
    return np.array(values, np.float64).reshape(-1, 3).astype(np.float32)


def _same(read: np.ndarray, expected: np.ndarray) -> bool:
    """float32-exact, the sign of zero included."""
    return read.dtype == np.float32 and read.shape == expected.shape and \
        np.array_equal(read.view(np.uint32), expected.view(np.uint32))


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
    _check_error(info.value, path, case["error"])
    # Not asked for normals, the frame reader reads and refuses the same.
    with pytest.raises(BundleError) as info:
        load_obj_frame(path)
    _check_error(info.value, path, case["error"])


@pytest.mark.parametrize("case", NORMAL_CASES, ids=[c["name"] for c in NORMAL_CASES])
def test_normal_case(tmp_path, case):
    """Read with normals asked (rule 6); not asked, the case's vertices or error (above)."""
    path = tmp_path / "0000.obj"
    path.write_bytes(_bytes(case))
    if "normals" in case:
        vertices, normals = load_obj_frame(path, normals=True)
        assert _same(vertices, _float32(case["vertices"])), vertices
        assert _same(normals, _float32(case["normals"])), normals
        return
    with pytest.raises(BundleError) as info:
        load_obj_frame(path, normals=True)
    _check_error(info.value, path, case["normalsError"])


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_not_asked_ignores_normals(tmp_path, case):
    """A reader not asked reads a file as if it had no vn lines at all."""
    path = tmp_path / "0000.obj"
    path.write_bytes(_bytes(case))
    if "vertices" in case:
        vertices, normals = load_obj_frame(path)
        assert normals is None and _same(vertices, _float32(case["vertices"]))


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_both_paths_agree(tmp_path, case):
    """The vectorised path reads a file exactly as the line-by-line one, or leaves it."""
    data = _bytes(case)
    fast = _fast_vertices(data)
    try:
        exact = _exact_vertices(tmp_path / "f.obj", data)
    except BundleError:
        assert fast is None, "the fast path read a file the contract refuses"
    else:
        if fast is not None:
            assert np.array_equal(fast.view(np.uint32), exact.view(np.uint32))
    # ... and with normals asked.
    fast = _fast_frame(data)
    try:
        exact = _exact_frame(tmp_path / "f.obj", data, normals=True)
    except BundleError:
        assert fast is None, "the fast path read a file the contract refuses (normals asked)"
        return
    if fast is not None:
        for a, b in zip(fast, exact):
            assert np.array_equal(a.view(np.uint32), b.view(np.uint32))


def test_common_files_take_the_fast_path():
    """Files as the bakers and Blender write them do not go line by line."""
    fast = {c["name"] for c in CASES if "vertices" in c and _fast_vertices(_bytes(c)) is not None}
    assert {"plain", "CRLF", "UTF-8 BOM", "Blender export", "tabs between numbers",
            "unused vertices with mtllib", "w coordinate", "exponents and signs"} <= fast
    fast = {c["name"] for c in CASES if "normals" in c and _fast_frame(_bytes(c)) is not None}
    assert {"normals: one per vertex", "normals: before the vertices", "normals: f a//a faces",
            "normals: CRLF", "normals: UTF-8 BOM before a vn line",
            "normals: Blender-style export with uv and a//b faces"} <= fast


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


@pytest.mark.parametrize("fmt", ["%.9g", "%.17g", "%.3f", "%.7e"])
def test_many_normals_both_paths(tmp_path, rng, fmt):
    """Normals as exporters write them: the vectorised path reads them as the exact one."""
    vertices = rng.uniform(-1e3, 1e3, (400, 3))
    normals = rng.normal(size=(400, 3))
    low = 0 if fmt.endswith("f") else -30  # fixed point writes tiny normals as zero
    normals[::7] *= 10.0 ** rng.integers(low, 30, (len(normals[::7]), 1))
    lines = ["v " + " ".join(fmt % x for x in row) for row in vertices.tolist()]
    lines[100:100] = ["vn " + " ".join(fmt % x for x in row) for row in normals.tolist()]
    data = ("\n".join(lines + ["f 1//1 2//2 3//3"]) + "\n").encode()
    fast = _fast_frame(data)
    exact = _exact_frame(tmp_path / "f.obj", data, normals=True)
    expected = [np.array([[np.float32(float(fmt % x)) for x in row] for row in values.tolist()])
                for values in (vertices, normals)]
    assert fast is not None
    for read in (fast, exact):
        assert all(np.array_equal(a, b) for a, b in zip(read, expected))
