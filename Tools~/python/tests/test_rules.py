"""Spec rules: what breaks the spec in a bundle that still decodes, and notes."""

import struct
import zlib

import numpy as np
import pytest

from gpuanim.check import check_bundle
from gpuanim.manifest import load_manifest
from gpuanim.maps import png_chunks
from gpuanim.rules import (ReferenceBounds, closest_power_of_two, manifest_rules,
                           reference_rules, sanitize)


def rules_of(path, severity="fail"):
    return [f.rule for f in check_bundle(path).findings if f.severity == severity]


def insert_chunk(path, kind: bytes, data: bytes) -> None:
    """Insert a chunk right after IHDR (8 signature + 25 IHDR bytes)."""
    png = path.read_bytes()
    chunk = struct.pack(">I", len(data)) + kind + data + \
        struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    path.write_bytes(png[:33] + chunk + png[33:])


def test_a_good_bundle_breaks_no_rule(bundle):
    for precision in ["rgb24", "rgb24-axis", "rgb24x2", "half"]:
        fake = bundle(precision, "atlas", max_width=8, folder=precision)
        assert rules_of(fake.path) == []


@pytest.mark.parametrize("chunk", [b"gAMA", b"sRGB"])
def test_colour_chunk_fails_and_names_the_file(bundle, chunk):
    fake = bundle("rgb24")
    path = next(fake.path.glob("*Walk*.png"))
    insert_chunk(path, chunk, struct.pack(">I", 45455) if chunk == b"gAMA" else b"\x00")
    assert chunk.decode() in png_chunks(path)
    report = check_bundle(fake.path)
    (finding,) = [f for f in report.findings if f.failed]
    assert finding.rule == "colour-chunks" and finding.path == path
    assert report.passed is False and all(c.passed for c in report.clips)


def test_sampler_params_must_follow_the_bounds(bundle):
    fake = bundle("rgb24-axis")
    fake.edit_manifest(lambda d: d["samplerParams"]["offset"].__setitem__(0, -50.0))
    assert "sampler-params" in rules_of(fake.path)


@pytest.mark.parametrize("change, words", [(-1.0, "do not hold"), (+1.0, "wider than")])
def test_bounds_must_be_the_reference_bounds(bundle, change, words):
    fake = bundle("rgb24")
    fake.edit_manifest(lambda d: d["bounds"]["max"].__setitem__(1, d["bounds"]["max"][1] + change))
    found = [f for f in check_bundle(fake.path).findings if f.rule == "bounds"]
    assert len(found) == 1 and words in found[0].message


def test_layout_must_follow_max_width(bundle):
    fake = bundle("rgb24", "atlas", max_width=8)
    fake.edit_manifest(lambda d: d["settings"].update(maxWidth=16))
    assert rules_of(fake.path) == ["layout"]
    fake.edit_manifest(lambda d: d["settings"].update(maxWidth="wide"))
    assert rules_of(fake.path) == ["layout"]


def test_padding_texels_must_be_zero(bundle):
    from bundle_factory import save_png
    from PIL import Image
    fake = bundle("rgb24", "atlas", max_width=8)  # 37 vertices in 5 rows of 8: 3 padding
    path = next(fake.path.glob("*.png"))
    texels = np.asarray(Image.open(path))[::-1].copy()
    texels[4, 7] = 9  # frame 0's last row, column 7: no vertex
    save_png(path, texels)
    report = check_bundle(fake.path)
    assert [f.rule for f in report.findings if f.failed] == ["padding"]
    assert "x 7, y 4" in report.findings[-1].message or \
        any("x 7, y 4" in f.message for f in report.findings)


def test_half_alpha_must_be_one(bundle):
    fake = bundle("half")
    path = next(fake.path.glob("*Walk*.npy"))
    texels = np.load(path)
    texels[1, 3, 3] = 0.5
    np.save(path, texels)
    assert rules_of(fake.path) == ["half-alpha"]


def test_unity_frame_counts_are_a_note(bundle):
    fake = bundle("rgb24")  # 5 and 3 frames
    fake.edit_manifest(lambda d: d["source"].update(tool="GPU Anim Baker (Unity)"))
    report = check_bundle(fake.path)
    assert report.passed
    (note,) = [f for f in report.findings if f.rule == "frame-count"]
    assert note.severity == "note" and "Walk (5), Run (3)" in note.message
    fake.edit_manifest(lambda d: d["settings"].update(sampleRate=30))  # lengths 5/30, 3/30 s
    (note,) = [f for f in check_bundle(fake.path).findings if f.rule == "frame-count"]
    assert "Walk (5, not 4)" in note.message and "Run (3, not 4)" in note.message
    fake.edit_manifest(lambda d: d["source"].update(tool="gpuanim-bake"))
    assert rules_of(fake.path, "note") == []  # the offline command takes any count


def test_file_names_are_a_note(bundle):
    fake = bundle("rgb24")
    fake.edit_manifest(lambda d: d["maps"][0].update(name="Custom"))
    report = check_bundle(fake.path)
    assert report.passed and "file-names" in rules_of(fake.path, "note")


def test_helpers_follow_the_csharp_core():
    assert [closest_power_of_two(v) for v in (0, 1, 2, 3, 5, 6, 7, 12, 70, 205)] == \
        [0, 1, 2, 4, 4, 8, 8, 16, 64, 256]
    assert sanitize("Run Fast!") == "Run_Fast_" and sanitize("..") == "__"


def test_manifest_rules_need_no_files(bundle):
    fake = bundle("rgb24x2")
    fake.edit_manifest(lambda d: d["source"].update(tool="gpuanim-bake"))
    assert manifest_rules(load_manifest(fake.path)) == []


def test_bounds_rule_reads_running_bounds(bundle):
    # The rule gets the bounds clip by clip, never the frames of every clip at once.
    fake = bundle("rgb24-axis")
    m = load_manifest(fake.path)
    walk, run = fake.positions["Walk"], fake.positions["Run"]
    bounds = ReferenceBounds()
    bounds.add(walk)
    bounds.add(run)
    both = np.concatenate([walk, run], axis=0)
    np.testing.assert_array_equal(bounds.low, both.min(axis=(0, 1)))
    np.testing.assert_array_equal(bounds.high, both.max(axis=(0, 1)))
    assert bounds.low.dtype == np.float64 and reference_rules(m, bounds) == []
    # Bounds of one clip only: the manifest's (those of both) are wider than them.
    one = ReferenceBounds()
    one.add(run)
    assert np.any(one.low > bounds.low) or np.any(one.high < bounds.high)
    (finding,) = reference_rules(m, one)
    assert finding.rule == "bounds" and "wider than" in finding.message
