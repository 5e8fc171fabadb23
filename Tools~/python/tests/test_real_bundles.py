"""Acceptance test on real animation: bake with gpuanim-bake, then check.

The real assets (``<repo>/../shared/testdata``) are written out as OBJ frames,
baked by the offline C# command (``<repo>/.build/bin/gpuanim-bake``, or the
path in ``GPUANIM_BAKE``) in every precision and layout, and checked; the docs'
measured precision tables are compared with the same bundles. Skips when the
command or the data is absent.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from gpuanim.check import check_bundle
from gpuanim.precision import (LIFE_SIZE_KIND, PRECISION_KIND, block_problems, expected_rows,
                               find_blocks, measure)
from gpuanim.reference import _plain_obj_vertices, _trimesh_vertices, load_reference
from gpuanim.testdata import load_clips, write_frames, write_job

REPO_ROOT = Path(__file__).resolve().parents[3]  # tests -> python -> Tools~ -> repo
BAKE = Path(os.environ.get("GPUANIM_BAKE") or REPO_ROOT / ".build" / "bin" / "gpuanim-bake")
TESTDATA = REPO_ROOT.parent / "shared" / "testdata"
ASSETS = ["Fox", "RiggedFigure", "greenman", "SimpleSkin", "AnimatedMorphCube"]
PRECISIONS = ["rgb24", "rgb24-axis", "rgb24x2", "half"]
LAYOUTS = ["per-clip", "atlas"]
INSTALLED = Path(sys.executable).parent / "gpuanim-check"
DOCS = REPO_ROOT / "Documentation~"
MANUAL_PRECISION = DOCS / "precision.md"  # and any translation's precision.md

# Reference OBJs hold the input text byte for byte and it is float32-exact, so
# they equal the npz positions up to float32 parsing, far below this (relative).
REFERENCE_MATCH = 1e-6

pytestmark = [
    pytest.mark.skipif(not BAKE.is_file(),
                       reason=f"{BAKE} is missing: run .ci/setup to build gpuanim-bake"),
    pytest.mark.skipif(not TESTDATA.is_dir(),
                       reason=f"no real test data at {TESTDATA} (../shared/testdata)"),
]


class Asset:
    """One test asset's clips, written as OBJ frames under ``root``."""

    def __init__(self, name: str, root: Path):
        self.name = name
        self.clips = load_clips(TESTDATA / name)
        for clip, entry in zip(self.clips, write_frames(TESTDATA / name, root, self.clips)):
            clip["frames"] = entry["frames"]


class Baker:
    """Bakes assets with gpuanim-bake, each combination once per session."""

    def __init__(self, root: Path):
        self.root, self.assets, self.bundles = root, {}, {}

    def asset(self, name: str) -> Asset:
        if name not in self.assets:
            self.assets[name] = Asset(name, self.root)
        return self.assets[name]

    def job(self, asset: str, precision: str, layout: str, max_width: int = 2048) -> Path:
        clips = [{k: c[k] for k in ("name", "length", "loop", "frames")}
                 for c in self.asset(asset).clips]
        return write_job(self.root, asset, clips, precision, layout, max_width)

    def bake(self, asset: str, precision: str, layout: str, max_width: int = 2048) -> Path:
        key = (asset, precision, layout, max_width)
        if key not in self.bundles:
            job = self.job(*key)
            out = self.root / "out" / job.name[:-len(".job.json")]  # the bundle folder
            result = run_bake(job, out)
            assert result.returncode == 0, f"gpuanim-bake failed on {job}:\n{result.stderr}"
            self.bundles[key] = out
        return self.bundles[key]


def run_bake(job: Path, out: Path) -> subprocess.CompletedProcess:
    out.parent.mkdir(parents=True, exist_ok=True)
    return subprocess.run([str(BAKE), str(job), "--out", str(out)], capture_output=True,
                          text=True, timeout=300)


@pytest.fixture(scope="session")
def baker(tmp_path_factory):
    return Baker(tmp_path_factory.mktemp("real"))


@pytest.mark.parametrize("layout", LAYOUTS)
@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("asset", ASSETS)
def test_bake_and_check(baker, asset, precision, layout):
    report = check_bundle(baker.bake(asset, precision, layout))
    m = report.manifest
    clips = baker.asset(asset).clips
    assert (m.name, m.precision, m.layout) == (asset, precision, layout)
    assert [(c.name, c.frames, c.loop) for c in m.clips] == \
        [(c["name"], len(c["positions"]), c["loop"]) for c in clips]
    for clip in report.clips:
        assert clip.passed, f"{asset}/{clip.name}: error beyond bound at {clip.worst}"
        assert clip.max_error.max() <= clip.bound + clip.allowance
    # Every spec rule holds; the offline command's bundles get no notes either.
    assert report.passed and report.findings == [], report.findings
    # Bounds over every frame of every clip, float32-exact.
    stacked = np.concatenate([c["positions"].reshape(-1, 3) for c in clips])
    assert m.bounds_min == tuple(stacked.min(axis=0).astype(float))
    assert m.bounds_max == tuple(stacked.max(axis=0).astype(float))
    # The bundle's reference frames are the input frames, copied byte for byte.
    for clip, expected in zip(m.clips, clips):
        copied = m.folder / clip.reference
        for source in sorted((baker.root / expected["frames"]).iterdir()):
            assert (copied / source.name).read_bytes() == source.read_bytes(), source.name
        reference = load_reference(m, clip)
        scale = np.abs(expected["positions"]).max()
        assert np.abs(reference - expected["positions"]).max() <= REFERENCE_MATCH * scale
        if (precision, layout) == ("rgb24", "atlas"):  # once per asset
            for frame in (0, clip.frames - 1):
                obj = copied / ("%04d.obj" % frame)
                np.testing.assert_array_equal(_plain_obj_vertices(obj), _trimesh_vertices(obj))


