"""Reference frames: OBJ loading, order and counts, and the bundle's boundary.

The OBJ reader's contract itself is tests/test_obj_contract.py.
"""

import os
import shutil

import numpy as np
import pytest

from bundle_factory import random_clips, random_normals, write_obj
from gpuanim import BundleError
from gpuanim.manifest import load_manifest
from gpuanim.reference import (load_obj_frame, load_obj_vertices, load_reference,
                               load_reference_frames)


def test_loads_frames_in_order(bundle, rng):
    faces = rng.integers(0, 37, (20, 3))
    fake = bundle("rgb24", faces=faces)
    m = load_manifest(fake.path)
    for clip in m.clips:
        frames = load_reference(m, clip)
        assert frames.shape == (clip.frames, 37, 3) and frames.dtype == np.float32
        assert np.array_equal(frames, fake.positions[clip.name])  # float32 exact


def test_values_are_rounded_to_float32(tmp_path):
    (tmp_path / "a.obj").write_text("v 0.1 0.2 0.3\n")
    v = load_obj_vertices(tmp_path / "a.obj")
    assert v.dtype == np.float32 and np.array_equal(v, np.float32([[0.1, 0.2, 0.3]]))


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



@pytest.mark.parametrize("content, line, message", [
    ("", None, "the file has no vertices ('v' lines); is it an OBJ frame?"),
    ("v 1 2\nv x y z\n", 1, "a 'v' line needs three coordinates"),
    ("v 1 2 3\nv 1 nan 3\n", 2, "vertex 1 has the coordinate 'nan', which is not finite"),
])
def test_broken_frame_names_file_and_line(bundle, content, line, message):
    fake = bundle("rgb24")
    path = fake.path / "reference" / "Walk" / "0002.obj"
    path.write_text(content)
    m = load_manifest(fake.path)
    with pytest.raises(BundleError) as info:
        load_reference(m, m.clips[0])
    assert info.value.path == path and info.value.line == line
    assert info.value.message.startswith(message)


def test_frames_the_bake_accepts_are_read(bundle):
    """Tabs, a BOM, CR line ends, mtllib with loose vertices, faces past the end."""
    fake = bundle("rgb24")
    folder = fake.path / "reference" / "Walk"
    frames = fake.positions["Walk"]
    texts = [lambda t: t.replace(" ", "\t"), lambda t: "\ufeff" + t,
             lambda t: t.replace("\n", "\r"),
             lambda t: "mtllib m.mtl\nusemtl a\n" + t + "f 1 2 3\nf 1 2 999\n"]
    for f, change in enumerate(texts):
        write_obj(folder / f"{f:04d}.obj", frames[f])
        text = (folder / f"{f:04d}.obj").read_text()
        (folder / f"{f:04d}.obj").write_bytes(change(text).encode())
    m = load_manifest(fake.path)
    assert np.array_equal(load_reference(m, m.clips[0]), frames)


def test_frame_that_is_a_folder(bundle):
    fake = bundle("rgb24")
    path = fake.path / "reference" / "Walk" / "0001.obj"
    path.unlink()
    path.mkdir()
    m = load_manifest(fake.path)
    with pytest.raises(BundleError, match="is a folder, not an OBJ file") as info:
        load_reference(m, m.clips[0])
    assert info.value.path == path


def test_reference_folder_linked_out_of_the_bundle(bundle, tmp_path):
    fake = bundle("rgb24")
    folder = fake.path / "reference" / "Run"
    outside = tmp_path / "elsewhere"
    shutil.move(folder, outside)
    folder.symlink_to(outside, target_is_directory=True)
    m = load_manifest(fake.path)
    with pytest.raises(BundleError) as info:
        load_reference(m, m.clips[1])
    assert info.value.path == folder
    assert info.value.message.startswith('clips[1].reference "reference/Run" leads out of the '
                                         f"bundle folder through a link (to {outside})")


def test_reference_frame_linked_out_of_the_bundle(bundle, tmp_path):
    fake = bundle("rgb24")
    path = fake.path / "reference" / "Run" / "0002.obj"
    outside = tmp_path / "frame.obj"
    shutil.move(path, outside)
    path.symlink_to(outside)
    m = load_manifest(fake.path)
    with pytest.raises(BundleError, match='clips.1..reference "reference/Run/0002.obj" leads '
                                          "out of the bundle folder") as info:
        load_reference(m, m.clips[1])
    assert info.value.path == path


