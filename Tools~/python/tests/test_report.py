"""The report: table and JSON carry the diagnoses; the pictures are drawn and telling."""

import numpy as np
import pytest
from PIL import Image

import breakers
from bundle_factory import make_bundle, random_clips
from gpuanim.check import check_bundle
from gpuanim.pictures import write_pictures
from gpuanim.report import format_table, report_dict

NAMES = ["errors_Walk.png", "errors_Run.png", "heatmap_Test_Atlas_AnimMap_RGB24.png",
         "silhouettes.png"]


@pytest.fixture
def good_and_broken(tmp_path, rng):
    """The same clips baked right, and baked from a reordered mesh (with faces)."""
    clips = random_clips(rng)
    faces = rng.integers(0, 37, (30, 3))
    good = make_bundle(tmp_path / "good", clips, "rgb24", "atlas", faces=faces)
    bad = breakers.shuffled_vertices(tmp_path / "bad", clips, rng, "rgb24", layout="atlas",
                                     faces=faces)
    return check_bundle(good.path), check_bundle(bad.path)


def test_pictures_are_written_and_differ(tmp_path, good_and_broken):
    pictures = {}
    for name, report in zip(("good", "bad"), good_and_broken):
        written = write_pictures(report, tmp_path / "out" / name)
        assert sorted(p.name for p in written) == sorted(NAMES)
        pictures[name] = {p.name: np.asarray(Image.open(p).convert("RGB")) for p in written}
    for name in NAMES:
        good, bad = pictures["good"][name], pictures["bad"][name]
        assert good.shape[0] >= 150 and good.shape[1] >= 600, name
        # Non-trivial: many colours, not a blank canvas.
        packed = good.astype(np.int32) @ np.array([65536, 256, 1], np.int32)
        assert len(np.unique(packed)) > 20, name
        assert good.shape != bad.shape or np.mean(np.any(good != bad, axis=2)) > 0.01, name
    # The broken heatmap is hot (red/magenta over the bound), the good one is not.
    hot = {k: np.mean((p[..., 0] > 180) & (p[..., 1] < 120))
           for k, p in ((k, pictures[k][NAMES[2]]) for k in pictures)}
    assert hot["bad"] > 0.2 and hot["good"] < 0.02  # the legend bar alone is ~1.4%


def test_table_names_the_cause(good_and_broken):
    table = format_table(good_and_broken[1]).splitlines()
    assert table[2].split()[0] == "Walk" and table[2].endswith("FAIL    vertex order mismatch")
    assert table[5].startswith("  worst value: clip ")
    assert table[6].startswith("  likely cause: vertex order mismatch: matched by their paths")
    assert "Fix: re-bake" in table[6] and table[6].endswith("[clips: Walk, Run]")


def test_json_carries_diagnoses_findings_and_checks(good_and_broken):
    good, bad = (report_dict(r) for r in good_and_broken)
    assert good["status"] == "passed" and good["diagnoses"] == []
    assert set(good["checks"].values()) <= {"pass", "note"} and good["checks"]["decode"] == "pass"
    assert bad["status"] == "failed" and bad["checks"]["decode"] == "fail"
    (d,) = bad["diagnoses"]
    assert d["cause"] == "vertex-order" and d["explained"] and d["clips"] == ["Walk", "Run"]
    assert d["stepsAfter"] < 0.5 < 10 < d["stepsBefore"] and d["withinAfter"] == 1.0
    assert bad["clips"][0]["causes"] == ["vertex-order"]
    assert len(bad["clips"][0]["frameMaxSteps"]) == 5


def test_unexplained_failure_says_so(tmp_path, rng):
    clips = random_clips(rng)
    other = random_clips(np.random.default_rng(99))
    report = check_bundle(make_bundle(tmp_path / "b", other, "rgb24", reference=clips).path)
    table = format_table(report)
    assert "FAIL    no known cause" in table
    assert "no known cause fits clip(s) Walk, Run" in table


def test_half_and_point_clouds_draw(tmp_path, rng):
    fake = make_bundle(tmp_path / "h", random_clips(rng, frames=(1,)), "half", "atlas")
    written = write_pictures(check_bundle(fake.path), tmp_path / "pictures")
    assert all(p.stat().st_size > 2000 for p in written)


