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


@pytest.mark.parametrize("pipeline, lighting, shader_name", [
    ("builtin", "unlit", "GPUAnimBaker/Unlit"), ("urp", "unlit", "GPUAnimBaker/URP/Unlit"),
    ("builtin", "lit", "GPUAnimBaker/Lit"), ("urp", "lit", "GPUAnimBaker/URP/Lit")])
def test_variant_counts_are_the_manuals(pipeline, lighting, shader_name):
    """The manual states each shader's variant count (Documentation~/shaders.md, Keywords); the
    shaders keep to it, so a new keyword group cannot multiply build times unnoticed."""
    import re
    from gpuanim.shaders import ALL_SHADER_FILES, parse_shader
    shader = parse_shader(ALL_SHADER_FILES[(pipeline, lighting)])
    assert shader.name == shader_name
    per_pass = [(p.name, unity_variants(p)) for p in shader.passes]
    total = sum(n for _, n in per_pass)
    print("%s: %d variants per precision and API (%s)" % (shader_name, total,
          ", ".join("%s %d" % item for item in per_pass)))
    manual = (REPO_ROOT / "Documentation~" / "shaders.md").read_text()
    stated = re.search(r"\| `%s` \| ([\d,]+) " % re.escape(shader_name), manual)
    assert stated, "the manual's Keywords section states no variant count for " + shader_name
    assert total == int(stated.group(1).replace(",", "")), per_pass


# ---------------------------------------------------------------------------------------------
# The lit shaders on llvmpipe: the oct24 decode and the tangent turn of GPUAnimDecode.hlsl against
# the table and numpy, and every lit pass's vertex stage against the unlit shader's.

import json  # noqa: E402

from gpuanim import normals as oct24  # noqa: E402
from gpuanim.play import context  # noqa: E402
from gpuanim.shaders import KeywordGroup, ShaderPass, parse_shader  # noqa: E402
from gpuanim import unitylib  # noqa: E402
from gpuanim.testdata import load_clips, write_frames, write_job  # noqa: E402
from test_real_bundles import BAKE, TESTDATA, run_bake  # noqa: E402

TABLE = REPO_ROOT / "Tools~" / "testcases" / "normal-oct24.json"
# Float32 on llvmpipe against float64 numpy: the decode's normalize and the octahedral fold
# round each component by a few ulps of 1; 2e-6 covers that and nothing larger (one 12-bit
# code step moves a component by about 5e-4).
FLOAT_SLACK = 2e-6
# The angle slack of a float32 decode against the bound (degrees): 2e-6 rad is 1.2e-4 deg.
ANGLE_SLACK = 2e-4


def synthetic(program: str) -> ShaderPass:
    return ShaderPass("Synthetic", program, {"vert": "Vert", "frag": "Frag"},
                      [KeywordGroup("multi_compile_instancing", ["", unitylib.INSTANCING_KEYWORD])], "3.0", False)


FRAMEBUFFERS = []


def transform_feedback(program: str, inputs: dict, count: int):
    """A moderngl program of a GLSL vertex stage, ready to capture ``count`` points with per-vertex
    ``inputs`` {attribute: (count, n) float32}: (program, vertex array, output buffer, [(out, n)],
    floats per point)."""
    import moderngl
    ctx = context()
    glsl = program
    outputs = []
    for line in glsl.splitlines():
        words = line.rstrip(";").split()
        if len(words) == 3 and words[0] == "out" and words[1] in ("float", "vec2", "vec3", "vec4"):
            outputs.append((words[2], {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}[words[1]]))
    prog = ctx.program(vertex_shader=glsl, varyings=[name for name, _ in outputs])
    content = []
    for name, data in inputs.items():
        data = np.ascontiguousarray(data, np.float32).reshape(count, -1)
        attribute = next(a for a in prog if a.endswith(name) and not isinstance(prog[a], moderngl.Uniform))
        content.append((ctx.buffer(data.tobytes()), "%df" % data.shape[1], attribute))
    vao = ctx.vertex_array(prog, content)
    stride = sum(n for _, n in outputs)
    out = ctx.buffer(reserve=count * stride * 4)
    # A bound framebuffer, or transform feedback captures zeros (TOOLCHAIN.md).
    FRAMEBUFFERS.append(ctx.simple_framebuffer((1, 1)))
    FRAMEBUFFERS[-1].use()
    return prog, vao, out, outputs, stride


