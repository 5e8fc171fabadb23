// GPU Anim Baker: material keywords to the constants of GPUAnimDecode.hlsl.
// With no keyword of a group enabled, the first of the group applies.

#ifndef GPUANIMBAKER_KEYWORDS_HLSL
#define GPUANIMBAKER_KEYWORDS_HLSL

#include "GPUAnimDecode.hlsl"

#if defined(_PLAY_ONCE)
    #define GPUANIM_PLAY_MODE GPUANIM_PLAY_ONCE
#elif defined(_PLAY_PINGPONG)
    #define GPUANIM_PLAY_MODE GPUANIM_PLAY_PINGPONG
#else
    #define GPUANIM_PLAY_MODE GPUANIM_PLAY_LOOP
#endif

#if defined(_DISPLAY_TRAIL)
    #define GPUANIM_DISPLAY_MODE GPUANIM_DISPLAY_TRAIL
#elif defined(_DISPLAY_TRAIL_SKIP)
    #define GPUANIM_DISPLAY_MODE GPUANIM_DISPLAY_TRAIL_SKIP
#elif defined(_DISPLAY_MOTION_BLUR)
    #define GPUANIM_DISPLAY_MODE GPUANIM_DISPLAY_MOTION_BLUR
#elif defined(_DISPLAY_TRAIL_DRIFT)
    #define GPUANIM_DISPLAY_MODE GPUANIM_DISPLAY_TRAIL_DRIFT
#elif defined(_DISPLAY_TRAIL_SKIP_DRIFT)
    #define GPUANIM_DISPLAY_MODE GPUANIM_DISPLAY_TRAIL_SKIP_DRIFT
#else
    #define GPUANIM_DISPLAY_MODE GPUANIM_DISPLAY_NORMAL
#endif

#if defined(_PRECISION_RGB24_AXIS)
    #define GPUANIM_PRECISION GPUANIM_PRECISION_RGB24_AXIS
#elif defined(_PRECISION_RGB24X2)
    #define GPUANIM_PRECISION GPUANIM_PRECISION_RGB24X2
#elif defined(_PRECISION_HALF)
    #define GPUANIM_PRECISION GPUANIM_PRECISION_HALF
#else
    #define GPUANIM_PRECISION GPUANIM_PRECISION_RGB24
#endif

// Alpha below which an opaque pixel, and any depth or shadow, is dropped: the same in every
// pass, so depth matches colour.
#define GPUANIM_ALPHA_CUTOFF 0.5

// Drops a pixel fainter than the cut-off (a fading pose, a faint afterimage copy), in every
// pass. A solid material (_BLEND_SOLID) never fades and compiles no discard at all, so
// tile-based GPUs keep early depth testing.
void GPUAnimClipAlpha(float alpha)
{
#if !defined(_BLEND_SOLID)
    clip(alpha - GPUANIM_ALPHA_CUTOFF);
#endif
}

// Fragment colour for a blend mode: opaque drops faded pixels, solid draws every pixel,
// additive fades by darkening, alpha blend fades by alpha.
float4 GPUAnimBlendColor(float4 color, float alpha)
{
#if defined(_BLEND_ADDITIVE)
    return float4(color.rgb * color.a * alpha, color.a * alpha);
#elif defined(_BLEND_ALPHA)
    return float4(color.rgb, color.a * alpha);
#else
    GPUAnimClipAlpha(alpha);
    return float4(color.rgb, 1.0);
#endif
}

#endif // GPUANIMBAKER_KEYWORDS_HLSL
