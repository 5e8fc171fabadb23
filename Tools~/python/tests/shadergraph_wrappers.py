"""Shader Graph's code for the GPUAnimVertex sub graph, reproduced as a pass the harness can compile
and play (`gpuanim.play.Player(shader_pass=...)`), for each texture convention of a Custom Function
node (`CONVENTIONS`).

What is reproduced, and from where in Shader Graph's C# sources (com.unity.shadergraph by tag):

- The node call: ``<name>_$precision(<inputs>, <outputs>)`` with `$precision` the node's precision
  (7.7.1 ``Editor/Data/Nodes/Utility/CustomFunctionNode.cs:121``; 10.10.1 ``:157-158``), after an
  ``#include`` of the file by its asset path (7.7.1 ``:155-175``).
- Texture inputs: Shader Graph 7 passes the texture variable itself (a ``Texture2D``); Shader Graph
  10+ passes a ``UnityTexture2D`` (``SlotValueTypeUtil.cs:145``), with ``.tex`` / ``.samplerstate``
  appended for the "bare" slots that every node read from a 7-9 file gets on upgrade
  (``CustomFunctionNode.cs:167-177, 466-479``).
- An unconnected SamplerState input: 7.7.1 a ``<slot variable>_Linear_Repeat`` sampler the node
  declares (``SamplerStateMaterialSlot.cs:24-48``); 10+ ``UnityBuildSamplerStateStruct(
  SamplerState_Linear_Repeat)`` (10.10.1 ``SamplerStateMaterialSlot.cs:35, 53-59``).
- Texture properties: 7.7.1 ``TEXTURE2D(x); SAMPLER(samplerx); float4 x_TexelSize;``
  (``Texture2DShaderProperty.cs:35``) and, as sub graph arguments, ``TEXTURE2D_ARGS(x, samplerx),
  x_TexelSize`` (``SubGraphNode.cs:203``); 10+ the same globals, passed to a sub graph as
  ``UnityBuildTexture2DStructNoScale(x)`` (10.10.1 ``Texture2DShaderProperty.cs:36-61``).
- Keywords: ``#pragma <definition>_local <reference>_<entry> ...`` (7.7.1 ``ShaderKeyword.cs:159-169``).
- The vertex stage: URP's graph passes set up the instance id first, build the vertex description
  inputs (object-space normal and tangent, the mesh's uv2 = TEXCOORD2), call the vertex description
  function and transform its object-space Position; Alpha is the surface description's, which calls
  the same sub graph function (here in the vertex stage too, so the harness can read it).

The libraries are Unity's own (`../shared/unity-srp`): URP's Core.hlsl and ShaderGraphFunctions.hlsl,
which includes Shader Graph's ``ShaderGraphLibrary/Functions.hlsl`` (7.7.1, 10.10.1, 12.1.0), or, for
URP 17 (no Shader Graph copy there), Core's ``Texture.hlsl`` with URP's Core.hlsl.
"""
import tempfile
from pathlib import Path

from gpuanim.shaders import parse_shader

# The sub graph's inputs in order: (reference, HLSL type in the sub graph function).
PROPERTIES = [("_AnimMap", "texture"), ("_AnimMapLow", "texture"), ("_AnimNormalMap", "texture"),
              ("_SamplerParams", "float4"), ("_SamplerScale", "float4"), ("_AnimClip", "float4"),
              ("_AnimLength", "float"), ("_AnimTime", "float4"), ("_AnimFade", "float4"),
              ("_AnimClipFrom", "float4"), ("_AnimTimeFrom", "float4"), ("_CopyCount", "float"),
              ("_FadeStep", "float"), ("_AnimStep", "float"), ("_OffsetStep", "float4"),
              ("_HardwareBlend", "float"), ("_HasAnimNormals", "float")]
TEXTURES = [name for name, kind in PROPERTIES if kind == "texture"]
VALUES = [(name, kind) for name, kind in PROPERTIES if kind != "texture"]

# Custom Function node texture conventions: Shader Graph 7-9 (Texture2D + SamplerState), the
# shipped sub graph as Shader Graph 10+ upgrades it ("bare" Texture2D + SamplerState from
# UnityTexture2D), and a node made in Shader Graph 10+ (UnityTexture2D).
CONVENTIONS = ("sg7", "sg10-bare", "sg10-struct")
# Unity's libraries each convention is compiled against (Shader Graph 7 ships with URP 7).
LIBRARIES = {"sg7": ["urp-7.7.1/gles3", "urp-7.7.1/vulkan"],
             "sg10-bare": ["urp-10.10.1/gles3", "urp-12.1.0/vulkan", "urp-17.2.0/vulkan"],
             "sg10-struct": ["urp-10.10.1/vulkan", "urp-12.1.0/gles3", "urp-17.2.0/gles3"]}

