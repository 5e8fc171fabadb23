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

// The animated vertex at clock time `now`.
GPUAnimVertex GPUAnimAnimateVertexAt(float2 uv3, float now)
{
    float4 timeFrom = GPUANIM_INSTANCE(_AnimTimeFrom);
    GPUAnimPlayback to = GPUAnimMakePlayback(GPUANIM_INSTANCE(_AnimClip), GPUANIM_INSTANCE(_AnimLength),
        GPUANIM_INSTANCE(_AnimTime));
    GPUAnimPlayback from = GPUAnimMakePlayback(GPUANIM_INSTANCE(_AnimClipFrom), timeFrom.w,
        float4(timeFrom.xyz, -1.0));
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

#endif // GPUANIMBAKER_VERTEX_HLSL
