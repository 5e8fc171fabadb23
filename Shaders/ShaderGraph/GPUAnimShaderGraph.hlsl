// GPU Anim Baker: the decode as a Shader Graph Custom Function (Type: File, Name: GPUAnimShaderGraph).
//
// The GPUAnimVertex sub graph beside this file calls it; a graph can also call it from its own
// Custom Function node. Shader Graph appends the node's precision to the name, so each entry point
// comes as GPUAnimShaderGraph_float and GPUAnimShaderGraph_half, in both of Shader Graph's texture
// conventions:
//
// - Texture2D + SamplerState (Shader Graph 7 to 9, and every node Shader Graph 10+ upgraded from a
//   7-9 file, which it marks "bare" and passes .tex and .samplerstate): the maps as Texture2D, then
//   the map's SamplerState (bilinear, read only for the one-fetch frame blend, which stays between
//   two rows of one clip at a texel centre's x, so its wrap mode does not matter: the sub graph
//   leaves it unconnected, Shader Graph's linear-repeat default). The texel size comes from the map
//   (GetDimensions). This is the signature the shipped sub graph uses in every version.
// - UnityTexture2D (a Custom Function node made in Shader Graph 10+): the maps as UnityTexture2D,
//   each with its own sampler and texel size (Core's Texture.hlsl); no SamplerState input.
//
// Inputs, in order: UV3 (the mesh's uv3, TEXCOORD2; Shader Graph's UV node on channel UV2: x the
// vertex id, y the afterimage copy index), the three maps (_AnimMap, _AnimMapLow, _AnimNormalMap),
// [the map's sampler], then the material's _SamplerParams, _SamplerScale, _AnimClip, _AnimLength,
// _AnimTime, _AnimFade, _AnimClipFrom, _AnimTimeFrom, _CopyCount, _FadeStep, _AnimStep,
// _OffsetStep (xyz), _HardwareBlend and _HasAnimNormals, and the mesh's object-space normal and
// tangent (xyz). Outputs: the object-space Position, Normal and Tangent for the vertex stage, and
// Alpha (fade x afterimage copy) for the fragment stage's Alpha.
//
// It is the hand-written shaders' decode (GPUAnimDecode.hlsl, GPUAnimKeywords.hlsl), not a copy:
// the same keywords (_PLAY_*, _DISPLAY_*, _PRECISION_*: the sub graph's enum keywords), the same
// clock (_GPUAnimTime), explicit-LOD fetches at texel centres through a point sampler, and, in
// instanced variants, the six per-instance properties read from the same instancing buffer as the
// hand-written shaders (GPUAnimPlayer's MaterialPropertyBlock values), in place of the inputs.
//
// Precision: Shader Graph declares its texture properties at default precision (TEXTURE2D), which
// a mobile GPU samples at half precision unless Player Settings > Shader Precision Model is
// Unified (Unity 2020.3+). rgb24, rgb24-axis and half maps keep their bounds at half precision
// within a rounding of 2.4e-4 of a stored value; rgb24x2 needs full precision (shader-graph.md).
// The _half entry points decode in float: a half UV loses vertex ids above 2048, so keep the UV
// input (and the node) at float precision.

#ifndef GPUANIMBAKER_SHADERGRAPH_HLSL
#define GPUANIMBAKER_SHADERGRAPH_HLSL

#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimKeywords.hlsl"

#ifndef GPUANIMBAKER_VERTEX_HLSL
// The package's clock (GPUAnimClock), as GPUAnimVertex.hlsl declares it: a global, not a material
// property.
float _GPUAnimTime;
#endif

// An inline sampler state (Unity reads "point" and "clamp" from its name) for the exact fetches.
SamplerState sampler_GPUAnim_PointClamp;

// Per instance: the hand-written URP shaders' instancing buffer (GPUANIM_INSTANCE_OR reads an
// instance's value in instanced variants, else the node's input).
#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimInstance.hlsl"

