// GPU Anim Baker: material inputs of GPUAnimBaker/URP/Unlit, the same in every pass.

#ifndef GPUANIMBAKER_UNLIT_URP_INPUT_HLSL
#define GPUANIMBAKER_UNLIT_URP_INPUT_HLSL

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"

// The maps at full precision (TEXTURE2D_FLOAT; a plain texture samples at half precision on
// mobile), passed to the decode with the same declaration.
#define GPUANIM_MAP_PARAM(name) TEXTURE2D_FLOAT(name)
#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimKeywords.hlsl"

// One layout in every pass and every variant, instanced or not: the SRP Batcher requires it
// (URP's own LitInput.hlsl: "Do not ifdef the properties here"). Instanced variants read the
// per-instance six from the instancing buffer below and leave these copies unread.
CBUFFER_START(UnityPerMaterial)
    float4 _MainTex_ST;
    float4 _Color;
    float4 _AnimMap_TexelSize;
    float4 _SamplerParams;
    float4 _SamplerScale;
    float4 _OffsetStep;
    float4 _AnimClip;
    float4 _AnimTime;
    float4 _AnimFade;
    float4 _AnimClipFrom;
    float4 _AnimTimeFrom;
    float _AnimLength;
    float _HardwareBlend;
    float _CopyCount;
    float _FadeStep;
    float _AnimStep;
CBUFFER_END

// Per instance (GPUAnimPlayer writes them per renderer): the instancing buffer, or the copies above.
#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimInstance.hlsl"

sampler2D _MainTex;
TEXTURE2D_FLOAT(_AnimMap);
SAMPLER(sampler_AnimMap);
TEXTURE2D_FLOAT(_AnimMapLow);
// An inline sampler state (Unity reads "point" and "clamp" from its name) for exact fetches.
SAMPLER(sampler_GPUAnim_PointClamp);

struct GPUAnimAttributes
{
    float2 uv : TEXCOORD0;
    float2 uv3 : TEXCOORD2; // x: vertex id, y: afterimage copy index
    UNITY_VERTEX_INPUT_INSTANCE_ID
};

#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimVertex.hlsl"

#endif // GPUANIMBAKER_UNLIT_URP_INPUT_HLSL