def test_links_inside_the_bundle_are_fine(bundle):
    fake = bundle("rgb24")
    ref = fake.path / "reference"
    os.rename(ref / "Run", ref / "run-frames")
    (ref / "Run").symlink_to("run-frames", target_is_directory=True)
    frame = ref / "Walk" / "0003.obj"
    os.rename(frame, fake.path / "walk-3.obj")
    frame.symlink_to(os.path.relpath(fake.path / "walk-3.obj", frame.parent))
    m = load_manifest(fake.path)
    assert np.array_equal(load_reference(m, m.clips[1]), fake.positions["Run"])
    assert np.array_equal(load_reference(m, m.clips[0]), fake.positions["Walk"])


def test_linked_bundle_folder_is_fine(bundle, tmp_path):
    """The bundle folder itself may be a link: its files are inside its target."""
    fake = bundle("rgb24")
    link = tmp_path / "link"
    link.symlink_to(fake.path, target_is_directory=True)
    m = load_manifest(link)
    assert np.array_equal(load_reference(m, m.clips[0]), fake.positions["Walk"])


# --- Normals (OBJ frames rule 6): read when the bundle has a normal stream --------------------


@pytest.fixture
def with_normals(bundle, rng):
    clips = random_clips(rng)
    return bundle("rgb24", "atlas", clips=clips, normals=random_normals(rng, clips))


def test_normals_are_read_with_the_positions(with_normals):
    m = load_manifest(with_normals.path)
    for clip in m.clips:
        positions, normals = load_reference_frames(m, clip)
        assert np.array_equal(positions, with_normals.positions[clip.name])
        assert normals.dtype == np.float32 and normals.shape == positions.shape
        assert np.array_equal(normals, with_normals.normals[clip.name])  # float32 exact
        assert np.array_equal(load_reference(m, clip), positions)  # the positions alone
        assert load_reference_frames(m, clip, normals=False)[1] is None


def test_normals_not_asked_for_without_a_normal_stream(bundle):
    fake = bundle("rgb24")
    m = load_manifest(fake.path)
    assert load_reference_frames(m, m.clips[0])[1] is None
    with pytest.raises(BundleError, match="the file has no normals") as info:
        load_reference_frames(m, m.clips[0], normals=True)
    assert info.value.path == fake.path / "reference" / "Walk" / "0000.obj"


def test_a_bundle_with_normals_refuses_a_frame_without(with_normals):
    path = with_normals.path / "reference" / "Run" / "0002.obj"
    write_obj(path, with_normals.positions["Run"][2])
    m = load_manifest(with_normals.path)
    load_reference(m, m.clips[0])  # Walk is whole
    with pytest.raises(BundleError) as info:
        load_reference(m, m.clips[1])
    assert info.value.path == path and info.value.line is None
    assert info.value.message == ("the file has no normals ('vn' lines); export the frames "
                                  "with normals, or bake without them")


def test_a_broken_normal_names_file_and_line(with_normals):
    path = with_normals.path / "reference" / "Walk" / "0001.obj"
    lines = path.read_text().splitlines()
    lines[37 + 4] = "vn 0 inf 1"  # the fifth normal line
    path.write_text("\n".join(lines) + "\n")
    m = load_manifest(with_normals.path)
    with pytest.raises(BundleError) as info:
        load_reference(m, m.clips[0])
    assert (info.value.path, info.value.line) == (path, 42)
    assert info.value.message == ("normal 4 has the coordinate 'inf', which is not finite; fix "
                                  "the mesh's normals")
    # A bundle without normals does not read them: the same frame is fine there.
    assert load_obj_vertices(path).shape == (37, 3)


def test_normals_in_any_order_of_lines(tmp_path, rng):
    """vn lines before, between or after the v lines: the n-th is vertex n's."""
    vertices = rng.normal(size=(6, 3)).astype(np.float32)
    normals = rng.normal(size=(6, 3)).astype(np.float32)
    v = ["v %.9g %.9g %.9g" % tuple(p) for p in vertices]
    n = ["vn %.9g %.9g %.9g" % tuple(p) for p in normals]
    for order in (n + v, v[:2] + n[:4] + v[2:] + n[4:], [x for pair in zip(v, n) for x in pair]):
        path = tmp_path / "f.obj"
        path.write_text("\n".join(order + ["f 1//1 2//2 3//3"]) + "\n")
        read_vertices, read_normals = load_obj_frame(path, normals=True)
        assert np.array_equal(read_vertices, vertices) and np.array_equal(read_normals, normals)
        assert load_obj_frame(path)[1] is None
        assert np.array_equal(load_obj_vertices(path), vertices)
