using System;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class HalfFloatTests
    {
        [TestCase(0f, (ushort)0x0000)]
        [TestCase(1f, (ushort)0x3C00)]
        [TestCase(-2f, (ushort)0xC000)]
        [TestCase(65504f, (ushort)0x7BFF)]
        [TestCase(65519f, (ushort)0x7BFF)]
        [TestCase(65520f, (ushort)0x7C00)]
        [TestCase(0.000061035156f, (ushort)0x0400)]
        [TestCase(5.9604645e-8f, (ushort)0x0001)]
        [TestCase(2.9802322e-8f, (ushort)0x0000)]
        [TestCase(1.0009765625f, (ushort)0x3C01)]
        [TestCase(1.00048828125f, (ushort)0x3C00)]
        [TestCase(1.00146484375f, (ushort)0x3C02)]
        public void FromFloat_KnownValues(float value, ushort expected)
        {
            Assert.AreEqual(expected, HalfFloat.FromFloat(value));
        }

        [Test]
        public void RoundTrip_EveryFiniteHalf()
        {
            for (var bits = 0; bits < 0x10000; bits++)
            {
                var half = (ushort)bits;
                if ((half & 0x7C00) == 0x7C00) continue;
                Assert.AreEqual(half, HalfFloat.FromFloat(HalfFloat.ToFloat(half)), $"0x{bits:X4}");
            }
        }

        [Test]
        public void FromFloat_IsNearest()
        {
            var random = new Random(7);
            for (var i = 0; i < 20000; i++)
            {
                var value = (float)((random.NextDouble() - 0.5) * Math.Pow(2, random.Next(-20, 16)));
                var half = HalfFloat.FromFloat(value);
                var error = Math.Abs(HalfFloat.ToFloat(half) - (double)value);
                var up = HalfFloat.ToFloat((ushort)(half + 1));
                var down = half == 0 || half == 0x8000 ? (float)HalfFloat.ToFloat(half) : HalfFloat.ToFloat((ushort)(half - 1));
                Assert.LessOrEqual(error, Math.Abs(up - (double)value), $"{value:R}");
                Assert.LessOrEqual(error, Math.Abs(down - (double)value), $"{value:R}");
            }
        }
    }
}
