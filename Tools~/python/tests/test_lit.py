"""The lit shaders on llvmpipe against Blender's normals (issue 14's acceptance).

Every clip of every asset in ../shared/testdata is baked with normals (oct24) by gpuanim-bake.
The lit passes' vertex stage (`Player(..., lighting="lit")`, what ``gpuanim-play --lighting lit
--normals-out`` writes) then gives the npz normals:

- at frame times within oct24's bound (0.0586 deg) plus float slack;
- between frames (a bundle baked from every other frame, played at the skipped frames) within
  that bound plus the data's own nlerp error there (how far Blender's normal at the skipped frame
  is from the normalized blend of its two neighbours, per vertex).

The forward passes' fragment stage (one directional light and a known ambient probe; no shadow,
fog or other light) is drawn into a float32 image and compared with a numpy evaluation of the same
lighting model (Built-in: Lambert N.L x light colour + ShadeSH9, times albedo; URP:
UniversalFragmentBlinnPhong's diffuse-only result with no specular map: the main light's
LightingLambert + SampleSH, times albedo) from normals interpolated with the rasterizer's own
barycentric weights, for both pipelines, through the stand-ins and Unity's real libraries.
"""
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from gpuanim.check import check_bundle
from gpuanim.normalcheck import clip_normal_texels
from gpuanim.normals import BOUND_DEGREES, angle_degrees, decode
from gpuanim.play import Instance, Lights, Player
from gpuanim.shaders import Compiler
from gpuanim.testdata import load_clips, write_frames, write_job
from gpuanim.tolerances import NORMAL_SLACK_DEGREES
from gpuanim import unitylib
from test_real_bundles import ASSETS, BAKE, REPO_ROOT, TESTDATA, run_bake

SHARED = REPO_ROOT.parent / "shared"
needs_unity = pytest.mark.skipif(unitylib.find_shared(SHARED) is None,
                                 reason=f"Unity's shader libraries are not at {SHARED} (../shared/unity-srp, "
                                        "../shared/unity-builtin)")
PIPELINES = ["builtin", "urp"]

# The oct24 bound plus the checker's float slack (tolerances.NORMAL_SLACK_DEGREES: float32 normals are
# a few float32 steps, 3.4e-6 deg each, off their direction; the vertex stage decodes and normalizes in
# float32 as well).
LIMIT_DEGREES = BOUND_DEGREES + NORMAL_SLACK_DEGREES
# Float32 lighting on llvmpipe against float64 numpy on the same normals: colours are below 1.5 here,
# float32 carries 6e-8 of that per operation; 1e-5 leaves a wide margin and is still 40 times below the
# smallest change of lighting the oct24 bound allows (albedo 0.4 x 1e-3).
LIGHT_FLOAT_TOLERANCE = 1e-5

pytestmark = [
    pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslang is not installed; run bash .ci/setup"),
    pytest.mark.skipif(not BAKE.is_file(), reason=f"{BAKE} is missing: run .ci/setup to build gpuanim-bake"),
    pytest.mark.skipif(not TESTDATA.is_dir(), reason=f"no real test data at {TESTDATA} (../shared/testdata): "
                                                     "the acceptance needs Blender's per-frame normals"),
]


