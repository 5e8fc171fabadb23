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

    /// <summary>The names precision modes have in job files, manifests and the docs.</summary>
    public static class PrecisionNames
    {
        static readonly string[] Names = { "rgb24", "rgb24-axis", "rgb24x2", "half" };
        static readonly string[] FileTokens = { "RGB24", "RGB24Axis", "RGB24x2", "RGBAHalf" };

        public static string ToName(this Precision precision) => Names[(int)precision];

        /// <summary>Suffix used in map names, for example <c>RGB24Axis</c>.</summary>
        public static string ToFileToken(this Precision precision) => FileTokens[(int)precision];

        public static bool TryParse(string name, out Precision precision)
        {
            var index = Array.IndexOf(Names, name);
            precision = index < 0 ? Precision.Rgb24 : (Precision)index;
            return index >= 0;
        }

        public static string AllNames => string.Join(" | ", Names);

        /// <summary>Number of 8-bit maps (or the one half map) a map set holds.</summary>
        public static int MapsPerSet(this Precision precision) => precision == Precision.Rgb24x2 ? 2 : 1;

        /// <summary>Largest stored integer per channel (255, 65535), or 0 for half floats.</summary>
        public static int Levels(this Precision precision)
        {
            switch (precision)
            {
                case Precision.Rgb24:
                case Precision.Rgb24Axis: return 255;
                case Precision.Rgb24x2: return 65535;
                default: return 0;
            }
        }

        public static TextureFormatName TextureFormat(this Precision precision) =>
            precision == Precision.Half ? TextureFormatName.RGBAHalf : TextureFormatName.RGB24;
    }

    /// <summary>Texture formats a map can have, named as Unity's <c>TextureFormat</c> names them.</summary>
    public enum TextureFormatName
    {
        RGB24,
        RGBAHalf
    }
}
