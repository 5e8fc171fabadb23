// GPU Anim Baker: decode of baked vertex animation maps.
//
// Pure HLSL: no Unity include, no uniforms, no keywords. Everything comes in as
// arguments, so the same functions serve the Built-in RP and URP shaders and the Shader
// Graph custom function (ShaderGraph/GPUAnimShaderGraph.hlsl). The bundle format it decodes is
// Documentation~/bundle-format.md; the names here follow it.
//
// Maps are read as linear data with explicit-LOD fetches in the vertex stage; the vertex id
// comes from the mesh (UV3.x), not from a system-value semantic, and no texture array is used:
// it runs at shader target 3.0, OpenGL ES 3.0 included.
//
// How the maps reach the decode: as DX11-style textures and sampler states, which every API
// the package runs on takes at target 3.0 (all but OpenGL ES 2.0, which the shaders exclude).
// A host declares its maps at full precision (Texture2D_float, TEXTURE2D_FLOAT: on mobile a
// plain texture samples at half precision, which would lose rgb24x2 most of its bits) and
// defines GPUANIM_MAP_PARAM(name) as the same declaration before including this file.
// Two samplers come with them: the map's own (bilinear where the baker made the map bilinear,
// read only for the one-fetch frame blend) and a point sampler for every other fetch, which
// returns exactly the texel at the sample point, so no neighbour can bleed in.

#ifndef GPUANIMBAKER_DECODE_HLSL
#define GPUANIMBAKER_DECODE_HLSL

#ifndef GPUANIM_MAP_PARAM
#define GPUANIM_MAP_PARAM(name) Texture2D name
#endif

// The maps of a map set as parameters and as arguments: the map (high bytes in rgb24x2), its
// low-byte map (read only in rgb24x2), the map's sampler and the point sampler.
#define GPUANIM_MAPS_PARAMS GPUANIM_MAP_PARAM(map), GPUANIM_MAP_PARAM(mapLow), SamplerState mapSampler, SamplerState pointSampler
#define GPUANIM_MAPS_ARGS map, mapLow, mapSampler, pointSampler

// Play modes: how play time maps to clip time.
#define GPUANIM_PLAY_LOOP 0
#define GPUANIM_PLAY_ONCE 1
#define GPUANIM_PLAY_PINGPONG 2

// Precision modes (bundle-format.md, "Precision modes and decoding").
#define GPUANIM_PRECISION_RGB24 0
#define GPUANIM_PRECISION_RGB24_AXIS 1
#define GPUANIM_PRECISION_RGB24X2 2
#define GPUANIM_PRECISION_HALF 3

// Display modes: the normal pose and the afterimage looks.
#define GPUANIM_DISPLAY_NORMAL 0
#define GPUANIM_DISPLAY_TRAIL 1
#define GPUANIM_DISPLAY_TRAIL_SKIP 2
#define GPUANIM_DISPLAY_MOTION_BLUR 3
#define GPUANIM_DISPLAY_TRAIL_DRIFT 4
#define GPUANIM_DISPLAY_TRAIL_SKIP_DRIFT 5

// The two frames around a clip time and the weight of the second.
struct GPUAnimFrames
{
    float frame0;
    float frame1;
    float weight;
};

// One copy of an afterimage trail: the play time it shows, its alpha and offset.
struct GPUAnimCopy
{
    float time;
    float alpha;
    float3 offset;
};

// Clip time in [0, length] for a play time in seconds (loop: [0, length)).
float GPUAnimClipTime(float time, float length, int playMode)
{
    if (playMode == GPUANIM_PLAY_ONCE)
        return clamp(time, 0.0, length);
    if (playMode == GPUANIM_PLAY_PINGPONG)
    {
        float phase = time / (2.0 * length);
        phase -= floor(phase);
        return (1.0 - abs(2.0 * phase - 1.0)) * length;
    }
    float cycle = time / length;
    return (cycle - floor(cycle)) * length;
}