def _one_texel_off(tmp_path, rng, precision="rgb24"):
    """A bundle with one stored byte of clip Run, frame 2, vertex 7, axis y raised by 40."""
    from PIL import Image as PILImage
    fake = make_bundle(tmp_path / "b", random_clips(rng), precision)
    path = next(fake.path.glob("*Run*.png"))
    texels = np.asarray(PILImage.open(path))[::-1].copy()  # texel order
    texels[2, 7, 1] = np.clip(int(texels[2, 7, 1]) + 40 * (1 if texels[2, 7, 1] < 128 else -1),
                              0, 255)
    PILImage.fromarray(np.ascontiguousarray(texels[::-1]), "RGB").save(path)
    m = fake.manifest()
    # The manifest's numbers are float32 values, as the checker reads them.
    scale, offset = (float(np.float32(m["samplerParams"][k][1])) for k in ("scale", "offset"))
    decoded = texels[2, 7, 1] / 255.0 * scale + offset
    return fake, decoded, scale / 255.0


def test_table_names_the_worst_value(tmp_path, rng):
    fake, decoded, step = _one_texel_off(tmp_path, rng)
    report = check_bundle(fake.path)
    assert not report.passed
    lines = format_table(report).splitlines()
    reference = float(fake.positions["Run"][2, 7, 1])
    steps = abs(decoded - reference) / step
    assert steps > 10
    assert lines[4].startswith("FAIL: 1 of 2 clip(s)")
    assert lines[5] == (f"  worst value: clip Run, frame 2, vertex 7, axis y: decoded "
                        f"{decoded:.7g} vs reference {reference:.7g}, error {steps:.3g} steps "
                        "(the bound is 0.5); reference/Run/0002.obj")
    worst = report_dict(report)["clips"][1]["worst"]
    assert (worst["frame"], worst["vertex"], worst["axis"]) == (2, 7, 1)
    assert worst["file"] == "reference/Run/0002.obj"
    assert worst["reference"] == reference and abs(worst["decoded"] - decoded) < 1e-9


def test_passing_table_names_the_largest_error(tmp_path, rng):
    fake = make_bundle(tmp_path / "b", random_clips(rng), "rgb24-axis")
    report = check_bundle(fake.path)
    assert report.passed
    line = format_table(report).splitlines()[4 + 1]
    # rgb24-axis: a bound per axis; the clip with the largest error in steps is named.
    step = np.float32(fake.manifest()["samplerParams"]["scale"]).astype(np.float64) / 255.0
    steps = {c: fake.true_error(c) / step for c in ("Walk", "Run")}
    clip = max(steps, key=lambda c: steps[c].max())
    frame, vertex, axis = np.unravel_index(np.argmax(steps[clip]), steps[clip].shape)
    assert line.startswith(f"  largest error: clip {clip}, frame {frame}, vertex {vertex}, "
                           f"axis {'xyz'[axis]}: decoded ")
    assert f"error {steps[clip].max():.3g} steps; reference/{clip}/{frame:04d}.obj" in line
    assert "FAIL" not in line and "PASS" not in line


def test_report_folder_ownership(tmp_path):
    from gpuanim.reportdir import check_report_folder, write_index
    root = tmp_path / "rep"
    assert check_report_folder(root) is None  # new
    root.mkdir()
    (root / "notes.txt").write_text("kept\n")
    assert check_report_folder(root) is None  # no index.html
    write_index(root, [], "0 bundles: 0 passed, 0 failed, 0 unusable")
    assert check_report_folder(root) is None  # ours
    assert sorted(p.name for p in root.iterdir()) == ["index.html", "notes.txt"]
    page = root / "index.html"
    page.write_text('<!doctype html><meta name="generator" content="gpuanim-check"><p>x')
    assert check_report_folder(root) is None
    for foreign in ["<html><body>mine</body></html>", "<p>made with gpuanim-check</p>", ""]:
        page.write_text(foreign)
        refused = check_report_folder(root)
        assert refused is not None and refused.path == page
        assert refused.message == ("was not written by gpuanim-check; nothing was written; "
                                   "choose a new or empty --report folder, or remove the file")


