namespace GPUAnimBaker
{
    /// <summary>Texture filter a map needs.</summary>
    internal enum MapFilter
    {
        /// <summary>Exact texel fetches only; the shader blends frames with two samples.</summary>
        Point,
        /// <summary>Hardware bilinear may blend two adjacent frame rows in one fetch.</summary>
        Bilinear
    }

    /// <summary>How maps are sampled: always linear data (never sRGB), no mipmaps, clamped.</summary>
    internal static class MapSampling
    {
        /// <summary>
        /// Bilinear only where frames of a clip sit in adjacent rows (one row per frame) of a map whose
        /// encoding filters (<see cref="MapEncoding.Filterable"/>: the high and low bytes of rgb24x2 do
        /// not interpolate, nor do half floats exactly enough on every GPU).
        /// </summary>
        public static MapFilter Filter(Precision precision, int rowsPerFrame) => Filter(MapEncoding.Of(precision), rowsPerFrame);

        /// <summary>The filter of a texture of <paramref name="encoding"/>, as <see cref="Filter(Precision, int)"/> decides it.</summary>
        public static MapFilter Filter(MapEncoding encoding, int rowsPerFrame) =>
            rowsPerFrame == 1 && encoding.Filterable ? MapFilter.Bilinear : MapFilter.Point;
    }
}
