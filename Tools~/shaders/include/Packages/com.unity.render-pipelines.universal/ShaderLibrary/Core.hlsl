// Test-only stub of URP's ShaderLibrary/Core.hlsl: the transforms, time and fog functions
// the package uses, with URP's names and signatures.
#ifndef UNIVERSAL_PIPELINE_CORE_INCLUDED
#define UNIVERSAL_PIPELINE_CORE_INCLUDED

#include "HLSLSupportStub.hlsl"

float4 _Time;
float4x4 unity_ObjectToWorld;
float4x4 unity_MatrixVP;
float4 unity_FogParams;
float4 unity_FogColor;

#define real float
#define real3 float3
#define UNITY_MATRIX_M unity_ObjectToWorld
#define UNITY_MATRIX_VP unity_MatrixVP
#define TRANSFORM_TEX(tex, name) (tex.xy * name##_ST.xy + name##_ST.zw)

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