def test_heatmap_rings_and_names_one_bad_texel_of_a_wide_wrapped_map(tmp_path, rng):
    """A single bad texel in a 1500-texel-wide map is pooled into a dot a pixel or two wide:
    the picture rings it and its title names the texel, clip, frame and vertex (review: one bad
    texel in a 14000 x 60 map was nearly invisible)."""
    from gpuanim.manifest import load_manifest
    from gpuanim.pictures import heatmap, worst_texel

    clips = random_clips(rng, vertices=3000, frames=(4, 6))
    fake = make_bundle(tmp_path / "b", clips, "rgb24", "atlas", max_width=1500)
    m = load_manifest(fake.path)
    run = next(c for c in m.clips if c.name == "Run")
    assert run.rows_per_frame == 2
    # Frame 3 of Run, vertex 1500 + 1234: row 1 of that frame, column 1234.
    y, x = run.first_row + 3 * 2 + 1, 1234
    texels = np.asarray(Image.open(fake.path / m.maps[0].files[0]).convert("RGB")).copy()
    texels[m.maps[0].height - 1 - y, x, 1] ^= 0x40
    Image.fromarray(texels).save(fake.path / m.maps[0].files[0])
    report = check_bundle(fake.path)
    assert not report.passed
    worst = worst_texel(report, 0)
    assert (worst.x, worst.y, worst.clip, worst.frame, worst.vertex) == (x, y, "Run", 3, 1500 + 1234)
    picture = np.asarray(heatmap(report, 0).convert("RGB"))
    good = np.asarray(heatmap(check_bundle(make_bundle(tmp_path / "g", clips, "rgb24", "atlas",
                                                       max_width=1500).path), 0).convert("RGB"))
    white = lambda p: np.count_nonzero(np.all(p == 255, axis=2))
    assert white(picture) > white(good) + 40, "a white ring marks the bad texel"
    assert worst.describe() == f"at texel ({x}, {y}): clip Run, frame 3, vertex {1500 + 1234}, " \
                               f"{worst.steps:.3g} steps"


def _lit_bundle(tmp_path, rng, facing: float):
    """Random clips with faces whose every normal is ``facing`` times the lit picture's light
    direction, in model space (the view's frame, `pictures._view`, turned back)."""
    from gpuanim.pictures import LIT_LIGHT, _view
    clips = random_clips(rng)
    faces = rng.integers(0, 37, (30, 3))
    probe = make_bundle(tmp_path / "probe", clips, "rgb24", faces=faces)
    _, _, to_view = _view(check_bundle(probe.path))
    basis = to_view(np.eye(3))  # row i: model axis i in the view's frame (orthonormal)
    light = np.asarray(LIT_LIGHT) / np.linalg.norm(LIT_LIGHT)
    normal = facing * (light @ basis.T)
    normals = {k: np.broadcast_to(normal, v.shape).copy() for k, v in clips.items()}
    return make_bundle(tmp_path / ("towards" if facing > 0 else "away"), clips, "rgb24", faces=faces,
                       normals=normals)


def test_lit_picture_is_shaded_from_the_decoded_normals(tmp_path, rng):
    """A bundle with normals gets lit.png: Lambert from its decoded normals, so normals towards the
    light draw the model bright (albedo) and normals away from it dark (the ambient term only)."""
    from gpuanim.pictures import LIT_PICTURE
    mean = {}
    for facing in (1.0, -1.0):
        fake = _lit_bundle(tmp_path, np.random.default_rng(7), facing)
        report = check_bundle(fake.path)
        assert report.passed and report.manifest.normals == "oct24"
        assert all(p.normals is not None and p.normals.shape == p.decoded.shape for p in report.previews)
        written = write_pictures(report, tmp_path / "pictures" / str(facing))
        assert [p.name for p in written][-1] == LIT_PICTURE
        picture = np.asarray(Image.open(written[-1]).convert("RGB")).astype(int)
        assert picture.shape[1] >= 600
        # The first cell (below the title row and the cell's caption): the mesh is what is not its grey.
        from gpuanim.pictures import CELL
        cell = picture[44 + 18:44 + 18 + CELL, 8:8 + CELL]
        mesh = np.any(cell != 235, axis=2)
        assert 0.01 < mesh.mean() < 0.9, mesh.mean()
        mean[facing] = cell[mesh][:, 0].mean()
    # Bright: 0.85 x 255 = 217 in red; dark: the ambient 0.22 of it, 48.
    assert mean[1.0] > 150 and mean[-1.0] < 70, mean


def test_no_lit_picture_without_normals_and_the_page_says_so(tmp_path, rng, run_cli):
    from gpuanim.pictures import LIT_PICTURE
    from gpuanim.reportdir import NO_LIT_PICTURE
    plain = make_bundle(tmp_path / "plain", random_clips(rng), "rgb24", faces=rng.integers(0, 37, (30, 3)))
    assert LIT_PICTURE not in [p.name for p in write_pictures(check_bundle(plain.path), tmp_path / "p")]
    lit = _lit_bundle(tmp_path, rng, 1.0)
    result = run_cli(plain.path, lit.path, "--report", tmp_path / "report")
    assert result.returncode == 0, result.stderr
    page = (tmp_path / "report" / "index.html").read_text(encoding="utf-8")
    import html
    assert page.count(html.escape(NO_LIT_PICTURE)) == 1
    plain_part, lit_part = page.split("<h2")[1:3]
    assert html.escape(NO_LIT_PICTURE) in plain_part and LIT_PICTURE not in plain_part
    assert "towards/" + LIT_PICTURE in lit_part
    assert (tmp_path / "report" / "towards" / LIT_PICTURE).is_file()
