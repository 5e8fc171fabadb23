using System;
using System.Drawing;
using System.Drawing.Imaging;
using System.IO;
using System.Runtime.InteropServices;

namespace GPUAnimBaker.Offline
{
    /// <summary>
    /// Writes RGB24 texel data as an 8-bit RGB PNG (System.Drawing), top row first as PNG stores it,
    /// with no colour-space chunks: a map is data, and gAMA/sRGB/cHRM/iCCP would invite a
    /// viewer or importer to colour-convert it.
    /// </summary>
    static class PngWriter
    {
        static readonly string[] ColourChunks = { "gAMA", "sRGB", "cHRM", "iCCP" };

        /// <summary>PNG bytes of RGB24 texel data (texel order: row 0 is the bottom row).</summary>
        public static byte[] EncodeRgb24(int width, int height, byte[] texels)
        {
            using (var bitmap = new Bitmap(width, height, PixelFormat.Format24bppRgb))
            {
                var data = bitmap.LockBits(new Rectangle(0, 0, width, height), ImageLockMode.WriteOnly, PixelFormat.Format24bppRgb);
                var row = new byte[data.Stride];
                for (var y = 0; y < height; y++)
                {
                    // Texel row y (0 = bottom) is PNG row height-1-y; GDI+ stores pixels as BGR.
                    var source = 3 * width * y;
                    for (var x = 0; x < width; x++)
                    {
                        row[3 * x] = texels[source + 3 * x + 2];
                        row[3 * x + 1] = texels[source + 3 * x + 1];
                        row[3 * x + 2] = texels[source + 3 * x];
                    }
                    Marshal.Copy(row, 0, data.Scan0 + data.Stride * (height - 1 - y), data.Stride);
                }
                bitmap.UnlockBits(data);
                using (var png = new MemoryStream())
                {
                    bitmap.Save(png, ImageFormat.Png);
                    return WithoutColourChunks(png.ToArray());
                }
            }
        }

        /// <summary>Copies a PNG chunk by chunk, leaving out the colour-space ones (each chunk carries its own CRC).</summary>
        static byte[] WithoutColourChunks(byte[] png)
        {
            var result = new MemoryStream(png.Length);
            result.Write(png, 0, 8);
            for (var i = 8; i + 12 <= png.Length;)
            {
                var length = (png[i] << 24) | (png[i + 1] << 16) | (png[i + 2] << 8) | png[i + 3];
                var type = System.Text.Encoding.ASCII.GetString(png, i + 4, 4);
                if (Array.IndexOf(ColourChunks, type) < 0) result.Write(png, i, length + 12);
                i += length + 12;
            }
            return result.ToArray();
        }
    }
}
