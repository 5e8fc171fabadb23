namespace GPUAnimBaker
{
    /// <summary>A float4 shader property, engine-free.</summary>
    internal struct Float4
    {
        public float X, Y, Z, W;

        public Float4(float x, float y, float z, float w)
        {
            X = x; Y = y; Z = z; W = w;
        }

        public override string ToString() => $"({X}, {Y}, {Z}, {W})";
    }

    /// <summary>
    /// The per-instance shader properties of one player (Documentation~/shaders.md): what the
    /// GPUAnimPlayer writes into its renderers' MaterialPropertyBlock, and only when they change.
    /// </summary>
    internal struct PlaybackProperties
    {
        /// <summary><c>_AnimClip</c>: first row, frames, rows per frame, loop.</summary>
        public Float4 Clip;

        /// <summary><c>_AnimLength</c>.</summary>
        public float Length;

        /// <summary><c>_AnimTime</c>: start time, time offset, speed, fade-out finish time (negative: not ended).</summary>
        public Float4 Time;

        /// <summary><c>_AnimFade</c>: fade-in, fade-out, cross-fade start time, cross-fade duration.</summary>
        public Float4 Fade;

        /// <summary><c>_AnimClipFrom</c>: the clip cross-faded from.</summary>
        public Float4 ClipFrom;

        /// <summary><c>_AnimTimeFrom</c>: start time, time offset, speed, length of the clip cross-faded from.</summary>
        public Float4 TimeFrom;

        public static Float4 ClipVector(PlayerClip clip) =>
            new Float4(clip.FirstRow, clip.FrameCount, clip.RowsPerFrame, clip.Loop ? 1f : 0f);
    }
}
