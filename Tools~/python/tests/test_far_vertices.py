"""The spec's far-vertex rule (bundle-format.md, "Far vertices") in the checker."""

from pathlib import Path

import numpy as np
import pytest

from bundle_factory import make_bundle, random_clips
from gpuanim.check import check_bundle
from gpuanim.report import format_table
from gpuanim.rules import FAR_SIZES, RULES, far_coordinates

REPO_ROOT = Path(__file__).resolve().parents[3]  # tests -> python -> Tools~ -> repo
TESTDATA = REPO_ROOT.parent / "shared" / "testdata"
REAL_CLIPS = sorted(TESTDATA.glob("*/*.npz"))


def seven_unit_clips(rng):
    """Two clips of a model 7 units wide (x), 3.5 high, 1.75 deep."""
    return random_clips(rng, extent=3.5)


def far_findings(report):
    return [f for f in report.findings if f.rule == "far-vertices"]


def test_the_rule_is_listed():
    assert "far-vertices" in RULES and "100 sizes" in RULES["far-vertices"]


def test_one_vertex_at_1e30_fails_naming_file_vertex_and_value(tmp_path, rng):
    clips = seven_unit_clips(rng)
    clips["Walk"][3, 5, 1] = 1e30  # frame 3, vertex 5, y
    fake = make_bundle(tmp_path / "b", clips, "rgb24")
    report = check_bundle(fake.path)
    # Every clip decodes within its (1e30-wide) bound: only the rule catches it.
    assert all(c.passed for c in report.clips) and not report.passed
    (finding,) = far_findings(report)
    assert finding.severity == "fail"
    assert finding.path == fake.path / "reference" / "Walk" / "0003.obj"
    assert "vertex 5 has y = 1e+30" in finding.message
    assert "1 coordinate(s) more than 100 sizes" in finding.message
    assert "--allow-far-vertices" in finding.message
    # How many sizes from the middle: 1e30 over the clip's largest interquartile range.
    far = far_coordinates(clips["Walk"])
    assert far.first == (3, 5, 1) and far.count == 1 and 2 < far.size < 5  # IQR of x, about 3.5
    assert f"{far.sizes:.3g} sizes from the clip's middle" in finding.message
    assert "spec [far-vertices] reference/Walk/0003.obj: vertex 5 has y = 1e+30" in \
        format_table(report)
    assert [f.rule for f in report.findings if f.failed] == ["far-vertices"]


def test_allow_far_vertices_makes_it_a_note(tmp_path, rng):
    clips = seven_unit_clips(rng)
    clips["Walk"][3, 5, 1] = 1e30
    fake = make_bundle(tmp_path / "b", clips, "rgb24x2")
    fake.edit_manifest(lambda d: d["settings"].update(allowFarVertices=True))
    report = check_bundle(fake.path)
    (finding,) = far_findings(report)
    assert finding.severity == "note" and report.passed
    assert finding.path == fake.path / "reference" / "Walk" / "0003.obj"
    assert "vertex 5 has y = 1e+30" in finding.message and "allowFarVertices" in finding.message
    # Only true itself allows them: a string or a 1 is not the flag.
    for value in ("true", 1):
        fake.edit_manifest(lambda d: d["settings"].update(allowFarVertices=value))
        assert [f.severity for f in far_findings(check_bundle(fake.path))] == ["fail"]


def test_the_first_far_coordinate_is_named_each_clip(tmp_path, rng):
    clips = seven_unit_clips(rng)
    clips["Walk"][1, 0, 2] = -4e4    # frame 1, vertex 0, z
    clips["Walk"][0, 7, 0] = 5e4     # frame 0, vertex 7, x: first in frame order
    clips["Walk"][0, 7, 2] = 6e4     # the same vertex's z comes after its x
    clips["Run"][2, 30, 1] = -7e4
    fake = make_bundle(tmp_path / "b", clips, "rgb24-axis", "atlas")
    walk, run = far_findings(check_bundle(fake.path))
    assert walk.path.name == "0000.obj" and walk.path.parent.name == "Walk"
    assert "vertex 7 has x = 50000" in walk.message and "3 coordinate(s)" in walk.message
    assert run.path.parent.name == "Run" and run.path.name == "0002.obj"
    assert "vertex 30 has y = -70000" in run.message and "1 coordinate(s)" in run.message


