using System;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Text;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class PngEncoderTests
    {
        static List<KeyValuePair<string, byte[]>> Chunks(byte[] png)
        {
            Assert.AreEqual(new byte[] { 0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A }, Slice(png, 0, 8));
            var chunks = new List<KeyValuePair<string, byte[]>>();
            for (var i = 8; i < png.Length;)
            {
                var length = (int)ReadUInt32(png, i);
                var type = Encoding.ASCII.GetString(png, i + 4, 4);
                var data = Slice(png, i + 8, length);
                Assert.AreEqual(Crc32(Slice(png, i + 4, length + 4)), ReadUInt32(png, i + 8 + length), "CRC of " + type);
                chunks.Add(new KeyValuePair<string, byte[]>(type, data));
                i += length + 12;
            }
            return chunks;
        }

        /// <summary>The raw scanlines of the IDAT zlib stream, checking its header and Adler-32.</summary>
        static byte[] Inflate(byte[] zlib)
        {
            Assert.AreEqual(0, (zlib[0] * 256 + zlib[1]) % 31, "zlib header check");
            Assert.AreEqual(8, zlib[0] & 0x0F, "deflate");
            using (var input = new MemoryStream(zlib, 2, zlib.Length - 6))
            using (var deflate = new DeflateStream(input, CompressionMode.Decompress))
            using (var output = new MemoryStream())
            {
                deflate.CopyTo(output);
                var raw = output.ToArray();
                uint a = 1, b = 0;
                foreach (var value in raw)
                {
                    a = (a + value) % 65521;
                    b = (b + a) % 65521;
                }
                Assert.AreEqual((b << 16) | a, ReadUInt32(zlib, zlib.Length - 4), "Adler-32");
                return raw;
            }
        }

        /// <summary>Undoes the "Up" filter of every scanline; returns the rows, top first, without filter bytes.</summary>
        static byte[] Unfilter(byte[] raw, int rowBytes)
        {
            var rows = raw.Length / (rowBytes + 1);
            var image = new byte[rows * rowBytes];
            for (var r = 0; r < rows; r++)
            {
                Assert.AreEqual(2, raw[r * (rowBytes + 1)], "filter Up");
                for (var i = 0; i < rowBytes; i++)
                    image[r * rowBytes + i] = (byte)(raw[r * (rowBytes + 1) + 1 + i] + (r == 0 ? 0 : image[(r - 1) * rowBytes + i]));
            }
            return image;
        }

        [Test]
        public void EncodeRgb24_8BitRgbTopRowFirstNoColourSpace()
        {
            // 2 x 3 texels; texel row 0 is the bottom row.
            var texels = new byte[] { 1, 2, 3, 4, 5, 6, 10, 20, 30, 40, 50, 60, 100, 110, 120, 130, 140, 150 };
            var chunks = Chunks(PngEncoder.EncodeRgb24(2, 3, texels));
            Assert.AreEqual(new[] { "IHDR", "IDAT", "IEND" }, chunks.ConvertAll(c => c.Key).ToArray());
            var header = chunks[0].Value;
            Assert.AreEqual(2u, ReadUInt32(header, 0));
            Assert.AreEqual(3u, ReadUInt32(header, 4));
            Assert.AreEqual(8, header[8], "bit depth");
            Assert.AreEqual(2, header[9], "colour type RGB");
            Assert.AreEqual(new byte[]
            {
                100, 110, 120, 130, 140, 150,
                10, 20, 30, 40, 50, 60,
                1, 2, 3, 4, 5, 6
            }, Unfilter(Inflate(chunks[1].Value), 6));
        }

        [Test]
        public void EncodeRgb24_WrongSize_Throws()
        {
            Assert.Throws<ArgumentException>(() => PngEncoder.EncodeRgb24(2, 2, new byte[11]));
        }

        [Test]
        public void EncodeRgb24_LargeMap_RoundTrips()
        {
            var texels = new byte[3 * 300 * 70];
            for (var i = 0; i < texels.Length; i++) texels[i] = (byte)(i * 7 % 251);
            var raw = Inflate(Chunks(PngEncoder.EncodeRgb24(300, 70, texels))[1].Value);
            Assert.AreEqual(70 * (1 + 900), raw.Length);
            var image = Unfilter(raw, 900);
            for (var r = 0; r < 70; r++)
                for (var i = 0; i < 900; i++)
                    Assert.AreEqual(texels[(69 - r) * 900 + i], image[r * 900 + i]);
        }

        static byte[] Slice(byte[] data, int start, int length)
        {
            var slice = new byte[length];
            Array.Copy(data, start, slice, 0, length);
            return slice;
        }

        static uint ReadUInt32(byte[] data, int i) => (uint)(data[i] << 24 | data[i + 1] << 16 | data[i + 2] << 8 | data[i + 3]);

        static uint Crc32(byte[] data)
        {
            var crc = 0xFFFFFFFFu;
            foreach (var value in data)
            {
                crc ^= value;
                for (var k = 0; k < 8; k++) crc = (crc & 1) != 0 ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
            }
            return ~crc;
        }
    }
}
