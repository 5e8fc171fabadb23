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
