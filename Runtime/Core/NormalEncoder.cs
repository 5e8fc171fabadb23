namespace GPUAnimBaker
{
    /// <summary>Writes a frame's normals into a map set's normal texture, at the positions' texel address.</summary>
    internal static class NormalEncoder
    {
        /// <summary>
        /// Encodes one frame: <paramref name="normals"/> holds vertexCount normals (3 floats each), written for
        /// <paramref name="frame"/> at <paramref name="placement"/>'s rows into <paramref name="texture"/>
        /// (RGB24 texels, <paramref name="width"/> wide), as <see cref="NormalOct24"/> encodes them.
        /// </summary>
        public static void EncodeFrame(float[] normals, int frame, ClipPlacement placement, int width, byte[] texture)
        {
            var vertexCount = normals.Length / 3;
            var rowStart = placement.FirstRow + frame * placement.RowsPerFrame;
            for (var v = 0; v < vertexCount; v++)
            {
                var texel = (rowStart + v / width) * width + v % width;
                NormalOct24.Encode(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2], texture, 3 * texel);
            }
        }
    }
}
