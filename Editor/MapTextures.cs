using UnityEngine;
using UnityEngine.Rendering;

namespace GPUAnimBaker.Editor
{
    /// <summary>Creates map textures from baked texel data: linear, no mipmaps, clamped, filtered as the layout allows.</summary>
    static class MapTextures
    {
        static TextureFormat FormatOf(Precision precision) => FormatOf(MapEncoding.Of(precision));

        static TextureFormat FormatOf(MapEncoding encoding) =>
            encoding.TextureFormat == TextureFormatName.RGBAHalf ? TextureFormat.RGBAHalf : TextureFormat.RGB24;

        /// <summary>
        /// Throws before sampling when this Editor cannot create the maps' format. new Texture2D of a format the
        /// graphics device does not support gives a texture with no pixels (2019.4 to 6), which happens under the
        /// null device of -nographics.
        /// </summary>
        public static void RequireSupported(string assetPath, Precision precision, bool validationExport)
        {
            var format = FormatOf(precision);
            // The validation export encodes its PNGs through an RGB24 texture.
            if (validationExport && SystemInfo.SupportsTextureFormat(format)) format = TextureFormat.RGB24;
            if (SystemInfo.SupportsTextureFormat(format)) return;
            var device = SystemInfo.graphicsDeviceType == GraphicsDeviceType.Null
                ? "the Editor runs with no graphics device (-nographics)"
                : $"the Editor's graphics device ({SystemInfo.graphicsDeviceType}) does not support it";
            throw new BakeException(assetPath, $"cannot create {format} maps: {device}; run the batch bake without -nographics, or bake from the Editor window");
        }

        /// <summary>The map, not readable from scripts (no CPU copy in players) unless <paramref name="keepReadable"/>.</summary>
        public static Texture2D Create(MapSetPlan map, LayoutPlan plan, int file, byte[] texels, bool keepReadable = false)
        {
            // The stream the file belongs to decides the format and the filter (a normal texture is RGB24, point).
            var encoding = map.TextureOfFile(file).Encoding;
            var texture = new Texture2D(map.Width, map.Height, FormatOf(encoding), false, true)
            {
                name = System.IO.Path.GetFileNameWithoutExtension(map.Files[file]),
                wrapMode = TextureWrapMode.Clamp,
                filterMode = MapSampling.Filter(encoding, plan.RowsPerFrame) == MapFilter.Bilinear
                    ? FilterMode.Bilinear
                    : FilterMode.Point
            };
            texture.LoadRawTextureData(texels);
            // Uploads, and keeps the texels for AssetDatabase.CreateAsset / CopySerialized to save
            // (makeNoLongerReadable would free them first); the saved flag then says what players do.
            texture.Apply(false, false);
            ReadWriteFlag.Set(texture, Readability.MapsReadable(keepReadable));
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
