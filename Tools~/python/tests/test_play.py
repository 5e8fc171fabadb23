"""The shaders' vertex stage, executed on llvmpipe over maps baked from real animations,
against Blender's frames: frame times, in-between times, play modes, afterimage copies,
instancing, fades and every pass; compiled against the stand-ins (the default) and against
Unity's real libraries (../shared/unity-srp, ../shared/unity-builtin: URP 10.10.1 on OpenGL
ES 3 and on Vulkan's reversed Z, the Built-in RP on OpenGL core), where instances stand at
their own object matrices."""
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from gpuanim.decode import decode_clip, quantization_bound
from gpuanim.manifest import load_manifest
from gpuanim.maps import load_maps
from gpuanim.play import Afterimage, Instance, Player
from gpuanim import unitylib
from gpuanim.shaders import Compiler, ShaderError
from gpuanim.testdata import load_clips, write_frames, write_job
from test_real_bundles import BAKE, REPO_ROOT, TESTDATA, run_bake

SHARED = REPO_ROOT.parent / "shared"
needs_unity = pytest.mark.skipif(unitylib.find_shared(SHARED) is None,
                                 reason=f"Unity's shader libraries are not at {SHARED} (../shared/unity-srp, ../shared/unity-builtin)")
# Unity's real libraries, one per API convention: GLES3 (clip z in [-w, w], near at -1), Vulkan
# (reversed Z: near at 1), and the Built-in RP on OpenGL core.
REAL = {"urp-10.10.1/gles3": "urp", "urp-10.10.1/vulkan": "urp", "builtin-2019.4.1/glcore": "builtin"}

# Float32 decoding and timing on the GPU: the spec's allowance is 1e-6 of the largest
# coordinate; the vertex stage also turns time into a frame weight in float32, which moves
# a frame-time sample by about 1e-6 of a frame's motion. 1e-5 covers both with margin.
GPU_NOISE = 1e-5
# llvmpipe filters RGB8 with 8-bit weights and rounds the result to 1/255 (TOOLCHAIN.md):
# a hardware-blended fetch may differ from exact maths by up to 1.6 steps of 1/255.
LLVMPIPE_FILTER_STEPS = 1.6

ASSETS = ["Fox", "greenman"]
PRECISIONS = ["rgb24", "rgb24-axis", "rgb24x2", "half"]

pytestmark = [
    pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslang is not installed; run bash .ci/setup"),
    pytest.mark.skipif(not BAKE.is_file(), reason=f"{BAKE} is missing: run .ci/setup to build gpuanim-bake"),
]


class Bundles:
    """Atlas bundles of the real assets, baked once per session: all frames, or every other one."""

    def __init__(self, root: Path):
        self.root, self.bundles, self.clips, self.jobs = root, {}, {}, {}
        self.compiler = Compiler(root / "shaders", shared=SHARED)

    def reference(self, asset: str):
        if asset not in self.clips:
            self.clips[asset] = load_clips(TESTDATA / asset)
        return self.clips[asset]

    def entries(self, asset: str, every_other: bool):
        """The job's clip entries, frames written on first use."""
        key = (asset, every_other)
        if key not in self.jobs:
            clips = self.reference(asset)
            if every_other:
                clips = [half_rate(c) for c in clips if len(c["positions"]) >= 5]
            self.jobs[key] = write_frames(TESTDATA / asset, self.root / ("half-rate" if every_other else "full"), clips)
        return self.jobs[key]

    def bake(self, asset: str, precision: str, every_other: bool = False) -> Path:
        key = (asset, precision, every_other)
        if key not in self.bundles:
            folder = self.root / ("half-rate" if every_other else "full")
            job = write_job(folder, asset, self.entries(asset, every_other), precision, "atlas")
            out = folder / "bundles" / ("%s-%s" % (asset, precision))
            result = run_bake(job, out)
            assert result.returncode == 0, result.stderr
            self.bundles[key] = out
        return self.bundles[key]


