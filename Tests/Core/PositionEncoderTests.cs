using System;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class PositionEncoderTests
    {
        static float[] RandomFrame(int vertices, int seed, float size)
        {
            var random = new Random(seed);
            var xyz = new float[3 * vertices];
            for (var i = 0; i < xyz.Length; i++) xyz[i] = (float)((random.NextDouble() - 0.3) * size * (1 + i % 3));
            return xyz;
        }

        static Bounds3 BoundsOf(float[] xyz)
        {
            var bounds = Bounds3.Empty;
            bounds.Encapsulate(xyz);
            return bounds;
        }

        /// <summary>Decodes texel (x, y) of a map set the way the bundle spec says a decoder must.</summary>
        static double Decode(Precision precision, SamplerParams p, byte[][] maps, int texel, int axis)
        {
            switch (precision)
            {
                case Precision.Half:
                    return HalfFloat.ToFloat((ushort)(maps[0][8 * texel + 2 * axis] | (maps[0][8 * texel + 2 * axis + 1] << 8)));
                case Precision.Rgb24x2:
                    return (maps[0][3 * texel + axis] * 256 + maps[1][3 * texel + axis]) / 65535.0 * p.Scale(axis) + p.Offset(axis);
                default:
                    return maps[0][3 * texel + axis] / 255.0 * p.Scale(axis) + p.Offset(axis);
            }
        }

        [TestCase(Precision.Rgb24)]
        [TestCase(Precision.Rgb24Axis)]
        [TestCase(Precision.Rgb24x2)]
        public void EncodeFrame_RoundTripWithinHalfAStep(Precision precision)
        {
            var xyz = RandomFrame(500, 1, 3f);
            var p = SamplerParams.For(precision, BoundsOf(xyz));
            var encoder = new PositionEncoder(precision, p);
            var maps = encoder.CreateMaps(500, 1);
            encoder.EncodeFrame(xyz, 0, new ClipPlacement(0, 0, 1, 1), 500, maps);
            var levels = precision.Levels();
            var worst = 0.0;
            for (var v = 0; v < 500; v++)
                for (var axis = 0; axis < 3; axis++)
                {
                    var bound = 0.5 * p.Scale(axis) / levels;
                    var error = Math.Abs(Decode(precision, p, maps, v, axis) - xyz[3 * v + axis]);
                    Assert.LessOrEqual(error, bound * (1 + 1e-9), $"vertex {v} axis {axis}");
                    worst = Math.Max(worst, error / bound);
                }
            // Round to nearest uses the whole half step; truncation would need a full one.
            Assert.Greater(worst, 0.9);
        }

        [Test]
        public void Quantize_RoundsToNearestAndHalvesUp()
        {
            var p = new SamplerParams(0f, 0f, 0f, 255f, 255f, 255f);
            var encoder = new PositionEncoder(Precision.Rgb24Axis, p);
            Assert.AreEqual(10, encoder.Quantize(0, 10.49));
            Assert.AreEqual(11, encoder.Quantize(0, 10.5));
            Assert.AreEqual(0, encoder.Quantize(0, -7.0));
            Assert.AreEqual(255, encoder.Quantize(0, 300.0));
        }

        [Test]
        public void Rgb24x2_SplitsHighAndLowBytes()
        {
            var p = new SamplerParams(0f, 0f, 0f, 65535f, 65535f, 65535f);
            var encoder = new PositionEncoder(Precision.Rgb24x2, p);
            var maps = encoder.CreateMaps(1, 1);
            encoder.EncodeFrame(new[] { 4660f, 65535f, 0f }, 0, new ClipPlacement(0, 0, 1, 1), 1, maps); // 4660 = 0x1234
            Assert.AreEqual(new byte[] { 0x12, 0xFF, 0x00 }, maps[0]);
            Assert.AreEqual(new byte[] { 0x34, 0xFF, 0x00 }, maps[1]);
        }

        [Test]
        public void Half_StoresPositionsAndAlphaOne()
        {
            var encoder = new PositionEncoder(Precision.Half, SamplerParams.Identity);
            var maps = encoder.CreateMaps(1, 1);
            encoder.EncodeFrame(new[] { 1f, -2f, 0.5f }, 0, new ClipPlacement(0, 0, 1, 1), 1, maps);
            Assert.AreEqual(new byte[] { 0x00, 0x3C, 0x00, 0xC0, 0x00, 0x38, 0x00, 0x3C }, maps[0]);
        }

        [Test]
        public void EncodeFrame_WrappedRows_PutsEachVertexAtItsTexel()
        {
            // 5 vertices in rows of 3: frame 1 of a clip at row 4 takes rows 6 and 7.
            var p = new SamplerParams(0f, 0f, 0f, 255f, 255f, 255f);
            var encoder = new PositionEncoder(Precision.Rgb24Axis, p);
            var maps = encoder.CreateMaps(3, 8);
            var xyz = new float[15];
            for (var v = 0; v < 5; v++) xyz[3 * v] = 10 + v;
            var placement = new ClipPlacement(0, 4, 2, 2);
            encoder.EncodeFrame(xyz, 1, placement, 3, maps);
            for (var v = 0; v < 5; v++)
            {
                placement.Texel(v, 1, 3, out var x, out var y);
                Assert.AreEqual(10 + v, maps[0][3 * (y * 3 + x)], $"vertex {v}");
            }
            Assert.AreEqual(0, maps[0][3 * (7 * 3 + 2)], "padding texel stays zero");
        }
    }
}