KEYWORDS = """#pragma multi_compile_instancing
#pragma multi_compile_local _PLAY_LOOP _PLAY_ONCE _PLAY_PINGPONG
#pragma multi_compile_local _DISPLAY_NORMAL _DISPLAY_TRAIL _DISPLAY_TRAIL_SKIP _DISPLAY_MOTION_BLUR _DISPLAY_TRAIL_DRIFT _DISPLAY_TRAIL_SKIP_DRIFT
#pragma shader_feature_local _PRECISION_RGB24 _PRECISION_RGB24_AXIS _PRECISION_RGB24X2 _PRECISION_HALF
"""
INCLUDE = '#include "Packages/com.gpuanimbaker.baker/Shaders/ShaderGraph/GPUAnimShaderGraph.hlsl"'
# The custom function's sampler slot variable, as Shader Graph 7 names it (_<node>_<guid>_<slot>).
SG7_SAMPLER = "_CustomFunction_9D2E31A4_MapSampler_4_Linear_Repeat"


def _libraries(convention: str, library: str) -> str:
    """The pass's includes, as URP's graph passes list them: Core, Core's Texture.hlsl (10+), Lighting,
    then ShaderGraphFunctions (which includes Shader Graph's Functions.hlsl; not for URP 17, whose
    Shader Graph library is not in ../shared)."""
    text = '#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"\n'
    if convention != "sg7":
        text += '#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/Texture.hlsl"\n'
    text += '#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Lighting.hlsl"\n'
    if library.startswith("urp-17"):
        return text
    return text + '#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/ShaderGraphFunctions.hlsl"\n'


def _properties(convention: str) -> str:
    """The graph's property declarations (GraphProperties), as the version declares them."""
    members = "".join("    %s %s;\n" % (kind, name) for name, kind in VALUES)
    if convention != "sg7":  # 10+: the texel sizes are per-material values too
        members = "".join("    float4 %s_TexelSize;\n" % t for t in TEXTURES) + members
    text = "CBUFFER_START(UnityPerMaterial)\n" + members + "CBUFFER_END\n"
    for t in TEXTURES:
        text += "TEXTURE2D(%s); SAMPLER(sampler%s);%s\n" % (t, t, " float4 %s_TexelSize;" % t if convention == "sg7" else "")
    text += "SAMPLER(%s);\n" % (SG7_SAMPLER if convention == "sg7" else "SamplerState_Linear_Repeat")
    return text


def _node_call(convention: str, precision: str) -> str:
    """The custom function's call inside the sub graph function (its parameters are the properties)."""
    p = precision
    vector = {"float": p, "float4": p + "4"}
    lines = ["    %s4 _UV_Out_0 = IN.uv2;" % p]
    lines += ["    %s _Property_%s_Out_0 = %s;" % ("UnityTexture2D" if convention != "sg7" else "Texture2D", t, t)
              for t in TEXTURES] if convention != "sg7" else []
    lines += ["    %s _Property_%s_Out_0 = %s;" % (vector[kind], name, name) for name, kind in VALUES]
    lines += ["    %s3 _CustomFunction_Position_19; %s3 _CustomFunction_Normal_20; %s3 _CustomFunction_Tangent_21; %s _CustomFunction_Alpha_22;"
              % (p, p, p, p)]
    if convention == "sg7":
        maps = list(TEXTURES) + [SG7_SAMPLER]
    elif convention == "sg10-bare":
        maps = ["_Property_%s_Out_0.tex" % t for t in TEXTURES] + [
            "UnityBuildSamplerStateStruct(SamplerState_Linear_Repeat).samplerstate"]
    else:
        maps = ["_Property_%s_Out_0" % t for t in TEXTURES]
    values = []
    for name, kind in VALUES:
        value = "_Property_%s_Out_0" % name
        values.append("(%s.xyz)" % value if name == "_OffsetStep" else value)
    arguments = ["(_UV_Out_0.xy)"] + maps + values + ["IN.ObjectSpaceNormal", "IN.ObjectSpaceTangent",
                                                     "_CustomFunction_Position_19", "_CustomFunction_Normal_20",
                                                     "_CustomFunction_Tangent_21", "_CustomFunction_Alpha_22"]
    lines.append("    GPUAnimShaderGraph_%s(%s);" % (p, ", ".join(arguments)))
    lines += ["    Position_1 = _CustomFunction_Position_19;", "    Normal_2 = _CustomFunction_Normal_20;",
              "    Tangent_3 = _CustomFunction_Tangent_21;", "    Alpha_4 = _CustomFunction_Alpha_22;"]
    return "\n".join(lines) + "\n"


