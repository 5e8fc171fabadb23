using System;

namespace GPUAnimBaker
{
    /// <summary>When to sample a clip: how many frames, and the time of each.</summary>
    internal readonly struct FramePlan
    {
        /// <summary>Number of frames (rows per vertex) the clip takes in the map.</summary>
        public readonly int FrameCount;

        /// <summary>Clip length in seconds.</summary>
        public readonly float Length;

        /// <summary>Whether the clip loops: it then covers [0, length), else [0, length].</summary>
        public readonly bool Loop;

        public FramePlan(int frames, float length, bool loop)
        {
            FrameCount = frames;
            Length = length;
            Loop = loop;
        }

        /// <summary>Seconds between two frames: length / frames when looping, length / (frames - 1) otherwise.</summary>
        public float FrameDuration
        {
            get
            {
                if (Loop) return Length / FrameCount;
                return FrameCount > 1 ? Length / (FrameCount - 1) : 0f;
            }
        }

        /// <summary>Clip time of frame <paramref name="frame"/> in seconds.</summary>
        public float TimeOf(int frame)
        {
            if (frame < 0 || frame >= FrameCount) throw new ArgumentOutOfRangeException(nameof(frame));
            // The last frame of a non-looping clip is exactly its length, free of rounding.
            if (!Loop && frame == FrameCount - 1) return Length;
            return (float)((double)frame * Length / (Loop ? FrameCount : Math.Max(1, FrameCount - 1)));
        }
    }

    /// <summary>The seed's frame-count rule, with an optional sample-rate override.</summary>
    internal static class FramePlanner
    {
        /// <summary>
        /// frames = ClosestPowerOfTwo(floor(rate x length)), where rate is the override when given
        /// (greater than 0) and the clip's frame rate otherwise. At least 1 frame for a looping clip
        /// and 2 for a non-looping one, so its first and final poses are both in the map.
        /// </summary>
        public static FramePlan Plan(float length, float frameRate, bool loop, float sampleRateOverride = 0f)
        {
            if (float.IsNaN(length) || float.IsInfinity(length) || length <= 0f)
                throw new BakeException($"clip length is {length} s; a clip needs a length greater than 0 to be baked");
            var rate = sampleRateOverride > 0f ? sampleRateOverride : frameRate;
            if (float.IsNaN(rate) || float.IsInfinity(rate) || rate <= 0f)
                throw new BakeException($"sample rate is {rate}; set a frame rate or a sample-rate override greater than 0");
            var raw = (int)Math.Min(int.MaxValue / 2, Math.Floor((double)rate * length));
            var frames = ClosestPowerOfTwo(raw);
            frames = Math.Max(frames, loop ? 1 : 2);
            return new FramePlan(frames, length, loop);
        }

        /// <summary>Same result as Unity's Mathf.ClosestPowerOfTwo: ties go to the larger power, 0 stays 0.</summary>
        public static int ClosestPowerOfTwo(int value)
        {
            if (value <= 0) return 0;
            var lower = 1;
            while (lower <= value / 2) lower <<= 1;
            var upper = lower << 1;
            return value - lower < upper - value ? lower : upper;
        }
    }
}
