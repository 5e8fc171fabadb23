"""The demo sample's creature through the offline chain: its frames (written by
gpuanim-demo-frames from the sample's engine-free builder) bake with gpuanim-bake, check
within bound, and the sample's six recipes played by the shader give the looks the manual
promises. Needs no test data: the creature is built from code."""
import shutil
from pathlib import Path

import numpy as np
import pytest

from gpuanim.check import check_bundle
from gpuanim.looks import DISPLAY, composite, draw_looks, play_looks, bake_creature, write_creature
from gpuanim.play import Afterimage, Player

ROOT = Path(__file__).resolve().parents[3]
FRAMES_TOOL = ROOT / ".build" / "bin" / "gpuanim-demo-frames"
BAKE = ROOT / ".build" / "bin" / "gpuanim-bake"
TIME = 0.7  # mid-sway, and later than every trail's span (3 x 0.16 s)
# The same shader decoding the same time through another display mode differs by float noise
# only (2 units tall: 1e-5 is far below a quantization step of about 0.005).
GPU_NOISE = 1e-5

pytestmark = [
    pytest.mark.skipif(not FRAMES_TOOL.is_file() or not BAKE.is_file(),
                       reason=f"{FRAMES_TOOL} or {BAKE} is missing: run bash .ci/build"),
]
needs_glslang = pytest.mark.skipif(shutil.which("glslangValidator") is None,
                                   reason="glslang is not installed; run bash .ci/setup")


@pytest.fixture(scope="module")
def creature(tmp_path_factory):
    return write_creature(FRAMES_TOOL, tmp_path_factory.mktemp("creature"))


@pytest.fixture(scope="module")
def bundle(creature):
    return bake_creature(BAKE, creature, "rgb24")


@pytest.fixture(scope="module")
def looks(bundle, creature):
    return {look.display: look for look in play_looks(bundle, creature, TIME)}


def recipe(creature, display):
    return next(r for r in creature["recipes"] if DISPLAY[r["displayMode"]] == display)


def live_pose(bundle, creature, times):
    """Copy 0 of the normal look at each time: the decoded pose, fetched as the looks fetch it."""
    player = Player(bundle, creature["clip"]["name"], display="normal")
    return player.run(times, Afterimage(copies=1)).positions[:, 0, 0]


def test_the_creature_is_the_samples(creature):
    assert creature["vertexCount"] == 17 * 13 + 1
    assert creature["clip"] == {"name": "Sway", "length": 2.0, "loop": True, "frameCount": 64,
                                "frames": "Creature/Sway"}, "ClosestPowerOfTwo(30 fps x 2 s) frames, as Unity's bake takes"
    assert len(creature["triangles"]) == (16 * 12 * 2 + 12) * 3
    assert [r["displayMode"] for r in creature["recipes"]] == list(DISPLAY)
    assert creature["copies"] == 4
    frames = sorted((Path(creature["root"]) / creature["clip"]["frames"]).glob("*.obj"))
    assert len(frames) == 64 and frames[0].name == "0000.obj"


def test_the_creature_bakes_and_checks_within_bound(bundle):
    report = check_bundle(bundle)
    assert report.passed, [f.message for f in report.findings if f.failed]
    (clip,) = report.clips
    assert clip.frames == 64 and clip.max_steps <= 0.5 + 1e-6
    # The creature is 2 units tall and sways about a unit: an 8-bit step is a few millimetres.
    assert 0.002 < clip.bound < 0.01


@needs_glslang
def test_normal_shows_the_live_pose_only(looks):
    normal = looks["normal"]
    assert np.all(normal.alpha[0] == 1.0) and np.all(normal.alpha[1:] <= 0.0)


@needs_glslang
def test_trails_fade_by_the_recipes_step_and_show_earlier_poses(looks, bundle, creature):
    for display in ("trail", "trail-drift"):
        r = recipe(creature, display)
        alpha = looks[display].alpha.mean(axis=1)
        assert np.allclose(alpha, [1 - k * r["fadeStep"] for k in range(4)], atol=1e-6), display
        assert alpha[-1] > 0, "the oldest copy stays visible"
    r = recipe(creature, "trail")
    earlier = live_pose(bundle, creature, [TIME - k * r["animStep"] for k in range(4)])
    assert np.abs(looks["trail"].positions - earlier).max() <= GPU_NOISE
    spread = np.abs(looks["trail"].positions[3] - looks["trail"].positions[0]).max()
    assert spread > 0.1, "the oldest copy lags visibly behind the live pose"


@needs_glslang
def test_frame_skipping_copies_hold_poses_on_the_step_grid(looks, bundle, creature):
    r = recipe(creature, "trail-skip")
    step = r["animStep"]
    held = [TIME] + [step * np.floor((TIME - k * step) / step) for k in range(1, 4)]
    expected = live_pose(bundle, creature, held)
    assert np.abs(looks["trail-skip"].positions - expected).max() <= GPU_NOISE


@needs_glslang
def test_motion_blur_weighs_every_copy_equally(looks):
    alpha = looks["motion-blur"].alpha.mean(axis=1)
    assert np.allclose(alpha, [1 / 4, 1 / 3, 1 / 2, 1], atol=1e-6)
    # Drawn oldest first with alpha blending, each copy ends up weighing 1/4.
    weights, remaining = [], 1.0
    for a in alpha:  # newest last drawn: its weight is its alpha; each older one is covered by the newer
        weights.append(a * remaining)
        remaining *= 1 - a
    assert np.allclose(weights, [0.25] * 4, atol=1e-6)


@needs_glslang
def test_drifting_copies_are_the_trails_moved_by_the_offset_step(looks, creature):
    for drift, plain in (("trail-drift", "trail"), ("trail-skip-drift", "trail-skip")):
        offset = np.array(recipe(creature, drift)["offsetStep"])
        assert np.abs(offset).max() > 0
        moved = looks[drift].positions - looks[plain].positions
        for k in range(4):
            assert np.allclose(moved[k], k * offset, atol=GPU_NOISE), (drift, k)


@needs_glslang
def test_the_looks_picture_shows_each_look(looks, creature):
    faces = np.asarray(creature["triangles"], int).reshape(-1, 3)
    ordered = [looks[DISPLAY[r["displayMode"]]] for r in creature["recipes"]]
    image = draw_looks(ordered, faces, "test")
    assert image.size[0] == 6 * 170
    # Trails cover more of their panel than the normal look; additive drifts brighten it most.
    everything = np.concatenate([look.positions.reshape(-1, 3) for look in ordered])
    low, high = everything.min(axis=0), everything.max(axis=0)
    scale = 100 / (high - low).max()

    def to_pixels(p):
        return np.stack([85 + (p[:, 0] - 0.5 * (low[0] + high[0])) * scale, 240 - (p[:, 1] - low[1]) * scale], axis=1)

    lit = {look.display: composite(look, faces, to_pixels, (170, 260)).sum() for look in ordered}
    assert lit["trail"] > lit["normal"] and lit["trail-skip"] > lit["normal"]
    assert lit["trail-drift"] > lit["trail"]
