"""The normal check of version 2 bundles: oct24 normal maps against the reference normals.

Bundles come from tests/bundle_factory.py (its own oct24 encoder, written from the
spec); the real normals from ../shared/testdata (skipped where it is absent).
"""

import json
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from bundle_factory import make_bundle, oct24_decode, random_clips, random_normals, save_png
from conftest import MEASUREMENTS
from gpuanim import BundleError
from gpuanim.check import check_bundle
from gpuanim.manifest import load_manifest
from gpuanim.maps import load_normal_maps
from gpuanim.normalcheck import compare_normals
from gpuanim.normals import BOUND_DEGREES, angle_degrees
from gpuanim.reference import load_reference_frames
from gpuanim.report import format_table, report_dict
from gpuanim.reportdir import write_index
from gpuanim.testdata import load_clips
from test_rules import insert_chunk

REPO_ROOT = Path(__file__).resolve().parents[3]
TESTDATA = REPO_ROOT.parent / "shared" / "testdata"
NEEDS_TESTDATA = pytest.mark.skipif(not TESTDATA.is_dir(),
                                    reason=f"no real test data at {TESTDATA} (../shared/testdata)")
LIMIT = BOUND_DEGREES + 1e-4


def _normal_bundle(tmp_path, rng, precision="rgb24", layout="per-clip", folder="b", **kw):
    clips = random_clips(rng)
    return make_bundle(tmp_path / folder, clips, precision, layout,
                       normals=random_normals(rng, clips), **kw)


def _true_angles(fake, clip: str) -> np.ndarray:
    """(frames, vertices) degrees: the factory's own decode of its texels vs the reference."""
    from bundle_factory import oct24_encode
    reference = fake.normals[clip].astype(np.float64)
    reference /= np.linalg.norm(reference, axis=-1, keepdims=True)
    return angle_degrees(oct24_decode(oct24_encode(fake.normals[clip])), reference)


def _normal_png(fake, clip: str = None) -> Path:
    names = [t["files"][0] for m in fake.manifest()["maps"] for t in m["textures"]
             if t["stream"] == "normal"]
    return fake.path / next(n for n in names if clip is None or f"_{clip}_" in n)


def _edit_png(path: Path, edit) -> None:
    """Edit a PNG's texels in texel order (row 0 at the bottom)."""
    texels = np.asarray(Image.open(path).convert("RGB"))[::-1].copy()
    save_png(path, edit(texels))


@pytest.mark.parametrize("precision", ["rgb24", "rgb24-axis", "rgb24x2", "half"])
@pytest.mark.parametrize("layout, max_width", [("per-clip", 2048), ("atlas", 2048), ("atlas", 8)])
def test_oct24_bundle_passes(tmp_path, rng, precision, layout, max_width):
    fake = _normal_bundle(tmp_path, rng, precision, layout, max_width=max_width)
    report = check_bundle(fake.path)
    assert report.passed, format_table(report)
    for clip in report.clips:
        n = clip.normals
        true = _true_angles(fake, clip.name)
        assert n.encoding == "oct24" and n.passed and n.bound == BOUND_DEGREES and n.slack == 1e-4
        # What it reports is the real encoding error, frame by frame.
        np.testing.assert_allclose(n.max_angle, true.max(), rtol=1e-9)
        np.testing.assert_allclose(n.mean_angle, true.mean(), rtol=1e-9)
        np.testing.assert_allclose(n.frame_max_angle, true.max(axis=1), rtol=1e-9)
        assert n.worst == tuple(int(i) for i in np.unravel_index(np.argmax(true), true.shape))
        assert 0.02 < n.max_angle <= LIMIT


@NEEDS_TESTDATA
@pytest.mark.parametrize("asset", ["Fox", "RiggedFigure", "greenman", "SimpleSkin",
                                   "AnimatedMorphCube"])
def test_real_normals_pass(tmp_path, asset):
    """The npz normals of every clip, stored in oct24, decode within the bound."""
    clips = load_clips(TESTDATA / asset, normals=True)
    fake = make_bundle(tmp_path / asset, {c["name"]: c["positions"] for c in clips}, "rgb24",
                       "atlas", name=asset, faces=clips[0]["faces"],
                       normals={c["name"]: c["normals"] for c in clips})
    report = check_bundle(fake.path)
    assert report.passed, format_table(report)
    worst = max(c.normals.max_angle for c in report.clips)
    assert 0 < worst <= LIMIT
    MEASUREMENTS.append(f"oct24 normals of {asset}: worst {worst:.5f} deg over "
                        f"{sum(c.frames for c in report.clips)} frames (bound {BOUND_DEGREES})")


