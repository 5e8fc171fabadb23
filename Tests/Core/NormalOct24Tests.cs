using System;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class NormalOct24Tests
    {
        static double AngleDegrees(double ax, double ay, double az, double bx, double by, double bz)
        {
            // atan2 of the cross and dot products keeps its precision at the tiny angles measured here.
            var cx = ay * bz - az * by;
            var cy = az * bx - ax * bz;
            var cz = ax * by - ay * bx;
            return Math.Atan2(Math.Sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz) * 180.0 / Math.PI;
        }

        static double RoundTripError(double x, double y, double z)
        {
            var length = Math.Sqrt(x * x + y * y + z * z);
            x /= length;
            y /= length;
            z /= length;
            var texel = new byte[3];
            NormalOct24.Encode(x, y, z, texel, 0);
            double dx, dy, dz;
            NormalOct24.Decode(texel[0], texel[1], texel[2], out dx, out dy, out dz);
            return AngleDegrees(x, y, z, dx, dy, dz);
        }

        [Test]
        public void RoundTrip_StaysWithinTheBoundOverTheSphere()
        {
            // A Fibonacci sphere: even cover of every direction, both hemispheres and the folds.
            const int count = 400000;
            var worst = 0.0;
            var golden = Math.PI * (3.0 - Math.Sqrt(5.0));
            for (var i = 0; i < count; i++)
            {
                var z = 1.0 - 2.0 * (i + 0.5) / count;
                var r = Math.Sqrt(1.0 - z * z);
                var phi = golden * i;
                worst = Math.Max(worst, RoundTripError(r * Math.Cos(phi), r * Math.Sin(phi), z));
            }
            Assert.LessOrEqual(worst, NormalOct24.BoundDegrees);
            // The precise encoding, not plain rounding (0.0589 degrees), and not 8+8 bits (about 0.9).
            Assert.Less(worst, 0.041, "worst " + worst);
            Assert.Greater(worst, 0.02, "the grid cannot be finer than 12 bits; worst " + worst);
        }

        [TestCase(1, 0, 0)]
        [TestCase(-1, 0, 0)]
        [TestCase(0, 1, 0)]
        [TestCase(0, -1, 0)]
        [TestCase(0, 0, 1)]
        [TestCase(0, 0, -1)]
        [TestCase(1, 1, -1)]
        [TestCase(-1, 1e-9, -1e-9)]
        [TestCase(0.3, -0.2, -1e-12)]
        public void RoundTrip_HoldsOnAxesFoldsAndEdges(double x, double y, double z)
        {
            Assert.LessOrEqual(RoundTripError(x, y, z), NormalOct24.BoundDegrees);
        }

        [Test]
        public void Encode_UsesTheDocumentedBitLayout()
        {
            int u, v;
            NormalOct24.Codes(0.2, -0.7, 0.4, out u, out v);
            var texel = new byte[5];
            NormalOct24.Encode(0.2, -0.7, 0.4, texel, 2);
            Assert.AreEqual(u >> 4, texel[2]);
            Assert.AreEqual(((u & 15) << 4) | (v >> 8), texel[3]);
            Assert.AreEqual(v & 255, texel[4]);
            Assert.AreEqual(0, texel[0] | texel[1], "writes only its own texel");
            // +z is the middle of the square.
            NormalOct24.Codes(0, 0, 1, out u, out v);
            Assert.That(u, Is.InRange(2047, 2048));
            Assert.That(v, Is.InRange(2047, 2048));
        }

        [Test]
        public void Encode_WritesADegenerateVectorAsPlusZ()
        {
            var texel = new byte[3];
            double x, y, z;
            foreach (var bad in new[] { new[] { 0.0, 0.0, 0.0 }, new[] { double.NaN, 0.0, 1.0 }, new[] { double.PositiveInfinity, 0.0, 0.0 } })
            {
                NormalOct24.Encode(bad[0], bad[1], bad[2], texel, 0);
                NormalOct24.Decode(texel[0], texel[1], texel[2], out x, out y, out z);
                Assert.Greater(z, 0.99999, string.Join(",", bad));
            }
        }

        [Test]
        public void Decode_GivesAUnitVectorForEveryTexel()
        {
            for (var r = 0; r < 256; r += 5)
                for (var g = 0; g < 256; g += 3)
                    for (var b = 0; b < 256; b += 7)
                    {
                        double x, y, z;
                        NormalOct24.Decode((byte)r, (byte)g, (byte)b, out x, out y, out z);
                        Assert.AreEqual(1.0, Math.Sqrt(x * x + y * y + z * z), 1e-12);
                    }
        }
    }
}
