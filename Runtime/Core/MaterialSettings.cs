namespace GPUAnimBaker
{
    /// <summary>How play time maps to the clip.</summary>
    public enum AnimPlayMode
    {
        Loop,
        Once,
        PingPong
    }

    /// <summary>The normal pose and the seed's afterimage looks.</summary>
    public enum AnimDisplayMode
    {
        Normal,
        Trail,
        TrailSkip,
        MotionBlur,
        TrailDrift,
        TrailSkipDrift
    }

    /// <summary>How the effect composites.</summary>
    public enum AnimBlendMode
    {
        /// <summary>Opaque; a fading pose or a faint copy is cut out at alpha 0.5 (alpha-test queue).</summary>
        Opaque,
        AlphaBlend,
        Additive,

        /// <summary>Opaque that never fades: no discard in any pass, so tile-based GPUs keep early depth testing.</summary>
        Solid
    }

    /// <summary>Colour channels written, as Unity's ColorWriteMask values.</summary>
    public enum ChannelMask
    {
        RGBA = 15,
        RGB = 14,
        A = 1,
        None = 0
    }

    /// <summary>What an artist chooses for a GPU animation material; <see cref="MaterialSetup"/> turns it into keywords and render state.</summary>
    public sealed class MaterialSettings
    {
        public AnimPlayMode PlayMode = AnimPlayMode.Loop;
        public AnimDisplayMode DisplayMode = AnimDisplayMode.Normal;
        public AnimBlendMode BlendMode = AnimBlendMode.Opaque;
        public Precision Precision = Precision.Rgb24;
        public ChannelMask ChannelMask = ChannelMask.RGBA;

        /// <summary>Lit shaders: the artist's tangent-space normal map is applied (<see cref="MaterialSetup.NormalMapKeyword"/>).</summary>
        public bool NormalMap;

        /// <summary>Render queue chosen by hand; -1 uses the blend mode's queue.</summary>
        public int RenderQueue = -1;

        public MaterialSettings Clone() => (MaterialSettings)MemberwiseClone();
    }
}