// The frames of a clip around a clip time. clip = (firstRow, frames, rowsPerFrame, loop).
// A clip sampled as a loop covers [0, length) and blends its last frame into frame 0;
// one sampled as not looping has its final pose as its last frame.
GPUAnimFrames GPUAnimFramesAt(float clipTime, float length, float4 clip)
{
    float frames = clip.y;
    bool loopSampled = clip.w > 0.5;
    float intervals = loopSampled ? frames : max(frames - 1.0, 1.0);
    float position = clipTime / length * intervals;
    // A time within a thousandth of a frame of a sample shows that sample exactly: float
    // rounding would otherwise blend in 1/256 of a neighbour (the filter-weight precision).
    float nearest = floor(position + 0.5);
    position = abs(position - nearest) < 1e-3 ? nearest : position;
    GPUAnimFrames result;
    if (loopSampled)
    {
        float whole = floor(position);
        result.weight = position - whole;
        result.frame0 = whole >= frames ? whole - frames : whole;
        result.frame1 = result.frame0 + 1.0 >= frames ? 0.0 : result.frame0 + 1.0;
    }
    else
    {
        result.frame0 = min(floor(position), max(frames - 2.0, 0.0));
        result.weight = saturate(position - result.frame0);
        result.frame1 = min(result.frame0 + 1.0, frames - 1.0);
    }
    return result;
}

// Texel-centre UV of a vertex in a frame row (plus a row fraction for hardware blending).
// texelSize = (1 / width, 1 / height, width, height), as Unity's _TexelSize.
float2 GPUAnimTexelUV(float vertexId, float frame, float rowFraction, float4 clip, float4 texelSize)
{
    float rowInFrame = floor((vertexId + 0.5) * texelSize.x);
    float x = vertexId - rowInFrame * texelSize.z;
    float row = clip.x + frame * clip.z + rowInFrame;
    return float2((x + 0.5) * texelSize.x, (row + 0.5 + rowFraction) * texelSize.y);
}

// Lerp that returns a exactly at w = 0 and b exactly at w = 1.
float3 GPUAnimLerp(float3 a, float3 b, float w)
{
    return a * (1.0 - w) + b * w;
}

// Stored values (0..1 per channel; the high and low map values for rgb24x2) to model space.
// samplerParams = (offset xyz, uniform scale w); samplerScale = (per-axis scale xyz, 0).
float3 GPUAnimDecodePosition(float3 stored, float3 storedLow, float4 samplerParams, float4 samplerScale, int precision)
{
    if (precision == GPUANIM_PRECISION_HALF)
        return stored;
    if (precision == GPUANIM_PRECISION_RGB24)
        return stored * samplerParams.w + samplerParams.xyz;
    if (precision == GPUANIM_PRECISION_RGB24X2)
        stored = (stored * 65280.0 + storedLow * 255.0) / 65535.0;
    return stored * samplerScale.xyz + samplerParams.xyz;
}

// A normal stored as oct24 (bundle-format.md, "Normal encodings"): the fetched texel (0..1 per
// channel) back to its bytes, the two 12-bit octahedral codes, and the unit normal.
float3 GPUAnimDecodeNormalOct24(float3 stored)
{
    float3 bytes = floor(stored * 255.0 + 0.5);
    float highG = floor(bytes.y / 16.0);
    float2 codes = float2(bytes.x * 16.0 + highG, (bytes.y - highG * 16.0) * 256.0 + bytes.z);
    float2 p = codes * (2.0 / 4095.0) - 1.0;
    float3 n = float3(p, 1.0 - abs(p.x) - abs(p.y));
    float fold = max(-n.z, 0.0);
    // The lower half folds over the diagonals; sign(0) counts as +1, as the encoder has it.
    n.x += p.x >= 0.0 ? -fold : fold;
    n.y += p.y >= 0.0 ? -fold : fold;
    return normalize(n);
}

// Normal of a vertex between two frames, in model space: two exact fetches of the normal map
// (point-sampled: the packed codes do not interpolate), each decoded, then blended and
// renormalized. Two opposite normals (a 180-degree turn within one frame) keep the first.
float3 GPUAnimSampleNormal(GPUANIM_MAP_PARAM(normalMap), SamplerState pointSampler, float4 texelSize, float vertexId,
    GPUAnimFrames frames, float4 clip)
{
    float2 uv0 = GPUAnimTexelUV(vertexId, frames.frame0, 0.0, clip, texelSize);
    float2 uv1 = GPUAnimTexelUV(vertexId, frames.frame1, 0.0, clip, texelSize);
    float3 n0 = GPUAnimDecodeNormalOct24(normalMap.SampleLevel(pointSampler, uv0, 0.0).rgb);
    float3 n1 = GPUAnimDecodeNormalOct24(normalMap.SampleLevel(pointSampler, uv1, 0.0).rgb);
    float3 n = GPUAnimLerp(n0, n1, frames.weight);
    float length2 = dot(n, n);
    return length2 > 1e-12 ? n * rsqrt(length2) : n0;
}