def test_reference_frames_carry_the_normals(tmp_path, rng):
    fake = _normal_bundle(tmp_path, rng, "rgb24x2", "atlas", max_width=8, faces=np.array(
        [[0, 1, 2], [2, 3, 4]]))
    text = (fake.path / "reference" / "Walk" / "0000.obj").read_text()
    assert text.count("\nvn ") == 37 and "f 1//1 2//2 3//3" in text
    m = load_manifest(fake.path)
    positions, normals = load_reference_frames(m, m.clips[0])
    assert np.array_equal(positions, fake.positions["Walk"])
    assert np.array_equal(normals, fake.normals["Walk"]) and normals.dtype == np.float32


@pytest.mark.parametrize("layout, max_width", [("per-clip", 2048), ("atlas", 8)])
def test_one_corrupt_texel_names_frame_and_vertex(tmp_path, rng, layout, max_width):
    fake = _normal_bundle(tmp_path, rng, "rgb24", layout, max_width=max_width)
    m = load_manifest(fake.path)
    clip = m.clips[1]  # Run: in the atlas, above Walk's rows
    frame, vertex = 2, 30
    width = m.maps[clip.map].width
    y = clip.first_row + frame * clip.rows_per_frame + vertex // width
    x = vertex % width

    def corrupt(texels):
        texels[y, x] ^= np.array([0x40, 0x04, 0x00], np.uint8)  # high bits of U and V
        return texels
    _edit_png(_normal_png(fake, None if layout == "atlas" else "Run"), corrupt)
    report = check_bundle(fake.path)
    assert not report.passed
    walk, run = report.clips
    assert walk.passed and walk.normals.passed and run.passed  # positions still pass
    assert not run.normals.passed and run.normals.worst == (frame, vertex)
    assert run.normals.max_angle > 1.0
    assert int(np.argmax(run.normals.frame_max_angle)) == frame
    assert np.all(np.delete(run.normals.frame_max_angle, frame) <= LIMIT)
    table = format_table(report).splitlines()
    assert table[0].startswith("bundle Test (") and ", normals oct24, " in table[0]
    row = next(line for line in table if line.startswith("Run ") and "°" in line)
    assert row.split()[4:8] == [str(frame), str(vertex), f"{BOUND_DEGREES:g}°", "FAIL"]
    summary = next(line for line in table if line.startswith("FAIL: "))
    assert "2 of 2 clip(s) within bound" in summary
    assert f"normals of 1 of 2 clip(s) within {BOUND_DEGREES:g}° + 0.0001°" in summary
    worst = next(line for line in table if line.startswith("  worst normal: "))
    assert worst.startswith(f"  worst normal: clip Run, frame {frame}, vertex {vertex}: decoded (")
    assert worst.endswith(f"(the bound is {BOUND_DEGREES:g}° + 0.0001°); "
                          f"reference/Run/{frame:04d}.obj")
    assert any(line.startswith("  no known cause fits the normals of clip(s) Run") for line in table)
    d = report_dict(report)
    assert d["normals"] == "oct24" and d["checks"]["normals"] == "fail"
    assert d["checks"]["decode"] == "pass" and d["status"] == "failed"
    n = d["clips"][1]["normals"]
    assert not n["passed"] and n["worst"]["frame"] == frame and n["worst"]["vertex"] == vertex
    assert n["worst"]["file"] == f"reference/Run/{frame:04d}.obj" and n["causes"] == []
    assert n["maxAngle"] == pytest.approx(run.normals.max_angle) and len(n["frameMaxAngle"]) == 3
    json.dumps(d, allow_nan=False)


def test_flipped_normal_map_fails_and_is_named(tmp_path, rng):
    fake = _normal_bundle(tmp_path, rng, "rgb24-axis", "atlas")
    _edit_png(_normal_png(fake), lambda t: t[::-1].copy())
    report = check_bundle(fake.path)
    assert not report.passed and all(c.passed for c in report.clips)  # the positions are fine
    for clip in report.clips:
        assert not clip.normals.passed and clip.normals.max_angle > 10
        assert [c.cause for c in clip.normals.causes] == ["flipped"]
    table = format_table(report)
    assert "FAIL    normal map flipped vertically" in table
    assert "  likely cause: normal map flipped vertically: with its rows read bottom-up" in table
    assert "[clips: Walk, Run]" in table


@pytest.mark.parametrize("held, transfer", [
    ("linear-to-sRGB", lambda c: np.where(c <= 0.0031308, 12.92 * c,
                                          1.055 * c ** (1 / 2.4) - 0.055)),
    ("sRGB-to-linear", lambda c: np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)),
])
def test_srgb_converted_normal_map_fails_and_is_named(tmp_path, rng, held, transfer):
    fake = _normal_bundle(tmp_path, rng, "rgb24")
    for clip in ("Walk", "Run"):
        _edit_png(_normal_png(fake, clip), lambda t: np.clip(
            np.floor(255 * transfer(t / 255.0) + 0.5), 0, 255).astype(np.uint8))
    report = check_bundle(fake.path)
    assert not report.passed
    for clip in report.clips:
        assert clip.passed and not clip.normals.passed and clip.normals.max_angle > 1
        assert [c.cause for c in clip.normals.causes] == ["srgb"]
        assert held in clip.normals.causes[0].text
    assert "FAIL    normal map converted as sRGB" in format_table(report)


