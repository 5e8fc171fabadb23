"""gpuanim.testdata: OBJ frames and job files from npz clips, with and without normals."""

import json
from pathlib import Path

import numpy as np
import pytest

from gpuanim.reference import load_obj_frame, load_obj_vertices
from gpuanim.testdata import load_clips, main, write_frames, write_job, write_obj

REPO_ROOT = Path(__file__).resolve().parents[3]
TESTDATA = REPO_ROOT.parent / "shared" / "testdata"


@pytest.fixture
def asset(tmp_path, rng):
    """A small asset folder in the test data's form: a looping and a one-way clip."""
    folder = tmp_path / "Blob"
    folder.mkdir()
    faces = np.array([[0, 1, 2], [1, 2, 3]], np.int32)
    clips = []
    for name, loop in (("Spin", True), ("Fall", False)):
        positions = rng.normal(size=(4, 5, 3)).astype(np.float32)
        if loop:
            positions[-1] = positions[0]
        normals = rng.normal(size=(4, 5, 3))
        normals = (normals / np.linalg.norm(normals, axis=-1, keepdims=True)).astype(np.float32)
        np.savez(folder / f"{name}.npz", positions=positions, normals=normals, faces=faces,
                 times=np.linspace(0, 1, 4), uv=np.zeros((5, 2), np.float32))
        clips.append({"name": name, "file": f"{name}.npz", "length": 1.0})
    (folder / "info.json").write_text(json.dumps({"clips": clips}))
    return folder


def test_default_obj_is_as_before(tmp_path):
    path = tmp_path / "a.obj"
    write_obj(path, np.array([[0.1, 2, -3]]), np.array([[0, 0, 0]]))
    assert path.read_text() == "v 0.100000001 2 -3\nf 1 1 1\n"


def test_obj_with_normals(tmp_path, rng):
    vertices = rng.normal(size=(6, 3)).astype(np.float32)
    normals = rng.normal(size=(6, 3)).astype(np.float32)
    path = tmp_path / "a.obj"
    write_obj(path, vertices, np.array([[0, 1, 2], [3, 4, 5]]), normals)
    lines = path.read_text().splitlines()
    assert [line.split()[0] for line in lines] == ["v"] * 6 + ["vn"] * 6 + ["f"] * 2
    assert lines[-1] == "f 4//4 5//5 6//6"
    read_vertices, read_normals = load_obj_frame(path, normals=True)
    assert np.array_equal(read_vertices, vertices) and np.array_equal(read_normals, normals)
    assert np.array_equal(load_obj_vertices(path), vertices)


def test_clips_with_normals(asset):
    plain, with_normals = load_clips(asset), load_clips(asset, normals=True)
    assert all("normals" not in c for c in plain)
    for a, b in zip(plain, with_normals):
        assert np.array_equal(a["positions"], b["positions"])
        assert b["normals"].shape == b["positions"].shape
    assert [len(c["positions"]) for c in plain] == [3, 4]  # the looping clip drops its end


def test_frames_and_job_default_unchanged(asset, tmp_path):
    root = tmp_path / "work"
    entries = write_frames(asset, root)
    assert entries[0] == {"name": "Spin", "length": 1.0, "loop": True, "frames": "frames/Blob/Spin"}
    text = (root / "frames" / "Blob" / "Spin" / "0000.obj").read_text()
    assert "vn" not in text and "//" not in text
    job = write_job(root, "Blob", entries)
    assert job.name == "Blob.rgb24.atlas.2048.job.json"
    assert json.loads(job.read_text()) == {"name": "Blob", "precision": "rgb24", "layout": "atlas",
                                           "maxWidth": 2048, "clips": entries}


@pytest.mark.parametrize("normals, key, suffix", [(True, True, ".normals"),
                                                 ("oct24", "oct24", ".oct24")])
def test_frames_and_job_with_normals(asset, tmp_path, normals, key, suffix):
    root = tmp_path / "work"
    entries = write_frames(asset, root, normals=True)
    assert [e["frames"] for e in entries] == ["frames-normals/Blob/Spin", "frames-normals/Blob/Fall"]
    clips = load_clips(asset, normals=True)
    for clip, entry in zip(clips, entries):
        for f in range(len(clip["positions"])):
            vertices, read = load_obj_frame(root / entry["frames"] / f"{f:04d}.obj", normals=True)
            assert np.array_equal(vertices, clip["positions"][f])
            assert np.array_equal(read, clip["normals"][f])
    job = write_job(root, "Blob", entries, "half", "per-clip", 64, normals=normals)
    assert job.name == f"Blob.half.per-clip.64{suffix}.job.json"
    document = json.loads(job.read_text())
    assert document["normals"] == key and document["clips"] == entries
    assert list(document) == ["name", "precision", "layout", "maxWidth", "normals", "clips"]


def test_frames_with_normals_need_them(asset, tmp_path):
    with pytest.raises(ValueError, match="has no normals"):
        write_frames(asset, tmp_path, load_clips(asset), normals=True)


def test_command_line(asset, tmp_path, capsys):
    assert main([str(asset), str(tmp_path / "plain")]) == 0
    assert capsys.readouterr().out.strip().endswith("Blob.rgb24.atlas.2048.job.json")
    assert main([str(asset), str(tmp_path / "lit"), "--normals", "--precision", "rgb24x2"]) == 0
    job = Path(capsys.readouterr().out.strip())
    assert job.name == "Blob.rgb24x2.atlas.2048.normals.job.json"
    assert json.loads(job.read_text())["normals"] is True
    assert (tmp_path / "lit" / "frames-normals" / "Blob" / "Fall" / "0003.obj").read_text() \
        .count("\nvn ") == 5
    assert main([str(asset), str(tmp_path / "named"), "--normals", "oct24"]) == 0
    assert json.loads(Path(capsys.readouterr().out.strip()).read_text())["normals"] == "oct24"


@pytest.mark.skipif(not TESTDATA.is_dir(), reason=f"no real test data at {TESTDATA}")
def test_real_assets_have_normals():
    for asset in sorted(p for p in TESTDATA.iterdir() if (p / "info.json").is_file()):
        for clip in load_clips(asset, normals=True):
            assert clip["normals"].shape == clip["positions"].shape, (asset.name, clip["name"])