// Whether one bilinear fetch can blend the two frames: adjacent rows of one clip in one
// 8-bit map (the baker filters exactly those maps bilinearly; rgb24x2's split bytes do not
// interpolate, and half maps are point-sampled).
bool GPUAnimCanBlendInHardware(GPUAnimFrames frames, float4 clip, int precision)
{
    return (precision == GPUANIM_PRECISION_RGB24 || precision == GPUANIM_PRECISION_RGB24_AXIS)
        && clip.z == 1.0 && frames.frame1 == frames.frame0 + 1.0;
}

// Position of a vertex between two frames, in model space. mapLow is read only in rgb24x2.
// hardwareBlend: use one filtered fetch where GPUAnimCanBlendInHardware allows it (the map
// must then be bilinear-filtered); otherwise two exact fetches at texel centres and a lerp.
float3 GPUAnimSamplePosition(GPUANIM_MAPS_PARAMS, float4 texelSize, float vertexId,
    GPUAnimFrames frames, float4 clip, float4 samplerParams, float4 samplerScale, int precision, bool hardwareBlend)
{
    if (hardwareBlend && GPUAnimCanBlendInHardware(frames, clip, precision))
    {
        float2 uv = GPUAnimTexelUV(vertexId, frames.frame0, frames.weight, clip, texelSize);
        return GPUAnimDecodePosition(map.SampleLevel(mapSampler, uv, 0.0).rgb, 0.0, samplerParams, samplerScale, precision);
    }
    float2 uv0 = GPUAnimTexelUV(vertexId, frames.frame0, 0.0, clip, texelSize);
    float2 uv1 = GPUAnimTexelUV(vertexId, frames.frame1, 0.0, clip, texelSize);
    float3 stored = GPUAnimLerp(map.SampleLevel(pointSampler, uv0, 0.0).rgb, map.SampleLevel(pointSampler, uv1, 0.0).rgb, frames.weight);
    float3 storedLow = 0.0;
    if (precision == GPUANIM_PRECISION_RGB24X2)
        storedLow = GPUAnimLerp(mapLow.SampleLevel(pointSampler, uv0, 0.0).rgb, mapLow.SampleLevel(pointSampler, uv1, 0.0).rgb, frames.weight);
    return GPUAnimDecodePosition(stored, storedLow, samplerParams, samplerScale, precision);
}

// Copy copyIndex (0 = the live pose) of an afterimage trail of copyCount copies at play time
// `time`. Trails: copy k shows time - k * animStep with alpha 1 - k * fadeStep; the drifting
// looks add an offset of k * offsetStep. The frame-skipping looks quantize each copy's time
// down to a multiple of animStep, so copies jump from pose to pose. Motion blur divides the
// alpha of copy k by (copyCount - k), so copies drawn oldest first average out evenly.
// The normal look hides every copy but the live one.
GPUAnimCopy GPUAnimAfterimage(float copyIndex, float copyCount, float time, float fadeStep, float animStep,
    float3 offsetStep, int displayMode)
{
    GPUAnimCopy copy;
    float k = copyIndex;
    copy.time = time - k * animStep;
    copy.alpha = saturate(1.0 - k * fadeStep);
    copy.offset = 0.0;
    bool skip = displayMode == GPUANIM_DISPLAY_TRAIL_SKIP || displayMode == GPUANIM_DISPLAY_TRAIL_SKIP_DRIFT;
    if (skip && k > 0.0 && animStep > 0.0)
        copy.time = floor(copy.time / animStep) * animStep;
    if (displayMode == GPUANIM_DISPLAY_TRAIL_DRIFT || displayMode == GPUANIM_DISPLAY_TRAIL_SKIP_DRIFT)
        copy.offset = k * offsetStep;
    if (displayMode == GPUANIM_DISPLAY_MOTION_BLUR)
        copy.alpha /= max(copyCount - k, 1.0);
    if (displayMode == GPUANIM_DISPLAY_NORMAL)
    {
        copy.time = time;
        copy.alpha = k > 0.0 ? 0.0 : 1.0;
    }
    return copy;
}