def test_normal_padding_must_be_zero(tmp_path, rng):
    fake = _normal_bundle(tmp_path, rng, "rgb24", "atlas", max_width=8)  # 37 in 5 x 8
    m = load_manifest(fake.path)
    y = m.clips[0].first_row + 3 * m.clips[0].rows_per_frame + 4  # frame 3's last row
    _edit_png(_normal_png(fake), lambda t: (t.__setitem__((y, 6), [1, 2, 3]), t)[1])
    report = check_bundle(fake.path)
    assert all(c.passed and c.normals.passed for c in report.clips)
    (finding,) = [f for f in report.findings if f.rule == "padding"]
    assert finding.failed and finding.path == _normal_png(fake)
    assert finding.message.startswith('1 padding texel(s) of clip "Walk" are not zero (first: x 6, '
                                      f"y {y})")
    assert not report.passed and report_dict(report)["checks"]["padding"] == "fail"


def test_normal_png_with_a_colour_chunk_fails(tmp_path, rng):
    fake = _normal_bundle(tmp_path, rng)
    path = _normal_png(fake, "Walk")
    insert_chunk(path, b"sRGB", b"\x00")
    report = check_bundle(fake.path)
    (finding,) = [f for f in report.findings if f.rule == "colour-chunks"]
    assert finding.path == path and "sRGB" in finding.message and not report.passed


def test_normal_map_name_is_a_note(tmp_path, rng):
    fake = _normal_bundle(tmp_path, rng, "rgb24x2")
    fake.edit_manifest(lambda d: d["maps"][0]["textures"][1].update(name="Normals"))
    report = check_bundle(fake.path)
    assert report.passed
    (note,) = [f for f in report.findings if f.rule == "file-names"]
    assert note.message == ('normal map "Normals" (Test_Walk_NormalMap_Oct24.png): the spec names '
                            'it "Test_Walk_NormalMap_Oct24" (Test_Walk_NormalMap_Oct24.png)')


UNUSABLE = {
    "missing normal map": (lambda f: _normal_png(f, "Run").unlink(), lambda f: _normal_png(f, "Run"),
                           'map file of "Test_Run_NormalMap_Oct24" is missing; re-export the '
                           "bundle"),
    "normal map of the wrong size": (
        lambda f: save_png(_normal_png(f, "Walk"), np.zeros((5, 36, 3), np.uint8)),
        lambda f: _normal_png(f, "Walk"),
        'is 36x5 texels, but manifest.json says map "Test_Walk_NormalMap_Oct24" is 37x5'),
    "normal map not a PNG": (lambda f: _normal_png(f, "Walk").write_bytes(b"not a png at all" * 4),
                             lambda f: _normal_png(f, "Walk"), "not a PNG file"),
    "a frame without normals": (
        lambda f: (f.path / "reference/Run/0001.obj").write_text(
            "".join(line for line in (f.path / "reference/Run/0001.obj").read_text()
                    .splitlines(True) if not line.startswith("vn "))),
        lambda f: f.path / "reference/Run/0001.obj",
        "the file has no normals ('vn' lines); export the frames with normals, or bake without "
        "them"),
    "a frame with a normal too few": (
        lambda f: (f.path / "reference/Walk/0004.obj").write_text(
            (f.path / "reference/Walk/0004.obj").read_text().replace("vn ", "# vn ", 1)),
        lambda f: f.path / "reference/Walk/0004.obj",
        "the file has 36 normals ('vn' lines) for 37 vertices; write one normal per vertex, in "
        "vertex order"),
    "a zero normal": (
        lambda f: (f.path / "reference/Walk/0002.obj").write_text(
            re.sub(r"\nvn [^\n]*", "\nvn 0 0 0", (f.path / "reference/Walk/0002.obj")
                   .read_text(), count=1)),
        lambda f: f.path / "reference/Walk/0002.obj:38",
        "normal 0 has zero length; fix the mesh's normals"),
}


@pytest.mark.parametrize("edit, where, message", UNUSABLE.values(), ids=UNUSABLE.keys())
def test_unusable_normal_input(tmp_path, rng, run_cli, edit, where, message):
    fake = _normal_bundle(tmp_path, rng)
    edit(fake)
    with pytest.raises(BundleError) as info:
        check_bundle(fake.path)
    assert str(info.value).startswith(f"{where(fake)}: {message}")
    result = run_cli(fake.path)
    assert result.returncode == 2 and result.stderr.startswith(
        f"gpuanim-check: error: {where(fake)}: {message}")
    assert result.stderr.count("\n") == 1


