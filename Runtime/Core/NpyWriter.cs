using System.Globalization;
using System.IO;
using System.Text;

namespace GPUAnimBaker
{
    /// <summary>Writes NumPy .npy (format 1.0) files: the lossless container of RGBAHalf maps in a bundle.</summary>
    internal static class NpyWriter
    {
        /// <summary>Writes a (height, width, 4) little-endian float16 array; <paramref name="texels"/> is 8 bytes a texel, row 0 first.</summary>
        public static void WriteHalfMap(Stream stream, int width, int height, byte[] texels)
        {
            var shape = string.Format(CultureInfo.InvariantCulture, "({0}, {1}, 4)", height, width);
            var header = "{'descr': '<f2', 'fortran_order': False, 'shape': " + shape + ", }";
            // Magic (6) + version (2) + header length (2) + header, padded with spaces to a multiple of 64, ending in '\n'.
            var total = 10 + header.Length + 1;
            header = header.PadRight(header.Length + (64 - total % 64) % 64) + "\n";
            var bytes = Encoding.ASCII.GetBytes(header);
            stream.Write(new byte[] { 0x93, (byte)'N', (byte)'U', (byte)'M', (byte)'P', (byte)'Y', 1, 0 }, 0, 8);
            stream.WriteByte((byte)(bytes.Length & 0xFF));
            stream.WriteByte((byte)(bytes.Length >> 8));
            stream.Write(bytes, 0, bytes.Length);
            stream.Write(texels, 0, texels.Length);
        }
    }
}