@pytest.mark.parametrize("asset", ASSETS)
def test_bake_with_normals_and_check(baker, asset):
    """Frames with vn lines from the npz normals, baked with "normals": true, then checked:
    the normals are within oct24's bound, and the baker's texels are the oracle's."""
    from gpuanim.maps import load_normal_maps
    from gpuanim.normalcheck import clip_normal_texels
    from gpuanim.normals import BOUND_DEGREES, encode
    from gpuanim.reference import load_reference_frames
    from conftest import MEASUREMENTS

    root = baker.root / "normals"
    clips = load_clips(TESTDATA / asset, normals=True)
    entries = write_frames(TESTDATA / asset, root, clips, normals=True)
    job = write_job(root, asset, entries, "rgb24", "atlas", normals=True)
    out = root / "out" / job.name[:-len(".job.json")]
    result = run_bake(job, out)
    if result.returncode != 0 and "normals" in result.stderr and "unknown" in result.stderr:
        pytest.skip(f"this gpuanim-bake does not bake normals yet: {result.stderr.strip()}")
    assert result.returncode == 0, f"gpuanim-bake failed on {job}:\n{result.stderr}"
    report = check_bundle(out)
    m = report.manifest
    assert (m.format_version, m.precision, m.normals) == (2, "rgb24", "oct24")
    assert report.passed and report.findings == [], report.findings
    textures = load_normal_maps(m)
    same = total = 0
    for clip, entry in zip(report.clips, m.clips):
        assert clip.passed and clip.normals.passed, (clip.name, clip.normals.worst)
        assert clip.normals.max_angle <= BOUND_DEGREES + 1e-4
        _, normals = load_reference_frames(m, entry)
        expected = next(c for c in clips if c["name"] == entry.name)["normals"]
        assert np.array_equal(normals, expected)  # the vn lines hold the npz normals exactly
        stored = clip_normal_texels(m, textures[entry.map], entry)
        agree = np.all(stored == encode(normals), axis=-1)
        same, total = same + int(agree.sum()), total + agree.size
    worst = max(c.normals.max_angle for c in report.clips)
    MEASUREMENTS.append(f"gpuanim-bake normals of {asset}: worst {worst:.5f} deg; texels equal to "
                        f"gpuanim.normals.encode: {same} of {total}")
    assert same >= 0.999 * total


def test_wrapped_atlas_decodes_the_same(baker):
    wide = check_bundle(baker.bake("Fox", "rgb24", "atlas", 2048))
    narrow = check_bundle(baker.bake("Fox", "rgb24", "atlas", 512))
    m = narrow.manifest
    assert [c.rows_per_frame for c in m.clips] == [4, 4, 4]
    assert m.maps[0].width == 432  # ceil(1728 / 4)
    for a, b in zip(wide.clips, narrow.clips):
        assert b.passed and b.frames == a.frames
        np.testing.assert_allclose(b.max_error, a.max_error, rtol=1e-12)


def test_cli_table_on_a_real_bundle(baker, run_cli):
    bundle = baker.bake("Fox", "rgb24", "atlas")
    command = [str(INSTALLED)] if INSTALLED.exists() else None
    result = run_cli(bundle, command=command)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith("bundle Fox (") and "precision rgb24, layout atlas" in lines[0]
    assert [line.split()[0] for line in lines[2:5]] == ["Run", "Survey", "Walk"]
    assert all(line.endswith("PASS") for line in lines[2:5])


def _copy(bundle: Path, to: Path) -> Path:
    shutil.copytree(bundle, to)
    return to


def _edit_png(path: Path, edit) -> None:
    """Rewrite a map PNG through ``edit`` on its (H, W, 3) int64 texels, texel order."""
    texels = np.asarray(Image.open(path)).astype(np.int64)[::-1]
    Image.fromarray(np.clip(edit(texels), 0, 255).astype(np.uint8)[::-1], "RGB").save(path)


def _unity_obj(path: Path, vertices: np.ndarray) -> None:
    """A reference frame as the Unity export's ObjWriter writes it: v lines of the
    shortest text that reads back as the same float."""
    path.write_text("".join("v %s %s %s\n" % tuple(str(c) for c in v)
                            for v in vertices.astype(np.float32)))


