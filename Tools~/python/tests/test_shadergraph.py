"""The Shader Graph custom function (Shaders/ShaderGraph/GPUAnimShaderGraph.hlsl) on llvmpipe: compiled
inside wrappers that reproduce what Shader Graph generates around the GPUAnimVertex sub graph for each
texture convention (`shadergraph_wrappers`), against Unity's own URP, Core and Shader Graph libraries,
it gives the same positions, alpha and normals as the hand-written URP shaders for the same inputs:
every map precision, play mode and node precision (_float, _half), instanced or not."""
import numpy as np
import pytest

from gpuanim import normals as oct24
from gpuanim.play import Afterimage, Instance, Player
from shadergraph_wrappers import CONVENTIONS, LIBRARIES, program, wrapper_pass
from test_play import PRECISIONS, bundles, needs_unity  # noqa: F401 (fixtures)
from test_shader_passes import lit_fox  # noqa: F401 (fixture)

pytestmark = needs_unity

MODES = ["loop", "once", "pingpong"]
TIMES = [0.0, 0.37, 1.1, 2.95]
# Three instances apart in time and speed: instanced variants read them from the instancing buffer.
INSTANCES = [Instance(), Instance(offset=0.23, speed=1.3), Instance(start=0.4, offset=0.5, speed=0.7)]


def play(bundle, compiler, library, mode="loop", shader_pass=None, instancing=True, display="normal",
         afterimage=Afterimage(), times=TIMES, lighting="unlit"):
    player = Player(bundle, "Walk", "urp", mode, display=display, compiler=compiler, library=library,
                    instancing=instancing, shader_pass=shader_pass, lighting=lighting)
    return player, player.run(times, afterimage=afterimage, instances=INSTANCES if instancing else INSTANCES[:1])


def assert_same_as_hand_written(bundle, compiler, convention, library, mode, precision="float", instancing=True,
                                display="normal", afterimage=Afterimage()):
    graph, got = play(bundle, compiler, library, mode, wrapper_pass(convention, library, precision), instancing,
                      display, afterimage)
    _, expected = play(bundle, compiler, library, mode, None, instancing, display, afterimage)
    size = np.abs(graph.manifest.bounds_max).max()
    assert np.abs(got.positions - expected.positions).max() <= 1e-5 * size
    np.testing.assert_allclose(got.alpha, expected.alpha, atol=1e-6)
    assert np.abs(got.positions[1] - got.positions[2]).max() > 1.0, "the wrapper does not animate"
    if instancing:
        assert np.abs(got.positions[1, 0] - got.positions[1, 1]).max() > 1.0, "the instances play alike"
    return graph


@pytest.mark.parametrize("convention", CONVENTIONS)
@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("precision", PRECISIONS)
def test_every_precision_and_play_mode_decodes_as_the_urp_shader(bundles, convention, mode, precision):
    """Each convention on its first library, _float and _half nodes, instanced (three instances at
    other times and speeds) and not."""
    bundle = bundles.bake("Fox", precision)
    library = LIBRARIES[convention][0]
    for node_precision in ("float", "half"):
        for instancing in (True, False):
            assert_same_as_hand_written(bundle, bundles.compiler, convention, library, mode, node_precision, instancing)


@pytest.mark.parametrize("convention, library", [(c, l) for c in CONVENTIONS for l in LIBRARIES[c][1:]])
def test_every_library_version_decodes_as_the_urp_shader(bundles, convention, library):
    """The other URP / Shader Graph versions of each convention, rgb24x2 (the precision with two maps)."""
    bundle = bundles.bake("Fox", "rgb24x2")
    for precision in ("float", "half"):
        assert_same_as_hand_written(bundle, bundles.compiler, convention, library, "loop", precision)


@pytest.mark.parametrize("convention", CONVENTIONS)
@pytest.mark.parametrize("display", ["trail-skip-drift", "motion-blur"])
def test_afterimage_copies_decode_as_the_urp_shader(bundles, convention, display):
    bundle = bundles.bake("Fox", "rgb24")
    afterimage = Afterimage(copies=4, fade_step=0.2, anim_step=0.1, offset_step=(0.0, 0.0, 3.0))
    assert_same_as_hand_written(bundle, bundles.compiler, convention, LIBRARIES[convention][0], "loop",
                                display=display, afterimage=afterimage)


@pytest.mark.parametrize("convention", CONVENTIONS)
def test_baked_normals_come_out_as_the_urp_lit_shaders(lit_fox, bundles, convention):
    """With a normal stream (_HasAnimNormals 1) the node's Normal is the lit shader's animated normal:
    the same world normal as GPUAnimBaker/URP/Lit's ForwardLit pass, Blender's within the oct24 bound."""
    bundle, clips = lit_fox
    library = LIBRARIES[convention][0]
    graph, got = play(bundle, bundles.compiler, library, shader_pass=wrapper_pass(convention, library))
    lit = Player(bundle, "Walk", "urp", "loop", pass_name="ForwardLit", compiler=bundles.compiler, library=library,
                 instancing=True, lighting="lit")
    assert graph.has_normals
    expected = lit.run(TIMES, instances=INSTANCES).normals
    assert np.abs(got.normals - expected).max() <= 1e-5
    frame = graph.clip.frames // 3
    t = frame * graph.clip.length / graph.clip.frames
    normal = graph.run([t]).normals[0, 0, 0].astype(np.float64)
    assert oct24.angle_degrees(normal, clips["Walk"]["normals"][frame]).max() <= oct24.BOUND_DEGREES + 1e-4


