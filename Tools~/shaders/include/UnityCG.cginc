// Test-only stub of the Built-in RP's UnityCG.cginc (with UnityShaderVariables and the
// shadow-caster and fog macros the package uses).
#ifndef UNITY_CG_INCLUDED
#define UNITY_CG_INCLUDED

#include "HLSLSupportStub.hlsl"

float4 _Time;
float4x4 unity_ObjectToWorld;
float4x4 unity_MatrixVP;
float4 unity_LightShadowBias;
float4 unity_FogParams;
float4 unity_FogColor;

#define UNITY_INITIALIZE_OUTPUT(type, name) name = (type)0;
#define TRANSFORM_TEX(tex, name) (tex.xy * name##_ST.xy + name##_ST.zw)

float4 UnityObjectToClipPos(float3 positionOS)
{
    return mul(unity_MatrixVP, mul(unity_ObjectToWorld, float4(positionOS, 1.0)));
}

float4 UnityObjectToClipPos(float4 positionOS)
{
    return UnityObjectToClipPos(positionOS.xyz);
}

// Shadow caster (directional and spot lights: SHADOWS_DEPTH).
float4 UnityApplyLinearShadowBias(float4 clipPos)
{
    clipPos.z += saturate(unity_LightShadowBias.x / clipPos.w);
    return clipPos;
}

#define V2F_SHADOW_CASTER float4 pos : SV_POSITION
#define TRANSFER_SHADOW_CASTER(o) o.pos = UnityObjectToClipPos(v.vertex.xyz); o.pos = UnityApplyLinearShadowBias(o.pos);
#define SHADOW_CASTER_FRAGMENT(i) return 0;

// Fog.
#if defined(FOG_LINEAR) || defined(FOG_EXP) || defined(FOG_EXP2)
    #define UNITY_FOG_COORDS(idx) float1 fogCoord : TEXCOORD##idx;
    #define UNITY_TRANSFER_FOG(o, outpos) o.fogCoord = (outpos).z;
    #define UNITY_APPLY_FOG_COLOR(coord, col, fogCol) col.rgb = lerp((fogCol).rgb, (col).rgb, saturate(coord * unity_FogParams.z + unity_FogParams.w));
#else
    #define UNITY_FOG_COORDS(idx)
    #define UNITY_TRANSFER_FOG(o, outpos)
    #define UNITY_APPLY_FOG_COLOR(coord, col, fogCol)
#endif
#define UNITY_APPLY_FOG(coord, col) UNITY_APPLY_FOG_COLOR(coord, col, unity_FogColor)

#endif
