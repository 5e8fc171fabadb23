// GPU Anim Baker: ShadowCaster and DepthOnly passes of GPUAnimBaker/URP/Unlit and GPUAnimBaker/URP/Lit.
// The animated pose writes depth and casts the shadow (no T-pose); copies fainter than
// GPUANIM_ALPHA_CUTOFF do neither. The lit shader (GPUANIM_NORMALS) biases the shadow along the
// animated normal.

#ifndef GPUANIMBAKER_UNLIT_URP_DEPTH_PASS_HLSL
#define GPUANIMBAKER_UNLIT_URP_DEPTH_PASS_HLSL

// Shadows.hlsl calls LerpWhiteTo, which is in CommonMaterial.hlsl: Unity's own shaders include
// it first (through their Input files); URP 7 and 10 do not include it for you.
#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/CommonMaterial.hlsl"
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

// The shadow caster's clip-space depth clamp (pancaking), as URP's own ShadowCasterPass.hlsl of
// each version does it: URP 7 and 10 clamp to the near plane at w; 11 to 16 to the constant
// near value; Unity 6 (URP 17) at w, for directional lights only (_ShadowBias.z is the light
// type, 1 directional: Shadows.hlsl's IsDirectionalLight).
float4 GPUAnimClampShadowDepth(float4 positionCS)
{
#if UNITY_VERSION >= 202110 && UNITY_VERSION < 600000
    float nearValue = UNITY_NEAR_CLIP_VALUE;
#else
    float nearValue = positionCS.w * UNITY_NEAR_CLIP_VALUE;
#endif
#if UNITY_REVERSED_Z
    float clamped = min(positionCS.z, nearValue);
#else
    float clamped = max(positionCS.z, nearValue);
#endif
#if UNITY_VERSION >= 600000
    positionCS.z = round(_ShadowBias.z) == 1.0 ? clamped : positionCS.z;
#else
    positionCS.z = clamped;
#endif
    return positionCS;
}

GPUAnimDepthVaryings GPUAnimShadowVert(GPUAnimAttributes input)
{
    GPUAnimDepthVaryings output = (GPUAnimDepthVaryings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output);
    GPUAnimVertex anim = GPUAnimAnimateVertex(input.uv3);
    float3 positionWS = TransformObjectToWorld(anim.positionOS);
#if defined(GPUANIM_NORMALS)
    // Without baked normals (0, 0, 0): depth bias only, as the unlit shader.
    float3 normalWS = _HasAnimNormals > 0.5 ? TransformObjectToWorldNormal(GPUAnimAnimateNormalOS(input.uv3)) : float3(0.0, 0.0, 0.0);
#else
    // The unlit shader has no normals: depth bias only, no normal offset.
    float3 normalWS = float3(0.0, 0.0, 0.0);
#endif
#if defined(_CASTING_PUNCTUAL_LIGHT_SHADOW)
    float3 lightDirectionWS = normalize(_LightPosition - positionWS);
#else
    float3 lightDirectionWS = _LightDirection;
#endif
    float4 positionCS = TransformWorldToHClip(ApplyShadowBias(positionWS, normalWS, lightDirectionWS));
    output.positionCS = GPUAnimClampShadowDepth(positionCS);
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

float4 GPUAnimShadowFrag(GPUAnimDepthVaryings input) : SV_Target
{
    GPUAnimClipAlpha(input.alpha);
    return 0;
}

// DepthOnly writes the depth to red as well, as URP 14+ does (ColorMask R): its depth copies
// may draw the pass into an R32 colour target.
float4 GPUAnimDepthFrag(GPUAnimDepthVaryings input) : SV_Target
{
    GPUAnimClipAlpha(input.alpha);
    return input.positionCS.z;
}

#endif // GPUANIMBAKER_UNLIT_URP_DEPTH_PASS_HLSL