def half_rate(clip):
    """Every other frame of a clip, as a non-looping clip ending on a kept frame.

    The full clip's frames are uniform over [0, length] (or [0, length) when it loops);
    the kept frames 0, 2, ..., 2m span 2m of its steps.
    """
    positions = clip["positions"]
    intervals = len(positions) if clip["loop"] else len(positions) - 1
    step = clip["length"] / intervals
    last = 2 * ((len(positions) - 1) // 2)
    return {"name": clip["name"], "length": last * step, "loop": False,
            "positions": positions[:last + 1:2], "faces": clip["faces"], "full": positions[:last + 1], "step": step}


@pytest.fixture(scope="session")
def bundles(tmp_path_factory):
    if not TESTDATA.is_dir():
        pytest.skip(f"no real test data at {TESTDATA} (../shared/testdata)")
    return Bundles(tmp_path_factory.mktemp("play"))


def frame_times(clip):
    """Times of a manifest clip's frames."""
    intervals = clip.frames if clip.loop else max(clip.frames - 1, 1)
    return np.arange(clip.frames) * clip.length / intervals


def allowance(manifest):
    return GPU_NOISE * max(np.abs(manifest.bounds_min).max(), np.abs(manifest.bounds_max).max())


@pytest.mark.parametrize("pipeline", ["builtin", "urp"])
@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("asset", ASSETS)
def test_frame_times_decode_within_bound(bundles, asset, precision, pipeline):
    bundle = bundles.bake(asset, precision)
    for reference in bundles.reference(asset):
        player = Player(bundle, reference["name"], pipeline, "loop" if reference["loop"] else "once",
                        compiler=bundles.compiler)
        m, clip = player.manifest, player.clip
        got = player.run(frame_times(clip)).positions[:, 0, 0]
        expected = reference["positions"].astype(np.float64)
        error = np.abs(got - expected)
        limit = quantization_bound(m, expected) + allowance(m)
        assert (error <= limit).all(), "%s %s: worst %.3g > %.3g" % (
            asset, clip.name, error.max(), np.broadcast_to(limit, error.shape)[np.unravel_index(error.argmax(), error.shape)])


def between_frames(bundles, asset, precision, hardware_blend):
    """Per clip: (max error, max linear-blend error, bound, extra) at the skipped frames."""
    bundle = bundles.bake(asset, precision, every_other=True)
    rows = []
    for reference in bundles.reference(asset):
        if len(reference["positions"]) < 5:
            continue
        half = half_rate(reference)
        player = Player(bundle, half["name"], "builtin", "once", hardware_blend=hardware_blend, compiler=bundles.compiler)
        m = player.manifest
        full = half["full"].astype(np.float64)
        odd = np.arange(1, len(full), 2)
        got = player.run(odd * half["step"]).positions[:, 0, 0]
        blend = np.abs(0.5 * (full[odd - 1] + full[odd + 1]) - full[odd])
        # The two baked frames' rounding (half floats: at their own values), blended.
        bound = np.maximum(quantization_bound(m, full[odd - 1]), quantization_bound(m, full[odd + 1]))
        extra = 0.0
        if hardware_blend and m.precision in ("rgb24", "rgb24-axis"):
            extra = LLVMPIPE_FILTER_STEPS * np.asarray(m.scale) / 255
        error = np.abs(got - full[odd])
        ok = (error <= bound + blend + extra + allowance(m)).all()
        rows.append((half["name"], error.max(), blend.max(), ok))
    return rows


@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("asset", ASSETS)
def test_between_frames_within_bound_plus_linear_blend(bundles, asset, precision):
    import conftest
    for name, error, blend, ok in between_frames(bundles, asset, precision, hardware_blend=False):
        conftest.MEASUREMENTS.append("between frames %s %s %s: shader max error %.4g, numpy linear blend %.4g"
                                     % (asset, name, precision, error, blend))
        assert ok, name


@pytest.mark.parametrize("precision", ["rgb24", "rgb24-axis"])
def test_between_frames_hardware_blend(bundles, precision):
    for name, error, blend, ok in between_frames(bundles, "Fox", precision, hardware_blend=True):
        assert ok, name


@pytest.fixture(scope="module")
def walk(bundles):
    """Fox Walk (a looping clip), rgb24: its bundle and decoded frames."""
    bundle = bundles.bake("Fox", "rgb24")
    player = Player(bundle, "Walk", "builtin", "loop", compiler=bundles.compiler)
    decoded = decode_clip(player.manifest, load_maps(player.manifest), player.clip)
    return bundle, player, decoded


def test_loop_at_zero_is_frame_zero_and_continuous_across_the_wrap(bundles, walk):
    bundle, player, decoded = walk
    m, clip = player.manifest, player.clip
    tight = 1e-6 * np.abs(m.bounds_max).max()
    start = player.run([0.0, clip.length, 3 * clip.length]).positions[:, 0, 0]
    assert np.abs(start - decoded[0]).max() <= tight, "loop mode at t = 0 is not frame 0"
    # No blend with the last frame: frame 0 and the half-way pose to the last frame differ.
    assert np.abs(0.5 * (decoded[0] + decoded[-1]) - decoded[0]).max() > 10 * tight
    step = clip.length / clip.frames
    times = clip.length + np.linspace(-step, step, 41)
    inside = np.linspace(step, 3 * step, 41)
    jumps = np.abs(np.diff(player.run(times).positions[:, 0, 0], axis=0)).max()
    interior = np.abs(np.diff(player.run(inside).positions[:, 0, 0], axis=0)).max()
    assert jumps <= 1.5 * interior + 2 * quantization_bound(m, decoded).max()


def test_once_holds_the_final_pose(bundles):
    bundle = bundles.bake("greenman", "rgb24x2")
    player = Player(bundle, "2_move", "builtin", "once", compiler=bundles.compiler)
    m, clip = player.manifest, player.clip
    assert not clip.loop
    decoded = decode_clip(m, load_maps(m), clip)
    got = player.run([clip.length, clip.length + 0.3, 10 * clip.length]).positions[:, 0, 0]
    assert np.abs(got - decoded[-1]).max() <= 1e-6 * np.abs(m.bounds_max).max()
    before = player.run([0.5 * clip.length]).positions[0, 0, 0]
    assert np.abs(before - decoded[-1]).max() > 1e-3


def test_pingpong_mirrors(bundles, walk):
    bundle, _, decoded = walk
    player = Player(bundle, "Walk", "builtin", "pingpong", compiler=bundles.compiler)
    length = player.clip.length
    t = np.array([0.1, 0.23, 0.4, 0.61]) * length
    forward = player.run(t).positions[:, 0, 0]
    mirrored = player.run(2 * length - t).positions[:, 0, 0]
    again = player.run(2 * length + t).positions[:, 0, 0]
    tight = 1e-5 * np.abs(player.manifest.bounds_max).max()
    assert np.abs(forward - mirrored).max() <= tight
    assert np.abs(forward - again).max() <= tight
    at_length = player.run([length]).positions[0, 0, 0]
    assert np.abs(at_length - decoded[0]).max() <= tight  # a looping clip's pose at length is frame 0


AFTERIMAGE = Afterimage(copies=4, fade_step=0.25, anim_step=0.05, offset_step=(0.1, 0.0, 0.2))


@pytest.mark.parametrize("display, drift", [("trail", False), ("trail-drift", True)])
def test_trail_copy_k_is_the_pose_k_anim_steps_ago(bundles, walk, display, drift):
    bundle = walk[0]
    normal = Player(bundle, "Walk", "builtin", "loop", compiler=bundles.compiler)
    trail = Player(bundle, "Walk", "builtin", "loop", display=display, compiler=bundles.compiler)
    t = 1.37
    result = trail.run([t], AFTERIMAGE)
    k = np.arange(AFTERIMAGE.copies)
    expected = normal.run(t - k * AFTERIMAGE.anim_step).positions[:, 0, 0]
    if drift:
        expected = expected + k[:, None, None] * np.array(AFTERIMAGE.offset_step)
    assert np.abs(result.positions[0, 0] - expected).max() <= 1e-5 * np.abs(normal.manifest.bounds_max).max()
    np.testing.assert_allclose(result.alpha[0, 0, :, 0], 1 - k * AFTERIMAGE.fade_step, atol=1e-6)


@pytest.mark.parametrize("display, drift", [("trail-skip", False), ("trail-skip-drift", True)])
def test_skip_trail_quantizes_copy_times_to_anim_steps(bundles, walk, display, drift):
    bundle = walk[0]
    normal = Player(bundle, "Walk", "builtin", "loop", compiler=bundles.compiler)
    skip = Player(bundle, "Walk", "builtin", "loop", display=display, compiler=bundles.compiler)
    step = AFTERIMAGE.anim_step
    t = 27.2 * step  # off the grid, and so is t + 0.5 step
    k = np.arange(AFTERIMAGE.copies)
    copy_times = np.where(k == 0, t, np.floor((t - k * step) / step) * step)
    expected = normal.run(copy_times).positions[:, 0, 0]
    if drift:
        expected = expected + k[:, None, None] * np.array(AFTERIMAGE.offset_step)
    got = skip.run([t], AFTERIMAGE).positions[0, 0]
    assert np.abs(got - expected).max() <= 1e-5 * np.abs(normal.manifest.bounds_max).max()
    # Within one step the copies hold still, the live pose does not.
    later = skip.run([t + 0.5 * step], AFTERIMAGE).positions[0, 0]
    assert np.abs(later[1:] - got[1:]).max() == 0.0 and np.abs(later[0] - got[0]).max() > 0.0


def test_motion_blur_and_normal_alpha(bundles, walk):
    bundle = walk[0]
    k = np.arange(AFTERIMAGE.copies)
    blur = Player(bundle, "Walk", "builtin", "loop", display="motion-blur", compiler=bundles.compiler).run([1.0], AFTERIMAGE)
    np.testing.assert_allclose(blur.alpha[0, 0, :, 0], (1 - k * AFTERIMAGE.fade_step) / (AFTERIMAGE.copies - k), atol=1e-6)
    normal = Player(bundle, "Walk", "builtin", "loop", compiler=bundles.compiler).run([1.0], AFTERIMAGE)
    np.testing.assert_array_equal(normal.alpha[0, 0, :, 0], [1, 0, 0, 0])


@pytest.mark.parametrize("pipeline", ["builtin", "urp"])
def test_two_instances_with_different_time_offsets_show_different_frames(bundles, walk, pipeline):
    bundle = walk[0]
    single = Player(bundle, "Walk", pipeline, "loop", compiler=bundles.compiler)
    instanced = Player(bundle, "Walk", pipeline, "loop", instancing=True, compiler=bundles.compiler)
    t, offset = 0.9, 0.3
    both = instanced.run([t], instances=[Instance(), Instance(offset=offset)]).positions[0, :, 0]
    tight = 1e-5 * np.abs(single.manifest.bounds_max).max()
    assert np.abs(both[0] - single.run([t]).positions[0, 0, 0]).max() <= tight
    assert np.abs(both[1] - single.run([t + offset]).positions[0, 0, 0]).max() <= tight
    assert np.abs(both[0] - both[1]).max() > 1.0


def test_speed_and_start_time_per_instance(bundles, walk):
    bundle = walk[0]
    single = Player(bundle, "Walk", "builtin", "loop", compiler=bundles.compiler)
    got = single.run([2.0], instances=[Instance(start=1.5, speed=0.5)]).positions[0, 0, 0]
    expected = single.run([0.25]).positions[0, 0, 0]
    assert np.abs(got - expected).max() <= 1e-5 * np.abs(single.manifest.bounds_max).max()


def test_fade_in_and_out_from_start_and_end_times(bundles, walk):
    player = Player(walk[0], "Walk", "urp", "loop", compiler=bundles.compiler)
    playing = Instance(start=1.0, fade_in=0.5, fade_out=0.25)
    alpha = player.run([0.5, 1.25, 2.0], instances=[playing]).alpha[:, 0, 0, 0]
    np.testing.assert_allclose(alpha, [0.0, 0.5, 1.0], atol=1e-6)
    ended = Instance(start=1.0, end=3.25, fade_in=0.5, fade_out=0.25)  # End() at 3 s
    alpha = player.run([3.0, 3.125, 4.0], instances=[ended]).alpha[:, 0, 0, 0]
    np.testing.assert_allclose(alpha, [1.0, 0.5, 0.0], atol=1e-6)


@pytest.mark.parametrize("pipeline", ["builtin", "urp"])
def test_cross_fade_blends_two_clips_of_the_atlas(bundles, pipeline):
    bundle = bundles.bake("Fox", "rgb24")
    run = Player(bundle, "Run", pipeline, "loop", compiler=bundles.compiler)
    walk = Player(bundle, "Walk", pipeline, "loop", compiler=bundles.compiler)
    now, start, duration = 5.0, 4.9, 0.4  # a quarter of the way from Run to Walk
    fading = Instance(start=4.9, clip="Walk", from_clip="Run", from_start=2.0, from_offset=0.1,
                      cross_start=start, cross_duration=duration)
    got = walk.run([now], instances=[fading]).positions[0, 0, 0]
    to_pose = walk.run([now - 4.9]).positions[0, 0, 0]
    from_pose = run.run([now - 2.0 + 0.1]).positions[0, 0, 0]
    expected = 0.75 * from_pose + 0.25 * to_pose
    assert np.abs(got - expected).max() <= 1e-5 * np.abs(walk.manifest.bounds_max).max()
    done = walk.run([start + duration + 0.01], instances=[fading]).positions[0, 0, 0]
    assert np.abs(done - walk.run([start + duration + 0.01 - 4.9]).positions[0, 0, 0]).max() <= 1e-4


@pytest.mark.parametrize("pipeline, pass_name", [("builtin", "ShadowCaster"), ("urp", "ShadowCaster"), ("urp", "DepthOnly")])
def test_every_pass_animates(bundles, walk, pipeline, pass_name):
    bundle = walk[0]
    forward = Player(bundle, "Walk", pipeline, "loop", compiler=bundles.compiler).run([0.37]).positions
    other = Player(bundle, "Walk", pipeline, "loop", pass_name=pass_name, compiler=bundles.compiler).run([0.37]).positions
    tight = 1e-5 * np.abs(walk[1].manifest.bounds_max).max()
    assert np.abs(forward[..., :2] - other[..., :2]).max() <= tight
    # URP's shadow caster clamps depth to the near plane (-1 here, with identity matrices).
    clamped = np.maximum(forward[..., 2], -1.0) if (pipeline, pass_name) == ("urp", "ShadowCaster") else forward[..., 2]
    assert np.abs(clamped - other[..., 2]).max() <= tight
    still = Player(bundle, "Walk", pipeline, "loop", pass_name=pass_name, compiler=bundles.compiler).run([0.0]).positions
    assert np.abs(other - still).max() > 1.0, "the pass does not animate"


@needs_unity
@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("asset", ASSETS)
@pytest.mark.parametrize("library", sorted(REAL))
def test_frame_times_decode_within_bound_through_unitys_libraries(bundles, asset, precision, library):
    """The same bound as the stand-ins' test, with the pass compiled against Unity's own files."""
    bundle = bundles.bake(asset, precision)
    for reference in bundles.reference(asset):
        player = Player(bundle, reference["name"], REAL[library], "loop" if reference["loop"] else "once",
                        compiler=bundles.compiler, library=library)
        assert player.library.name == library and "unity_ObjectToWorld" in player.glsl
        m, clip = player.manifest, player.clip
        got = player.run(frame_times(clip)).positions[:, 0, 0]
        expected = reference["positions"].astype(np.float64)
        error = np.abs(got - expected)
        limit = quantization_bound(m, expected) + allowance(m)
        assert (error <= limit).all(), "%s %s %s: worst %.3g" % (library, asset, clip.name, error.max())


def transform(matrix, points):
    """points (..., 3) through a 4x4 matrix (rows), divided by w."""
    h = np.concatenate([points, np.ones(points.shape[:-1] + (1,))], axis=-1) @ np.asarray(matrix).T
    return h[..., :3] / h[..., 3:4]


def placement(angle, scale, offset):
    """An object-to-world matrix: a rotation about y, a uniform scale and a translation."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c * scale, 0, s * scale, offset[0]], [0, scale, 0, offset[1]],
                     [-s * scale, 0, c * scale, offset[2]], [0, 0, 0, 1]])


@needs_unity
@pytest.mark.parametrize("library", sorted(REAL))
def test_instances_stand_at_their_own_object_matrices(bundles, walk, library):
    """Two instances of one instanced draw, each with its own unity_ObjectToWorld (Unity's
    unity_Builtins0Array[i]) and time offset, come out where their matrices put their poses;
    a third instance (Unity sizes the arrays per draw) too."""
    bundle = walk[0]
    pipeline = REAL[library]
    single = Player(bundle, "Walk", pipeline, "loop", compiler=bundles.compiler, library=library)
    instanced = Player(bundle, "Walk", pipeline, "loop", instancing=True, compiler=bundles.compiler, library=library)
    assert "unity_Builtins0Array" in instanced.glsl and "GPUAnimInstanceArray" in instanced.glsl
    a, b, c = placement(0.3, 1.0, (5.0, 0.0, -2.0)), placement(-1.2, 0.5, (-40.0, 3.0, 25.0)), placement(2.0, 2.0, (0, -9, 0))
    t, offset = 0.9, 0.3
    instances = [Instance(object_to_world=a), Instance(offset=offset, object_to_world=b)]
    both = instanced.run([t], instances=instances).positions[0, :, 0]
    here, there = single.run([t]).positions[0, 0, 0], single.run([t + offset]).positions[0, 0, 0]
    size = np.abs(walk[1].manifest.bounds_max).max()
    np.testing.assert_allclose(both[0], transform(a, here), atol=1e-5 * size)
    np.testing.assert_allclose(both[1], transform(b, there), atol=1e-5 * size)
    assert np.linalg.norm(both[0].mean(0) - both[1].mean(0)) > 40, "the instances stand in one place"
    three = instanced.run([t], instances=instances + [Instance(object_to_world=c)]).positions[0, :, 0]
    np.testing.assert_allclose(three[2], transform(c, here), atol=2e-5 * size)
    np.testing.assert_allclose(three[:2], both, atol=1e-5 * size)
    # One matrix without instancing: unity_ObjectToWorld of UnityPerDraw.
    alone = single.run([t], instances=[Instance(object_to_world=b)]).positions[0, 0, 0]
    np.testing.assert_allclose(alone, transform(b, here), atol=1e-5 * size)


def test_the_stand_ins_refuse_instances_at_different_matrices(bundles, walk):
    instanced = Player(walk[0], "Walk", "urp", "loop", instancing=True, compiler=bundles.compiler)
    with pytest.raises(ValueError, match="real library target"):
        instanced.run([0.5], instances=[Instance(), Instance(object_to_world=placement(0, 1, (1, 0, 0)))])


@pytest.mark.parametrize("library", [None] + [pytest.param(n, marks=needs_unity) for n in sorted(REAL)])
def test_view_projection_is_unity_matrix_vp(bundles, walk, library):
    pipeline = REAL.get(library, "urp")
    player = Player(walk[0], "Walk", pipeline, "loop", compiler=bundles.compiler, library=library)
    object_space = player.run([0.4]).positions[0, 0, 0]
    size = np.abs(walk[1].manifest.bounds_max).max()
    n, f = 1.0, 10 * size
    projection = np.array([[1.2, 0, 0, 0], [0, 1.6, 0, 0], [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)], [0, 0, -1, 0]])
    view = placement(0.0, 1.0, (0.0, 0.0, -3 * size))
    vp = projection @ view
    got = player.run([0.4], view_projection=vp).positions[0, 0, 0]
    np.testing.assert_allclose(got, transform(vp, object_space), atol=1e-5)
    assert np.abs(got - object_space).max() > 0.1


@needs_unity
@pytest.mark.parametrize("library", ["urp-10.10.1/gles3", "urp-10.10.1/vulkan", "urp-17.2.0/gles3", "urp-17.2.0/vulkan"])
@pytest.mark.parametrize("pass_name", ["ShadowCaster", "DepthOnly"])
def test_depth_passes_animate_and_clamp_shadows_to_the_apis_near_plane(bundles, walk, library, pass_name):
    """Through Unity's URP: the depth passes show the forward pass's pose; the shadow caster
    clamps clip z to UNITY_NEAR_CLIP_VALUE, -1 on GLES3 and 1 on Vulkan (reversed Z)."""
    bundle = walk[0]
    forward = Player(bundle, "Walk", "urp", "loop", compiler=bundles.compiler, library=library).run([0.37]).positions
    other = Player(bundle, "Walk", "urp", "loop", pass_name=pass_name, compiler=bundles.compiler,
                   library=library).run([0.37]).positions
    tight = 1e-5 * np.abs(walk[1].manifest.bounds_max).max()
    assert np.abs(forward[..., :2] - other[..., :2]).max() <= tight
    z = forward[..., 2]
    assert (z > 1).any() and (z < -1).any(), "the pose does not cross either near plane; the clamp is untested"
    if pass_name == "ShadowCaster":
        z = np.minimum(z, 1.0) if unitylib.library_target(library).reversed_z else np.maximum(z, -1.0)
    assert np.abs(z - other[..., 2]).max() <= tight


@needs_unity
def test_a_library_for_the_other_pipeline_is_refused(bundles, walk):
    with pytest.raises(ShaderError, match="cannot compile the urp shader"):
        Player(walk[0], "Walk", "urp", compiler=bundles.compiler, library="builtin-2019.4.1/glcore")
    with pytest.raises(ShaderError, match="unknown library target 'urp-9.9.9/metal'"):
        Player(walk[0], "Walk", "urp", compiler=bundles.compiler, library="urp-9.9.9/metal")


def test_gpuanim_play_cli_writes_positions(bundles, walk, tmp_path):
    import subprocess
    import sys
    bundle = walk[0]
    out = tmp_path / "positions.npy"
    command = [sys.executable, "-m", "gpuanim.play", str(bundle), "--clip", "Walk", "--times", "0,0.2,0.4",
               "--mode", "loop", "--pipeline", "urp", "--out", str(out)]
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1]))
    result = subprocess.run(command, capture_output=True, text=True, env=env)
    assert result.returncode == 0, result.stderr
    positions = np.load(out)
    assert positions.shape == (3, walk[1].manifest.vertex_count, 3)
    assert np.abs(positions[0] - walk[2][0]).max() <= 1e-5 * np.abs(walk[1].manifest.bounds_max).max()
    missing = subprocess.run(command[:5] + ["Nope"] + command[6:], capture_output=True, text=True, env=env)
    assert missing.returncode == 2 and "no clip 'Nope'" in missing.stderr



TRACE = BAKE.parent / "gpuanim-player-trace"


@pytest.mark.skipif(not TRACE.is_file(), reason=f"{TRACE} is missing: run .ci/setup")
def test_shader_shows_what_the_core_player_state_machine_says(bundles):
    """The C# state machine's properties, replayed in the shader, give its alpha, time and blend."""
    import json
    import subprocess
    bundle = bundles.bake("Fox", "rgb24")
    probe = Player(bundle, "Run", "builtin", "loop", instancing=True, compiler=bundles.compiler)
    clips = {c.first_row: c for c in probe.manifest.clips}
    run, walk = clips[0], next(c for c in probe.manifest.clips if c.name == "Walk")
    arg = lambda c: "%d,%d,%d,%d,%r" % (c.first_row, c.frames, c.rows_per_frame, 1 if c.loop else 0, c.length)
    lines = subprocess.run([str(TRACE), arg(run), arg(walk)], capture_output=True, text=True, check=True).stdout.splitlines()
    assert len(lines) >= 10
    single = {name: Player(bundle, name, "builtin", "loop", compiler=bundles.compiler) for name in ("Run", "Walk")}
    tight = 1e-4 * np.abs(probe.manifest.bounds_max).max()
    for line in lines:
        t = json.loads(line)
        to_clip, from_clip = clips[int(t["clip"][0])], clips[int(t["clipFrom"][0])]
        instance = Instance(start=t["time"][0], offset=t["time"][1], speed=t["time"][2], end=t["time"][3],
                            clip=to_clip.name, fade_in=t["fade"][0], fade_out=t["fade"][1],
                            cross_start=t["fade"][2], cross_duration=t["fade"][3], from_clip=from_clip.name,
                            from_start=t["timeFrom"][0], from_offset=t["timeFrom"][1], from_speed=t["timeFrom"][2])
        got = probe.run([t["now"]], instances=[instance])
        assert abs(got.alpha[0, 0, 0, 0] - t["alpha"]) <= 1e-5, t["name"]
        to_pose = single[to_clip.name].run([t["playTime"]]).positions[0, 0, 0]
        from_pose = single[from_clip.name].run([t["fromPlayTime"]]).positions[0, 0, 0]
        expected = (1 - t["weight"]) * from_pose + t["weight"] * to_pose
        assert np.abs(got.positions[0, 0, 0] - expected).max() <= tight, t["name"]


@pytest.mark.skipif(not TRACE.is_file(), reason=f"{TRACE} is missing: run .ci/setup")
def test_shader_shows_the_frames_the_core_clip_clock_says(bundles):
    """ClipClock (the core's restatement of GPUAnimClipTime and GPUAnimFramesAt) names the frames and
    weight the shader shows, in every play mode, at frame times, near them, mid-frame, across the loop
    wrap, at negative times, over several cycles and at ping-pong turnarounds."""
    # Fox's clips are sampled as loops; baked from every other frame, as not looping.
    checked = set()
    for bundle in (bundles.bake("Fox", "rgb24"), bundles.bake("Fox", "rgb24", every_other=True)):
        check_clip_clock(bundles, bundle, checked)
    assert {loop for loop, *_ in checked} == {True, False}
    # The times reach the wrap (a loop-sampled clip's last frame blending into frame 0), a not-looping
    # clip's last frame, and exact samples.
    assert any(loop and f1 == 0 and f0 > 0 for loop, _, _, f0, f1, _ in checked)
    assert any(not loop and f1 == f0 + 1 and f1 == frames - 1 for loop, frames, _, f0, f1, _ in checked)
    assert any(exact for *_, exact in checked)


def check_clip_clock(bundles, bundle, checked):
    """Runs the clock trace for each clip of ``bundle`` and compares; adds what it saw to ``checked``."""
    import json
    import subprocess
    m = load_manifest(bundle)
    maps = load_maps(m)
    tight = 1e-5 * np.abs(np.asarray(m.bounds_max) - np.asarray(m.bounds_min)).max()
    for clip in m.clips:
        decoded = decode_clip(m, maps, clip)
        arg = "%d,%d,%d,%d,%r" % (clip.first_row, clip.frames, clip.rows_per_frame, 1 if clip.loop else 0, clip.length)
        result = subprocess.run([str(TRACE), "--clock", arg], capture_output=True, text=True, check=True)
        lines = [json.loads(line) for line in result.stdout.splitlines()]
        modes = sorted({t["mode"] for t in lines})
        assert modes == ["loop", "once", "pingpong"], modes
        for mode in modes:
            rows = [t for t in lines if t["mode"] == mode]
            assert len(rows) >= 20
            player = Player(bundle, clip.name, "builtin", mode, hardware_blend=False, compiler=bundles.compiler)
            got = player.run([t["time"] for t in rows]).positions[:, 0, 0]
            for t, shown in zip(rows, got):
                assert 0 <= t["frame0"] < clip.frames and 0 <= t["frame1"] < clip.frames, t
                expected = (1 - t["weight"]) * decoded[t["frame0"]] + t["weight"] * decoded[t["frame1"]]
                error = np.abs(shown - expected).max()
                assert error <= tight, "%s %s at %r: ClipClock says frames %d, %d weight %r; the shader is %.3g off" % (
                    clip.name, mode, t["time"], t["frame0"], t["frame1"], t["weight"], error)
                checked.add((clip.loop, clip.frames, mode, t["frame0"], t["frame1"], t["weight"] == 0))


# gpuanim-play on bad input: one line naming the argument or file, exit 2, no traceback, and
# nothing written. A small bundle baked from OBJ frames written here (no test data needed).

import json  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402

from gpuanim.play import MAX_COPIES  # noqa: E402

PYTHON_ROOT = Path(__file__).resolve().parents[1]
CHECKOUT = PYTHON_ROOT.parents[1]
SMALL_FRAMES = 5
SMALL_VERTICES = 6


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """A 6-vertex, 5-frame bundle (one looping clip "Wave", 1 s), and its source positions."""
    root = tmp_path_factory.mktemp("small")
    t = np.linspace(0, 1, SMALL_FRAMES)[:, None, None]
    positions = np.sin(3 * t + np.arange(SMALL_VERTICES * 3).reshape(1, SMALL_VERTICES, 3))
    (root / "frames" / "Wave").mkdir(parents=True)
    for i, frame in enumerate(positions):
        (root / "frames" / "Wave" / ("%04d.obj" % i)).write_text("".join("v %.9g %.9g %.9g\n" % tuple(v) for v in frame))
    job = root / "job.json"
    job.write_text(json.dumps({"name": "Small", "precision": "rgb24", "layout": "atlas", "maxWidth": 2048,
                               "clips": [{"name": "Wave", "length": 1.0, "loop": True, "frames": "frames/Wave"}]}))
    result = run_bake(job, root / "bundle")
    assert result.returncode == 0, result.stderr
    return root / "bundle"


def play(args, cwd, env=None):
    """Runs gpuanim-play from the source tree in ``cwd``."""
    env = dict(os.environ if env is None else env, PYTHONPATH=str(PYTHON_ROOT))
    return subprocess.run([sys.executable, "-m", "gpuanim.play"] + [str(a) for a in args], cwd=str(cwd),
                          capture_output=True, text=True, env=env, timeout=300)


def tree(*roots):
    """Every file and folder under ``roots``, with size and modification time."""
    found = {}
    for root in roots:
        for path in [root] + sorted(Path(root).rglob("*")):
            stat = path.lstat()
            found[str(path)] = (path.is_dir(), stat.st_size, stat.st_mtime_ns)
    return found


def assert_one_line_error(result, *words):
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    assert result.stdout == ""
    assert "Traceback" not in result.stderr, result.stderr
    lines = result.stderr.strip("\n").splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("gpuanim-play: error: "), lines[0]
    for word in words:
        assert word in lines[0], (word, lines[0])
    return lines[0]


def write_package(folder: Path, shaders: bool):
    folder.mkdir()
    (folder / "package.json").write_text('{"name": "com.gpuanimbaker.baker"}')
    if shaders:
        (folder / "Shaders").mkdir()
        (folder / "Shaders" / "GPUAnimUnlit.shader").write_text("Shader \"x\" {}")


# (id, arguments after BUNDLE (BUNDLE itself for a missing one), words the line must hold)
BAD_INPUT = [
    ("out-is-a-folder", ["--clip", "Wave", "--times", "0", "--out", "folder"], ["--out", "folder", "is a folder"]),
    ("out-in-a-missing-folder", ["--clip", "Wave", "--times", "0", "--out", "no/such/x.npy"],
     ["--out", "no/such/x.npy", "does not exist"]),
    ("out-without-npy", ["--clip", "Wave", "--times", "0", "--out", "out"], ["--out", "out", ".npy"]),
    ("times-nan-inf", ["--clip", "Wave", "--times", "nan,inf", "--out", "x.npy"], ["--times", "nan", "finite"]),
    ("times-inf", ["--clip", "Wave", "--times", "0,inf", "--out", "x.npy"], ["--times", "inf", "finite"]),
    ("times-minus-inf", ["--clip", "Wave", "--times", "-inf", "--out", "x.npy"], ["--times", "-inf", "finite"]),
    ("times-empty", ["--clip", "Wave", "--times", "", "--out", "x.npy"], ["--times", "''", "not a number"]),
    ("times-commas", ["--clip", "Wave", "--times", ",,", "--out", "x.npy"], ["--times", "not a number"]),
    ("times-not-a-number", ["--clip", "Wave", "--times", "abc", "--out", "x.npy"], ["--times", "'abc'", "not a number"]),
    ("unknown-clip", ["--clip", "Jump", "--times", "0", "--out", "x.npy"], ["--clip", "no clip 'Jump'", "Wave"]),
    ("copies-0", ["--clip", "Wave", "--times", "0", "--copies", "0", "--out", "x.npy"], ["--copies", "0", "1", str(MAX_COPIES)]),
    ("copies-negative", ["--clip", "Wave", "--times", "0", "--copies", "-3", "--out", "x.npy"],
     ["--copies", "-3", str(MAX_COPIES)]),
    ("copies-above-the-limit", ["--clip", "Wave", "--times", "0", "--copies", str(MAX_COPIES + 1), "--out", "x.npy"],
     ["--copies", str(MAX_COPIES + 1), str(MAX_COPIES)]),
    ("copies-100000", ["--clip", "Wave", "--times", "0", "--copies", "100000", "--out", "x.npy"],
     ["--copies", "100000", str(MAX_COPIES)]),
    ("copies-not-a-number", ["--clip", "Wave", "--times", "0", "--copies", "two", "--out", "x.npy"], ["--copies", "'two'"]),
    ("bundle-missing", ["nope", "--clip", "Wave", "--times", "0", "--out", "x.npy"], ["nope", "manifest.json"]),
    ("unknown-pass", ["--clip", "Wave", "--times", "0", "--pass", "Bogus", "--out", "x.npy"],
     ["--pass", "no pass 'Bogus'", "Unlit", "ShadowCaster"]),
    ("unknown-pipeline", ["--clip", "Wave", "--times", "0", "--pipeline", "hdrp", "--out", "x.npy"], ["--pipeline", "hdrp"]),
    ("package-without-anything", ["--clip", "Wave", "--times", "0", "--package", "empty", "--out", "x.npy"],
     ["--package", "empty", "package.json"]),
    ("package-without-shaders", ["--clip", "Wave", "--times", "0", "--package", "noshaders", "--out", "x.npy"],
     ["--package", "noshaders", "Shaders/GPUAnimUnlit.shader"]),
    ("package-missing", ["--clip", "Wave", "--times", "0", "--package", "gone", "--out", "x.npy"],
     ["--package", "gone", "no such folder"]),
    ("offset-step-two-numbers", ["--clip", "Wave", "--times", "0", "--offset-step", "1,2", "--out", "x.npy"],
     ["--offset-step", "'1,2'", "X,Y,Z"]),
    ("offset-step-nan", ["--clip", "Wave", "--times", "0", "--offset-step", "0,nan,0", "--out", "x.npy"],
     ["--offset-step", "nan"]),
    ("fade-step-nan", ["--clip", "Wave", "--times", "0", "--fade-step", "nan", "--out", "x.npy"], ["--fade-step", "nan"]),
    ("anim-step-minus-inf", ["--clip", "Wave", "--times", "0", "--anim-step", "-inf", "--out", "x.npy"],
     ["--anim-step", "-inf"]),
    ("times-missing", ["--clip", "Wave", "--out", "x.npy"], ["--times", "required"]),
    ("library-unknown", ["--clip", "Wave", "--times", "0", "--library", "urp-9.9.9/metal", "--out", "x.npy"],
     ["--library", "urp-9.9.9/metal", "urp-10.10.1/gles3"]),
    ("normals-out-unlit", ["--clip", "Wave", "--times", "0", "--out", "x.npy", "--normals-out", "n.npy"],
     ["--normals-out", "unlit", "--lighting lit"]),
    ("normals-out-without-normals", ["--clip", "Wave", "--times", "0", "--lighting", "lit", "--out", "x.npy",
                                     "--normals-out", "n.npy"], ["--normals-out", "stores no normals", "job key normals set to true"]),
    ("normals-out-is-out", ["--clip", "Wave", "--times", "0", "--lighting", "lit", "--out", "x.npy",
                            "--normals-out", "x.npy"], ["--normals-out", "x.npy", "--out file"]),
    ("normals-out-in-a-missing-folder", ["--clip", "Wave", "--times", "0", "--lighting", "lit", "--out", "x.npy",
                                         "--normals-out", "no/such/n.npy"], ["--normals-out", "no/such/n.npy", "does not exist"]),
    ("normals-out-without-npy", ["--clip", "Wave", "--times", "0", "--lighting", "lit", "--out", "x.npy",
                                 "--normals-out", "n"], ["--normals-out", ".npy"]),
    ("lighting-unknown", ["--clip", "Wave", "--times", "0", "--lighting", "pbr", "--out", "x.npy"], ["--lighting", "pbr"]),
    ("library-of-the-other-pipeline", ["--clip", "Wave", "--times", "0", "--library", "builtin-2019.4.1/glcore",
                                       "--pipeline", "urp", "--out", "x.npy"],
     ["--library", "builtin-2019.4.1/glcore", "--pipeline builtin"]),
]


@pytest.mark.parametrize("args, words", [(a, w) for _, a, w in BAD_INPUT], ids=[i for i, _, _ in BAD_INPUT])
def test_gpuanim_play_refuses_bad_input_in_one_line(small, tmp_path, args, words):
    (tmp_path / "folder").mkdir()
    (tmp_path / "folder" / "kept.txt").write_text("kept")
    write_package(tmp_path / "noshaders", shaders=False)
    (tmp_path / "empty").mkdir()
    if args[0] != "nope":
        args = [small] + args
    before = tree(tmp_path, small)
    line = assert_one_line_error(play(args, tmp_path), *words)
    assert '"' not in line, "stray quotes (a KeyError repr?): " + line
    assert tree(tmp_path, small) == before, "a refused run changed files"


def test_out_in_a_missing_folder_is_refused_before_the_bundle_is_read(tmp_path):
    # The bundle does not exist either: the --out check comes first, before any rendering.
    result = play(["nope", "--clip", "Wave", "--times", "0", "--out", "no/such/x.npy"], tmp_path)
    assert_one_line_error(result, "--out", "no/such")
    assert sorted(tmp_path.iterdir()) == []


def test_package_with_a_shader_but_no_include_stubs_names_them(small, tmp_path, monkeypatch):
    import gpuanim.shaders as shaders
    write_package(tmp_path / "partial", shaders=True)
    (tmp_path / "partial" / "Shaders" / "GPUAnimUnlitURP.shader").write_text("Shader \"y\" {}")
    monkeypatch.setattr(shaders, "INSTALLED", tmp_path / "not-installed")
    with pytest.raises(shaders.ShaderError, match=r"partial: no stand-ins for Unity's includes"):
        shaders.find_package(tmp_path / "partial")


def test_negative_times_list_works_and_matches_the_player(small, tmp_path):
    result = play([small, "--clip", "Wave", "--times", "-0.5,-100", "--out", "neg.npy"], tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "wrote neg.npy: 2x%dx3 positions (times x vertices x xyz) from the builtin Unlit pass" \
        % SMALL_VERTICES
    got = np.load(tmp_path / "neg.npy")
    with Compiler() as compiler:
        expected = Player(small, "Wave", compiler=compiler).run([-0.5, -100.0]).positions[:, 0, 0]
    np.testing.assert_array_equal(got, expected)
    # The same list given as --times=...: the same file.
    again = play([small, "--clip", "Wave", "--times=-0.5,-100", "--out", "again.npy"], tmp_path)
    assert again.returncode == 0, again.stderr
    np.testing.assert_array_equal(np.load(tmp_path / "again.npy"), got)


def test_success_message_names_the_file_and_the_shape_it_holds(small, tmp_path):
    (tmp_path / "x.npy").write_bytes(b"old")  # replaced
    one = play([small, "--clip", "Wave", "--times", "0,0.25,0.5", "--out", "x.npy"], tmp_path)
    assert one.returncode == 0, one.stderr
    assert one.stdout.startswith("wrote x.npy: 3x%dx3 positions (times x vertices x xyz)" % SMALL_VERTICES), one.stdout
    assert np.load(tmp_path / "x.npy").shape == (3, SMALL_VERTICES, 3)
    trail = play([small, "--clip", "Wave", "--times", "0,0.5", "--copies", "4", "--display", "trail", "--out",
                  tmp_path / "trail.npy"], tmp_path)
    assert trail.returncode == 0, trail.stderr
    assert trail.stdout.startswith("wrote %s: 2x4x%dx3 positions (times x copies x vertices x xyz)"
                                   % (tmp_path / "trail.npy", SMALL_VERTICES)), trail.stdout
    assert np.load(tmp_path / "trail.npy").shape == (2, 4, SMALL_VERTICES, 3)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["trail.npy", "x.npy"], "a partial file was left behind"


@needs_unity
def test_library_option_plays_through_unitys_libraries(small, tmp_path):
    for library, pipeline in [("urp-10.10.1/vulkan", "urp"), ("builtin-2019.4.1/glcore", "builtin")]:
        result = play([small, "--clip", "Wave", "--times", "0.1,0.6", "--pipeline", pipeline, "--library", library,
                       "--out", "real.npy"], tmp_path)
        assert result.returncode == 0, result.stderr
        with Compiler(shared=SHARED) as compiler:
            expected = Player(small, "Wave", pipeline, compiler=compiler, library=library).run([0.1, 0.6]).positions[:, 0, 0]
            stand_in = Player(small, "Wave", pipeline, compiler=compiler).run([0.1, 0.6]).positions[:, 0, 0]
        np.testing.assert_array_equal(np.load(tmp_path / "real.npy"), expected)
        np.testing.assert_allclose(expected, stand_in, atol=1e-6)


def test_library_option_without_unitys_libraries_says_where_they_go(small, tmp_path):
    env = dict(os.environ, GPUANIM_UNITY_SHARED=str(tmp_path / "nowhere"))
    lib = tmp_path / "lib"  # a copy away from the checkout: no ../shared to fall back on
    shutil.copytree(PYTHON_ROOT / "gpuanim", lib / "gpuanim", ignore=shutil.ignore_patterns("__pycache__", "_package"))
    env["PYTHONPATH"] = str(lib)
    result = subprocess.run([sys.executable, "-m", "gpuanim.play", str(small), "--clip", "Wave", "--times", "0",
                             "--pipeline", "urp", "--library", "urp-10.10.1/gles3", "--package", str(CHECKOUT),
                             "--out", "x.npy"], cwd=str(tmp_path), capture_output=True, text=True, env=env, timeout=300)
    assert_one_line_error(result, "--library", "not found", "GPUANIM_UNITY_SHARED")
    assert not (tmp_path / "x.npy").exists()


def test_the_copies_limit_itself_is_accepted(small, tmp_path):
    result = play([small, "--clip", "Wave", "--times", "0.3", "--copies", str(MAX_COPIES), "--display", "trail",
                   "--anim-step", "0.01", "--out", "most.npy"], tmp_path)
    assert result.returncode == 0, result.stderr
    positions = np.load(tmp_path / "most.npy")
    assert positions.shape == (1, MAX_COPIES, SMALL_VERTICES, 3) and np.isfinite(positions).all()
    assert np.abs(positions[0, -1] - positions[0, 0]).max() > 0  # the last copy is 0.31 s behind


def test_copies_limit_is_the_bakes_limit():
    """gpuanim-play's --copies limit is IndexFormatRule.MaxCopies, the most a baked mesh holds."""
    import re
    source = (CHECKOUT / "Runtime" / "Core" / "IndexFormatRule.cs").read_text(encoding="utf-8")
    assert int(re.search(r"const int MaxCopies = (\d+);", source).group(1)) == MAX_COPIES


def test_package_option_runs_the_named_checkout(small, tmp_path):
    default = play([small, "--clip", "Wave", "--times", "0.4", "--out", "default.npy"], tmp_path)
    named = play([small, "--clip", "Wave", "--times", "0.4", "--package", CHECKOUT, "--out", "named.npy"], tmp_path)
    assert default.returncode == 0 and named.returncode == 0, default.stderr + named.stderr
    np.testing.assert_array_equal(np.load(tmp_path / "default.npy"), np.load(tmp_path / "named.npy"))


def test_a_copy_away_from_any_checkout_without_installed_shaders_says_so(small, tmp_path):
    """The module copied outside the checkout with no gpuanim/_package: --help works, a run says in
    one line that no shaders are found and names --package; with --package it runs."""
    lib = tmp_path / "lib"
    shutil.copytree(PYTHON_ROOT / "gpuanim", lib / "gpuanim",
                    ignore=shutil.ignore_patterns("__pycache__", "_package"))
    work = tmp_path / "work"
    work.mkdir()
    env = dict(os.environ, PYTHONPATH=str(lib))

    def run(args):
        return subprocess.run([sys.executable, "-m", "gpuanim.play"] + [str(a) for a in args], cwd=str(work),
                              capture_output=True, text=True, env=env, timeout=300)

    helped = run(["--help"])
    assert helped.returncode == 0 and "--package DIR" in helped.stdout, helped.stderr
    lost = run([small, "--clip", "Wave", "--times", "0", "--out", "x.npy"])
    assert_one_line_error(lost, "shaders are not found", "--package")
    assert list(work.iterdir()) == []
    found = run([small, "--clip", "Wave", "--times", "0", "--package", CHECKOUT, "--out", "x.npy"])
    assert found.returncode == 0, found.stderr
    assert np.load(work / "x.npy").shape == (1, SMALL_VERTICES, 3)


def test_gpuanim_play_leaves_no_temp_folder(small, tmp_path):
    temp = tmp_path / "tmp"
    temp.mkdir()
    env = dict(os.environ, TMPDIR=str(temp))
    ok = play([small, "--clip", "Wave", "--times", "0", "--out", tmp_path / "x.npy"], tmp_path, env)
    assert ok.returncode == 0, ok.stderr
    refused = play([small, "--clip", "Nope", "--times", "0", "--out", tmp_path / "y.npy"], tmp_path, env)
    assert refused.returncode == 2, refused.stderr
    assert sorted(p.name for p in temp.iterdir()) == [], "left in the temp folder"


def test_compiler_removes_its_temp_folder(tmp_path, monkeypatch):
    import gc
    import tempfile
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    with Compiler() as compiler:
        work = compiler.work
        assert work.parent == tmp_path and work.name.startswith("gpuanim-shaders-") and work.is_dir()
    assert not work.exists()
    dropped = Compiler()
    work = dropped.work
    del dropped
    gc.collect()
    assert not work.exists(), "a garbage-collected compiler left its temp folder"
    given = tmp_path / "given"
    Compiler(given).close()
    assert given.is_dir(), "a work folder the caller gave was removed"
    assert [p.name for p in tmp_path.iterdir()] == ["given"]


@pytest.fixture(scope="module")
def small_lit(tmp_path_factory):
    """The small bundle's clip with a normal per vertex (vn lines, f a//a faces, "normals": true),
    and the unit normals it was baked from, (frames, vertices, 3)."""
    from gpuanim.testdata import write_obj
    root = tmp_path_factory.mktemp("small-lit")
    t = np.linspace(0, 1, SMALL_FRAMES)[:, None, None]
    positions = np.sin(3 * t + np.arange(SMALL_VERTICES * 3).reshape(1, SMALL_VERTICES, 3))
    normals = np.cos(2 * t + np.arange(SMALL_VERTICES * 3).reshape(1, SMALL_VERTICES, 3) * 0.7) + 0.1
    normals = (normals / np.linalg.norm(normals, axis=-1, keepdims=True)).astype(np.float32)
    faces = np.array([[0, 1, 2], [3, 4, 5]])
    (root / "frames" / "Wave").mkdir(parents=True)
    for i in range(SMALL_FRAMES):
        write_obj(root / "frames" / "Wave" / ("%04d.obj" % i), positions[i], faces, normals[i])
    job = root / "job.json"
    job.write_text(json.dumps({"name": "SmallLit", "precision": "rgb24", "layout": "atlas", "maxWidth": 2048,
                               "normals": True,
                               "clips": [{"name": "Wave", "length": 1.0, "loop": True, "frames": "frames/Wave"}]}))
    result = run_bake(job, root / "bundle")
    assert result.returncode == 0, result.stderr
    return root / "bundle", normals


@pytest.mark.parametrize("pipeline", ["builtin", "urp"])
def test_normals_out_writes_the_lit_vertex_stages_normals(small_lit, tmp_path, pipeline):
    """--lighting lit --normals-out: the lit forward pass's object-space normals, [times, vertices, 3],
    equal to the player's, and within oct24's bound of the baked normals at frame times."""
    from gpuanim.normals import BOUND_DEGREES, angle_degrees
    bundle, normals = small_lit
    (tmp_path / "n.npy").write_bytes(b"old")  # replaced
    result = play([bundle, "--clip", "Wave", "--times", "0,0.2,0.6", "--lighting", "lit", "--pipeline", pipeline,
                   "--out", "p.npy", "--normals-out", "n.npy"], tmp_path)
    assert result.returncode == 0, result.stderr
    forward = {"builtin": "ForwardBase", "urp": "ForwardLit"}[pipeline]
    assert result.stdout.splitlines() == [
        "wrote p.npy: 3x%dx3 positions (times x vertices x xyz) from the %s %s pass" % (SMALL_VERTICES, pipeline, forward),
        "wrote n.npy: 3x%dx3 object-space normals (times x vertices x xyz) from the %s %s pass"
        % (SMALL_VERTICES, pipeline, forward)]
    got = np.load(tmp_path / "n.npy")
    with Compiler() as compiler:
        expected = Player(bundle, "Wave", pipeline, compiler=compiler, lighting="lit").run([0.0, 0.2, 0.6])
    np.testing.assert_array_equal(got, expected.normals[:, 0, 0])
    np.testing.assert_array_equal(np.load(tmp_path / "p.npy"), expected.positions[:, 0, 0])
    assert angle_degrees(got, normals[[0, 1, 3]]).max() <= BOUND_DEGREES + 1e-4
    assert sorted(p.name for p in tmp_path.iterdir()) == ["n.npy", "p.npy"], "a partial file was left behind"


def test_normals_out_with_copies_is_shaped_like_the_positions(small_lit, tmp_path):
    bundle, _ = small_lit
    result = play([bundle, "--clip", "Wave", "--times", "0.3,0.5", "--lighting", "lit", "--copies", "3", "--display",
                   "trail", "--anim-step", "0.2", "--out", "p.npy", "--normals-out", "n.npy"], tmp_path)
    assert result.returncode == 0, result.stderr
    assert "2x3x%dx3 object-space normals (times x copies x vertices x xyz)" % SMALL_VERTICES in result.stdout
    normals = np.load(tmp_path / "n.npy")
    assert normals.shape == np.load(tmp_path / "p.npy").shape == (2, 3, SMALL_VERTICES, 3)
    # Copy k shows the pose 0.2 k s earlier: copy 1 at 0.5 s is the live pose at 0.3 s.
    np.testing.assert_allclose(normals[1, 1], normals[0, 0], atol=1e-6)


def test_normals_out_of_a_pass_without_normals_is_refused(small_lit, tmp_path):
    bundle, _ = small_lit
    result = play([bundle, "--clip", "Wave", "--times", "0", "--lighting", "lit", "--pass", "ShadowCaster",
                   "--out", "p.npy", "--normals-out", "n.npy"], tmp_path)
    assert_one_line_error(result, "--normals-out", "ShadowCaster", "outputs no normal")
    assert sorted(tmp_path.iterdir()) == []


def test_lit_without_normals_out_writes_positions_of_the_lit_pass(small_lit, tmp_path):
    """--lighting lit alone plays the lit forward pass: the same positions as the unlit one."""
    bundle, _ = small_lit
    for lighting in ("lit", "unlit"):
        result = play([bundle, "--clip", "Wave", "--times", "0.1,0.7", "--lighting", lighting, "--out",
                       lighting + ".npy"], tmp_path)
        assert result.returncode == 0, result.stderr
        assert ("ForwardBase" if lighting == "lit" else "Unlit") in result.stdout
    np.testing.assert_allclose(np.load(tmp_path / "lit.npy"), np.load(tmp_path / "unlit.npy"), atol=1e-5)


def test_pass_keywords_pick_what_unity_picks():
    """Of each keyword group the option asked for, else the first; a one-keyword shader_feature off."""
    from gpuanim.play import pass_keywords
    from gpuanim.shaders import default_package, parse_shader
    base = parse_shader(default_package().shader_file("builtin", "lit")).pass_named("ForwardBase")
    got = pass_keywords(base, ["_PLAY_ONCE", "_DISPLAY_TRAIL", "_PRECISION_HALF", "FOG_EXP"])
    assert got[0] == "DIRECTIONAL" and "_BLEND_OPAQUE" in got and "_NORMALMAP" not in got
    assert {"_PLAY_ONCE", "_DISPLAY_TRAIL", "_PRECISION_HALF", "FOG_EXP"} <= set(got)
    assert not {"_PLAY_LOOP", "_DISPLAY_NORMAL", "SHADOWS_SCREEN", "VERTEXLIGHT_ON"} & set(got)
    assert "_NORMALMAP" in pass_keywords(base, ["_NORMALMAP"])
    add = parse_shader(default_package().shader_file("builtin", "lit")).pass_named("ForwardAdd")
    assert pass_keywords(add, [])[0] == "POINT" and pass_keywords(add, ["SPOT"])[0] == "SPOT"