// Fade alpha at time `now`: fading in from the start time until ended, then fading out to
// reach 0 at endTime, the fade-out's finish (negative: not ended; shader time is never
// negative). Fade-in is ignored once ended, so a player that ends during fade-in picks a
// finish time that continues from the alpha reached. The CPU writes both once.
float GPUAnimFadeAlpha(float now, float startTime, float endTime, float fadeIn, float fadeOut)
{
    if (endTime >= 0.0)
        return fadeOut > 0.0 ? saturate((endTime - now) / fadeOut) : (now < endTime ? 1.0 : 0.0);
    return fadeIn > 0.0 ? saturate((now - startTime) / fadeIn) : (now >= startTime ? 1.0 : 0.0);
}

// Play time in animation seconds: animTime = (startTime, timeOffset, speed, endTime).
float GPUAnimPlayTime(float now, float4 animTime)
{
    return (now - animTime.x) * animTime.z + animTime.y;
}

// One clip playing: clip = (firstRow, frames, rowsPerFrame, loop), its length, and
// time = (startTime, timeOffset, speed, fade-out finish time).
struct GPUAnimPlayback
{
    float4 clip;
    float length;
    float4 time;
};

GPUAnimPlayback GPUAnimMakePlayback(float4 clip, float length, float4 time)
{
    GPUAnimPlayback playback;
    playback.clip = clip;
    playback.length = length;
    playback.time = time;
    return playback;
}

// The clip played and the clip cross-faded from, from the six per-instance properties
// (_AnimClip, _AnimLength, _AnimTime, _AnimClipFrom, _AnimTimeFrom; timeFrom.w is the length of
// the clip faded from, which never ends on its own).
void GPUAnimMakePlaybacks(float4 clip, float length, float4 time, float4 clipFrom, float4 timeFrom,
    out GPUAnimPlayback to, out GPUAnimPlayback from)
{
    to = GPUAnimMakePlayback(clip, length, time);
    from = GPUAnimMakePlayback(clipFrom, timeFrom.w, float4(timeFrom.xyz, -1.0));
}

// An animated vertex: model-space position and alpha (fade x afterimage copy).
struct GPUAnimVertex
{
    float3 positionOS;
    float alpha;
};

// Position of a vertex for a playback at play time delayed by `delay` (afterimage copies).
float3 GPUAnimPoseAt(GPUANIM_MAPS_PARAMS, float4 texelSize, float vertexId, float playTime,
    GPUAnimPlayback playback, float4 samplerParams, float4 samplerScale, bool hardwareBlend, int playMode, int precision)
{
    float clipTime = GPUAnimClipTime(playTime, playback.length, playMode);
    GPUAnimFrames frames = GPUAnimFramesAt(clipTime, playback.length, playback.clip);
    return GPUAnimSamplePosition(GPUANIM_MAPS_ARGS, texelSize, vertexId, frames, playback.clip,
        samplerParams, samplerScale, precision, hardwareBlend);
}

// Normal of a vertex for a playback at a play time (as GPUAnimPoseAt for positions).
float3 GPUAnimNormalAt(GPUANIM_MAP_PARAM(normalMap), SamplerState pointSampler, float4 texelSize, float vertexId,
    float playTime, GPUAnimPlayback playback, int playMode)
{
    float clipTime = GPUAnimClipTime(playTime, playback.length, playMode);
    GPUAnimFrames frames = GPUAnimFramesAt(clipTime, playback.length, playback.clip);
    return GPUAnimSampleNormal(normalMap, pointSampler, texelSize, vertexId, frames, playback.clip);
}

// What one vertex shows at clock time `now`: its afterimage copy (the play time it shows, its
// alpha and offset), the play time in the clip cross-faded from, and the cross-fade weight of
// the clip playing (1: no cross-fade).
struct GPUAnimMoment
{
    GPUAnimCopy copy;
    float fromTime;
    float weight;
};

GPUAnimMoment GPUAnimMomentAt(float2 uv3, float now, GPUAnimPlayback to, GPUAnimPlayback from, float4 fade,
    float4 afterimage, float3 offsetStep, int displayMode)
{
    GPUAnimMoment moment;
    float playTime = GPUAnimPlayTime(now, to.time);
    moment.copy = GPUAnimAfterimage(uv3.y, afterimage.x, playTime, afterimage.y, afterimage.z, offsetStep, displayMode);
    moment.weight = fade.w > 0.0 ? saturate((now - fade.z) / fade.w) : 1.0;
    // The copy keeps its delay in the clip it fades from.
    moment.fromTime = GPUAnimPlayTime(now, from.time) + (moment.copy.time - playTime);
    return moment;
}

