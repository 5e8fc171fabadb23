"""Passes and precision as Unity runs them, on llvmpipe against real bundles: the MotionVectors
pass decodes the animation at this frame's and the previous frame's clock; DepthNormals and
DepthNormalsOnly draw the animated pose; the maps' full-precision declarations keep rgb24x2
within its bound where a mobile GPU's half-precision fetch would not."""
import numpy as np
import pytest

from gpuanim.decode import quantization_bound
from gpuanim.play import Player, default_precision_maps, round_fetches_to_half
from test_play import REAL, SHARED, allowance, bundles, frame_times, needs_unity, walk  # noqa: F401 (fixtures)
from test_real_bundles import REPO_ROOT

SHADERS = REPO_ROOT / "Shaders"
MOTION_LIBRARIES = [None] + [pytest.param(n, marks=needs_unity) for n in
                             ("urp-10.10.1/gles3", "urp-12.1.0/vulkan", "urp-17.2.0/gles3", "urp-17.2.0/vulkan")]


@pytest.mark.parametrize("library", MOTION_LIBRARIES)
def test_motion_vectors_decode_the_pose_at_both_clock_times(bundles, library):
    """At frame k's time with the previous clock at frame k - 1's, the pass's non-jittered
    position is frame k and its previous position frame k - 1, within the decode bound: the
    vertex animation is in the motion vectors, not only the object's motion."""
    reference = next(r for r in bundles.reference("Fox") if r["name"] == "Run")
    bundle = bundles.bake("Fox", "rgb24x2")
    player = Player(bundle, "Run", "urp", "loop", pass_name="MotionVectors", compiler=bundles.compiler, library=library)
    m, clip = player.manifest, player.clip
    times = frame_times(clip)
    k = np.arange(1, clip.frames, 7)
    result = player.run(times[k], previous_times=times[k - 1])
    now = result.outputs["positionCSNoJitter"][:, 0, 0]
    before = result.outputs["previousPositionCSNoJitter"][:, 0, 0]
    for got, frames in ((now, k), (before, k - 1)):
        expected = reference["positions"][frames].astype(np.float64)
        error = np.abs(got[..., :3] / got[..., 3:4] - expected)
        assert (error <= quantization_bound(m, expected) + allowance(m)).all(), error.max()
    moved = np.abs(now[..., :3] - before[..., :3]).max()
    assert moved > 1.0, "frames k and k - 1 are apart, so the motion vectors are not zero"
    # The jittered position (here the same matrices) is the same pose.
    np.testing.assert_allclose(result.positions[:, 0, 0], now[..., :3] / now[..., 3:4], atol=1e-4)
    # With no clock step there is no vertex motion.
    still = player.run(times[k]).outputs
    assert np.abs(still["positionCSNoJitter"] - still["previousPositionCSNoJitter"]).max() == 0.0


@needs_unity
def test_motion_vectors_follow_the_previous_object_matrix(bundles, walk):
    """URP 12+: the previous position goes through unity_MatrixPreviousM (instanced:
    unity_PrevObjectToWorldArray), the current one through unity_ObjectToWorld."""
    player = Player(walk[0], "Walk", "urp", "loop", pass_name="MotionVectors", compiler=bundles.compiler,
                    library="urp-12.1.0/gles3")
    assert "unity_MatrixPreviousM" in player.glsl
    plain = Player(walk[0], "Walk", "urp", "loop", pass_name="MotionVectors", compiler=bundles.compiler,
                   library="urp-10.10.1/gles3")
    assert "unity_MatrixPreviousM" not in plain.glsl, "URP 10 has no previous object matrix"


@pytest.mark.parametrize("pass_name, library", [
    ("DepthNormals", None), ("DepthNormalsOnly", None),
    pytest.param("DepthNormals", "urp-10.10.1/vulkan", marks=needs_unity),
    pytest.param("DepthNormalsOnly", "urp-12.1.0/gles3", marks=needs_unity),
    pytest.param("DepthNormalsOnly", "urp-17.2.0/vulkan", marks=needs_unity)])
def test_depth_normals_passes_draw_the_animated_pose(bundles, walk, pass_name, library):
    forward = Player(walk[0], "Walk", "urp", "loop", compiler=bundles.compiler, library=library).run([0.37])
    depth = Player(walk[0], "Walk", "urp", "loop", pass_name=pass_name, compiler=bundles.compiler,
                   library=library).run([0.37])
    tight = 1e-5 * np.abs(walk[1].manifest.bounds_max).max()
    assert np.abs(forward.positions - depth.positions).max() <= tight
    np.testing.assert_allclose(depth.outputs["positionWS"], forward.positions, atol=tight)


