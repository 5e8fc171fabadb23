using System;

namespace GPUAnimBaker
{
    /// <summary>How the clips of a model share maps.</summary>
    public enum Layout
    {
        /// <summary>One map set per clip (the seed's layout).</summary>
        PerClip,
        /// <summary>Every clip of the model in one map set.</summary>
        Atlas
    }

    internal static class LayoutNames
    {
        static readonly string[] Names = { "per-clip", "atlas" };

        public static string ToName(this Layout layout) => Names[(int)layout];

        public static bool TryParse(string name, out Layout layout)
        {
            var index = Array.IndexOf(Names, name);
            layout = index < 0 ? Layout.PerClip : (Layout)index;
            return index >= 0;
        }

        public static string AllNames => string.Join(" | ", Names);
    }
}
