// GPU Anim Baker: material inputs of GPUAnimBaker/URP/Unlit, the same in every pass.

#ifndef GPUANIMBAKER_UNLIT_URP_INPUT_HLSL
#define GPUANIMBAKER_UNLIT_URP_INPUT_HLSL

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimKeywords.hlsl"

CBUFFER_START(UnityPerMaterial)
    float4 _MainTex_ST;
    float4 _Color;
    float4 _AnimMap_TexelSize;
    float4 _SamplerParams;
    float4 _SamplerScale;
    float4 _OffsetStep;
    float _HardwareBlend;
    float _CopyCount;
    float _FadeStep;
    float _AnimStep;
#ifndef UNITY_INSTANCING_ENABLED
    float4 _AnimClip;
    float4 _AnimTime;
    float4 _AnimFade;
    float4 _AnimClipFrom;
    float4 _AnimTimeFrom;
    float _AnimLength;
#endif
CBUFFER_END

// Per instance (GPUAnimPlayer writes them per renderer). Instanced variants read them from
// the instancing buffer (the SRP Batcher does not draw those); the others from the material.
#ifdef UNITY_INSTANCING_ENABLED
UNITY_INSTANCING_BUFFER_START(GPUAnimInstance)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimClip)
    UNITY_DEFINE_INSTANCED_PROP(float, _AnimLength)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimTime)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimFade)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimClipFrom)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimTimeFrom)
UNITY_INSTANCING_BUFFER_END(GPUAnimInstance)
#define GPUANIM_INSTANCE(name) UNITY_ACCESS_INSTANCED_PROP(GPUAnimInstance, name)
#else
#define GPUANIM_INSTANCE(name) name
#endif

sampler2D _MainTex;
sampler2D _AnimMap;
sampler2D _AnimMapLow;

struct GPUAnimAttributes
{
    float2 uv : TEXCOORD0;
    float2 uv3 : TEXCOORD2; // x: vertex id, y: afterimage copy index
    UNITY_VERTEX_INPUT_INSTANCE_ID
};

#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimVertex.hlsl"

#endif // GPUANIMBAKER_UNLIT_URP_INPUT_HLSL