DECODE_PROGRAM = """
#define GPUANIM_MAP_PARAM(name) Texture2D name
#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimDecode.hlsl"
Texture2D _Normals;
SamplerState sampler_Normals_Point;
float4 _TexelSize;
float _Weight;
struct V { float4 positionCS : SV_POSITION; float3 normal : TEXCOORD0; float3 stored : TEXCOORD1; };
V Vert(float2 uv3 : TEXCOORD2)
{
    GPUAnimFrames frames;
    frames.frame0 = 0.0;
    frames.frame1 = 1.0;
    frames.weight = _Weight;
    V output;
    output.positionCS = float4(0.0, 0.0, 0.0, 1.0);
    // Two frames of one clip: (first row 0, 2 frames, 1 row per frame, not looping).
    output.normal = GPUAnimSampleNormal(_Normals, sampler_Normals_Point, _TexelSize, uv3.x, frames, float4(0.0, 2.0, 1.0, 0.0));
    output.stored = GPUAnimDecodeNormalOct24(_Normals.SampleLevel(sampler_Normals_Point,
        GPUAnimTexelUV(uv3.x, 0.0, 0.0, float4(0.0, 2.0, 1.0, 0.0), _TexelSize), 0.0).rgb);
    return output;
}
float4 Frag() : SV_Target { return 1; }
"""


@pytest.fixture(scope="module")
def lit_compiler(tmp_path_factory):
    from gpuanim.shaders import Compiler
    with Compiler(tmp_path_factory.mktemp("lit-shaders"), shared=SHARED) as c:
        yield c


def test_oct24_decode_in_hlsl_gives_the_tables_normals(lit_compiler):
    """GPUAnimSampleNormal (texel address, point fetch, GPUAnimDecodeNormalOct24) on llvmpipe,
    over an RGB8 map holding every texel of Tools~/testcases/normal-oct24.json: each decodes to the
    checker's numpy decode of its bytes within float slack, and so within the encoding's bound of
    the table's normal; between two frames it is numpy's renormalized blend of the two."""
    import moderngl
    cases = json.loads(TABLE.read_text())["cases"]
    texels = np.array([c["texel"] for c in cases], np.uint8)
    expected_normals = np.array([c["normal"] for c in cases], np.float64)
    count = len(texels)
    # Row 0: the table; row 1 (frame 1): the table reversed.
    rows = np.stack([texels, texels[::-1]])
    glsl = lit_compiler.glsl(lit_compiler.spirv(synthetic(DECODE_PROGRAM), "vert", ("",)), "330", "vert")
    ctx = context()
    ids = np.stack([np.arange(count), np.zeros(count)], 1)
    prog, vao, out, outputs, stride = transform_feedback(glsl, {"uv3": ids}, count)
    texture = ctx.texture((count, 2), 3, np.ascontiguousarray(rows).tobytes(), alignment=1)
    sampler = ctx.sampler(texture=texture, repeat_x=False, repeat_y=False, filter=(moderngl.NEAREST, moderngl.NEAREST))
    sampler.use(0)
    for name in prog:
        if name.startswith("SPIRV_Cross_Combined"):
            prog[name].value = 0
    texel_size = next(n for n in prog if n.endswith("_TexelSize"))
    prog[texel_size].value = (1.0 / count, 0.5, float(count), 2.0)
    weight = next(n for n in prog if n.endswith("_Weight"))
    oracle = oct24.decode(texels)
    for w in (0.0, 0.25, 1.0):
        prog[weight].value = w
        vao.transform(out, mode=moderngl.POINTS, vertices=count)
        assert ctx.error == "GL_NO_ERROR"
        data = np.frombuffer(out.read(), np.float32).reshape(count, stride)
        got = {}
        start = 0
        for name, n in outputs:
            got[name.replace("_entryPointOutput_", "")] = data[:, start:start + n].astype(np.float64)
            start += n
        assert np.abs(got["stored"] - oracle).max() <= FLOAT_SLACK
        assert oct24.angle_degrees(got["stored"], expected_normals).max() <= oct24.BOUND_DEGREES + ANGLE_SLACK
        blend = (1.0 - w) * oracle + w * oracle[::-1]
        length = np.linalg.norm(blend, axis=1, keepdims=True)
        # Opposite normals (a 180-degree turn) keep frame 0's, as the decode documents.
        blend = np.where(length > 1e-6, blend / np.maximum(length, 1e-300), oracle)
        assert np.abs(got["normal"] - blend).max() <= 10 * FLOAT_SLACK, (w, np.abs(got["normal"] - blend).max())
    # The test would see a wrong layout: G's two nibbles swapped decode elsewhere.
    swapped = texels.copy()
    swapped[:, 1] = (texels[:, 1] >> 4) | ((texels[:, 1] & 15) << 4)
    assert oct24.angle_degrees(oct24.decode(swapped), expected_normals).max() > 1.0