// The whole node in float, whatever the convention: position, normal, tangent and alpha of one
// vertex at clock time _GPUAnimTime. texelSize = (1 / width, 1 / height, width, height).
void GPUAnimShaderGraphDecode(float2 uv3, Texture2D map, Texture2D mapLow, Texture2D normalMap, SamplerState mapSampler,
    float4 texelSize, float4 samplerParams, float4 samplerScale, float4 clip, float length, float4 time, float4 fade,
    float4 clipFrom, float4 timeFrom, float copyCount, float fadeStep, float animStep, float3 offsetStep,
    float hardwareBlend, float hasAnimNormals, float3 bindNormal, float3 bindTangent,
    out float3 position, out float3 normal, out float3 tangent, out float alpha)
{
    GPUAnimPlayback to, from;
    GPUAnimMakePlaybacks(GPUANIM_INSTANCE_OR(_AnimClip, clip), GPUANIM_INSTANCE_OR(_AnimLength, length),
        GPUANIM_INSTANCE_OR(_AnimTime, time), GPUANIM_INSTANCE_OR(_AnimClipFrom, clipFrom),
        GPUANIM_INSTANCE_OR(_AnimTimeFrom, timeFrom), to, from);
    fade = GPUANIM_INSTANCE_OR(_AnimFade, fade);
    float4 afterimage = float4(copyCount, fadeStep, animStep, 0.0);
    GPUAnimVertex animated = GPUAnimAnimate(map, mapLow, mapSampler, sampler_GPUAnim_PointClamp, texelSize, uv3,
        _GPUAnimTime, to, from, fade, samplerParams, samplerScale, afterimage, offsetStep, hardwareBlend > 0.5,
        GPUANIM_PLAY_MODE, GPUANIM_DISPLAY_MODE, GPUANIM_PRECISION);
    position = animated.positionOS;
    alpha = animated.alpha;
    normal = bindNormal;
    tangent = bindTangent;
    if (hasAnimNormals > 0.5)
    {
        // The bake stored normals: the animated one, and the mesh's tangent turned with it.
        normal = GPUAnimAnimateNormal(normalMap, sampler_GPUAnim_PointClamp, texelSize, uv3, _GPUAnimTime, to, from,
            fade, afterimage, offsetStep, GPUANIM_PLAY_MODE, GPUANIM_DISPLAY_MODE);
        tangent = GPUAnimRotateTangent(bindNormal, normal, bindTangent);
    }
}

// The texel size of a bare Texture2D, as Unity's _TexelSize.
float4 GPUAnimShaderGraphTexelSize(Texture2D map)
{
    float width, height;
    map.GetDimensions(width, height);
    return float4(1.0 / width, 1.0 / height, width, height);
}

// Texture2D + SamplerState (Shader Graph 7-9, and the shipped sub graph in every version).
void GPUAnimShaderGraph_float(float2 UV3, Texture2D AnimMap, Texture2D AnimMapLow, Texture2D AnimNormalMap,
    SamplerState MapSampler, float4 SamplerParams, float4 SamplerScale, float4 AnimClip, float AnimLength,
    float4 AnimTime, float4 AnimFade, float4 AnimClipFrom, float4 AnimTimeFrom, float CopyCount, float FadeStep,
    float AnimStep, float3 OffsetStep, float HardwareBlend, float HasAnimNormals, float3 BindNormal,
    float3 BindTangent, out float3 Position, out float3 Normal, out float3 Tangent, out float Alpha)
{
    GPUAnimShaderGraphDecode(UV3, AnimMap, AnimMapLow, AnimNormalMap, MapSampler, GPUAnimShaderGraphTexelSize(AnimMap),
        SamplerParams, SamplerScale, AnimClip, AnimLength, AnimTime, AnimFade, AnimClipFrom, AnimTimeFrom, CopyCount,
        FadeStep, AnimStep, OffsetStep, HardwareBlend, HasAnimNormals, BindNormal, BindTangent,
        Position, Normal, Tangent, Alpha);
}