def test_normal_map_linked_out_of_the_bundle(tmp_path, rng):
    fake = _normal_bundle(tmp_path, rng)
    path = _normal_png(fake, "Walk")
    outside = tmp_path / "outside.png"
    path.rename(outside)
    path.symlink_to(outside)
    with pytest.raises(BundleError) as info:
        check_bundle(fake.path)
    assert info.value.path == path
    assert info.value.message.startswith('maps[0].textures[1].files[0] '
                                         '"Test_Walk_NormalMap_Oct24.png" leads out of the bundle '
                                         "folder through a link")


def test_chunks_change_nothing(tmp_path, rng):
    fake = _normal_bundle(tmp_path, rng, "rgb24", "atlas", max_width=8)
    _edit_png(_normal_png(fake), lambda t: (t.__setitem__((6, 3), [200, 17, 9]), t)[1])
    m = load_manifest(fake.path)
    texture = load_normal_maps(m)[0]
    for clip in m.clips:
        _, normals = load_reference_frames(m, clip)
        whole = compare_normals(m, texture, clip, normals)
        for chunk in (1, 37, 38, 80):
            part = compare_normals(m, texture, clip, normals, chunk)
            assert (part.max_angle, part.worst, part.passed) == \
                (whole.max_angle, whole.worst, whole.passed)
            np.testing.assert_array_equal(part.frame_max_angle, whole.frame_max_angle)
            assert part.mean_angle == pytest.approx(whole.mean_angle, rel=1e-12)


def _same_report(a, b, root_a, root_b):
    """Two reports' table and JSON, with the bundles' paths taken out."""
    def plain(text):
        return text.replace(str(root_a), "BUNDLE").replace(str(root_b), "BUNDLE")
    assert plain(format_table(a)) == plain(format_table(b))
    assert plain(json.dumps(report_dict(a))) == plain(json.dumps(report_dict(b)))


@pytest.mark.parametrize("precision", ["rgb24", "rgb24x2", "half"])
def test_v2_without_normals_checks_exactly_like_v1(tmp_path, rng, precision):
    clips = random_clips(rng)
    v1 = make_bundle(tmp_path / "one" / "Test", clips, precision, "atlas", max_width=8)
    v2 = make_bundle(tmp_path / "two" / "Test", clips, precision, "atlas", max_width=8, version=2)
    assert v2.manifest()["formatVersion"] == 2 and "precision" not in v2.manifest()
    _same_report(check_bundle(v1.path), check_bundle(v2.path), v1.path, v2.path)
    # ... failing alike too: the same broken reference frame in both.
    for fake in (v1, v2):
        path = fake.path / "reference" / "Run" / "0001.obj"
        lines = path.read_text().splitlines()
        lines[3] = "v 100 100 100"
        path.write_text("\n".join(lines) + "\n")
    a, b = check_bundle(v1.path), check_bundle(v2.path)
    assert not a.passed and all(c.normals is None for c in a.clips + b.clips)
    _same_report(a, b, v1.path, v2.path)


def test_cli_table_and_json(tmp_path, rng, run_cli):
    fake = _normal_bundle(tmp_path, rng)
    result = run_cli(fake.path)
    assert result.returncode == 0, result.stdout + result.stderr
    lines = result.stdout.splitlines()
    assert lines[4].split() == ["normals", "frames", "max", "angle", "mean", "angle", "at",
                                "frame", "vertex", "bound", "result", "cause"]
    assert lines[5].split()[:2] == ["Walk", "5"] and lines[5].endswith("PASS")
    assert lines[7].startswith("PASS: 2 of 2 clip(s) within bound")
    assert lines[9].startswith("  largest normal error: clip ")
    document = json.loads(run_cli(fake.path, "--json").stdout)
    (b,) = document["bundles"]
    assert b["normals"] == "oct24" and b["checks"]["normals"] == "pass"
    assert all(c["normals"]["passed"] and c["normals"]["maxAngle"] <= LIMIT for c in b["clips"])


def test_report_index_names_the_normals(tmp_path, rng):
    fake = _normal_bundle(tmp_path, rng)
    _edit_png(_normal_png(fake, "Walk"), lambda t: (t.__setitem__((1, 2), [9, 9, 9]), t)[1])
    d = report_dict(check_bundle(fake.path))
    (tmp_path / "report").mkdir()
    page = write_index(tmp_path / "report", [d], "1 bundle").read_text()
    assert "normals of Walk: largest angle" in page and "at frame 1, vertex 2" in page
    assert "normals of Run: largest angle" in page