def test_without_baked_normals_the_mesh_normal_passes_through(bundles):
    """_HasAnimNormals 0 (a bake without normals): Normal is the mesh's own (bind-pose) normal, which the
    harness feeds as GL's default attribute (0, 0, 0), so it reads back as zero, not as a decoded map."""
    bundle = bundles.bake("Fox", "rgb24")
    graph, got = play(bundle, bundles.compiler, LIBRARIES["sg10-bare"][0], shader_pass=wrapper_pass("sg10-bare", LIBRARIES["sg10-bare"][0]))
    assert not graph.has_normals
    assert np.abs(got.normals).max() == 0.0


def test_wrappers_call_the_node_as_each_shader_graph_version_does():
    """The generated call passes what each version passes: Texture2D variables (7), .tex/.samplerstate of
    UnityTexture2D (10+, upgraded "bare" slots), UnityTexture2D itself (a node made in 10+)."""
    sg7 = program("sg7", "urp-7.7.1/gles3")
    assert "GPUAnimShaderGraph_float((_UV_Out_0.xy), _AnimMap, _AnimMapLow, _AnimNormalMap, _CustomFunction_" in sg7
    assert "TEXTURE2D_ARGS(_AnimMap, sampler_AnimMap), _AnimMap_TexelSize" in sg7
    bare = program("sg10-bare", "urp-12.1.0/vulkan", "half")
    assert ("GPUAnimShaderGraph_half((_UV_Out_0.xy), _Property__AnimMap_Out_0.tex, _Property__AnimMapLow_Out_0.tex, "
            "_Property__AnimNormalMap_Out_0.tex, UnityBuildSamplerStateStruct(SamplerState_Linear_Repeat).samplerstate") in bare
    assert "UnityBuildTexture2DStructNoScale(_AnimMap)" in bare
    struct = program("sg10-struct", "urp-17.2.0/gles3")
    assert "GPUAnimShaderGraph_float((_UV_Out_0.xy), _Property__AnimMap_Out_0, _Property__AnimMapLow_Out_0, " in struct
    for text in (sg7, bare, struct):
        assert '#include "Packages/com.gpuanimbaker.baker/Shaders/ShaderGraph/GPUAnimShaderGraph.hlsl"' in text
    with pytest.raises(ValueError, match="no convention"):
        program("sg8", "urp-7.7.1/gles3")


def test_shader_graph_maps_sample_at_default_precision_which_only_rgb24x2_cannot_take(bundles, capsys):
    """Shader Graph declares texture properties TEXTURE2D (the platform's default precision: half on a
    mobile GPU, unless Player Settings' Shader Precision Model is Unified), so every map fetch of the
    node is rounded to fp16 there. Emulated on llvmpipe: rgb24, rgb24-axis and half stay within their
    bound plus an fp16 rounding of the stored value (2^-12 of the map's extent); rgb24x2, whose two
    bytes need 16 bits, breaks its bound many times over (shader-graph.md, Precision)."""
    from gpuanim.decode import quantization_bound
    from gpuanim.play import default_precision_maps
    from test_play import allowance, frame_times
    library = LIBRARIES["sg10-bare"][0]
    wrapper = wrapper_pass("sg10-bare", library)
    half = default_precision_maps(wrapper.program)
    assert half == ["_AnimMap", "_AnimMapLow"]
    reference = next(r for r in bundles.reference("Fox") if r["name"] == "Survey")
    expected = reference["positions"].astype(np.float64)
    ratios = {}
    for precision in PRECISIONS:
        player = Player(bundles.bake("Fox", precision), "Survey", "urp", "loop", compiler=bundles.compiler,
                        library=library, hardware_blend=False, half_fetch=half, shader_pass=wrapper)
        m = player.manifest
        got = player.run(frame_times(player.clip)).positions[:, 0, 0]
        error = np.abs(got - expected)
        bound = quantization_bound(m, expected) + allowance(m)
        fp16 = 0.0 if precision == "half" else 2.0 ** -12 * np.asarray(m.scale, np.float64)
        ratios[precision] = ((error / bound).max(), (error / (bound + fp16)).max())
    with capsys.disabled():
        print("\nShader Graph maps fetched at fp16, worst error / bound, and / (bound + fp16 rounding): "
              + ", ".join("%s %.3g, %.3g" % (p, a, b) for p, (a, b) in ratios.items()))
    assert max(ratios[p][1] for p in ("rgb24", "rgb24-axis", "half")) <= 1.0
    assert ratios["half"][0] <= 1.0
    assert ratios["rgb24x2"][0] > 8.0
