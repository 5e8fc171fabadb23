// GPU Anim Baker: ShadowCaster and DepthOnly passes of GPUAnimBaker/URP/Lit: those of
// GPUAnimBaker/URP/Unlit (GPUAnimUnlitURPDepthPass.hlsl: the animated pose, each URP version's
// depth clamp, the alpha cut-off), with the shadow's normal bias along the animated normal.

#ifndef GPUANIMBAKER_LIT_URP_SHADOW_PASS_HLSL
#define GPUANIMBAKER_LIT_URP_SHADOW_PASS_HLSL

#include "Packages/com.gpuanimbaker.baker/Shaders/GPUAnimUnlitURPDepthPass.hlsl"

GPUAnimDepthVaryings GPUAnimLitShadowVert(GPUAnimAttributes input)
{
    GPUAnimDepthVaryings output = (GPUAnimDepthVaryings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output);
    GPUAnimVertex anim = GPUAnimAnimateVertex(input.uv3);
    float3 normalOS = GPUAnimAnimateNormalOS(input.uv3);
    float3 positionWS = TransformObjectToWorld(anim.positionOS);
    // Without baked normals (0, 0, 0): depth bias only, as the unlit shader.
    float3 normalWS = _HasAnimNormals > 0.5 ? TransformObjectToWorldNormal(normalOS) : float3(0.0, 0.0, 0.0);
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

#endif // GPUANIMBAKER_LIT_URP_SHADOW_PASS_HLSL
