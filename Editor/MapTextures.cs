using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>Creates map textures from baked texel data: linear, no mipmaps, clamped, filtered as the layout allows.</summary>
    static class MapTextures
    {
        public static Texture2D Create(MapSetPlan map, LayoutPlan plan, int file, byte[] texels)
        {
            var format = plan.Precision == Precision.Half ? TextureFormat.RGBAHalf : TextureFormat.RGB24;
            var texture = new Texture2D(map.Width, map.Height, format, false, true)
            {
                name = System.IO.Path.GetFileNameWithoutExtension(map.Files[file]),
                wrapMode = TextureWrapMode.Clamp,
                filterMode = MapSampling.Filter(plan.Precision, plan.RowsPerFrame) == MapFilter.Bilinear
                    ? FilterMode.Bilinear
                    : FilterMode.Point
            };
            texture.LoadRawTextureData(texels);
            texture.Apply(false, false);
            return texture;
        }

        /// <summary>PNG bytes of RGB24 texel data, encoded by Unity (the validation export's maps).</summary>
        public static byte[] EncodePng(int width, int height, byte[] texels)
        {
            var texture = new Texture2D(width, height, TextureFormat.RGB24, false, true);
            try
            {
                texture.LoadRawTextureData(texels);
                texture.Apply(false, false);
                return texture.EncodeToPNG();
            }
            finally
            {
                Object.DestroyImmediate(texture);
            }
        }
    }
}