def _sub_graph(convention: str, precision: str) -> str:
    """The sub graph function and its bindings struct."""
    p = precision
    params = []
    for name, kind in PROPERTIES:
        if kind == "texture":
            params.append("TEXTURE2D_PARAM(%s, sampler%s), float4 %s_TexelSize" % (name, name, name)
                          if convention == "sg7" else "UnityTexture2D %s" % name)
        else:
            params.append("%s %s" % ({"float": p, "float4": p + "4"}[kind], name))
    bindings = ("struct Bindings_GPUAnimVertex\n{\n    float3 ObjectSpaceNormal;\n    float3 ObjectSpaceTangent;\n"
                "    %s4 uv2;\n};\n" % p)
    header = ("void SG_GPUAnimVertex_%s(%s, Bindings_GPUAnimVertex IN, out %s3 Position_1, out %s3 Normal_2, "
              "out %s3 Tangent_3, out %s Alpha_4)\n" % (p, ", ".join(params), p, p, p, p))
    return bindings + header + "{\n" + _node_call(convention, precision) + "}\n"


def _sub_graph_arguments(convention: str) -> str:
    arguments = []
    for name, kind in PROPERTIES:
        if kind == "texture":
            arguments.append("TEXTURE2D_ARGS(%s, sampler%s), %s_TexelSize" % (name, name, name)
                             if convention == "sg7" else "UnityBuildTexture2DStructNoScale(%s)" % name)
        else:
            arguments.append(name)
    return ", ".join(arguments)


def _stages(convention: str, precision: str) -> str:
    p = precision
    call = "    SG_GPUAnimVertex_%s(%s, bindings, position, normal, tangent, alpha);\n" % (p, _sub_graph_arguments(convention))
    return """struct VertexDescriptionInputs
{
    float3 ObjectSpaceNormal;
    float3 ObjectSpaceTangent;
    float4 uv2;
};

struct VertexDescription
{
    float3 Position;
    float3 Normal;
    float3 Tangent;
    float Alpha;
};

VertexDescription VertexDescriptionFunction(VertexDescriptionInputs IN)
{
    Bindings_GPUAnimVertex bindings;
    bindings.ObjectSpaceNormal = IN.ObjectSpaceNormal;
    bindings.ObjectSpaceTangent = IN.ObjectSpaceTangent;
    bindings.uv2 = IN.uv2;
    %(p)s3 position, normal, tangent;
    %(p)s alpha;
%(call)s    VertexDescription description;
    description.Position = position;
    description.Normal = normal;
    description.Tangent = tangent;
    description.Alpha = alpha;
    return description;
}

struct Attributes
{
    float3 positionOS : POSITION;
    float3 normalOS : NORMAL;
    float4 tangentOS : TANGENT;
    float4 uv2 : TEXCOORD2;
    UNITY_VERTEX_INPUT_INSTANCE_ID
};

struct Varyings
{
    float4 positionCS : SV_POSITION;
    float3 normalWS : TEXCOORD0;
    float alpha : TEXCOORD1;
    UNITY_VERTEX_INPUT_INSTANCE_ID
};

Varyings vert(Attributes input)
{
    Varyings output = (Varyings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_TRANSFER_INSTANCE_ID(input, output);
    VertexDescriptionInputs inputs;
    inputs.ObjectSpaceNormal = input.normalOS;
    inputs.ObjectSpaceTangent = input.tangentOS.xyz;
    inputs.uv2 = input.uv2;
    VertexDescription description = VertexDescriptionFunction(inputs);
    float3 positionWS = TransformObjectToWorld(description.Position);
    output.positionCS = TransformWorldToHClip(positionWS);
    float3 normalWS = TransformObjectToWorldNormal(description.Normal);
    output.normalWS = normalWS;
    output.alpha = description.Alpha;
    return output;
}

half4 frag(Varyings input) : SV_Target
{
    return half4(input.normalWS * 0.5 + 0.5, input.alpha);
}
""" % {"p": p, "call": call}


def program(convention: str, library: str, precision: str = "float") -> str:
    """The HLSL program of the wrapper pass: what Shader Graph generates around the node."""
    if convention not in CONVENTIONS:
        raise ValueError("no convention %r (conventions: %s)" % (convention, ", ".join(CONVENTIONS)))
    return ("\n#pragma target 3.5\n#pragma vertex vert\n#pragma fragment frag\n" + KEYWORDS + _libraries(convention, library)
            + _properties(convention) + INCLUDE + "\n" + _sub_graph(convention, precision) + _stages(convention, precision))


def wrapper_pass(convention: str, library: str, precision: str = "float"):
    """The wrapper as a `gpuanim.shaders.ShaderPass` (named ``ShaderGraph-<convention>``)."""
    text = ('Shader "GPUAnimBaker/Tests/ShaderGraph"\n{\n    SubShader\n    {\n        Pass\n        {\n'
            '            Name "ShaderGraph-%s"\n            HLSLPROGRAM%s            ENDHLSL\n        }\n    }\n}\n'
            % (convention, program(convention, library, precision)))
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "ShaderGraphWrapper.shader"
        path.write_text(text)
        return parse_shader(path).passes[0]
