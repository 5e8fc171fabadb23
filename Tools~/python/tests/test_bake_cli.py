"""The offline bake command on bad input: one clear line naming the file, a non-zero exit, no partial bundle."""
import json
import os
import subprocess

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BAKE = os.path.join(ROOT, ".build", "bin", "gpuanim-bake")

pytestmark = pytest.mark.skipif(not os.path.exists(BAKE), reason="gpuanim-bake is not built; run bash .ci/setup")


def write_frames(folder, positions):
    """One OBJ per frame: positions (frames, vertices, 3)."""
    os.makedirs(folder, exist_ok=True)
    for i, frame in enumerate(positions):
        with open(os.path.join(folder, "%04d.obj" % i), "w") as f:
            f.writelines("v %.9g %.9g %.9g\n" % tuple(v) for v in frame)


def job(tmp_path, clips=None, **fields):
    """A job with one good clip 'Wave' unless clips are given; returns its path."""
    if clips is None:
        t = np.linspace(0, 1, 5)[:, None, None]
        write_frames(tmp_path / "frames" / "Wave", np.sin(t + np.arange(12).reshape(1, 4, 3)))
        clips = [{"name": "Wave", "length": 1.0, "loop": False, "frames": "frames/Wave"}]
    body = {"name": "Model", "precision": "rgb24", "layout": "atlas", "clips": clips}
    body.update(fields)
    path = tmp_path / "job.json"
    path.write_text(json.dumps(body))
    return path


def bake(job_path, out):
    return subprocess.run([BAKE, str(job_path), "--out", str(out)], capture_output=True, text=True)


def assert_refused(result, out, *words):
    assert result.returncode == 1, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("gpuanim-bake: error: ")
    for word in words:
        assert word in lines[0], lines[0]
    assert not os.path.exists(out), "a partial bundle was left behind"
    parent = os.path.dirname(str(out))
    if os.path.isdir(parent):
        assert not [n for n in os.listdir(parent) if ".partial-" in n], "staging folder left behind"


def test_good_job_bakes_a_bundle(tmp_path):
    out = tmp_path / "out"
    result = bake(job(tmp_path), out)
    assert result.returncode == 0, result.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["clips"][0]["frames"] == 5 and manifest["vertexCount"] == 4
    assert sorted(os.listdir(out / "reference" / "Wave")) == ["%04d.obj" % i for i in range(5)]
    assert "Model_Atlas_AnimMap_RGB24.png" in os.listdir(out)


def test_rebake_replaces_an_earlier_bundle(tmp_path):
    out = tmp_path / "out"
    assert bake(job(tmp_path), out).returncode == 0
    assert bake(job(tmp_path, precision="half"), out).returncode == 0
    assert sorted(os.listdir(out)) == ["Model_Atlas_AnimMap_RGBAHalf.npy", "manifest.json", "reference"]


def test_differing_vertex_counts(tmp_path):
    path = job(tmp_path)
    with open(tmp_path / "frames" / "Wave" / "0003.obj", "a") as f:
        f.write("v 0 0 0\n")
    assert_refused(bake(path, tmp_path / "out"), tmp_path / "out", "0003.obj", "5 vertices", "4")


def test_empty_frame_folder(tmp_path):
    os.makedirs(tmp_path / "frames" / "Empty")
    path = job(tmp_path, clips=[{"name": "Empty", "length": 1.0, "frames": "frames/Empty"}])
    assert_refused(bake(path, tmp_path / "out"), tmp_path / "out", "Empty", "no .obj files")


def test_missing_frame_folder(tmp_path):
    path = job(tmp_path, clips=[{"name": "Gone", "length": 1.0, "frames": "frames/Gone"}])
    assert_refused(bake(path, tmp_path / "out"), tmp_path / "out", "Gone", "does not exist")


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
def test_non_finite_coordinates(tmp_path, value):
    path = job(tmp_path)
    obj = tmp_path / "frames" / "Wave" / "0002.obj"
    lines = obj.read_text().splitlines()
    lines[1] = "v 0 %s 0" % value
    obj.write_text("\n".join(lines) + "\n")
    assert_refused(bake(path, tmp_path / "out"), tmp_path / "out", "0002.obj", "vertex 1", "finite")


