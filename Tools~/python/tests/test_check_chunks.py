"""The check compares a clip a chunk of frames at a time: the figures are those of the
whole clip's arrays at once, bit for bit, whatever the chunk size; and it holds one
clip at a time."""

import tracemalloc

import numpy as np
import pytest

import breakers
from bundle_factory import make_bundle, random_clips
from gpuanim.check import check_bundle
from gpuanim.decode import (decode_clip, noise_allowance, quantization_bound,
                            texel_address)
from gpuanim.manifest import load_manifest
from gpuanim.maps import load_maps
from gpuanim.reference import load_reference


def whole_clip_figures(m, maps, clip):
    """A clip's figures computed the straightforward way: every array of the whole clip
    at once, in float64 (what the check computed before it went chunk by chunk)."""
    reference = load_reference(m, clip).astype(np.float64)
    decoded = decode_clip(m, maps, clip)
    error = np.abs(decoded - reference)
    error[np.isnan(error)] = np.inf
    bound = quantization_bound(m, reference)
    allowance = noise_allowance(m)
    step = 2.0 * bound
    with np.errstate(divide="ignore", invalid="ignore"):
        steps = error / step
    if np.any(step == 0):
        steps = np.where(step > 0, steps, np.where(error <= allowance, 0.0, np.inf))
    excess = error - bound
    worst = np.unravel_index(int(np.argmax(excess)), error.shape)
    y, x = texel_address(m, clip)
    return {"max_error": error.max(axis=(0, 1)), "mean_error": error.mean(axis=(0, 1)),
            "frame_max_error": error.max(axis=(1, 2)),
            "frame_max_steps": steps.max(axis=(1, 2)),
            "frame_mean_steps": steps.mean(axis=(1, 2)),
            "max_steps": float(steps.max()), "bound": float(np.max(bound)),
            "worst": tuple(int(i) for i in worst),
            "worst_value": (decoded[worst], reference[worst], steps[worst]),
            "passed": bool(excess[worst] <= allowance),
            "texels": (y, x, steps.max(axis=2)), "decoded": decoded, "reference": reference,
            "over": np.any(error > np.broadcast_to(bound, error.shape) + allowance, axis=2)}


def assert_same_as_whole(path, chunk_vertex_frames):
    """check_bundle with this chunk size gives every figure of `whole_clip_figures`."""
    report = check_bundle(path, chunk_vertex_frames=chunk_vertex_frames)
    m = load_manifest(path)
    maps = load_maps(m)
    expected_texels = [np.full((s.height, s.width), np.nan, np.float32) for s in m.maps]
    for clip, got, preview in zip(m.clips, report.clips, report.previews):
        want = whole_clip_figures(m, maps, clip)
        for name in ("max_error", "mean_error", "frame_max_error", "frame_max_steps",
                     "frame_mean_steps"):
            np.testing.assert_array_equal(getattr(got, name), want[name],
                                          err_msg=f"{clip.name}: {name}")
            assert getattr(got, name).dtype == np.float64
        assert (got.max_steps, got.bound, got.worst, got.passed) == \
            (want["max_steps"], want["bound"], want["worst"], want["passed"]), clip.name
        np.testing.assert_array_equal(got.worst_value, want["worst_value"])
        y, x, texel = want["texels"]
        expected_texels[clip.map][y, x[None, :]] = texel
        # The previews' frames, decoded and reference, as the whole arrays have them.
        np.testing.assert_array_equal(preview.decoded, want["decoded"][preview.frames])
        np.testing.assert_array_equal(preview.reference, want["reference"][preview.frames])
        np.testing.assert_array_equal(preview.over, want["over"][preview.frames])
        np.testing.assert_array_equal(preview.steps, want["frame_max_steps"][preview.frames])
    for got, want in zip(report.texel_steps, expected_texels):
        np.testing.assert_array_equal(got, want)
    return report


def long_clips(rng, vertices=300, frames=(23, 9)):
    """Clips long enough for many chunks, with errors of many magnitudes to sum."""
    return random_clips(rng, vertices=vertices, frames=frames, extent=50.0)


# (precision, layout, max width, clips): 1 row a frame and several; byte and half maps.
BUNDLES = {
    "rgb24 per-clip": ("rgb24", "per-clip", 2048, None),
    "rgb24-axis atlas, 38 rows a frame": ("rgb24-axis", "atlas", 8, None),
    "rgb24x2 atlas": ("rgb24x2", "atlas", 2048, None),
    "half atlas, 5 rows a frame": ("half", "atlas", 64, None),
    "rgb24 long clips": ("rgb24", "atlas", 2048, "long"),
}


