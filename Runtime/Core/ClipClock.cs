using System;

namespace GPUAnimBaker
{
    /// <summary>
    /// The shader's play-time rules (Shaders/GPUAnimDecode.hlsl, <c>GPUAnimClipTime</c> and <c>GPUAnimFramesAt</c>)
    /// in C#, for players that run on the CPU (the root motion of RootTrack). The shader tests hold the two to each
    /// other: gpuanim-player-trace --clock prints these frames and the shader on llvmpipe must show them.
    /// </summary>
    internal static class ClipClock
    {
        /// <summary>As <c>GPUAnimClipTime</c>: once clamps to [0, length]; ping-pong folds 2 lengths; loop wraps to [0, length).</summary>
        public static double ClipTime(double time, double length, AnimPlayMode mode)
        {
            if (mode == AnimPlayMode.Once) return Math.Min(Math.Max(time, 0.0), length);
            if (mode == AnimPlayMode.PingPong)
            {
                var phase = time / (2.0 * length);
                phase -= Math.Floor(phase);
                return (1.0 - Math.Abs(2.0 * phase - 1.0)) * length;
            }
            var cycle = time / length;
            return (cycle - Math.Floor(cycle)) * length;
        }

        /// <summary>Whole cycles before <paramref name="time"/> in loop play (floor of time / length); 0 in once and ping-pong play.</summary>
        public static long Cycles(double time, double length, AnimPlayMode mode) =>
            mode == AnimPlayMode.Loop ? (long)Math.Floor(time / length) : 0;

        /// <summary>
        /// As <c>GPUAnimFramesAt</c>: the frames around a clip time and the weight of the second. A clip sampled as
        /// a loop blends its last frame into frame 0; a time within a thousandth of a frame of a sample is that sample.
        /// </summary>
        public static void FramesAt(double clipTime, double length, int frames, bool loopSampled,
            out int frame0, out int frame1, out double weight)
        {
            bool wrapped;
            FramesAt(clipTime, length, frames, loopSampled, out frame0, out frame1, out weight, out wrapped);
        }

        /// <summary>As the other overload; <paramref name="wrapped"/>: a loop's time at or past its length, shown as frame 0.</summary>
        public static void FramesAt(double clipTime, double length, int frames, bool loopSampled,
            out int frame0, out int frame1, out double weight, out bool wrapped)
        {
            wrapped = false;
            double intervals = loopSampled ? frames : Math.Max(frames - 1.0, 1.0);
            var position = clipTime / length * intervals;
            var nearest = Math.Floor(position + 0.5);
            position = Math.Abs(position - nearest) < 1e-3 ? nearest : position;
            if (loopSampled)
            {
                var whole = Math.Floor(position);
                weight = position - whole;
                wrapped = whole >= frames;
                var f0 = wrapped ? whole - frames : whole;
                frame0 = (int)f0;
                frame1 = f0 + 1.0 >= frames ? 0 : (int)f0 + 1;
            }
            else
            {
                var f0 = Math.Min(Math.Floor(position), Math.Max(frames - 2.0, 0.0));
                weight = Math.Min(Math.Max(position - f0, 0.0), 1.0);
                frame0 = (int)f0;
                frame1 = (int)Math.Min(f0 + 1.0, frames - 1.0);
            }
        }
    }
}