TANGENT_PROGRAM = """
#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimDecode.hlsl"
struct V { float4 positionCS : SV_POSITION; float3 tangent : TEXCOORD0; };
V Vert(float3 bindNormal : TEXCOORD0, float3 normal : TEXCOORD1, float3 bindTangent : TEXCOORD2)
{
    V output;
    output.positionCS = float4(0.0, 0.0, 0.0, 1.0);
    output.tangent = GPUAnimRotateTangent(bindNormal, normal, bindTangent);
    return output;
}
float4 Frag() : SV_Target { return 1; }
"""


def shortest_arc(a, b, v):
    """v turned by the rotation that takes unit a to unit b about a x b (numpy, float64)."""
    axis = np.cross(a, b)
    s = np.linalg.norm(axis, axis=1, keepdims=True)
    c = (a * b).sum(1, keepdims=True)
    k = axis / np.maximum(s, 1e-300)
    return v * c + np.cross(k, v) * s + k * (k * v).sum(1, keepdims=True) * (1.0 - c)


def test_rotate_tangent_turns_the_bind_tangent_by_the_normals_shortest_arc(lit_compiler):
    """GPUAnimRotateTangent on llvmpipe: the bind tangent turned by the shortest rotation from the
    bind normal to the animated one (numpy's Rodrigues), unit and orthogonal to the animated normal;
    a half turn (opposite normals) and a tangent along the normal still give a unit orthogonal
    tangent."""
    import moderngl
    rng = np.random.default_rng(14)
    count = 4096
    unit = lambda v: v / np.linalg.norm(v, axis=1, keepdims=True)
    bind_normal = unit(rng.normal(size=(count, 3)))
    normal = unit(rng.normal(size=(count, 3)))
    bind_tangent = unit(np.cross(bind_normal, rng.normal(size=(count, 3))))
    # Edge cases: no turn; a half turn; a tangent along the animated normal after the turn.
    normal[0] = bind_normal[0]
    normal[1] = -bind_normal[1]
    glsl = lit_compiler.glsl(lit_compiler.spirv(synthetic(TANGENT_PROGRAM), "vert", ("",)), "330", "vert")
    prog, vao, out, outputs, stride = transform_feedback(
        glsl, {"bindNormal": bind_normal, "normal": normal, "bindTangent": bind_tangent}, count)
    vao.transform(out, mode=moderngl.POINTS, vertices=count)
    assert context().error == "GL_NO_ERROR"
    got = np.frombuffer(out.read(), np.float32).reshape(count, stride)[:, :3].astype(np.float64)
    assert np.abs(np.linalg.norm(got, axis=1) - 1.0).max() < 1e-5
    assert np.abs((got * normal).sum(1)).max() < 1e-5
    np.testing.assert_allclose(got[0], bind_tangent[0], atol=1e-6)
    regular = (bind_normal * normal).sum(1) > -0.99
    regular[:2] = False
    expected = shortest_arc(bind_normal, normal, bind_tangent)
    assert np.abs(got[regular] - expected[regular]).max() < 1e-4
    # Not a projection: a projected bind tangent differs from the turned one where the normal turns far.
    projected = unit(bind_tangent - normal * (bind_tangent * normal).sum(1, keepdims=True))
    assert np.abs(projected[regular] - expected[regular]).max() > 0.5


