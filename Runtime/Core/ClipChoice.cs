namespace GPUAnimBaker
{
    /// <summary>One clip of a model and how the artist wants it baked.</summary>
    internal sealed class ClipChoice
    {
        public string Name;

        /// <summary>Seconds.</summary>
        public float Length;

        /// <summary>The clip's own frame rate (frames per second).</summary>
        public float FrameRate;

        /// <summary>Whether the clip is a Legacy clip, the only kind Animation.Sample plays.</summary>
        public bool Legacy = true;

        public bool Include = true;

        public bool Loop;

        /// <summary>Sample-rate override in frames per second; 0 uses <see cref="FrameRate"/>.</summary>
        public float SampleRate;
    }
}
