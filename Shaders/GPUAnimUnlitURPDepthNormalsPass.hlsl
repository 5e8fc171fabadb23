// GPU Anim Baker: DepthNormals (URP 10 and 11) and DepthNormalsOnly (URP 12+) passes of
// GPUAnimBaker/URP/Unlit and GPUAnimBaker/URP/Lit: the animated pose in the depth-normals
// prepass, so SSAO, decals and depth priming see it. The lit shader (GPUANIM_NORMALS) writes the
// animated normals; otherwise the normal is the triangle's own (GPUAnimFlatNormalWS).

#ifndef GPUANIMBAKER_UNLIT_URP_DEPTH_NORMALS_PASS_HLSL
#define GPUANIMBAKER_UNLIT_URP_DEPTH_NORMALS_PASS_HLSL

struct GPUAnimDepthNormalsVaryings
{
    float4 positionCS : SV_POSITION;
    float3 positionWS : TEXCOORD0;
    float alpha : TEXCOORD1;
#if defined(GPUANIM_NORMALS)
    float3 normalWS : TEXCOORD2;
#endif
    UNITY_VERTEX_OUTPUT_STEREO
};

// URP 12+ draws both DepthNormals and DepthNormalsOnly in its forward prepass (and only the
// latter in deferred); the DepthNormals pass, there for URP 10 and 11, then draws nothing:
// every vertex at one point, so no triangle has area, and the decode compiles out.
#if defined(GPUANIM_DEPTH_NORMALS_BEFORE_URP12) && UNITY_VERSION >= 202120
    #define GPUANIM_DEPTH_NORMALS_UNUSED 1
#endif

GPUAnimDepthNormalsVaryings GPUAnimDepthNormalsVert(GPUAnimAttributes input)
{
    GPUAnimDepthNormalsVaryings output = (GPUAnimDepthNormalsVaryings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output);
#if defined(GPUANIM_DEPTH_NORMALS_UNUSED)
    output.positionCS = float4(0.0, 0.0, 0.0, 1.0);
#else
    GPUAnimVertex anim = GPUAnimAnimateVertex(input.uv3);
    output.positionWS = TransformObjectToWorld(anim.positionOS);
    output.positionCS = TransformWorldToHClip(output.positionWS);
    output.alpha = anim.alpha;
    #if defined(GPUANIM_NORMALS)
    output.normalWS = _HasAnimNormals > 0.5 ? TransformObjectToWorldNormal(GPUAnimAnimateNormalOS(input.uv3)) : float3(0.0, 0.0, 0.0);
    #endif
#endif
    return output;
}

float4 GPUAnimDepthNormalsFrag(GPUAnimDepthNormalsVaryings input) : SV_Target
{
    GPUAnimClipAlpha(input.alpha);
    float3 normalWS = GPUAnimFlatNormalWS(input.positionWS, _WorldSpaceCameraPos);
#if defined(GPUANIM_NORMALS)
    float length2 = dot(input.normalWS, input.normalWS);
    if (_HasAnimNormals > 0.5 && length2 > 1e-12)
        normalWS = input.normalWS * rsqrt(length2);
#endif
#if UNITY_VERSION < 202120
    // URP 10 and 11: octahedral, as their DepthNormalsPass.hlsl writes it.
    return float4(PackNormalOctRectEncode(normalWS), 0.0, 0.0);
#elif defined(_GBUFFER_NORMALS_OCT)
    // URP 12+ with accurate G-buffer normals, as its DepthNormalsPass.hlsl writes them.
    float2 octNormalWS = PackNormalOctQuadEncode(normalWS);
    return float4(PackFloat2To888(saturate(octNormalWS * 0.5 + 0.5)), 0.0);
#else
    return float4(normalWS, 0.0);
#endif
}

#endif // GPUANIMBAKER_UNLIT_URP_DEPTH_NORMALS_PASS_HLSL
