// GPU Anim Baker: ShadowCaster and DepthOnly passes of GPUAnimBaker/URP/Unlit. The animated
// pose writes depth and casts the shadow (no T-pose); copies fainter than GPUANIM_ALPHA_CUTOFF do neither.

#ifndef GPUANIMBAKER_UNLIT_URP_DEPTH_PASS_HLSL
#define GPUANIMBAKER_UNLIT_URP_DEPTH_PASS_HLSL

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Shadows.hlsl"

// Set by URP for the light whose shadow map is drawn.
float3 _LightDirection;
float3 _LightPosition;

struct GPUAnimDepthVaryings
{
    float4 positionCS : SV_POSITION;
    float alpha : TEXCOORD1;
    UNITY_VERTEX_OUTPUT_STEREO
};

GPUAnimDepthVaryings GPUAnimShadowVert(GPUAnimAttributes input)
{
    GPUAnimDepthVaryings output = (GPUAnimDepthVaryings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output);
    GPUAnimVertex anim = GPUAnimAnimateVertex(input.uv3);
    float3 positionWS = TransformObjectToWorld(anim.positionOS);
#if defined(_CASTING_PUNCTUAL_LIGHT_SHADOW)
    float3 lightDirectionWS = normalize(_LightPosition - positionWS);
#else
    float3 lightDirectionWS = _LightDirection;
#endif
    // The baked mesh keeps no normals: depth bias only, no normal offset.
    float4 positionCS = TransformWorldToHClip(ApplyShadowBias(positionWS, float3(0.0, 0.0, 0.0), lightDirectionWS));
#if UNITY_REVERSED_Z
    positionCS.z = min(positionCS.z, UNITY_NEAR_CLIP_VALUE);
#else
    positionCS.z = max(positionCS.z, UNITY_NEAR_CLIP_VALUE);
#endif
    output.positionCS = positionCS;
    output.alpha = anim.alpha;
    return output;
}

GPUAnimDepthVaryings GPUAnimDepthVert(GPUAnimAttributes input)
{
    GPUAnimDepthVaryings output = (GPUAnimDepthVaryings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output);
    GPUAnimVertex anim = GPUAnimAnimateVertex(input.uv3);
    output.positionCS = TransformObjectToHClip(anim.positionOS);
    output.alpha = anim.alpha;
    return output;
}

float4 GPUAnimDepthFrag(GPUAnimDepthVaryings input) : SV_Target
{
    clip(input.alpha - GPUANIM_ALPHA_CUTOFF);
    return 0;
}

#endif // GPUANIMBAKER_UNLIT_URP_DEPTH_PASS_HLSL
