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
    assert table[5].startswith("  likely cause: vertex order mismatch: matched by their paths")
    assert "Fix: re-bake" in table[5] and table[5].endswith("[clips: Walk, Run]")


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