def half_rate(clip):
    """Every other frame of a clip (positions and normals), as a non-looping clip ending on a kept
    frame; ``full`` and ``full_normals`` keep every frame up to it, ``step`` the frame step."""
    positions = clip["positions"]
    intervals = len(positions) if clip["loop"] else len(positions) - 1
    step = clip["length"] / intervals
    last = 2 * ((len(positions) - 1) // 2)
    return {"name": clip["name"], "length": last * step, "loop": False, "faces": clip["faces"],
            "positions": positions[:last + 1:2], "normals": clip["normals"][:last + 1:2],
            "full_normals": clip["normals"][:last + 1], "step": step}


class LitBundles:
    """Atlas rgb24 bundles of the real assets baked with normals (all frames, or every other one),
    once per session, and one shader compiler for all."""

    def __init__(self, root: Path):
        self.root, self.bundles, self.clips = root, {}, {}
        self.compiler = Compiler(root / "shaders", shared=SHARED)

    def reference(self, asset: str):
        if asset not in self.clips:
            self.clips[asset] = load_clips(TESTDATA / asset, normals=True)
        return self.clips[asset]

    def bake(self, asset: str, every_other: bool = False) -> Path:
        key = (asset, every_other)
        if key not in self.bundles:
            clips = self.reference(asset)
            if every_other:
                clips = [half_rate(c) for c in clips]
            folder = self.root / ("half-rate" if every_other else "full")
            entries = write_frames(TESTDATA / asset, folder, clips, normals=True)
            job = write_job(folder, asset, entries, "rgb24", "atlas", normals=True)
            out = folder / "bundles" / asset
            result = run_bake(job, out)
            assert result.returncode == 0, result.stderr
            self.bundles[key] = out
        return self.bundles[key]


@pytest.fixture(scope="session")
def lit(tmp_path_factory):
    return LitBundles(tmp_path_factory.mktemp("lit"))


def frame_times(clip):
    intervals = clip.frames if clip.loop else max(clip.frames - 1, 1)
    return np.arange(clip.frames) * clip.length / intervals


def measure(line: str):
    import conftest
    conftest.MEASUREMENTS.append(line)
    print(line)


@pytest.mark.parametrize("asset", ASSETS)
def test_vertex_stage_normals_at_frame_times_within_oct24s_bound(lit, asset):
    """Every clip, every frame, every vertex, both lit shaders: the vertex stage's normal against
    Blender's, and gpuanim-check's normals of the same bundle."""
    bundle = lit.bake(asset)
    report = check_bundle(bundle)
    assert report.manifest.normals == "oct24" and report.passed, [c.normals.max_angle for c in report.clips]
    worst = {}
    for reference in lit.reference(asset):
        expected = reference["normals"].astype(np.float64)
        for pipeline in PIPELINES:
            player = Player(bundle, reference["name"], pipeline, "loop" if reference["loop"] else "once",
                            compiler=lit.compiler, lighting="lit")
            assert player.has_normals
            normals = player.run(frame_times(player.clip)).normals[:, 0, 0]
            assert normals.shape == expected.shape
            angle = angle_degrees(normals, expected)
            f, v = np.unravel_index(int(np.argmax(angle)), angle.shape)
            assert angle.max() <= LIMIT_DEGREES, "%s %s %s: %.5f deg at frame %d, vertex %d" % (
                pipeline, asset, reference["name"], angle.max(), f, v)
            worst[pipeline] = max(worst.get(pipeline, 0.0), float(angle.max()))
    measure("lit vertex stage normals of %s at frame times: worst %.5f deg (builtin), %.5f deg (urp); bound %.4f "
            "+ slack %.0e" % (asset, worst["builtin"], worst["urp"], BOUND_DEGREES, NORMAL_SLACK_DEGREES))


@pytest.mark.parametrize("asset", ASSETS)
def test_vertex_stage_normals_between_frames_within_bound_plus_nlerp(lit, asset):
    """A bundle of every other frame, played at the skipped frames' times: the vertex stage nlerps
    the two baked frames' normals; it stays within the bound plus the data's own nlerp error at
    each vertex (Blender's normal against the normalized mean of its neighbours)."""
    bundle = lit.bake(asset, every_other=True)
    worst_error = worst_nlerp = 0.0
    nlerps = []
    for reference in lit.reference(asset):
        half = half_rate(reference)
        full = half["full_normals"].astype(np.float64)
        odd = np.arange(1, len(full), 2)
        blend = full[odd - 1] + full[odd + 1]
        nlerp = angle_degrees(blend, full[odd])  # (skipped frames, vertices)
        for pipeline in PIPELINES:
            player = Player(bundle, half["name"], pipeline, "once", compiler=lit.compiler, lighting="lit")
            normals = player.run(odd * half["step"]).normals[:, 0, 0]
            angle = angle_degrees(normals, full[odd])
            excess = angle - (LIMIT_DEGREES + nlerp)
            f, v = np.unravel_index(int(np.argmax(excess)), excess.shape)
            assert excess.max() <= 0.0, "%s %s %s, skipped frame %d, vertex %d: %.5f deg > %.5f + %.5f" % (
                pipeline, asset, half["name"], odd[f], v, angle[f, v], LIMIT_DEGREES, nlerp[f, v])
            worst_error = max(worst_error, float(angle.max()))
        worst_nlerp = max(worst_nlerp, float(nlerp.max()))
        nlerps.append(nlerp.ravel())
    nlerps = np.concatenate(nlerps)
    measure("lit vertex stage normals of %s between frames: worst %.4f deg; the data's own nlerp error up to %.4f deg, "
            "99.9 %% of vertex-frames within %.4f deg (each vertex is held to %.4f deg + its own)"
            % (asset, worst_error, worst_nlerp, np.quantile(nlerps, 0.999), LIMIT_DEGREES))


@needs_unity
@pytest.mark.parametrize("library", ["builtin-2019.4.1/glcore", "urp-10.10.1/vulkan", "urp-17.2.0/gles3"])
def test_vertex_stage_normals_through_unitys_libraries(lit, library):
    """The same bound through Unity's own TransformObjectToWorldNormal / UnityObjectToWorldNormal."""
    bundle = lit.bake("Fox")
    pipeline = unitylib.library_target(library).pipeline
    for reference in lit.reference("Fox"):
        player = Player(bundle, reference["name"], pipeline, "loop" if reference["loop"] else "once",
                        compiler=lit.compiler, library=library, lighting="lit")
        normals = player.run(frame_times(player.clip)).normals[:, 0, 0]
        assert angle_degrees(normals, reference["normals"]).max() <= LIMIT_DEGREES, (library, reference["name"])


def test_vertex_stage_normals_follow_the_object_matrix(lit):
    """normalWS is the world normal: with a rotated, non-uniformly scaled object it is the inverse
    transpose of the object matrix applied to the object-space normal, normalized."""
    bundle = lit.bake("greenman")
    player = Player(bundle, "1_idle", "urp", "loop", compiler=lit.compiler, lighting="lit")
    c, s = math.cos(0.7), math.sin(0.7)
    matrix = np.array([[c * 2.0, 0, s, 1.0], [0, 0.5, 0, 2.0], [-s * 2.0, 0, c, 3.0], [0, 0, 0, 1]])
    here = player.run([0.4]).normals[0, 0, 0]
    placed = player.run([0.4], instances=[Instance(object_to_world=matrix)]).normals[0, 0, 0]
    expected = here @ np.linalg.inv(matrix[:3, :3])
    expected /= np.linalg.norm(expected, axis=-1, keepdims=True)
    assert angle_degrees(placed, expected).max() <= 1e-3
    assert angle_degrees(placed, here).max() > 10.0


def test_a_bundle_without_normals_gives_zero_normals(tmp_path):
    """_HasAnimNormals is 0 for a bundle baked without normals: the vertex stage's normal is (0, 0, 0)
    (the passes then light the triangle's own normal)."""
    clips = load_clips(TESTDATA / "SimpleSkin")
    entries = write_frames(TESTDATA / "SimpleSkin", tmp_path, clips)
    out = tmp_path / "bundle"
    assert run_bake(write_job(tmp_path, "SimpleSkin", entries), out).returncode == 0
    with Compiler() as compiler:
        player = Player(out, "Anim_0", "builtin", "loop", compiler=compiler, lighting="lit")
        assert not player.has_normals
        assert np.abs(player.run([0.0, 1.0]).normals).max() == 0.0


# --- The forward passes' lighting against numpy ---------------------------------------------------

LIGHTS = Lights(direction=(0.6, 0.7, 0.3), colour=(1.0, 0.9, 0.8),
                # The ambient probe, in Unity's packing (SHAr/g/b: L1 xyz and L0 w; SHBr/g/b and SHC: L2),
                # positive over the sphere so neither the stand-ins' nor URP's clamp at 0 acts.
                sh=[(0.05, 0.1, -0.03, 0.3), (0.02, 0.08, 0.01, 0.25), (-0.04, 0.05, 0.02, 0.35),
                    (0.01, -0.02, 0.03, 0.01), (0.02, 0.01, -0.01, 0.02), (-0.01, 0.02, 0.01, 0.015),
                    (0.02, -0.01, 0.03, 0.0)])
ALBEDO = (0.8, 0.6, 0.4, 1.0)
IMAGE = (160, 160)
RENDER_TARGETS = [("builtin", None), ("urp", None),
                  pytest.param("builtin", "builtin-2019.4.1/glcore", marks=needs_unity),
                  pytest.param("urp", "urp-7.7.1/gles3", marks=needs_unity),
                  pytest.param("urp", "urp-10.10.1/gles3", marks=needs_unity),
                  pytest.param("urp", "urp-12.1.0/gles3", marks=needs_unity),
                  pytest.param("urp", "urp-17.2.0/gles3", marks=needs_unity),
                  pytest.param("urp", "urp-17.2.0/vulkan", marks=needs_unity)]


def ambient(normals: np.ndarray, sh) -> np.ndarray:
    """(n, 3) RGB of the probe for unit normals (n, 3): ShadeSH9 / SampleSH9's L0 + L1 + L2."""
    sh = np.asarray(sh, np.float64)
    n4 = np.concatenate([normals, np.ones((len(normals), 1))], axis=1)
    quadratic = n4[:, [0, 1, 2, 2]] * n4[:, [1, 2, 2, 0]]
    return np.maximum(n4 @ sh[:3].T + quadratic @ sh[3:6].T
                      + sh[6, :3] * (normals[:, :1] ** 2 - normals[:, 1:2] ** 2), 0.0)


def lighting(normals: np.ndarray) -> np.ndarray:
    """The lighting model both forward passes run here, in float64: albedo x (light colour x
    max(0, N.L) + probe(N)). Built-in: _LightColor0 x Lambert x attenuation 1 + ShadeSH9 (no vertex
    lights); URP: the main light's LightingLambert (distance and shadow attenuation 1) + SampleSH
    (bakedGI), no specular (no _SPECGLOSSMAP / _SPECULAR_COLOR), no emission."""
    direction = np.asarray(LIGHTS.direction, np.float64)
    direction /= np.linalg.norm(direction)
    diffuse = np.asarray(LIGHTS.colour) * np.maximum(normals @ direction, 0.0)[:, None]
    return np.asarray(ALBEDO[:3]) * (diffuse + ambient(normals, LIGHTS.sh))


def interpolated(rendering, faces, normals):
    """The pixels' normals: per-vertex ``normals`` blended with the rasterizer's weights, normalized."""
    covered = rendering.triangle >= 0
    corners = faces[rendering.triangle[covered]]
    blended = (rendering.barycentric[covered][..., None] * normals[corners]).sum(axis=1)
    return blended / np.linalg.norm(blended, axis=-1, keepdims=True), blended


def side_view(manifest):
    """An orthographic view from +x of the model's bounds: z across, y up, x into the depth."""
    low, high = np.array(manifest.bounds_min), np.array(manifest.bounds_max)
    centre, half = (low + high) / 2, (high - low).max() / 2 * 1.05
    return np.array([[0, 0, 1 / half, -centre[2] / half], [0, 1 / half, 0, -centre[1] / half],
                     [-1 / half, 0, 0, centre[0] / half], [0, 0, 0, 1]])


@pytest.mark.parametrize("pipeline, library", RENDER_TARGETS)
def test_lit_forward_pass_equals_numpy_lighting_model(lit, pipeline, library):
    """Fox Run at frame 12, 160 x 160: every covered pixel of the lit forward pass against numpy.

    From the decoded normals (the oct24 texels, decoded by gpuanim.normals): float tolerance.
    From Blender's normals: the lighting moves by at most albedo x (light colour + the probe's
    gradient) x the normal's angle, which is at most the oct24 bound divided by the length of the
    pixel's blend of unit normals; plus the float tolerance."""
    bundle = lit.bake("Fox")
    reference = next(c for c in lit.reference("Fox") if c["name"] == "Run")
    faces = np.asarray(reference["faces"], np.int64)
    player = Player(bundle, "Run", pipeline, "loop", compiler=lit.compiler, library=library, lighting="lit")
    assert player.library.name == (library or "stand-in")
    m, clip = player.manifest, player.clip
    frame = 12
    rendering = player.render(float(frame_times(clip)[frame]), faces, IMAGE, side_view(m), LIGHTS, ALBEDO,
                              uv=None)
    if library is not None and pipeline == "urp":
        assert "UnityPerDraw" in player.fragment_glsl, "the fragment stage is not URP's own"
    covered = rendering.triangle >= 0
    colour = rendering.color[covered]
    assert covered.sum() > 1500, "too little of the model is in the picture"
    # The pass writes alpha 1 exactly where the triangles are, and nothing elsewhere.
    assert (colour[:, 3] == 1.0).all() and np.abs(rendering.color[~covered]).max() == 0.0
    decoded = decode(clip_normal_texels(m, player.normal_map, clip, slice(frame, frame + 1)))[0]
    got = colour[:, :3].astype(np.float64)
    from_decoded = np.abs(got - lighting(interpolated(rendering, faces, decoded)[0])).max()
    truth, blend = interpolated(rendering, faces, reference["normals"][frame].astype(np.float64))
    error = np.abs(got - lighting(truth))
    sh = np.asarray(LIGHTS.sh)
    gradient = np.abs(sh[:3, :3]).sum(axis=1) + 2 * np.abs(sh[3:6]).sum(axis=1) + 2 * np.abs(sh[6, :3])
    angle = math.radians(LIMIT_DEGREES) / np.linalg.norm(blend, axis=-1)
    tolerance = np.asarray(ALBEDO[:3]) * (np.asarray(LIGHTS.colour) + gradient) * angle[:, None] + LIGHT_FLOAT_TOLERANCE
    lit_side = np.asarray(LIGHTS.direction) @ truth.T > 0.2
    assert lit_side.mean() > 0.1 and (~lit_side).mean() > 0.1, "the light should fall on part of the model only"
    assert from_decoded <= LIGHT_FLOAT_TOLERANCE, from_decoded
    assert (error <= tolerance).all(), "max %.3g over its tolerance %.3g" % (
        error.max(), tolerance.flat[int(np.argmax(error - tolerance))])
    # The comparison has teeth: Blender's normals two frames on are far outside the tolerance.
    later = interpolated(rendering, faces, reference["normals"][frame + 2].astype(np.float64))[0]
    assert (np.abs(got - lighting(later)) > tolerance).mean() > 0.05
    measure("lit %s forward pass (%s) vs numpy over %d pixels: max %.2g from the decoded normals (tolerance %.0e), "
            "max %.3g from Blender's normals (tolerance %.3g to %.3g by pixel)" % (
                pipeline, library or "stand-ins", covered.sum(), from_decoded, LIGHT_FLOAT_TOLERANCE, error.max(),
                tolerance.min(), tolerance.max()))
