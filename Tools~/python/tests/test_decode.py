"""Texel addressing, precision decoding and the error bounds."""

import numpy as np
import pytest

from bundle_factory import make_bundle
from gpuanim.decode import (clip_texels, decode_clip, half_bound, noise_allowance,
                            quantization_bound, texel_address)
from gpuanim.manifest import load_manifest
from gpuanim.maps import load_maps

PRECISIONS = ["rgb24", "rgb24-axis", "rgb24x2", "half"]
LAYOUTS = [("per-clip", 2048), ("atlas", 2048), ("per-clip", 8), ("atlas", 8)]


def test_texel_address_wraps(bundle):
    # 37 vertices over rows of at most 8: 5 rows of 8 texels, 3 padding texels.
    m = load_manifest(bundle("rgb24", "atlas", max_width=8).path)
    run = m.clips[1]
    assert (m.maps[0].width, run.rows_per_frame, run.first_row) == (8, 5, 25)
    y, x = texel_address(m, run)
    assert y.shape == (3, 37) and x.shape == (37,)
    assert (y[0, 0], x[0]) == (25, 0)
    assert (y[0, 8], x[8]) == (26, 0)
    assert (y[2, 36], x[36]) == (25 + 2 * 5 + 4, 4)


@pytest.mark.parametrize("layout, max_width", LAYOUTS)
@pytest.mark.parametrize("precision", PRECISIONS)
def test_decode_matches_encoder(bundle, precision, layout, max_width):
    fake = bundle(precision, layout, max_width=max_width)
    m = load_manifest(fake.path)
    maps = load_maps(m)
    for clip in m.clips:
        decoded = decode_clip(m, maps, clip)
        assert decoded.shape == (clip.frames, 37, 3) and decoded.dtype == np.float64
        np.testing.assert_allclose(decoded, fake.decoded[clip.name], rtol=0, atol=1e-12)


def test_decode_rgb24x2_combines_bytes(bundle):
    fake = bundle("rgb24x2")
    m = load_manifest(fake.path)
    high, low = load_maps(m)[0]
    q = 256.0 * high[..., :3] + low[..., :3]
    # The unorm form a shader uses gives the same value.
    h, l = high / 255.0, low / 255.0
    np.testing.assert_allclose((h * 65280 + l * 255) / 65535, q / 65535, atol=1e-15)
    expected = q[:5] / 65535 * np.array(m.scale) + np.array(m.offset)
    np.testing.assert_allclose(decode_clip(m, load_maps(m), m.clips[0]), expected, atol=1e-12)


def test_flat_axis_decodes_to_offset(tmp_path, rng):
    clips = {"Flat": rng.uniform(-1, 1, (3, 6, 3)).astype(np.float32)}
    clips["Flat"][..., 2] = 2.5
    fake = make_bundle(tmp_path / "b", clips, "rgb24-axis")
    m = load_manifest(fake.path)
    assert m.scale[2] == 0 and m.offset[2] == 2.5
    decoded = decode_clip(m, load_maps(m), m.clips[0])
    assert np.all(decoded[..., 2] == 2.5)
    assert quantization_bound(m, decoded)[2] == 0


def test_quantization_bound_per_precision(bundle):
    for precision, divisor in [("rgb24", 255), ("rgb24-axis", 255), ("rgb24x2", 65535)]:
        m = load_manifest(bundle(precision, folder=precision).path)
        bound = quantization_bound(m, np.zeros((2, 37, 3)))
        assert bound.shape == (3,)
        np.testing.assert_allclose(bound, 0.5 * np.array(m.scale) / divisor, rtol=1e-15)
    m = load_manifest(bundle("rgb24", folder="uniform").path)
    assert len(set(quantization_bound(m, np.zeros(3)))) == 1  # one scale s in rgb24
    m = load_manifest(bundle("half", folder="half").path)
    positions = np.array([[[1.5, -3.0, 1000.0]]])
    np.testing.assert_array_equal(quantization_bound(m, positions),
                                  [[[2.0 ** -11, 2.0 ** -10, 0.25]]])