@needs_unity
@pytest.mark.parametrize("library", ["urp-12.1.0/gles3", "urp-17.2.0/vulkan"])
def test_urp12_draws_no_depth_normals_pass(bundles, walk, library):
    """URP 12+ draws DepthNormals and DepthNormalsOnly in one prepass: the first collapses every
    vertex to one point there (no triangle has area), so the objects are drawn once."""
    result = Player(walk[0], "Walk", "urp", "loop", pass_name="DepthNormals", compiler=bundles.compiler,
                    library=library).run([0.37])
    assert np.abs(result.positions).max() == 0.0


def test_package_maps_are_declared_at_full_precision():
    """A mobile GPU samples a texture declared at default precision (sampler2D, TEXTURE2D) at
    half precision; the package declares its maps TEXTURE2D_FLOAT / Texture2D_float."""
    for source in ("GPUAnimUnlitURPInput.hlsl", "GPUAnimUnlitBuiltin.cginc"):
        assert default_precision_maps((SHADERS / source).read_text()) == [], source
    old = "sampler2D _MainTex;\nsampler2D _AnimMap;\nsampler2D _AnimMapLow;\n"
    assert default_precision_maps(old) == ["_AnimMap", "_AnimMapLow"]
    assert default_precision_maps("TEXTURE2D(_AnimMap);\nTEXTURE2D_FLOAT(_AnimMapLow);") == ["_AnimMap"]


def test_half_rounding_of_fetches_is_fp16():
    glsl = "uniform sampler2D _AnimMap;\nvoid main()\n{\n    x = textureLod(_AnimMap, uv, 0.0);\n}\n"
    rounded = round_fetches_to_half(glsl, ["_AnimMap"])
    assert "gpuanimHalfFetch(_AnimMap," in rounded and rounded.index("gpuanimHalf(") < rounded.index("void main()")


@pytest.mark.parametrize("pipeline, library", [
    ("urp", None), ("builtin", None),
    pytest.param("urp", "urp-10.10.1/gles3", marks=needs_unity),
    pytest.param("builtin", "builtin-2019.4.1/glcore", marks=needs_unity)])
def test_full_precision_maps_keep_rgb24x2_within_its_bound_on_mobile(bundles, pipeline, library):
    """Emulating a mobile GPU (fetches from default-precision maps rounded to fp16): with the
    package's declarations no fetch is rounded, and rgb24x2 decodes within 0.5 x extent / 65535;
    declared as plain samplers (what the maps were before), the rounded fetches break that
    bound many times over."""
    reference = next(r for r in bundles.reference("Fox") if r["name"] == "Survey")
    bundle = bundles.bake("Fox", "rgb24x2")
    source = (SHADERS / ("GPUAnimUnlitURPInput.hlsl" if pipeline == "urp" else "GPUAnimUnlitBuiltin.cginc")).read_text()
    mobile = default_precision_maps(source)
    results = {}
    for name, half in (("package", mobile), ("sampler2D", ["_AnimMap", "_AnimMapLow"])):
        player = Player(bundle, "Survey", pipeline, "loop", compiler=bundles.compiler, library=library,
                        hardware_blend=False, half_fetch=half)
        m, clip = player.manifest, player.clip
        got = player.run(frame_times(clip)).positions[:, 0, 0]
        expected = reference["positions"].astype(np.float64)
        results[name] = np.abs(got - expected) / (quantization_bound(m, expected) + allowance(m))
    assert results["package"].max() <= 1.0
    assert results["sampler2D"].max() > 8.0, results["sampler2D"].max()


def unity_variants(shader_pass) -> int:
    """Variants Unity compiles for one pass, per precision mode and graphics API: every
    multi_compile group multiplies (engine ones included), shader_feature groups count one
    option (a material has one precision)."""
    count = 1
    for group in shader_pass.groups:
        if not group.pragma.startswith("shader_feature"):
            count *= len(group.options)
    return count


@pytest.mark.parametrize("pipeline, shader_name", [("builtin", "GPUAnimBaker/Unlit"), ("urp", "GPUAnimBaker/URP/Unlit")])
def test_variant_counts_are_the_manuals(pipeline, shader_name):
    """The manual states each shader's variant count (Documentation~/shaders.md, Keywords); the
    shaders keep to it, so a new keyword group cannot multiply build times unnoticed."""
    import re
    from gpuanim.shaders import SHADER_FILES, parse_shader
    shader = parse_shader(SHADER_FILES[pipeline])
    per_pass = [(p.name, unity_variants(p)) for p in shader.passes]
    total = sum(n for _, n in per_pass)
    print("%s: %d variants per precision and API (%s)" % (shader_name, total,
          ", ".join("%s %d" % item for item in per_pass)))
    manual = (REPO_ROOT / "Documentation~" / "shaders.md").read_text()
    stated = re.search(r"\| `%s` \| (\d+) " % re.escape(shader_name), manual)
    assert stated, "the manual's Keywords section states no variant count for " + shader_name
    assert total == int(stated.group(1)), per_pass
