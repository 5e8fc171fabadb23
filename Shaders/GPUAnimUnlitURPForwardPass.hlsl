// GPU Anim Baker: forward pass of GPUAnimBaker/URP/Unlit.

#ifndef GPUANIMBAKER_UNLIT_URP_FORWARD_PASS_HLSL
#define GPUANIMBAKER_UNLIT_URP_FORWARD_PASS_HLSL

struct GPUAnimVaryings
{
    float4 positionCS : SV_POSITION;
    float2 uv : TEXCOORD0;
    float alpha : TEXCOORD1;
    float fogFactor : TEXCOORD2;
    UNITY_VERTEX_OUTPUT_STEREO
};

GPUAnimVaryings GPUAnimVert(GPUAnimAttributes input)
{
    GPUAnimVaryings output = (GPUAnimVaryings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output);
    GPUAnimVertex anim = GPUAnimAnimateVertex(input.uv3);
    output.positionCS = TransformObjectToHClip(anim.positionOS);
    output.uv = TRANSFORM_TEX(input.uv, _MainTex);
    output.alpha = anim.alpha;
    output.fogFactor = ComputeFogFactor(output.positionCS.z);
    return output;
}

float4 GPUAnimFrag(GPUAnimVaryings input) : SV_Target
{
    float4 color = GPUAnimBlendColor(tex2D(_MainTex, input.uv) * _Color, input.alpha);
#if defined(_BLEND_ADDITIVE)
    color.rgb = MixFogColor(color.rgb, float3(0.0, 0.0, 0.0), input.fogFactor);
#else
    color.rgb = MixFog(color.rgb, input.fogFactor);
#endif
    return color;
}

#endif // GPUANIMBAKER_UNLIT_URP_FORWARD_PASS_HLSL
