namespace GPUAnimBaker
{
    /// <summary>Texture filter a map needs.</summary>
    public enum MapFilter
    {
        /// <summary>Exact texel fetches only; the shader blends frames with two samples.</summary>
        Point,
        /// <summary>Hardware bilinear may blend two adjacent frame rows in one fetch.</summary>
        Bilinear
    }

    /// <summary>How maps are sampled: always linear data (never sRGB), no mipmaps, clamped.</summary>
    public static class MapSampling
    {
        /// <summary>
        /// Bilinear only where frames of a clip sit in adjacent rows (one row per frame) of one 8-bit
        /// map: the high and low bytes of rgb24x2 do not interpolate, and half-float filtering is
        /// not exact enough at texel centres on every GPU (Mesa llvmpipe blends in 1/256 of the
        /// next row), so half maps are point-sampled and blended in the shader.
        /// </summary>
        public static MapFilter Filter(Precision precision, int rowsPerFrame) =>
            rowsPerFrame == 1 && (precision == Precision.Rgb24 || precision == Precision.Rgb24Axis)
                ? MapFilter.Bilinear
                : MapFilter.Point;
    }
}
