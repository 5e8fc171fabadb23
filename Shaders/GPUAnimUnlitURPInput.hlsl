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
    float4 _AnimClip;
    float4 _OffsetStep;
    float _AnimLength;
    float _HardwareBlend;
    float _CopyCount;
    float _FadeStep;
    float _AnimStep;
    float _FadeIn;
    float _FadeOut;
#ifndef UNITY_INSTANCING_ENABLED
    float4 _AnimTime;
#endif
CBUFFER_END

// Per instance: (start time, time offset, speed, end time). Instanced variants read it from
// the instancing buffer (the SRP Batcher does not draw those); the others from the material.
#ifdef UNITY_INSTANCING_ENABLED
UNITY_INSTANCING_BUFFER_START(GPUAnimInstance)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimTime)
UNITY_INSTANCING_BUFFER_END(GPUAnimInstance)
#define GPUANIM_ANIM_TIME UNITY_ACCESS_INSTANCED_PROP(GPUAnimInstance, _AnimTime)
#else
#define GPUANIM_ANIM_TIME _AnimTime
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

GPUAnimVertex GPUAnimAnimateVertex(float2 uv3)
{
    return GPUAnimAnimate(_AnimMap, _AnimMapLow, _AnimMap_TexelSize, uv3, _Time.y, GPUANIM_ANIM_TIME,
        _AnimClip, _AnimLength, _SamplerParams, _SamplerScale,
        float4(_CopyCount, _FadeStep, _AnimStep, 0.0), _OffsetStep.xyz, float2(_FadeIn, _FadeOut),
        _HardwareBlend > 0.5, GPUANIM_PLAY_MODE, GPUANIM_DISPLAY_MODE, GPUANIM_PRECISION);
}

#endif // GPUANIMBAKER_UNLIT_URP_INPUT_HLSL