@pytest.mark.parametrize("chunk", [1, 300, 2 * 300 + 1, 7 * 300, 10 ** 9])
@pytest.mark.parametrize("name", BUNDLES)
def test_chunked_figures_equal_the_whole_clips(tmp_path, rng, name, chunk):
    precision, layout, max_width, kind = BUNDLES[name]
    clips = long_clips(rng) if kind == "long" else random_clips(rng, vertices=300)
    fake = make_bundle(tmp_path / "b", clips, precision, layout, max_width=max_width)
    report = assert_same_as_whole(fake.path, chunk)
    assert report.passed


def test_chunked_figures_of_failing_clips(tmp_path, rng):
    # A wrong offset on one axis (every clip fails), a NaN texel, a wild reference vertex.
    fake = make_bundle(tmp_path / "offset", long_clips(rng), "rgb24x2", "atlas")
    fake.edit_manifest(lambda d: d["samplerParams"]["offset"].__setitem__(
        1, d["samplerParams"]["offset"][1] + 0.01))
    for chunk in (300, 4 * 300, 10 ** 9):
        report = assert_same_as_whole(fake.path, chunk)
        assert not any(c.passed for c in report.clips) and report.clips[0].worst[2] == 1

    fake = make_bundle(tmp_path / "nan", long_clips(rng), "half", "atlas")
    path = next(fake.path.glob("*.npy"))
    texels = np.load(path)
    texels[17, 250, 1] = np.nan  # clip Walk, frame 17, vertex 250
    np.save(path, texels)
    for chunk in (300, 5 * 300, 10 ** 9):
        walk = assert_same_as_whole(fake.path, chunk).clips[0]
        assert walk.worst == (17, 250, 1) and walk.max_steps == np.inf and not walk.passed

    fake = make_bundle(tmp_path / "wild", long_clips(rng), "rgb24-axis")
    obj = fake.path / "reference" / "Walk" / "0012.obj"
    lines = obj.read_text().splitlines()
    lines[40] = "v 30 20 10"
    obj.write_text("\n".join(lines) + "\n")
    for chunk in (300, 3 * 300, 10 ** 9):
        walk = assert_same_as_whole(fake.path, chunk).clips[0]
        assert not walk.passed and walk.worst[:2] == (12, 40)


def test_chunked_figures_of_a_flat_model(tmp_path, rng):
    positions = rng.uniform(-1, 1, (11, 9, 3)).astype(np.float32)
    positions[..., 1] = -0.75  # scale 0 on y: steps 0 there while within the allowance
    fake = make_bundle(tmp_path / "b", {"Still": positions}, "rgb24-axis")
    for chunk in (9, 4 * 9, 10 ** 9):
        clip = assert_same_as_whole(fake.path, chunk).clips[0]
        assert clip.passed and clip.max_error[1] == 0


def test_diagnoses_do_not_depend_on_the_chunks(tmp_path, rng):
    fake = make_bundle(tmp_path / "b", long_clips(rng), "rgb24", "atlas", max_width=64)
    breakers.half_texel(fake, dx=1, dy=1)
    small, large = (check_bundle(fake.path, chunk_vertex_frames=c) for c in (300, 10 ** 9))
    assert [[d.cause for d in c.diagnoses] for c in small.clips] == [["half-texel"]] * 2
    assert [[(d.cause, d.steps_before, d.steps_after, d.within_after) for d in c.diagnoses]
            for c in small.clips] == \
        [[(d.cause, d.steps_before, d.steps_after, d.within_after) for d in c.diagnoses]
         for c in large.clips]


def test_the_check_holds_one_clip_at_a_time(tmp_path, rng):
    """Peak traced memory (numpy's arrays included) stays within what the report keeps
    of the bundle plus a few times one clip's float32 reference frames. Before the check
    went clip by clip and chunk by chunk, this bundle took 87 bytes a vertex-frame
    (30 MiB; about 180 on a one-clip bundle); now about 19."""
    vertices, frames, names = 2000, 60, ("Walk", "Run", "Jump")
    clips = {name: rng.uniform(-5, 5, (frames, vertices, 3)).astype(np.float32)
             for name in names}
    fake = make_bundle(tmp_path / "b", clips, "rgb24", "atlas")
    check_bundle(fake.path)  # imports and caches warmed up
    tracemalloc.start()
    try:
        report = check_bundle(fake.path, chunk_vertex_frames=5 * vertices)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert report.passed
    bundle_vertex_frames = len(names) * frames * vertices
    clip_reference = frames * vertices * 3 * 4  # one clip's frames as float32
    # Kept for the report, per bundle: the map (3 bytes a texel), the texel map of
    # steps (4) and the previews (4 frames of each clip, decoded and reference float64).
    kept = bundle_vertex_frames * (3 + 4) + len(names) * 4 * vertices * 3 * 8 * 2
    assert peak < kept + 3 * clip_reference, \
        f"peak {peak / 2**20:.1f} MiB: {peak / bundle_vertex_frames:.0f} B a vertex-frame"
    assert peak < 30 * bundle_vertex_frames
