using System.Drawing;
using System.Drawing.Imaging;
using System.Runtime.InteropServices;

namespace GPUAnimBaker.Offline
{
    /// <summary>Writes RGB24 texel data as an 8-bit RGB PNG (System.Drawing), top row first as PNG stores it.</summary>
    static class PngWriter
    {
        public static void WriteRgb24(string path, int width, int height, byte[] texels)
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
                bitmap.Save(path, ImageFormat.Png);
            }
        }
    }
}