def test_nothing_is_far_when_the_size_is_zero(tmp_path):
    # More than half the coordinates of every axis are equal: S = 0, even beside 1e30.
    positions = np.tile(np.float32([1.0, 2.0, 3.0]), (4, 9, 1))
    positions[:, 8] = [[0, 0, 0], [5, 5, 5], [-5, 1e30, 5], [9, 9, 9]]
    far = far_coordinates(positions)
    assert far.size == 0 and far.count == 0 and far.first is None
    np.testing.assert_array_equal(far.middle, [1.0, 2.0, 3.0])
    fake = make_bundle(tmp_path / "b", {"Still": positions}, "rgb24-axis")
    assert far_findings(check_bundle(fake.path)) == []


def boundary_clip(value: np.float32) -> np.ndarray:
    """x: 39 coordinates at -1, 40 at +1 and ``value`` (Q1 -1, Q3 +1: middle 0, S 2);
    y and z within 0.5, so S is x's."""
    rng = np.random.default_rng(5)
    positions = rng.uniform(-0.5, 0.5, (2, 40, 3)).astype(np.float32)
    x = np.array([-1.0] * 39 + [1.0] * 40 + [float(value)], np.float32)
    positions[..., 0] = x.reshape(2, 40)
    return positions


def test_exactly_100_sizes_is_not_far_just_above_is(tmp_path):
    limit = np.float32(FAR_SIZES * 2.0)  # 200: exact in float32 and float64
    at = far_coordinates(boundary_clip(limit))
    assert (at.size, float(at.middle[0])) == (2.0, 0.0) and at.count == 0
    assert at.largest == FAR_SIZES
    above = np.nextafter(limit, np.float32(np.inf))
    beyond = far_coordinates(boundary_clip(above))
    assert beyond.count == 1 and beyond.first == (1, 39, 0) and beyond.value == float(above)
    assert beyond.sizes > FAR_SIZES
    # Below the middle alike (the quartiles stay -1 and +1).
    below = far_coordinates(boundary_clip(-limit))
    assert (below.size, float(below.middle[0]), below.count) == (2.0, 0.0, 0)
    assert far_coordinates(boundary_clip(-above)).count == 1
    fake = make_bundle(tmp_path / "at", {"Clip": boundary_clip(limit)}, "rgb24")
    assert far_findings(check_bundle(fake.path)) == []
    fake = make_bundle(tmp_path / "above", {"Clip": boundary_clip(above)}, "rgb24")
    (finding,) = far_findings(check_bundle(fake.path))
    assert finding.path.name == "0001.obj" and "vertex 39 has x = 200.00002" in finding.message


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 8, 9, 10, 101, 1000])
def test_quartiles_are_the_spec_ranks(rng, n):
    positions = rng.normal(0, 3, (1, n, 3)).astype(np.float32)
    positions[0, : n // 3, 1] = 2.5  # ties
    far = far_coordinates(positions)
    ordered = np.sort(positions.reshape(-1, 3), axis=0).astype(np.float64)
    q1, q3 = ordered[(n - 1) // 4], ordered[3 * (n - 1) // 4]
    np.testing.assert_array_equal(far.middle, (q1 + q3) / 2)
    assert far.size == float(np.max(q3 - q1))


@pytest.mark.skipif(not REAL_CLIPS, reason=f"no real test data at {TESTDATA} (../shared/testdata)")
@pytest.mark.parametrize("path", REAL_CLIPS, ids=[f"{p.parent.name}/{p.stem}" for p in REAL_CLIPS])
def test_real_models_have_no_far_vertex(path):
    positions = np.load(path)["positions"]
    far = far_coordinates(positions)
    assert far.count == 0 and far.size > 0
    # The spec's figure: the real models stay within 1.6 sizes of the middle.
    assert far.largest <= 1.6, f"{path}: {far.largest:.3f} sizes"
