// Test-only stub of the Built-in RP's AutoLight.cginc: the lighting-coordinate and attenuation
// macros with Unity's names, written from what they compute: the light's falloff texture for
// point and spot lights (cookies read as 1), and no shadow map (shadow attenuation 1).
#ifndef AUTOLIGHT_INCLUDED
#define AUTOLIGHT_INCLUDED

#include "UnityCG.cginc"

#if defined(POINT) || defined(SPOT) || defined(POINT_COOKIE)
sampler2D _LightTexture0;
float4x4 unity_WorldToLight;
#endif

// Shadow coordinates are computed in the vertex stage from `v.vertex` and `a.pos`, as Unity's are.
#if defined(SHADOWS_SCREEN) || defined(SHADOWS_DEPTH)
    #define UNITY_SHADOW_COORDS(idx1) float4 _ShadowCoord : TEXCOORD##idx1;
    #define UNITY_TRANSFER_SHADOW(a, coord) a._ShadowCoord = mul(unity_MatrixVP, mul(unity_ObjectToWorld, v.vertex));
#elif defined(SHADOWS_CUBE)
    #define UNITY_SHADOW_COORDS(idx1) float3 _ShadowCoord : TEXCOORD##idx1;
    #define UNITY_TRANSFER_SHADOW(a, coord) a._ShadowCoord = mul(unity_ObjectToWorld, v.vertex).xyz - _LightPositionRange.xyz;
#else
    #define UNITY_SHADOW_COORDS(idx1)
    #define UNITY_TRANSFER_SHADOW(a, coord)
#endif
#define UNITY_SHADOW_ATTENUATION(a, worldPos) 1.0

#define UNITY_LIGHTING_COORDS(idx1, idx2) UNITY_SHADOW_COORDS(idx2)
#define UNITY_TRANSFER_LIGHTING(a, coord) UNITY_TRANSFER_SHADOW(a, coord)

#if defined(POINT) || defined(POINT_COOKIE)
    #define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) \
        float3 lightCoord = mul(unity_WorldToLight, float4(worldPos, 1.0)).xyz; \
        float destName = tex2D(_LightTexture0, dot(lightCoord, lightCoord).xx).r * UNITY_SHADOW_ATTENUATION(input, worldPos);
#elif defined(SPOT)
    #define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) \
        float4 lightCoord = mul(unity_WorldToLight, float4(worldPos, 1.0)); \
        float destName = (lightCoord.z > 0.0 ? 1.0 : 0.0) * tex2D(_LightTexture0, dot(lightCoord.xyz, lightCoord.xyz).xx).r * UNITY_SHADOW_ATTENUATION(input, worldPos);
#else
    #define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) float destName = UNITY_SHADOW_ATTENUATION(input, worldPos);
#endif

#endif