def test_unreadable_coordinate_names_the_line(tmp_path):
    path = job(tmp_path)
    obj = tmp_path / "frames" / "Wave" / "0001.obj"
    obj.write_text(obj.read_text().replace("v ", "v x", 1))
    assert_refused(bake(path, tmp_path / "out"), tmp_path / "out", "0001.obj:1")


def test_zero_length_clip(tmp_path):
    path = job(tmp_path)
    body = json.loads(path.read_text())
    body["clips"][0]["length"] = 0
    path.write_text(json.dumps(body))
    assert_refused(bake(path, tmp_path / "out"), tmp_path / "out", "Wave", "greater than 0")


@pytest.mark.parametrize("text, words", [
    ("{not json", ["job.json:1:2", "not valid JSON"]),
    ('{"clips": []}', ["job.json:1", "name: missing"]),
    ('{"name": "M", "precision": "rgb16", "clips": [{"name": "a", "length": 1, "frames": "f"}]}',
     ["job.json", "rgb16", "rgb24 | rgb24-axis | rgb24x2 | half"]),
    ('{"name": "M", "clips": [{"name": "a", "frames": "f"}]}', ["job.json:1", "clips[0].length: missing"]),
])
def test_malformed_job(tmp_path, text, words):
    path = tmp_path / "job.json"
    path.write_text(text)
    assert_refused(bake(path, tmp_path / "out"), tmp_path / "out", *words)


def test_unwritable_output_folder(tmp_path):
    if os.geteuid() == 0:
        # Root may write anywhere on an ordinary file system; /proc refuses new folders even to root.
        out = "/proc/gpuanim-bake-test-out"
    else:
        locked = tmp_path / "locked"
        locked.mkdir()
        locked.chmod(0o500)
        out = locked / "out"
    result = bake(job(tmp_path), out)
    assert_refused(result, out, str(out), "writable")


def test_folder_that_is_not_a_bundle_is_left_untouched(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "notes.txt").write_text("my work")
    result = bake(job(tmp_path), out)
    assert result.returncode == 1
    assert "holds no bundle" in result.stderr and "untouched" in result.stderr
    assert os.listdir(out) == ["notes.txt"] and (out / "notes.txt").read_text() == "my work"


def test_usage_errors_exit_2(tmp_path):
    assert subprocess.run([BAKE], capture_output=True).returncode == 2
    assert subprocess.run([BAKE, "job.json"], capture_output=True).returncode == 2
    help_text = subprocess.run([BAKE, "--help"], capture_output=True, text=True)
    assert help_text.returncode == 0 and "precision" in help_text.stdout


def png_chunks(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    chunks, i = [], 8
    while i < len(data):
        length = int.from_bytes(data[i:i + 4], "big")
        chunks.append((data[i + 4:i + 8].decode("ascii"), data[i + 8:i + 8 + length]))
        i += length + 12
    return chunks


def test_png_maps_are_8bit_rgb_data_with_no_colour_space(tmp_path):
    out = tmp_path / "out"
    assert bake(job(tmp_path, precision="rgb24x2"), out).returncode == 0
    for name in ("Model_Atlas_AnimMap_RGB24x2_Hi.png", "Model_Atlas_AnimMap_RGB24x2_Lo.png"):
        chunks = png_chunks(out / name)
        header = chunks[0][1]
        assert chunks[0][0] == "IHDR" and header[8] == 8 and header[9] == 2, "8-bit RGB"
        assert not {"gAMA", "sRGB", "cHRM", "iCCP"} & {kind for kind, _ in chunks}
