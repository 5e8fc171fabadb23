// Test-only stand-in of URP's ShaderLibrary/Lighting.hlsl: the lights, the ambient probe and
// SimpleLit's UniversalFragmentBlinnPhong (URP 7 to 11's argument list), with URP's names and
// signatures, written from what they compute (not copied): Lambert diffuse from the main light
// and the additional lights (per pixel or per vertex), the probe's L0-L2 harmonics, and a main
// light shadow coordinate. No shadow map, cookie or SSAO is sampled (attenuation 1).
#ifndef UNIVERSAL_LIGHTING_INCLUDED
#define UNIVERSAL_LIGHTING_INCLUDED

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Shadows.hlsl"

#define GPUANIM_STAND_IN_MAX_LIGHTS 8

float4 _MainLightPosition; // xyz: direction towards the light (directional)
float4 _MainLightColor;
float4 _AdditionalLightsCount; // x: lights of this object
float4 _AdditionalLightsPosition[GPUANIM_STAND_IN_MAX_LIGHTS]; // w: 0 directional, 1 punctual
float4 _AdditionalLightsColor[GPUANIM_STAND_IN_MAX_LIGHTS];
float4 _AdditionalLightsAttenuation[GPUANIM_STAND_IN_MAX_LIGHTS]; // x: 1 / range^2; zw: spot angle scale, offset
float4 _AdditionalLightsSpotDir[GPUANIM_STAND_IN_MAX_LIGHTS];
float4 unity_LightData; // z: 1 when the main light is not culled by the renderer's layer mask
float4 unity_SHAr;
float4 unity_SHAg;
float4 unity_SHAb;
float4 unity_SHBr;
float4 unity_SHBg;
float4 unity_SHBb;
float4 unity_SHC;
float4x4 _MainLightWorldToShadow[1];

#if defined(_MAIN_LIGHT_SHADOWS) || defined(_MAIN_LIGHT_SHADOWS_CASCADE) || defined(_MAIN_LIGHT_SHADOWS_SCREEN)
    #define MAIN_LIGHT_CALCULATE_SHADOWS
    #if defined(_MAIN_LIGHT_SHADOWS) || (defined(_MAIN_LIGHT_SHADOWS_SCREEN) && !defined(_SURFACE_TYPE_TRANSPARENT))
        #define REQUIRES_VERTEX_SHADOW_COORD_INTERPOLATOR
    #endif
#endif
// Forward+ (URP 14+) and the cluster loop (URP 17) light every additional light per pixel.
#if defined(_FORWARD_PLUS) || defined(_CLUSTER_LIGHT_LOOP)
    #define GPUANIM_STAND_IN_PIXEL_LIGHTS 1
#elif defined(_ADDITIONAL_LIGHTS)
    #define GPUANIM_STAND_IN_PIXEL_LIGHTS 1
#endif

struct Light
{
    float3 direction;
    float3 color;
    float distanceAttenuation;
    float shadowAttenuation;
};

struct InputData
{
    float3 positionWS;
    float3 normalWS;
    float3 viewDirectionWS;
    float4 shadowCoord;
    float fogCoord;
    float3 vertexLighting;
    float3 bakedGI;
};

float4 TransformWorldToShadowCoord(float3 positionWS)
{
    return float4(mul(_MainLightWorldToShadow[0], float4(positionWS, 1.0)).xyz, 0.0);
}

float4 GetShadowCoord(VertexPositionInputs vertexInput)
{
    return TransformWorldToShadowCoord(vertexInput.positionWS);
}

Light GetMainLight(float4 shadowCoord)
{
    Light light;
    light.direction = _MainLightPosition.xyz;
    light.color = _MainLightColor.rgb;
    light.distanceAttenuation = unity_LightData.z;
    light.shadowAttenuation = 1.0;
    return light;
}

int GetAdditionalLightsCount()
{
    return int(min(_AdditionalLightsCount.x, float(GPUANIM_STAND_IN_MAX_LIGHTS)));
}

// Inverse-square falloff smoothed to 0 at the range, and the spot cone.
Light GetAdditionalLight(int index, float3 positionWS)
{
    float4 position = _AdditionalLightsPosition[index];
    float3 toLight = position.xyz - positionWS * position.w;
    float distanceSqr = max(dot(toLight, toLight), 6.103515625e-5);
    Light light;
    light.direction = toLight * rsqrt(distanceSqr);
    float4 attenuation = _AdditionalLightsAttenuation[index];
    float factor = distanceSqr * attenuation.x;
    float smooth = saturate(1.0 - factor * factor);
    float spot = saturate(dot(_AdditionalLightsSpotDir[index].xyz, light.direction) * attenuation.z + attenuation.w);
    light.distanceAttenuation = position.w > 0.5 ? smooth * smooth / distanceSqr * spot * spot : 1.0;
    light.color = _AdditionalLightsColor[index].rgb;
    light.shadowAttenuation = 1.0;
    return light;
}

float3 LightingLambert(float3 lightColor, float3 lightDir, float3 normal)
{
    return lightColor * saturate(dot(normal, lightDir));
}

// The ambient probe: L0 + L1 (the A coefficients with w as the constant) + L2.
float3 SampleSH(float3 normalWS)
{
    float4 n = float4(normalWS, 1.0);
    float3 l01 = float3(dot(unity_SHAr, n), dot(unity_SHAg, n), dot(unity_SHAb, n));
    float4 b = n.xyzz * n.yzzx;
    float3 l2 = float3(dot(unity_SHBr, b), dot(unity_SHBg, b), dot(unity_SHBb, b)) + unity_SHC.rgb * (n.x * n.x - n.y * n.y);
    return max(float3(0.0, 0.0, 0.0), l01 + l2);
}

float3 VertexLighting(float3 positionWS, float3 normalWS)
{
    float3 color = float3(0.0, 0.0, 0.0);
#if defined(_ADDITIONAL_LIGHTS_VERTEX)
    int count = GetAdditionalLightsCount();
    for (int i = 0; i < count; i++)
    {
        Light light = GetAdditionalLight(i, positionWS);
        color += LightingLambert(light.color * light.distanceAttenuation, light.direction, normalWS);
    }
#endif
    return color;
}

float4 UniversalFragmentBlinnPhong(InputData inputData, float3 diffuse, float4 specularGloss, float smoothness, float3 emission, float alpha)
{
    Light mainLight = GetMainLight(inputData.shadowCoord);
    float3 attenuated = mainLight.color * (mainLight.distanceAttenuation * mainLight.shadowAttenuation);
    float3 diffuseColor = inputData.bakedGI + LightingLambert(attenuated, mainLight.direction, inputData.normalWS);
#if defined(GPUANIM_STAND_IN_PIXEL_LIGHTS)
    int count = GetAdditionalLightsCount();
    for (int i = 0; i < count; i++)
    {
        Light light = GetAdditionalLight(i, inputData.positionWS);
        diffuseColor += LightingLambert(light.color * (light.distanceAttenuation * light.shadowAttenuation), light.direction, inputData.normalWS);
    }
#endif
#if defined(_ADDITIONAL_LIGHTS_VERTEX)
    diffuseColor += inputData.vertexLighting;
#endif
    return float4(diffuseColor * diffuse + emission, alpha);
}

#endif
