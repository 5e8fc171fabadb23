using System;

namespace GPUAnimBaker
{
    /// <summary>How a baked position is stored in the map(s).</summary>
    public enum Precision
    {
        /// <summary>RGB24, one uniform scale for all axes (the seed's mode).</summary>
        Rgb24,
        /// <summary>RGB24, one scale per axis.</summary>
        Rgb24Axis,
        /// <summary>16 bits per axis split over two RGB24 maps (high and low bytes).</summary>
        Rgb24x2,
        /// <summary>RGBAHalf, positions stored as half floats with no remap.</summary>
        Half
    }

    /// <summary>The facts of precision modes, read from their <see cref="MapEncoding"/>.</summary>
    internal static class PrecisionNames
    {
        static readonly MapEncoding[] Positions = MapEncoding.For(StreamKind.Position);

        /// <summary>The name in job files, manifests and the docs, for example <c>rgb24-axis</c>.</summary>
        public static string ToName(this Precision precision) => MapEncoding.Of(precision).Name;

        /// <summary>Suffix used in map names, for example <c>RGB24Axis</c>.</summary>
        public static string ToFileToken(this Precision precision) => MapEncoding.Of(precision).FileToken;

        public static bool TryParse(string name, out Precision precision)
        {
            var index = Array.FindIndex(Positions, e => e.Name == name);
            precision = index < 0 ? Precision.Rgb24 : (Precision)index;
            return index >= 0;
        }

        public static string AllNames => string.Join(" | ", Array.ConvertAll(Positions, e => e.Name));

        /// <summary>Number of 8-bit maps (or the one half map) a map set holds.</summary>
        public static int MapsPerSet(this Precision precision) => MapEncoding.Of(precision).TexturesPerSet;

        /// <summary>Largest stored integer per channel (255, 65535), or 0 for half floats.</summary>
        public static int Levels(this Precision precision) => MapEncoding.Of(precision).Levels;

        public static TextureFormatName TextureFormat(this Precision precision) => MapEncoding.Of(precision).TextureFormat;
    }

    /// <summary>Texture formats a map can have, named as Unity's <c>TextureFormat</c> names them.</summary>
    internal enum TextureFormatName
    {
        RGB24,
        RGBAHalf
    }
}
