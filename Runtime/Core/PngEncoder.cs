using System;
using System.IO;
using System.IO.Compression;

namespace GPUAnimBaker
{
    /// <summary>
    /// Encodes RGB24 texel data as an 8-bit RGB PNG, top row first as PNG stores it (texel row 0 is
    /// the bottom), with no colour-space chunk: a map is data, and gAMA/sRGB/cHRM/iCCP would invite a
    /// viewer or importer to colour-convert it. The offline command and the Unity export both use it.
    /// </summary>
    public static class PngEncoder
    {
        static readonly uint[] CrcTable = MakeCrcTable();

        /// <summary><paramref name="texels"/>: 3 bytes a texel, row 0 (the bottom row) first.</summary>
        public static byte[] EncodeRgb24(int width, int height, byte[] texels)
        {
            if (width < 1 || height < 1) throw new ArgumentOutOfRangeException(nameof(width), "a PNG needs at least one texel");
            var rowBytes = 3 * width;
            if (texels.Length != rowBytes * height) throw new ArgumentException($"needs {rowBytes * height} bytes", nameof(texels));

            var header = new byte[13];
            WriteUInt32(header, 0, (uint)width);
            WriteUInt32(header, 4, (uint)height);
            header[8] = 8; // bit depth
            header[9] = 2; // colour type: RGB
            using (var png = new MemoryStream())
            {
                png.Write(new byte[] { 0x89, (byte)'P', (byte)'N', (byte)'G', 0x0D, 0x0A, 0x1A, 0x0A }, 0, 8);
                WriteChunk(png, "IHDR", header);
                WriteChunk(png, "IDAT", Zlib(texels, width, height));
                WriteChunk(png, "IEND", new byte[0]);
                return png.ToArray();
            }
        }

        /// <summary>
        /// The image data as a zlib stream: each PNG row (top first) is filter byte 2 ("Up": each byte
        /// minus the one above it) and its texels. Neighbouring rows are neighbouring frames, so the
        /// differences are small and compress well.
        /// </summary>
        static byte[] Zlib(byte[] texels, int width, int height)
        {
            var rowBytes = 3 * width;
            uint a = 1, b = 0;
            using (var output = new MemoryStream())
            {
                output.WriteByte(0x78); // deflate, 32 KiB window
                output.WriteByte(0x9C); // default compression; header is a multiple of 31
                using (var deflate = new DeflateStream(output, CompressionMode.Compress, true))
                {
                    var row = new byte[rowBytes + 1];
                    row[0] = 2;
                    for (var r = 0; r < height; r++)
                    {
                        var at = (height - 1 - r) * rowBytes;
                        for (var i = 0; i < rowBytes; i++)
                            row[1 + i] = (byte)(texels[at + i] - (r == 0 ? 0 : texels[at + rowBytes + i]));
                        deflate.Write(row, 0, row.Length);
                        foreach (var value in row)
                        {
                            a = (a + value) % 65521;
                            b = (b + a) % 65521;
                        }
                    }
                }
                var adler = new byte[4];
                WriteUInt32(adler, 0, (b << 16) | a);
                output.Write(adler, 0, 4);
                return output.ToArray();
            }
        }

        static void WriteChunk(Stream png, string type, byte[] data)
        {
            var length = new byte[4];
            WriteUInt32(length, 0, (uint)data.Length);
            png.Write(length, 0, 4);
            var typeBytes = System.Text.Encoding.ASCII.GetBytes(type);
            png.Write(typeBytes, 0, 4);
            png.Write(data, 0, data.Length);
            var crc = Crc(Crc(0xFFFFFFFFu, typeBytes), data) ^ 0xFFFFFFFFu;
            var crcBytes = new byte[4];
            WriteUInt32(crcBytes, 0, crc);
            png.Write(crcBytes, 0, 4);
        }

        static uint Crc(uint crc, byte[] data)
        {
            foreach (var value in data) crc = CrcTable[(crc ^ value) & 0xFF] ^ (crc >> 8);
            return crc;
        }

        static uint[] MakeCrcTable()
        {
            var table = new uint[256];
            for (uint n = 0; n < 256; n++)
            {
                var c = n;
                for (var k = 0; k < 8; k++) c = (c & 1) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
                table[n] = c;
            }
            return table;
        }

        static void WriteUInt32(byte[] buffer, int index, uint value)
        {
            buffer[index] = (byte)(value >> 24);
            buffer[index + 1] = (byte)(value >> 16);
            buffer[index + 2] = (byte)(value >> 8);
            buffer[index + 3] = (byte)value;
        }
    }
}