@pytest.fixture(scope="module")
def lit_fox(tmp_path_factory):
    """Fox baked with normals (oct24), rgb24: the bundle and Blender's normals per clip."""
    if not TESTDATA.is_dir() or not BAKE.is_file():
        pytest.skip("no real test data (../shared/testdata) or no gpuanim-bake")
    root = tmp_path_factory.mktemp("lit-fox")
    clips = load_clips(TESTDATA / "Fox", normals=True)
    entries = write_frames(TESTDATA / "Fox", root, clips, normals=True)
    job = write_job(root, "Fox", entries, "rgb24", "atlas", normals=True)
    out = root / "bundles" / "Fox-rgb24-normals"
    result = run_bake(job, out)
    assert result.returncode == 0, result.stderr
    return out, {c["name"]: c for c in clips}


class LitPlayer(Player):
    """gpuanim.play's Player on a pass of a lit shader (``lighting="lit"``), with uniform ``values``
    that win over those its run sets (the shadow biases, the light): set at once and on every run."""

    def __init__(self, bundle, clip, pipeline, pass_name, compiler, library=None, values=None):
        self.values = dict(values or {})
        super().__init__(bundle, clip, pipeline, "loop", pass_name=pass_name, compiler=compiler, library=library,
                         lighting="lit")
        assert self.has_normals, "the bundle has no normal stream"
        for name, value in self.values.items():
            self.set(name, value)

    def set(self, name, value):
        super().set(name, self.values.get(name, value))


# Each lit pass and the unlit pass that draws the same pose: (pipeline, lit pass, unlit pass).
LIT_PASSES = [("builtin", "URPFallback", "URPFallback"), ("builtin", "ForwardBase", "Unlit"),
              ("builtin", "ForwardAdd", "Unlit"), ("builtin", "ShadowCaster", "ShadowCaster"),
              ("urp", "ForwardLit", "Unlit"), ("urp", "ShadowCaster", "ShadowCaster"), ("urp", "DepthOnly", "DepthOnly"),
              ("urp", "DepthNormals", "DepthNormals"), ("urp", "DepthNormalsOnly", "DepthNormalsOnly"),
              ("urp", "MotionVectors", "MotionVectors")]
# Unity's libraries for each pipeline: one per API convention.
LIT_LIBRARIES = {"builtin": ["builtin-2019.4.1/glcore"], "urp": ["urp-10.10.1/gles3", "urp-17.2.0/vulkan"]}


def lit_cases():
    for pipeline, lit, unlit in LIT_PASSES:
        yield pytest.param(pipeline, lit, unlit, None, id="%s-%s-stand-in" % (pipeline, lit))
        for library in LIT_LIBRARIES[pipeline]:
            if lit == "DepthNormals" and library.startswith("urp-17"):
                continue  # draws nothing from URP 12 on (test_urp12_draws_no_depth_normals_pass)
            yield pytest.param(pipeline, lit, unlit, library, marks=needs_unity, id="%s-%s-%s" % (pipeline, lit, library))


def test_every_lit_pass_is_covered():
    from gpuanim.shaders import LIT_SHADER_FILES
    for pipeline, path in LIT_SHADER_FILES.items():
        assert {p.name for p in parse_shader(path).passes} == {lit for pipe, lit, _ in LIT_PASSES if pipe == pipeline}