def test_unity_export_checks_the_same(baker, tmp_path):
    # The same bake, labelled and written as the Unity validation export writes it.
    bundle = baker.bake("RiggedFigure", "rgb24", "atlas")
    unity = _copy(bundle, tmp_path / "unity")
    document = json.loads((unity / "manifest.json").read_text())
    document["source"] = {"tool": "gpu-anim-baker-unity", "toolVersion": "0.1.0",
                          "input": "Assets/RiggedFigure.glb"}
    document["settings"]["sampleRate"] = 60
    (unity / "manifest.json").write_text(json.dumps(document, indent=1))
    clip = baker.asset("RiggedFigure").clips[0]
    for f, frame in enumerate(clip["positions"]):
        _unity_obj(unity / "reference" / "Anim_0" / ("%04d.obj" % f), frame)
    offline, made_in_unity = check_bundle(bundle), check_bundle(unity)
    assert made_in_unity.passed and offline.passed
    for a, b in zip(offline.clips, made_in_unity.clips):
        np.testing.assert_array_equal(a.max_error, b.max_error)
        np.testing.assert_array_equal(a.frame_max_error, b.frame_max_error)
    # Only the Unity baker is held to its power-of-two frame counts, and only as a note.
    (note,) = made_in_unity.findings
    assert (note.rule, note.severity) == ("frame-count", "note")
    assert "Anim_0 (76, not 64)" in note.message  # ClosestPowerOfTwo(floor(60 x 1.25)) = 64


BREAKS = {
    "srgb": lambda t: np.round(255 * np.where(t / 255 <= 0.04045, t / 255 / 12.92,
                                              ((t / 255 + 0.055) / 1.055) ** 2.4)),
    "half-texel": lambda t: (t + np.concatenate([t[:, 1:], t[:, -1:]], axis=1) + 1) // 2,
    "vertex-order": lambda t: t[:, np.random.default_rng(5).permutation(t.shape[1])],
}


@pytest.mark.parametrize("cause", list(BREAKS) + ["sampler-params", "half-frame"])
def test_broken_real_bundle_gets_its_diagnosis(baker, tmp_path, cause):
    if cause == "half-frame":
        # Baked from frames half a frame late (each averaged with the next; the clip
        # does not loop, so the end pose holds), checked against the true frames.
        asset = baker.asset("RiggedFigure")
        late = []
        for c in asset.clips:
            following = np.concatenate([c["positions"][1:], c["positions"][-1:]])
            assert not c["loop"]
            late.append(dict(c, positions=0.5 * (c["positions"] + following)))
        root = tmp_path / "late"
        entries = write_frames(TESTDATA / "RiggedFigure", root, late)
        job = write_job(root, "RiggedFigure", entries, "rgb24-axis", "atlas")
        broken = root / "bundle"
        assert run_bake(job, broken).returncode == 0
        shutil.rmtree(broken / "reference")
        shutil.copytree(baker.bake("RiggedFigure", "rgb24-axis", "atlas") / "reference",
                        broken / "reference")
    else:
        broken = _copy(baker.bake("RiggedFigure", "rgb24-axis", "atlas"), tmp_path / cause)
        if cause == "sampler-params":
            document = json.loads((broken / "manifest.json").read_text())
            document["samplerParams"]["scale"][1] *= 1.02
            (broken / "manifest.json").write_text(json.dumps(document))
        else:
            _edit_png(next(broken.glob("*.png")), BREAKS[cause])
    report = check_bundle(broken)
    (clip,) = report.clips
    assert not clip.passed
    assert [(d.cause, d.explained) for d in clip.diagnoses][:1] == [(cause, True)], \
        [d.sentence() for d in clip.diagnoses]


@pytest.fixture(scope="session")
def measured_rows(baker):
    """Kind -> rows of the docs' measured tables, from every asset in every precision, atlas."""
    figures = [measure(check_bundle(baker.bake(asset, p, "atlas")))
               for asset in ASSETS for p in PRECISIONS]
    return expected_rows(figures)


def test_docs_precision_tables_match_a_fresh_measurement(measured_rows):
    # Every marked table in README.md and the manual (translations included) holds the
    # formatter's rows. A precision.md holds every row; elsewhere (README: Fox) a block
    # holds every row of each asset it names. Headers may be translated and are not read.
    # Regenerate the rows: .venv/bin/python "Tools~/Bench/bench_precision.py"
    files = sorted(DOCS.rglob("*.md")) + [REPO_ROOT / "README.md"]
    blocks, problems = {}, []
    for path in files:
        found = find_blocks(path.read_text(encoding="utf-8"), path.relative_to(REPO_ROOT))
        blocks[path] = found
        for block in found:
            problems += block_problems(block, measured_rows.get(block.kind, []),
                                       complete=path.name == MANUAL_PRECISION.name)
    assert problems == [], "\n".join(problems)
    assert PRECISION_KIND in [b.kind for b in blocks.get(MANUAL_PRECISION, [])], \
        f"{MANUAL_PRECISION.relative_to(REPO_ROOT)} holds no measured:precision block"
    assert any(b.kind == LIFE_SIZE_KIND for found in blocks.values() for b in found), \
        "no file holds a measured:fox-life-size block"
