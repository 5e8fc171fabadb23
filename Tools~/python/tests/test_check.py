"""check_bundle on correct and broken bundles."""

import numpy as np
import pytest

from bundle_factory import make_bundle, random_clips
from gpuanim import BundleError
from gpuanim.check import check_bundle

PRECISIONS = ["rgb24", "rgb24-axis", "rgb24x2", "half"]
LAYOUTS = [("per-clip", 2048), ("atlas", 2048), ("atlas", 8)]


@pytest.mark.parametrize("layout, max_width", LAYOUTS)
@pytest.mark.parametrize("precision", PRECISIONS)
def test_correct_bundle_passes(bundle, precision, layout, max_width):
    fake = bundle(precision, layout, max_width=max_width)
    report = check_bundle(fake.path)
    assert report.passed and [c.name for c in report.clips] == ["Walk", "Run"]
    for clip in report.clips:
        true_error = fake.true_error(clip.name)
        # What it reports is the real quantization error, per axis.
        np.testing.assert_allclose(clip.max_error, true_error.max(axis=(0, 1)), rtol=1e-9)
        np.testing.assert_allclose(clip.mean_error, true_error.mean(axis=(0, 1)), rtol=1e-9)
        np.testing.assert_allclose(clip.frame_max_error, true_error.max(axis=(1, 2)),
                                   rtol=1e-9)
        assert clip.frame_max_error.shape == (clip.frames,)
        # Random positions use nearly the whole half step, never more.
        assert 0.4 < clip.max_steps <= 0.5 + 1e-6
        assert np.all(clip.max_error <= clip.bound + clip.allowance)


def test_wrong_scale_fails(bundle):
    fake = bundle("rgb24")
    fake.edit_manifest(lambda d: d["samplerParams"].update(
        scale=[s * 1.01 for s in d["samplerParams"]["scale"]]))
    report = check_bundle(fake.path)
    assert not report.passed
    assert all(not c.passed and c.max_steps > 1 for c in report.clips)


def test_wrong_offset_on_one_axis_fails(bundle):
    fake = bundle("rgb24x2")
    bound = check_bundle(fake.path).clips[0].bound
    fake.edit_manifest(lambda d: d["samplerParams"]["offset"].__setitem__(
        1, d["samplerParams"]["offset"][1] + 3 * bound))
    clip = check_bundle(fake.path).clips[0]
    assert not clip.passed and clip.worst[2] == 1 and clip.max_steps > 1.4


@pytest.mark.parametrize("precision", PRECISIONS)
def test_vertex_shuffle_fails(tmp_path, rng, precision):
    clips = random_clips(rng)
    fake = make_bundle(tmp_path / "b", clips, precision)
    order = np.roll(np.arange(37), 1)
    make_bundle(tmp_path / "shuffled", {k: v[:, order] for k, v in clips.items()}, precision)
    for clip in clips:  # maps of the shuffled bake, references of the original
        for obj in (fake.path / "reference" / clip).iterdir():
            (tmp_path / "shuffled" / "reference" / clip / obj.name).write_bytes(
                obj.read_bytes())
    report = check_bundle(tmp_path / "shuffled")
    assert not report.passed and all(c.max_steps > 10 for c in report.clips)


def test_one_bad_frame_shows_in_frame_errors(bundle):
    fake = bundle("rgb24-axis")
    path = fake.path / "reference" / "Walk" / "0003.obj"
    lines = path.read_text().splitlines()
    lines[5] = "v 100 100 100"
    path.write_text("\n".join(lines) + "\n")
    walk = check_bundle(fake.path).clips[0]
    assert not walk.passed and walk.worst[:2] == (3, 5)
    assert int(np.argmax(walk.frame_max_error)) == 3
    assert np.all(np.delete(walk.frame_max_error, 3) <= walk.bound + walk.allowance)


def test_flat_model_passes(tmp_path, rng):
    positions = rng.uniform(-1, 1, (4, 9, 3)).astype(np.float32)
    positions[..., 1] = -0.75  # a flat model: scale 0 on y
    report = check_bundle(make_bundle(tmp_path / "b", {"Still": positions},
                                      "rgb24-axis").path)
    clip = report.clips[0]
    assert clip.passed and clip.max_error[1] == 0 and np.isfinite(clip.max_steps)


def test_nan_in_half_map_fails(bundle):
    fake = bundle("half")
    path = next(fake.path.glob("*Walk*.npy"))
    texels = np.load(path)
    texels[2, 7, 0] = np.nan
    np.save(path, texels)
    walk = check_bundle(fake.path).clips[0]
    assert not walk.passed and walk.worst == (2, 7, 0) and walk.max_steps == np.inf


def test_unusable_bundle_raises(bundle):
    fake = bundle("rgb24", "atlas")
    next(fake.path.glob("*.png")).unlink()
    with pytest.raises(BundleError, match="map file of .* is missing"):
        check_bundle(fake.path)


def test_decorated_reference_checks_the_same(bundle, rng):
    # Reference frames from another exporter (header, group, normals, UVs, faces, CRLF).
    faces = rng.integers(0, 37, (20, 3))
    fake = bundle("rgb24-axis", faces=faces)
    plain = check_bundle(fake.path)
    for clip, positions in fake.positions.items():
        for f, frame in enumerate(positions):
            lines = ["# exported by a DCC tool", "g Test"]
            lines += ["v %.9g %.9g %.9g" % tuple(v) for v in frame]
            lines += ["vn 0 1 0"] * 37 + ["vt 0 0"] * 37
            lines += ["f %d/%d/%d %d/%d/%d %d/%d/%d" % tuple(np.repeat(t + 1, 3)) for t in faces]
            (fake.path / "reference" / clip / f"{f:04d}.obj").write_bytes(
                ("\r\n".join(lines) + "\r\n").encode())
    decorated = check_bundle(fake.path)
    for a, b in zip(plain.clips, decorated.clips):
        np.testing.assert_array_equal(a.max_error, b.max_error)
    assert decorated.passed
