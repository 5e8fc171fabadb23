// GPU Anim Baker: the animated vertex from the material and per-instance properties, shared
// by the Built-in RP and URP passes. Included after the properties and the maps (_AnimMap,
// _AnimMapLow, sampler_AnimMap, sampler_GPUAnim_PointClamp) are declared and
// GPUANIM_INSTANCE(name) reads a per-instance property.

#ifndef GPUANIMBAKER_VERTEX_HLSL
#define GPUANIMBAKER_VERTEX_HLSL

// The package's clock (GPUAnimClock): scaled seconds that only move forward, the same in every
// pipeline, set once per frame for all materials; and its value the frame before, for motion
// vectors. Not material properties.
float _GPUAnimTime;
float _GPUAnimTimePrevious;

// The clip played and the clip cross-faded from, from the material and per-instance properties.
void GPUAnimInstancePlayback(out GPUAnimPlayback to, out GPUAnimPlayback from)
{
    GPUAnimMakePlaybacks(GPUANIM_INSTANCE(_AnimClip), GPUANIM_INSTANCE(_AnimLength), GPUANIM_INSTANCE(_AnimTime),
        GPUANIM_INSTANCE(_AnimClipFrom), GPUANIM_INSTANCE(_AnimTimeFrom), to, from);
}

// The animated vertex at clock time `now`.
GPUAnimVertex GPUAnimAnimateVertexAt(float2 uv3, float now)
{
    GPUAnimPlayback to, from;
    GPUAnimInstancePlayback(to, from);
    return GPUAnimAnimate(_AnimMap, _AnimMapLow, sampler_AnimMap, sampler_GPUAnim_PointClamp,
        _AnimMap_TexelSize, uv3, now, to, from,
        GPUANIM_INSTANCE(_AnimFade), _SamplerParams, _SamplerScale,
        float4(_CopyCount, _FadeStep, _AnimStep, 0.0), _OffsetStep.xyz,
        _HardwareBlend > 0.5, GPUANIM_PLAY_MODE, GPUANIM_DISPLAY_MODE, GPUANIM_PRECISION);
}

// The animated vertex this frame.
GPUAnimVertex GPUAnimAnimateVertex(float2 uv3)
{
    return GPUAnimAnimateVertexAt(uv3, _GPUAnimTime);
}

// The triangle's own normal from the screen derivatives of its world position, turned towards
// the camera (whatever the API's derivative signs, the visible side faces it): what the unlit
// depth-normals passes write, and what a lit pass draws when the bake stored no normals.
float3 GPUAnimFlatNormalWS(float3 positionWS, float3 cameraPositionWS)
{
    float3 normal = cross(ddy(positionWS), ddx(positionWS));
    normal *= rsqrt(max(dot(normal, normal), 1e-30));
    return dot(normal, cameraPositionWS - positionWS) < 0.0 ? -normal : normal;
}

#if defined(GPUANIM_NORMALS)
// The lit shaders (their inputs define GPUANIM_NORMALS and declare _AnimNormalMap and
// _HasAnimNormals): the animated model-space normal at clock time `now`, at the same moment as
// GPUAnimAnimateVertexAt (afterimage copy, cross-fade); (0, 0, 0) when the bake stored no
// normals (_HasAnimNormals 0), for which the passes use the triangle's own (flat) normal.
float3 GPUAnimAnimateNormalAt(float2 uv3, float now)
{
    GPUAnimPlayback to, from;
    GPUAnimInstancePlayback(to, from);
    float3 normal = GPUAnimAnimateNormal(_AnimNormalMap, sampler_GPUAnim_PointClamp, _AnimMap_TexelSize, uv3, now,
        to, from, GPUANIM_INSTANCE(_AnimFade), float4(_CopyCount, _FadeStep, _AnimStep, 0.0), _OffsetStep.xyz,
        GPUANIM_PLAY_MODE, GPUANIM_DISPLAY_MODE);
    return _HasAnimNormals > 0.5 ? normal : float3(0.0, 0.0, 0.0);
}

// The animated normal this frame.
float3 GPUAnimAnimateNormalOS(float2 uv3)
{
    return GPUAnimAnimateNormalAt(uv3, _GPUAnimTime);
}
#endif

#endif // GPUANIMBAKER_VERTEX_HLSL
