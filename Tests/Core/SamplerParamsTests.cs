using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class SamplerParamsTests
    {
        static Bounds3 BoundsOf(params float[] xyz)
        {
            var bounds = Bounds3.Empty;
            bounds.Encapsulate(xyz);
            return bounds;
        }

        [Test]
        public void Uniform_CentresTheBoundsWithTheLargestExtent()
        {
            var p = SamplerParams.Uniform(BoundsOf(-1f, 0f, 10f, 3f, 2f, 11f));
            // Extents 4, 2, 1: scale 4; centres 1, 1, 10.5.
            Assert.AreEqual(4f, p.ScaleX);
            Assert.AreEqual(4f, p.ScaleY);
            Assert.AreEqual(4f, p.ScaleZ);
            Assert.AreEqual(-1f, p.OffsetX);
            Assert.AreEqual(-1f, p.OffsetY);
            Assert.AreEqual(8.5f, p.OffsetZ);
            Assert.AreEqual(0.5, p.ToStored(1, 1.0), 1e-12);
            Assert.AreEqual(0.5, p.ToStored(2, 10.5), 1e-12);
        }

        [Test]
        public void PerAxis_OffsetIsMinScaleIsExtent()
        {
            var p = SamplerParams.PerAxis(BoundsOf(-1f, 0f, 10f, 3f, 2f, 11f));
            Assert.AreEqual(-1f, p.OffsetX);
            Assert.AreEqual(0f, p.OffsetY);
            Assert.AreEqual(10f, p.OffsetZ);
            Assert.AreEqual(4f, p.ScaleX);
            Assert.AreEqual(2f, p.ScaleY);
            Assert.AreEqual(1f, p.ScaleZ);
        }

        [Test]
        public void ZeroExtentAxis_NoNaNAndDecodesToOffset()
        {
            // A flat model (y always 5) and one that never moves at all.
            var flat = SamplerParams.PerAxis(BoundsOf(0f, 5f, 0f, 1f, 5f, 2f));
            Assert.AreEqual(0f, flat.ScaleY);
            Assert.AreEqual(0.0, flat.ToStored(1, 5.0));
            Assert.AreEqual(5.0, flat.FromStored(1, flat.ToStored(1, 5.0)));

            var still = SamplerParams.Uniform(BoundsOf(2f, 3f, 4f));
            for (var axis = 0; axis < 3; axis++)
            {
                Assert.AreEqual(0f, still.Scale(axis));
                Assert.IsFalse(double.IsNaN(still.ToStored(axis, 3.0)));
            }
            Assert.AreEqual(3.0, still.FromStored(1, still.ToStored(1, 3.0)));
        }

        [Test]
        public void ToStored_ClampsOutsideTheBounds()
        {
            var p = SamplerParams.PerAxis(BoundsOf(0f, 0f, 0f, 1f, 1f, 1f));
            Assert.AreEqual(0.0, p.ToStored(0, -3.0));
            Assert.AreEqual(1.0, p.ToStored(0, 3.0));
        }

        [Test]
        public void For_HalfIsIdentity()
        {
            var p = SamplerParams.For(Precision.Half, BoundsOf(-100f, 0f, 0f, 100f, 1f, 1f));
            Assert.AreEqual(0f, p.OffsetX);
            Assert.AreEqual(1f, p.ScaleX);
        }

        [Test]
        public void ToShaderParams_UniformScaleInW_PerAxisOne()
        {
            var bounds = BoundsOf(-1f, 0f, 10f, 3f, 2f, 11f);
            SamplerParams.For(Precision.Rgb24, bounds).ToShaderParams(Precision.Rgb24, out var x, out _, out var z, out var w);
            Assert.AreEqual(-1f, x);
            Assert.AreEqual(8.5f, z);
            Assert.AreEqual(4f, w);
            SamplerParams.For(Precision.Rgb24Axis, bounds).ToShaderParams(Precision.Rgb24Axis, out x, out _, out _, out w);
            Assert.AreEqual(-1f, x);
            Assert.AreEqual(1f, w);
        }

        [Test]
        public void EmptyBounds_Throws()
        {
            Assert.Throws<BakeException>(() => SamplerParams.Uniform(Bounds3.Empty));
        }
    }
}