void GPUAnimShaderGraph_half(float2 UV3, Texture2D AnimMap, Texture2D AnimMapLow, Texture2D AnimNormalMap,
    SamplerState MapSampler, half4 SamplerParams, half4 SamplerScale, half4 AnimClip, half AnimLength,
    half4 AnimTime, half4 AnimFade, half4 AnimClipFrom, half4 AnimTimeFrom, half CopyCount, half FadeStep,
    half AnimStep, half3 OffsetStep, half HardwareBlend, half HasAnimNormals, half3 BindNormal,
    half3 BindTangent, out half3 Position, out half3 Normal, out half3 Tangent, out half Alpha)
{
    float3 position, normal, tangent;
    float alpha;
    GPUAnimShaderGraphDecode(UV3, AnimMap, AnimMapLow, AnimNormalMap, MapSampler, GPUAnimShaderGraphTexelSize(AnimMap),
        SamplerParams, SamplerScale, AnimClip, AnimLength, AnimTime, AnimFade, AnimClipFrom, AnimTimeFrom, CopyCount,
        FadeStep, AnimStep, OffsetStep, HardwareBlend, HasAnimNormals, BindNormal, BindTangent,
        position, normal, tangent, alpha);
    Position = position;
    Normal = normal;
    Tangent = tangent;
    Alpha = alpha;
}

#if defined(UNITY_TEXTURE_INCLUDED)
// UnityTexture2D (a Custom Function node made in Shader Graph 10+): each map brings its sampler and
// texel size (_AnimMap_TexelSize).
void GPUAnimShaderGraph_float(float2 UV3, UnityTexture2D AnimMap, UnityTexture2D AnimMapLow,
    UnityTexture2D AnimNormalMap, float4 SamplerParams, float4 SamplerScale, float4 AnimClip, float AnimLength,
    float4 AnimTime, float4 AnimFade, float4 AnimClipFrom, float4 AnimTimeFrom, float CopyCount, float FadeStep,
    float AnimStep, float3 OffsetStep, float HardwareBlend, float HasAnimNormals, float3 BindNormal,
    float3 BindTangent, out float3 Position, out float3 Normal, out float3 Tangent, out float Alpha)
{
    GPUAnimShaderGraphDecode(UV3, AnimMap.tex, AnimMapLow.tex, AnimNormalMap.tex, AnimMap.samplerstate, AnimMap.texelSize,
        SamplerParams, SamplerScale, AnimClip, AnimLength, AnimTime, AnimFade, AnimClipFrom, AnimTimeFrom, CopyCount,
        FadeStep, AnimStep, OffsetStep, HardwareBlend, HasAnimNormals, BindNormal, BindTangent,
        Position, Normal, Tangent, Alpha);
}

void GPUAnimShaderGraph_half(float2 UV3, UnityTexture2D AnimMap, UnityTexture2D AnimMapLow,
    UnityTexture2D AnimNormalMap, half4 SamplerParams, half4 SamplerScale, half4 AnimClip, half AnimLength,
    half4 AnimTime, half4 AnimFade, half4 AnimClipFrom, half4 AnimTimeFrom, half CopyCount, half FadeStep,
    half AnimStep, half3 OffsetStep, half HardwareBlend, half HasAnimNormals, half3 BindNormal,
    half3 BindTangent, out half3 Position, out half3 Normal, out half3 Tangent, out half Alpha)
{
    float3 position, normal, tangent;
    float alpha;
    GPUAnimShaderGraphDecode(UV3, AnimMap.tex, AnimMapLow.tex, AnimNormalMap.tex, AnimMap.samplerstate, AnimMap.texelSize,
        SamplerParams, SamplerScale, AnimClip, AnimLength, AnimTime, AnimFade, AnimClipFrom, AnimTimeFrom, CopyCount,
        FadeStep, AnimStep, OffsetStep, HardwareBlend, HasAnimNormals, BindNormal, BindTangent,
        position, normal, tangent, alpha);
    Position = position;
    Normal = normal;
    Tangent = tangent;
    Alpha = alpha;
}
#endif

#endif // GPUANIMBAKER_SHADERGRAPH_HLSL
