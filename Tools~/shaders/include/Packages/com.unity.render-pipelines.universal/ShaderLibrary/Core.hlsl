// Test-only stub of URP's ShaderLibrary/Core.hlsl: the transforms, time and fog functions
// the package uses, with URP's names and signatures.
#ifndef UNIVERSAL_PIPELINE_CORE_INCLUDED
#define UNIVERSAL_PIPELINE_CORE_INCLUDED

#include "HLSLSupportStub.hlsl"

float4 _Time;
float4x4 unity_ObjectToWorld;
float4x4 unity_MatrixVP;
float3 _WorldSpaceCameraPos;
float4x4 _NonJitteredViewProjMatrix;
float4x4 _PrevViewProjMatrix;
float4 unity_FogParams;
float4 unity_FogColor;

#define real float
#define real3 float3
#define UNITY_MATRIX_M unity_ObjectToWorld
#define UNITY_MATRIX_VP unity_MatrixVP
#define TRANSFORM_TEX(tex, name) (tex.xy * name##_ST.xy + name##_ST.zw)

// Textures and samplers (Core's API/*.hlsl, DX11-style declarations).
#define TEXTURE2D(textureName) Texture2D textureName
#define TEXTURE2D_FLOAT(textureName) Texture2D textureName
#define TEXTURE2D_HALF(textureName) Texture2D textureName
#define SAMPLER(samplerName) SamplerState samplerName
#define SAMPLE_TEXTURE2D_LOD(textureName, samplerName, coord2, lod) textureName.SampleLevel(samplerName, coord2, lod)

float3 TransformObjectToWorld(float3 positionOS)
{
    return mul(UNITY_MATRIX_M, float4(positionOS, 1.0)).xyz;
}

float4 TransformWorldToHClip(float3 positionWS)
{
    return mul(UNITY_MATRIX_VP, float4(positionWS, 1.0));
}

float4 TransformObjectToHClip(float3 positionOS)
{
    return mul(UNITY_MATRIX_VP, mul(UNITY_MATRIX_M, float4(positionOS, 1.0)));
}

// Normal packing (Core's Packing.hlsl names; written here from the octahedral mappings they
// implement, not copied): octahedral in [-1, 1]^2, the rectangle-folded octahedral of URP 10's
// depth-normals texture, and two 12-bit values in three 8-bit channels.
float2 PackNormalOctQuadEncode(float3 n)
{
    float3 p = n / max(abs(n.x) + abs(n.y) + abs(n.z), 1e-6);
    float2 fold = (1.0 - abs(p.yx)) * float2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
    return p.z < 0.0 ? fold : p.xy;
}

float2 PackNormalOctRectEncode(float3 n)
{
    float3 p = n / (abs(n.x) + abs(n.y) + abs(n.z));
    float r = saturate(0.5 - 0.5 * p.x + 0.5 * p.y);
    return float2(p.z < 0.0 ? -r : r, p.x + p.y);
}

float3 PackFloat2To888(float2 f)
{
    uint2 bits = (uint2)(f * 4095.5);
    return float3(bits.x & 255u, bits.y & 255u, (bits.x >> 8) | ((bits.y >> 8) << 4)) / 255.0;
}

real ComputeFogFactor(float z)
{
    return saturate(z * unity_FogParams.z + unity_FogParams.w);
}

real3 MixFogColor(real3 fragColor, real3 fogColor, real fogFactor)
{
    return lerp(fogColor, fragColor, fogFactor);
}

real3 MixFog(real3 fragColor, real fogFactor)
{
    return MixFogColor(fragColor, unity_FogColor.rgb, fogFactor);
}

#endif
