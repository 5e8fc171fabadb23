"""Reference frames: OBJ loading, order and counts."""

import shutil

import numpy as np
import pytest

from bundle_factory import write_obj
from gpuanim import BundleError
from gpuanim.manifest import load_manifest
from gpuanim.reference import load_obj_vertices, load_reference


def test_loads_frames_in_order(bundle, rng):
    faces = rng.integers(0, 37, (20, 3))
    fake = bundle("rgb24", faces=faces)
    m = load_manifest(fake.path)
    for clip in m.clips:
        frames = load_reference(m, clip)
        assert frames.shape == (clip.frames, 37, 3) and frames.dtype == np.float64
        assert np.array_equal(frames, fake.positions[clip.name])  # float32 exact


def test_values_are_rounded_to_float32(tmp_path):
    (tmp_path / "a.obj").write_text("v 0.1 0.2 0.3\n")
    v = load_obj_vertices(tmp_path / "a.obj")
    assert np.array_equal(v, np.float32([[0.1, 0.2, 0.3]]).astype(np.float64))


def test_point_only_obj(tmp_path, rng):
    points = rng.normal(size=(5, 3)).astype(np.float32)
    write_obj(tmp_path / "p.obj", points)
    assert np.array_equal(load_obj_vertices(tmp_path / "p.obj"), points)


def test_unreferenced_vertices_keep_their_place(tmp_path):
    (tmp_path / "u.obj").write_text("v 1 1 1\nv 2 2 2\nv 3 3 3\nv 4 4 4\nf 4 3 2\n")
    assert load_obj_vertices(tmp_path / "u.obj")[:, 0].tolist() == [1, 2, 3, 4]


def test_wrong_vertex_count_names_the_file(bundle):
    fake = bundle("rgb24")
    path = fake.path / "reference" / "Run" / "0001.obj"
    write_obj(path, fake.positions["Run"][1][:-1])
    m = load_manifest(fake.path)
    with pytest.raises(BundleError, match="has 36 vertices, but manifest.json says "
                                          "vertexCount 37") as info:
        load_reference(m, m.clips[1])
    assert info.value.path == path


@pytest.mark.parametrize("content", ["", "v 1 2\nv x y z\n"])
def test_empty_or_broken_obj(bundle, content):
    fake = bundle("rgb24")
    path = fake.path / "reference" / "Walk" / "0002.obj"
    path.write_text(content)
    m = load_manifest(fake.path)
    with pytest.raises(BundleError) as info:
        load_reference(m, m.clips[0])
    assert info.value.path == path


def test_wrong_file_count(bundle):
    fake = bundle("rgb24")
    (fake.path / "reference" / "Walk" / "0004.obj").unlink()
    m = load_manifest(fake.path)
    with pytest.raises(BundleError, match="holds 4 .obj file.*has 5 frames") as info:
        load_reference(m, m.clips[0])
    assert info.value.path == fake.path / "reference" / "Walk"


def test_misnamed_frame(bundle):
    fake = bundle("rgb24")
    folder = fake.path / "reference" / "Walk"
    (folder / "0003.obj").rename(folder / "frame3.obj")
    m = load_manifest(fake.path)
    with pytest.raises(BundleError, match="reference frame 3 is missing") as info:
        load_reference(m, m.clips[0])
    assert info.value.path == folder / "0003.obj"


def test_missing_folder(bundle):
    fake = bundle("rgb24")
    shutil.rmtree(fake.path / "reference" / "Run")
    m = load_manifest(fake.path)
    with pytest.raises(BundleError, match="reference folder of clip \"Run\" is missing"):
        load_reference(m, m.clips[1])


# Files the fast path reads: it must give exactly what trimesh gives.
PLAIN = {
    "points": "v 1 2 3\nv 4 5 6\nv 7 8 9\n",
    "faces": "v 1 2 3\nv 4 5 6\nv 7 8 9\nv 1 1 1\nf 4 3 2\nf 1 2 3\n",
    "normals and uvs": "# exported\no Mesh\nv 1 2 3\nvn 0 0 1\nvt 0 0\nv 4 5 6\nvn 0 1 0\n"
                       "vt 1 0\nv 7 8 9\nvn 1 0 0\nvt 0 1\ns off\nf 1/1/1 2/2/2 3/3/3\n",
    "crlf": "g Group\r\nv 1 2 3\r\nv 4 5 6\r\nv 7 8 9\r\nf 1 2 3\r\n",
    "exponents and signs": "v 1e-3 -2.5E+2 +3\nv .5 5. -0\nv 3.4028235e38 -1e-45 0\n",
    "no final newline": "v 1 2 3\nv 4 5 6",
    "blank lines": "\n\nv 1 2 3\n\nv 4 5 6\n\n",
}
# Files it leaves to trimesh (it returns None): anything trimesh might read otherwise.
ODD = {
    "tabs": "v\t1\t2\t3\nv 4 5 6\n",
    "two objects": "o A\nv 1 2 3\nf 1 1 1\no B\nv 4 5 6\nf 2 2 2\n",
    "materials": "mtllib a.mtl\nv 1 2 3\nusemtl m\nf 1 1 1\n",
    "colours": "v 1 2 3 0.5 0.5 0.5\nv 4 5 6 1 1 1\n",
    "continuation": "v 1 2 \\\n3\nv 4 5 6\n",
    "leading space": " v 1 2 3\nv 4 5 6\n",
    "not a number": "v 1 2 x\nv 4 5 6\n",
    "no vertices": "# nothing\n",
}


@pytest.mark.parametrize("text", PLAIN.values(), ids=PLAIN.keys())
def test_fast_path_matches_trimesh(tmp_path, text):
    from gpuanim.reference import _plain_obj_vertices, _trimesh_vertices
    path = tmp_path / "f.obj"
    path.write_bytes(text.encode())
    fast = _plain_obj_vertices(path)
    assert fast is not None
    np.testing.assert_array_equal(fast, _trimesh_vertices(path))


@pytest.mark.parametrize("text", ODD.values(), ids=ODD.keys())
def test_fast_path_leaves_odd_files_to_trimesh(tmp_path, text):
    from gpuanim.reference import _plain_obj_vertices
    path = tmp_path / "f.obj"
    path.write_bytes(text.encode())
    assert _plain_obj_vertices(path) is None


def test_fast_path_matches_trimesh_on_many_values(tmp_path, rng):
    from gpuanim.reference import _plain_obj_vertices, _trimesh_vertices
    values = np.concatenate([rng.normal(size=(300, 3)) * 10.0 ** rng.integers(-8, 9, (300, 1)),
                             rng.uniform(-1e3, 1e3, (300, 3))])
    for i, fmt in enumerate(["%.9g", "%.17g", "%.3f", "%.7e"]):
        path = tmp_path / f"{i}.obj"
        path.write_text("".join("v " + " ".join(fmt % x for x in row) + "\n" for row in values)
                        + "f 1 2 3\n")
        np.testing.assert_array_equal(_plain_obj_vertices(path), _trimesh_vertices(path))
