// GPU Anim Baker: forward pass of GPUAnimBaker/URP/Lit. The lighting is URP's own Blinn-Phong
// (SimpleLit's UniversalFragmentBlinnPhong, diffuse only): the main light with its shadows, the
// additional lights (per pixel, per vertex, or Forward+'s cluster loop) with theirs, the ambient
// probe (SampleSH), screen-space ambient occlusion and fog, all from the animated normals.

#ifndef GPUANIMBAKER_LIT_URP_FORWARD_PASS_HLSL
#define GPUANIMBAKER_LIT_URP_FORWARD_PASS_HLSL

// A blended material is transparent to URP's lighting: no screen-space shadows or SSAO (they are
// drawn from the opaque depth), as URP's own transparent materials. Defined before Lighting.hlsl
// (and its Shadows.hlsl) reads it.
#if defined(_BLEND_ALPHA) || defined(_BLEND_ADDITIVE)
    #define _SURFACE_TYPE_TRANSPARENT 1
#endif

// Shadows.hlsl calls LerpWhiteTo, which is in CommonMaterial.hlsl: URP 7 and 10 do not include it
// for you (Unity's own shaders include it first through their Input files).
#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/CommonMaterial.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Lighting.hlsl"

struct GPUAnimLitVaryings
{
    float4 positionCS : SV_POSITION;
    float2 uv : TEXCOORD0;
    float alpha : TEXCOORD1;
    float3 positionWS : TEXCOORD2;
    // The animated normal in world space ((0, 0, 0) when the bake stored none).
    float3 normalWS : TEXCOORD3;
#if defined(_NORMALMAP)
    // The mesh's tangent turned with the normal (GPUAnimRotateTangent); w: the bitangent's sign.
    float4 tangentWS : TEXCOORD4;
#endif
    // x: fog factor; yzw: per-vertex additional lights.
    float4 fogFactorAndVertexLight : TEXCOORD5;
#if defined(REQUIRES_VERTEX_SHADOW_COORD_INTERPOLATOR)
    float4 shadowCoord : TEXCOORD6;
#endif
    UNITY_VERTEX_OUTPUT_STEREO
};

GPUAnimLitVaryings GPUAnimLitVert(GPUAnimAttributes input)
{
    GPUAnimLitVaryings output = (GPUAnimLitVaryings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output);
    GPUAnimVertex anim = GPUAnimAnimateVertex(input.uv3);
    float3 normalOS = GPUAnimAnimateNormalOS(input.uv3);
    VertexPositionInputs vertexInput = GetVertexPositionInputs(anim.positionOS);
    output.positionCS = vertexInput.positionCS;
    output.positionWS = vertexInput.positionWS;
    output.normalWS = _HasAnimNormals > 0.5 ? TransformObjectToWorldNormal(normalOS) : float3(0.0, 0.0, 0.0);
#if defined(_NORMALMAP)
    float3 tangentOS = GPUAnimRotateTangent(input.normalOS, normalOS, input.tangentOS.xyz);
    output.tangentWS = float4(TransformObjectToWorldDir(tangentOS), input.tangentOS.w * GetOddNegativeScale());
#endif
    output.uv = TRANSFORM_TEX(input.uv, _MainTex);
    output.alpha = anim.alpha;
    float3 vertexLight = float3(0.0, 0.0, 0.0);
#if defined(_ADDITIONAL_LIGHTS_VERTEX)
    vertexLight = VertexLighting(output.positionWS, output.normalWS);
#endif
    output.fogFactorAndVertexLight = float4(ComputeFogFactor(output.positionCS.z), vertexLight);
#if defined(REQUIRES_VERTEX_SHADOW_COORD_INTERPOLATOR)
    output.shadowCoord = GetShadowCoord(vertexInput);
#endif
    return output;
}

// The fragment's world-space normal: the baked one (with the normal map's detail under
// _NORMALMAP), or the triangle's own when the bake stored none.
float3 GPUAnimLitNormalWS(GPUAnimLitVaryings input)
{
    float3 flat = GPUAnimFlatNormalWS(input.positionWS, GetCameraPositionWS());
    float length2 = dot(input.normalWS, input.normalWS);
    if (_HasAnimNormals < 0.5 || length2 < 1e-12)
        return flat;
    float3 normalWS = input.normalWS * rsqrt(length2);
#if defined(_NORMALMAP)
    float3 normalTS = UnpackNormalScale(tex2D(_BumpMap, input.uv), _BumpScale);
    float3 tangentWS = normalize(input.tangentWS.xyz);
    float3 bitangentWS = input.tangentWS.w * cross(normalWS, tangentWS);
    normalWS = normalize(mul(normalTS, float3x3(tangentWS, bitangentWS, normalWS)));
#endif
    return normalWS;
}

float4 GPUAnimLitFrag(GPUAnimLitVaryings input) : SV_Target
{
    float4 albedo = tex2D(_MainTex, input.uv) * _Color;
    InputData inputData = (InputData)0;
    inputData.positionWS = input.positionWS;
    inputData.normalWS = GPUAnimLitNormalWS(input);
    inputData.viewDirectionWS = SafeNormalize(GetCameraPositionWS() - input.positionWS);
#if defined(REQUIRES_VERTEX_SHADOW_COORD_INTERPOLATOR)
    inputData.shadowCoord = input.shadowCoord;
#elif defined(MAIN_LIGHT_CALCULATE_SHADOWS)
    inputData.shadowCoord = TransformWorldToShadowCoord(input.positionWS);
#else
    inputData.shadowCoord = float4(0.0, 0.0, 0.0, 0.0);
#endif
    inputData.fogCoord = input.fogFactorAndVertexLight.x;
    inputData.vertexLighting = input.fogFactorAndVertexLight.yzw;
    // The ambient probe per pixel (the baked mesh is never lightmapped).
    inputData.bakedGI = SampleSH(inputData.normalWS);
#if UNITY_VERSION >= 202030
    // URP 10+: screen-space occlusion and (Forward+) cluster lookups read the screen position;
    // dynamic objects take the light probes' shadowmask.
    inputData.normalizedScreenSpaceUV = GetNormalizedScreenSpaceUV(input.positionCS);
    inputData.shadowMask = SAMPLE_SHADOWMASK(float2(0.0, 0.0));
#endif
#if UNITY_VERSION >= 202120
    // URP 12+ takes the surface as SurfaceData (the argument list of URP 7 to 11 changed).
    inputData.positionCS = input.positionCS;
    SurfaceData surface = (SurfaceData)0;
    surface.albedo = albedo.rgb;
    surface.alpha = albedo.a;
    surface.occlusion = 1.0;
    surface.smoothness = 0.5;
    surface.normalTS = float3(0.0, 0.0, 1.0);
    float4 color = UniversalFragmentBlinnPhong(inputData, surface);
#else
    float4 color = UniversalFragmentBlinnPhong(inputData, albedo.rgb, float4(0.0, 0.0, 0.0, 1.0), 0.5, float3(0.0, 0.0, 0.0), albedo.a);
#endif
    color = GPUAnimBlendColor(float4(color.rgb, albedo.a), input.alpha);
#if defined(_BLEND_ADDITIVE)
    color.rgb = MixFogColor(color.rgb, float3(0.0, 0.0, 0.0), inputData.fogCoord);
#else
    color.rgb = MixFog(color.rgb, inputData.fogCoord);
#endif
    return color;
}

#endif // GPUANIMBAKER_LIT_URP_FORWARD_PASS_HLSL