def test_noise_allowance(bundle):
    fake = bundle("rgb24")
    fake.edit_manifest(lambda d: d["bounds"].update(min=[-3, -40, 1], max=[5, 2, 30]))
    assert noise_allowance(load_manifest(fake.path)) == pytest.approx(40e-6, rel=1e-12)


class TestHalfBound:
    """half_bound: half the float16 spacing in the binade of the exact value."""

    def test_inside_a_binade_equals_half_spacing(self):
        values = np.array([1.0, 1.3, 1.999, 3.0, 100.5, 0.01, 6e-5, 40000.0])
        naive = 0.5 * np.spacing(np.float16(values)).astype(np.float64)
        np.testing.assert_array_equal(half_bound(values), naive)
        np.testing.assert_array_equal(half_bound(-values), naive)

    def test_value_that_rounds_up_into_the_next_binade(self):
        # 2047.9 rounds to 2048.0 in float16, whose spacing is 2; but the error
        # of any value below 2048 is at most half the spacing below it, 0.5.
        value = np.float64(2047.9)
        assert np.float16(value) == 2048.0
        assert 0.5 * float(np.spacing(np.float16(value))) == 1.0  # the naive bound
        assert half_bound(value) == 0.5
        just_below = np.nextafter(np.float32(2.0), np.float32(0))
        assert np.float16(just_below) == 2.0 and half_bound(just_below) == 2.0 ** -11

    def test_powers_of_two_take_the_binade_above(self):
        for e in range(-14, 16):
            assert half_bound(2.0 ** e) == 2.0 ** (e - 11)

    def test_subnormals_and_zero(self):
        for value in [0.0, 1e-7, 3e-6, 2.0 ** -14 * 0.99]:
            assert half_bound(value) == 2.0 ** -25
        assert half_bound(2.0 ** -14) == 2.0 ** -25  # the first normal binade: same spacing

    def test_top_of_range(self):
        assert half_bound(65504.0) == 16.0
        assert half_bound(1e6) == 16.0  # beyond range: rounds to inf and fails anyway

    def test_holds_and_is_tight_for_many_values(self, rng):
        exponents = rng.uniform(-26, 15.9, 200000)
        values = (np.sign(rng.normal(size=exponents.size)) * 2.0 ** exponents)
        values = values.astype(np.float32).astype(np.float64)
        error = np.abs(values.astype(np.float16).astype(np.float64) - values)
        bound = half_bound(values)
        assert np.all(error <= bound)
        assert (error / bound).max() > 0.999  # no looser than it needs to be
        # Right below each power of two the bound halves, and it still holds.
        edges = 2.0 ** np.arange(-13, 16)
        below = (edges * (1 - 2.0 ** -13)).astype(np.float32).astype(np.float64)
        error = np.abs(below.astype(np.float16).astype(np.float64) - below)
        np.testing.assert_array_equal(half_bound(below), edges * 2.0 ** -12)
        assert np.all(error <= half_bound(below))


@pytest.mark.parametrize("precision", PRECISIONS)
def test_frames_of_a_clip_read_as_the_whole_clip(bundle, precision):
    # Any frames, as an index array or a run (slice), give the whole clip's rows for them.
    m = load_manifest(bundle(precision, "atlas", max_width=8).path)
    maps = load_maps(m)
    for clip in m.clips:
        y, x = texel_address(m, clip)
        whole = clip_texels(m, maps, clip)
        for frames in ([clip.frames - 1, 0], [1], np.arange(clip.frames)):
            part_y, part_x = texel_address(m, clip, np.array(frames))
            np.testing.assert_array_equal(part_y, y[frames])
            np.testing.assert_array_equal(part_x, x)
            for got, want in zip(clip_texels(m, maps, clip, np.array(frames)), whole):
                np.testing.assert_array_equal(got, want[frames])
        for got, want in zip(clip_texels(m, maps, clip, slice(1, clip.frames)), whole):
            assert got.dtype == np.float64 and got.shape == (clip.frames - 1, 37, 3)
            np.testing.assert_array_equal(got, want[1:])
        # The texels are those the addresses name.
        for got, texture in zip(whole, maps[clip.map]):
            np.testing.assert_array_equal(got, texture[y, x[None, :], :3])
