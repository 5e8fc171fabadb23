namespace GPUAnimBaker
{
    /// <summary>
    /// Material property names shared by the shaders, the baker, the inspector and the docs
    /// (Documentation~/bundle-format.md, "Material properties").
    /// </summary>
    public static class ShaderPropertyNames
    {
        /// <summary>Position map (the high bytes in rgb24x2).</summary>
        public const string AnimMap = "_AnimMap";

        /// <summary>Low-byte map of rgb24x2.</summary>
        public const string AnimMapLow = "_AnimMapLow";

        /// <summary>offset xyz and uniform scale w (1 in per-axis modes).</summary>
        public const string SamplerParams = "_SamplerParams";

        /// <summary>Per-axis scale xyz, for rgb24-axis and rgb24x2.</summary>
        public const string SamplerScale = "_SamplerScale";

        /// <summary>The clip played: (firstRow, frames, rowsPerFrame, 1 if its frames were sampled as a loop else 0).</summary>
        public const string AnimClip = "_AnimClip";

        /// <summary>Length in seconds of the clip played.</summary>
        public const string AnimLength = "_AnimLength";

        /// <summary>Afterimage copies the baked mesh holds (1 without a trail).</summary>
        public const string CopyCount = "_CopyCount";

        /// <summary>Afterimage: alpha lost per copy.</summary>
        public const string FadeStep = "_FadeStep";

        /// <summary>Afterimage: seconds of animation between copies.</summary>
        public const string AnimStep = "_AnimStep";

        /// <summary>Afterimage: object-space offset (xyz) per copy, for the drifting looks.</summary>
        public const string OffsetStep = "_OffsetStep";

        /// <summary>Per instance: (start time, time offset, speed, fade-out finish time; negative: not ended).</summary>
        public const string AnimTime = "_AnimTime";

        /// <summary>Per instance: (fade-in, fade-out, cross-fade start time, cross-fade duration).</summary>
        public const string AnimFade = "_AnimFade";

        /// <summary>Per instance: the clip cross-faded from, as <see cref="AnimClip"/>.</summary>
        public const string AnimClipFrom = "_AnimClipFrom";

        /// <summary>Per instance: (start time, time offset, speed, length) of the clip cross-faded from.</summary>
        public const string AnimTimeFrom = "_AnimTimeFrom";

        /// <summary>1: blend two frames with one bilinear fetch where the map allows it (the artist's toggle, default on).</summary>
        public const string HardwareBlend = "_HardwareBlend";

        /// <summary>Lit shaders: the map set's normal texture (oct24, point-sampled at the positions' texel address). A shader that declares it reads normals, so a bake for it stores them (<see cref="NormalsRule.Resolve"/>).</summary>
        public const string AnimNormalMap = "_AnimNormalMap";

        /// <summary>Lit shaders: 1 when <see cref="AnimNormalMap"/> holds the bake's normals, 0 (flat normals) when the bake stored none.</summary>
        public const string HasAnimNormals = "_HasAnimNormals";

        /// <summary>Lit shaders: the tangent-space normal map (the artist's; its keyword is <see cref="MaterialSetup.NormalMapKeyword"/>).</summary>
        public const string BumpMap = "_BumpMap";

        /// <summary>Lit shaders: the normal map's strength.</summary>
        public const string BumpScale = "_BumpScale";

        /// <summary>The properties only the lit shaders have (the unlit ones lack them).</summary>
        public static readonly string[] LitOnly = { AnimNormalMap, HasAnimNormals, BumpMap, BumpScale };
    }

    /// <summary>Shader keywords a bake decides (the inspector sets the others).</summary>
    internal static class ShaderKeywords
    {
        /// <summary>The keyword of a precision mode; exactly one is enabled on a material.</summary>
        public static string Of(Precision precision) => MapEncoding.Of(precision).Keyword;

        /// <summary>Every precision keyword, in <see cref="Precision"/> order.</summary>
        public static string[] AllPrecisions => System.Array.ConvertAll(MapEncoding.For(StreamKind.Position), e => e.Keyword);
    }
}