// The whole decode of one vertex. uv3 = (vertex id, copy index) from the mesh's UV3.
// `to` is the clip playing; `from` the clip it cross-fades from, weighted out over
// fade.zw = (cross-fade start time, duration); fade.xy = (fade-in, fade-out) seconds.
// afterimage = (copyCount, fadeStep, animStep, unused).
GPUAnimVertex GPUAnimAnimate(GPUANIM_MAPS_PARAMS, float4 texelSize, float2 uv3, float now,
    GPUAnimPlayback to, GPUAnimPlayback from, float4 fade, float4 samplerParams, float4 samplerScale,
    float4 afterimage, float3 offsetStep, bool hardwareBlend, int playMode, int displayMode, int precision)
{
    GPUAnimMoment moment = GPUAnimMomentAt(uv3, now, to, from, fade, afterimage, offsetStep, displayMode);
    float3 position = GPUAnimPoseAt(GPUANIM_MAPS_ARGS, texelSize, uv3.x, moment.copy.time, to,
        samplerParams, samplerScale, hardwareBlend, playMode, precision);
    if (moment.weight < 1.0)
    {
        float3 fromPosition = GPUAnimPoseAt(GPUANIM_MAPS_ARGS, texelSize, uv3.x, moment.fromTime, from,
            samplerParams, samplerScale, hardwareBlend, playMode, precision);
        position = GPUAnimLerp(fromPosition, position, moment.weight);
    }
    GPUAnimVertex result;
    result.positionOS = position + moment.copy.offset;
    result.alpha = moment.copy.alpha * GPUAnimFadeAlpha(now, to.time.x, to.time.w, fade.x, fade.y);
    return result;
}

// The model-space normal of the same vertex at the same moment (a cross-fade blends the two
// clips' normals and renormalizes). The normal map shares the positions' texel address.
float3 GPUAnimAnimateNormal(GPUANIM_MAP_PARAM(normalMap), SamplerState pointSampler, float4 texelSize, float2 uv3,
    float now, GPUAnimPlayback to, GPUAnimPlayback from, float4 fade, float4 afterimage, float3 offsetStep,
    int playMode, int displayMode)
{
    GPUAnimMoment moment = GPUAnimMomentAt(uv3, now, to, from, fade, afterimage, offsetStep, displayMode);
    float3 normal = GPUAnimNormalAt(normalMap, pointSampler, texelSize, uv3.x, moment.copy.time, to, playMode);
    if (moment.weight < 1.0)
    {
        float3 fromNormal = GPUAnimNormalAt(normalMap, pointSampler, texelSize, uv3.x, moment.fromTime, from, playMode);
        float3 n = GPUAnimLerp(fromNormal, normal, moment.weight);
        normal = dot(n, n) > 1e-12 ? normalize(n) : normal;
    }
    return normal;
}

// A tangent for normal mapping with an animated normal: the bind-pose tangent turned by the
// shortest rotation that takes the bind-pose normal to the animated one (Rodrigues' formula for
// the rotation about bindNormal x normal), then made orthogonal to the animated normal. The
// skinning's twist about the normal is not in a normal, so it is lost: the tangent frame keeps
// the bind pose's turn about the normal. A bind normal opposite the animated one, or a missing
// bind normal or tangent, falls back to the bind tangent (or any axis) projected on the
// animated normal's plane. All three are model-space; the result is a unit vector.
float3 GPUAnimRotateTangent(float3 bindNormal, float3 normal, float3 bindTangent)
{
    float3 axis = cross(bindNormal, normal);
    float c = dot(bindNormal, normal);
    float3 tangent = bindTangent;
    if (c > -0.999 && dot(bindNormal, bindNormal) > 0.25)
        tangent = bindTangent * c + cross(axis, bindTangent) + axis * (dot(axis, bindTangent) / (1.0 + c));
    tangent -= normal * dot(normal, tangent);
    float length2 = dot(tangent, tangent);
    if (length2 < 1e-8)
    {
        float3 other = abs(normal.x) < 0.9 ? float3(1.0, 0.0, 0.0) : float3(0.0, 1.0, 0.0);
        tangent = other - normal * dot(normal, other);
        length2 = dot(tangent, tangent);
    }
    return tangent * rsqrt(length2);
}

#endif // GPUANIMBAKER_DECODE_HLSL
