using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>The keywords and render state a material gets for its <see cref="MaterialSettings"/>.</summary>
    internal sealed class MaterialState
    {
        public readonly List<string> EnabledKeywords = new List<string>();
        public readonly List<string> DisabledKeywords = new List<string>();

        /// <summary><c>_SrcBlend</c>, <c>_DstBlend</c> as Unity's AnimBlendMode values.</summary>
        public int SrcBlend, DstBlend;

        /// <summary><c>_ZWrite</c>: 1 on, 0 off.</summary>
        public int ZWrite;

        /// <summary><c>_ColorMask</c> (ColorWriteMask).</summary>
        public int ColorMask;

        public int RenderQueue;

        /// <summary>The RenderType tag: the package's own for opaque materials (so Built-in replacement passes skip them), or Transparent.</summary>
        public string RenderType;
    }

    /// <summary>
    /// Settings to keywords and render state, and back from a material's keywords: the engine-free
    /// half of the material inspector, so every branch of the shader is set consistently.
    /// </summary>
    internal static class MaterialSetup
    {
        // Unity's Rendering.BlendMode values.
        const int Zero = 0, One = 1, SrcAlpha = 5, OneMinusSrcAlpha = 10;

        public const int GeometryQueue = 2000;
        public const int AlphaTestQueue = 2450;
        public const int TransparentQueue = 3000;

        /// <summary>
        /// RenderType of opaque materials: not "Opaque", so the Built-in camera's DepthNormals
        /// texture (drawn by shader replacement on RenderType) skips them instead of drawing the
        /// baked mesh's static pose.
        /// </summary>
        public const string OpaqueRenderType = "GPUAnimBaker";

        static readonly string[] Play = { "_PLAY_LOOP", "_PLAY_ONCE", "_PLAY_PINGPONG" };
        static readonly string[] Display =
        {
            "_DISPLAY_NORMAL", "_DISPLAY_TRAIL", "_DISPLAY_TRAIL_SKIP", "_DISPLAY_MOTION_BLUR",
            "_DISPLAY_TRAIL_DRIFT", "_DISPLAY_TRAIL_SKIP_DRIFT"
        };
        static readonly string[] Blend = { "_BLEND_OPAQUE", "_BLEND_ALPHA", "_BLEND_ADDITIVE", "_BLEND_SOLID" };

        /// <summary>Every keyword the package's shaders declare, by group.</summary>
        public static string[][] KeywordGroups => new[] { (string[])Play.Clone(), (string[])Display.Clone(), (string[])Blend.Clone(), ShaderKeywords.AllPrecisions };

        public static string KeywordOf(AnimPlayMode mode) => Play[(int)mode];

        public static string KeywordOf(AnimDisplayMode mode) => Display[(int)mode];

        public static string KeywordOf(AnimBlendMode mode) => Blend[(int)mode];

        /// <summary>Whether a display mode draws afterimage copies (and needs a mesh baked with copies).</summary>
        public static bool HasCopies(AnimDisplayMode mode) => mode != AnimDisplayMode.Normal;

        /// <summary>
        /// The lit shaders' normal-map keyword (shader_feature_local), on when the material has a normal map
        /// (<see cref="NormalMapRule"/>); an optional keyword, outside <see cref="KeywordGroups"/>.
        /// </summary>
        public const string NormalMapKeyword = "_NORMALMAP";

        /// <summary>
        /// The settings a new baked material starts with: the normal pose, opaque; or, for a mesh
        /// baked with afterimage copies, a continuous trail, alpha blended so the copies fade (in
        /// Opaque a copy is drawn solid or dropped at the cut-off).
        /// </summary>
        public static MaterialSettings DefaultsFor(int copies, Precision precision) => new MaterialSettings
        {
            DisplayMode = copies > 1 ? AnimDisplayMode.Trail : AnimDisplayMode.Normal,
            BlendMode = copies > 1 ? AnimBlendMode.AlphaBlend : AnimBlendMode.Opaque,
            Precision = precision
        };

        /// <summary>Whether the offset step moves the copies.</summary>
        public static bool Drifts(AnimDisplayMode mode) => mode == AnimDisplayMode.TrailDrift || mode == AnimDisplayMode.TrailSkipDrift;

        public static MaterialState Apply(MaterialSettings settings)
        {
            var state = new MaterialState();
            Choose(state, Play, (int)settings.PlayMode);
            Choose(state, Display, (int)settings.DisplayMode);
            Choose(state, Blend, (int)settings.BlendMode);
            Choose(state, ShaderKeywords.AllPrecisions, (int)settings.Precision);
            (settings.NormalMap ? state.EnabledKeywords : state.DisabledKeywords).Add(NormalMapKeyword);
            switch (settings.BlendMode)
            {
                case AnimBlendMode.AlphaBlend:
                    state.SrcBlend = SrcAlpha;
                    state.DstBlend = OneMinusSrcAlpha;
                    state.ZWrite = 0;
                    state.RenderType = "Transparent";
                    break;
                case AnimBlendMode.Additive:
                    // The shader premultiplies colour by alpha, so fades darken.
                    state.SrcBlend = One;
                    state.DstBlend = One;
                    state.ZWrite = 0;
                    state.RenderType = "Transparent";
                    break;
                default:
                    state.SrcBlend = One;
                    state.DstBlend = Zero;
                    state.ZWrite = 1;
                    state.RenderType = OpaqueRenderType;
                    break;
            }
            state.ColorMask = (int)settings.ChannelMask;
            state.RenderQueue = settings.RenderQueue >= 0 ? settings.RenderQueue : DefaultQueue(settings.BlendMode);
            return state;
        }

        /// <summary>
        /// The settings a material's keywords and render state express. A group with no keyword or
        /// several reads as its first or first-named keyword, as the shader does.
        /// </summary>
        public static MaterialSettings Read(ICollection<string> enabledKeywords, int colorMask = 15, int renderQueue = -1)
        {
            var settings = new MaterialSettings
            {
                PlayMode = (AnimPlayMode)Find(Play, enabledKeywords),
                DisplayMode = (AnimDisplayMode)Find(Display, enabledKeywords),
                BlendMode = (AnimBlendMode)Find(Blend, enabledKeywords),
                Precision = (Precision)Find(ShaderKeywords.AllPrecisions, enabledKeywords),
                ChannelMask = Enum.IsDefined(typeof(ChannelMask), colorMask) ? (ChannelMask)colorMask : ChannelMask.RGBA,
                NormalMap = enabledKeywords.Contains(NormalMapKeyword)
            };
            settings.RenderQueue = renderQueue >= 0 && renderQueue != DefaultQueue(settings.BlendMode) ? renderQueue : -1;
            return settings;
        }

        /// <summary>
        /// The queue of a blend mode: solid draws in Geometry; opaque, which discards faded pixels,
        /// in AlphaTest after it (as Unity's alpha-clipped materials), so the solid ones fill depth
        /// first; blended modes in Transparent.
        /// </summary>
        public static int DefaultQueue(AnimBlendMode mode)
        {
            switch (mode)
            {
                case AnimBlendMode.Solid: return GeometryQueue;
                case AnimBlendMode.Opaque: return AlphaTestQueue;
                default: return TransparentQueue;
            }
        }

        /// <summary>Whether a material's keywords are exactly one per group, as <see cref="Apply"/> leaves them.</summary>
        public static bool IsConsistent(ICollection<string> enabledKeywords)
        {
            foreach (var group in KeywordGroups)
            {
                var count = 0;
                foreach (var keyword in group)
                    if (enabledKeywords.Contains(keyword)) count++;
                if (count != 1) return false;
            }
            return true;
        }

        static void Choose(MaterialState state, string[] group, int index)
        {
            for (var i = 0; i < group.Length; i++)
                (i == index ? state.EnabledKeywords : state.DisabledKeywords).Add(group[i]);
        }

        static int Find(string[] group, ICollection<string> enabled)
        {
            for (var i = 0; i < group.Length; i++)
                if (enabled.Contains(group[i])) return i;
            return 0;
        }
    }
}