@pytest.mark.parametrize("pipeline, lit, unlit, library", list(lit_cases()))
def test_every_lit_pass_animates_as_the_unlit_pass(lit_fox, bundles, pipeline, lit, unlit, library):
    """Each pass of the lit shaders, the shadow caster included, on llvmpipe: the same positions as
    the unlit shader's pass for the same inputs (bundle, time, matrices; zero shadow bias), at a
    pose away from frame 0; every vertex output the unlit pass also has agrees; the forward passes
    carry the animated normal in world space, Blender's normal within the oct24 bound."""
    bundle, clips = lit_fox
    compiler = bundles.compiler
    t = 0.37
    plain = Player(bundle, "Walk", pipeline, "loop", pass_name=unlit, compiler=compiler, library=library).run([t])
    player = LitPlayer(bundle, "Walk", pipeline, lit, compiler, library=library)
    got = player.run([t])
    size = np.abs(player.manifest.bounds_max).max()
    tight = 1e-5 * size
    assert np.abs(got.positions - plain.positions).max() <= tight
    for name, values in plain.outputs.items():
        if name in got.outputs and name in ("positionWS", "positionCSNoJitter", "previousPositionCSNoJitter"):
            assert np.abs(got.outputs[name] - values).max() <= tight, name
    np.testing.assert_array_equal(got.alpha, plain.alpha)
    still = player.run([0.0]).positions
    assert np.abs(got.positions - still).max() > 1.0, "the pass does not animate"
    if "normalWS" in got.outputs:
        clip = player.clip
        times = frame_times(clip)[::9]
        frames = np.arange(clip.frames)[::9]
        normal = player.run(times).outputs["normalWS"][:, 0, 0].astype(np.float64)
        expected = clips["Walk"]["normals"][frames]
        angle = oct24.angle_degrees(normal, expected)
        assert angle.max() <= oct24.BOUND_DEGREES + ANGLE_SLACK, angle.max()
        assert np.abs(np.linalg.norm(normal, axis=-1) - 1.0).max() < 1e-4


@pytest.mark.parametrize("pipeline, library", [("urp", None), ("builtin", None),
                                               pytest.param("urp", "urp-10.10.1/gles3", marks=needs_unity),
                                               pytest.param("urp", "urp-17.2.0/vulkan", marks=needs_unity),
                                               pytest.param("builtin", "builtin-2019.4.1/glcore", marks=needs_unity)])
def test_lit_shadow_casters_offset_along_the_animated_normal(lit_fox, bundles, pipeline, library):
    """The normal bias moves each animated vertex along its animated normal, as the pipeline's own
    helper computes it (URP's ApplyShadowBias: n x (1 - saturate(n.l)) x _ShadowBias.y; the Built-in
    TRANSFER_SHADOW_CASTER_NORMALOFFSET: -n x unity_LightShadowBias.z x sin(n, l)); without baked
    normals (_HasAnimNormals 0) there is no offset, as in the unlit shader."""
    bundle, _ = lit_fox
    compiler = bundles.compiler
    t, bias = 0.37, 0.75
    light = np.array([0.0, 0.6, 0.8])
    if pipeline == "urp":
        values = {"_ShadowBias": (0.0, bias, 1.0, 0.0), "_LightDirection": tuple(light)}
    else:
        values = {"unity_LightShadowBias": (0.0, 0.0, bias, 0.0), "_WorldSpaceLightPos0": tuple(light) + (0.0,)}
    forward = LitPlayer(bundle, "Walk", pipeline, "ForwardLit" if pipeline == "urp" else "ForwardBase", compiler,
                        library=library).run([t])
    normal = forward.outputs["normalWS"][0, 0, 0].astype(np.float64)
    unbiased = LitPlayer(bundle, "Walk", pipeline, "ShadowCaster", compiler, library=library).run([t]).positions[0, 0, 0]
    biased = LitPlayer(bundle, "Walk", pipeline, "ShadowCaster", compiler, library=library, values=values).run([t]).positions[0, 0, 0]
    cos = normal @ light
    if pipeline == "urp":
        offset = normal * ((1.0 - np.clip(cos, 0.0, 1.0)) * bias)[:, None]
    else:
        offset = -normal * (bias * np.sqrt(np.maximum(1.0 - cos * cos, 0.0)))[:, None]
    # x and y (z may be clamped to the near plane in both).
    moved = biased - unbiased
    assert np.abs(moved[:, :2] - offset[:, :2]).max() < 2e-4
    assert np.abs(offset).max() > 0.5 * bias
    flat = LitPlayer(bundle, "Walk", pipeline, "ShadowCaster", compiler, library=library,
                     values=dict(values, _HasAnimNormals=0.0)).run([t]).positions[0, 0, 0]
    assert np.abs(flat[:, :2] - unbiased[:, :2]).max() <= 1e-5 * np.abs(forward.positions).max()
