"""An atlas taller than the bake's max height continues in further map sets (Atlas2, Atlas3):
gpuanim-bake writes them, gpuanim-check reads them and holds the split to the rule."""
import json
import os
import subprocess

import numpy as np
import pytest

from gpuanim import BundleError
from gpuanim.check import check_bundle
from gpuanim.manifest import load_manifest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BAKE = os.path.join(ROOT, ".build", "bin", "gpuanim-bake")

pytestmark = pytest.mark.skipif(not os.path.exists(BAKE), reason="gpuanim-bake is not built; run bash .ci/setup")


def bake_atlas(tmp_path, frames=(5, 3, 5, 2), max_height=8, vertices=6):
    rng = np.random.default_rng(3)
    clips = []
    for i, n in enumerate(frames):
        folder = tmp_path / "frames" / ("c%d" % i)
        folder.mkdir(parents=True)
        for f in range(n):
            (folder / ("%04d.obj" % f)).write_text(
                "".join("v %.6f %.6f %.6f\n" % tuple(v) for v in rng.uniform(-1, 1, (vertices, 3))))
        clips.append({"name": "c%d" % i, "length": 1.0, "loop": True, "frames": "frames/c%d" % i})
    job = tmp_path / "job.json"
    job.write_text(json.dumps({"name": "M", "layout": "atlas", "maxHeight": max_height, "clips": clips}))
    result = subprocess.run([BAKE, str(job), "--out", str(tmp_path / "out")], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return tmp_path / "out"


def test_an_atlas_past_the_max_height_continues_in_another_map_set(tmp_path):
    out = bake_atlas(tmp_path)
    manifest = json.loads((out / "manifest.json").read_text())
    # 5 + 3 rows fill the first map set to 8; the next 5 would not fit, so they start Atlas2.
    # The position textures' names, in either manifest version (the model reads both).
    assert [m.name for m in load_manifest(out).maps] == ["M_Atlas_AnimMap_RGB24", "M_Atlas2_AnimMap_RGB24"]
    assert [m["height"] for m in manifest["maps"]] == [8, 7]
    assert [(c["map"], c["firstRow"]) for c in manifest["clips"]] == [(0, 0), (0, 5), (1, 0), (1, 5)]
    assert manifest["settings"]["maxHeight"] == 8
    report = check_bundle(out)
    assert report.passed, [f.message for f in report.findings]
    assert not [f for f in report.findings if f.rule == "file-names"]


def edit(out, change):
    path = out / "manifest.json"
    manifest = json.loads(path.read_text())
    change(manifest)
    path.write_text(json.dumps(manifest))


def test_a_split_where_the_clip_fits_breaks_the_layout_rule(tmp_path):
    out = bake_atlas(tmp_path)
    edit(out, lambda m: m["settings"].update(maxHeight=16))
    report = check_bundle(out)
    (finding,) = [f for f in report.findings if f.rule == "layout"]
    assert finding.failed and "clip \"c2\" starts map set 1, but it fits under maxHeight 16" in finding.message


def test_a_map_taller_than_the_max_height_breaks_the_layout_rule(tmp_path):
    out = bake_atlas(tmp_path)
    edit(out, lambda m: m["settings"].update(maxHeight=4))
    (finding,) = [f for f in check_bundle(out).findings if f.rule == "layout"]
    assert "is 8 rows high, more than settings.maxHeight 4" in finding.message


@pytest.mark.parametrize("change, words", [
    (lambda m: m["clips"][3].update(map=0), "its map must be 1 (or 2 to start the next map set), not 0"),
    (lambda m: m["clips"][3].update(firstRow=0), "so its firstRow must be 5, not 0"),
    (lambda m: m["clips"][2].update(firstRow=1), "so its firstRow must be 0, not 1"),
    (lambda m: m["maps"][1].update(height=9), "atlas map \"M_Atlas2_AnimMap_RGB24\" is 9 rows high; its clips take 7"),
])
def test_atlas_map_sets_that_break_the_stacking_are_unusable(tmp_path, change, words):
    out = bake_atlas(tmp_path)
    edit(out, change)
    with pytest.raises(BundleError) as info:
        load_manifest(out)
    assert words in str(info.value)


def test_one_clip_taller_than_the_max_height_is_refused(tmp_path):
    with pytest.raises(AssertionError, match="max height 4"):
        bake_atlas(tmp_path, frames=(5,), max_height=4)
