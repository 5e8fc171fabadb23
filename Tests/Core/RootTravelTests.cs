using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class RootTravelTests
    {
        [Test]
        public void Offset_IsTheHorizontalTravelSpreadOverTheClip()
        {
            float x, z;
            RootTravel.Offset(1f, 2f, 5f, 10f, 0f, 2f, out x, out z);
            Assert.AreEqual(0f, x);
            Assert.AreEqual(0f, z);
            RootTravel.Offset(1f, 2f, 5f, 10f, 0.5f, 2f, out x, out z);
            Assert.AreEqual(1f, x, 1e-6f);
            Assert.AreEqual(2f, z, 1e-6f);
            RootTravel.Offset(1f, 2f, 5f, 10f, 2f, 2f, out x, out z);
            Assert.AreEqual(4f, x, 1e-6f);
            Assert.AreEqual(8f, z, 1e-6f);
        }

        [Test]
        public void Offset_MakesAWalkLoopInPlaceAndKeepsItsSway()
        {
            // A hips bone that walks 3 units forward over a 1 s cycle while swaying 0.1 sideways.
            System.Func<float, float> forward = t => 3f * t;
            System.Func<float, float> sway = t => 0.1f * (float)System.Math.Sin(2 * System.Math.PI * t);
            float x, z;
            for (var i = 0; i <= 10; i++)
            {
                var t = i / 10f;
                RootTravel.Offset(sway(0f), forward(0f), sway(1f), forward(1f), t, 1f, out x, out z);
                Assert.AreEqual(0f, forward(t) - z, 1e-5f, "no forward travel left at " + t);
                Assert.AreEqual(sway(t), sway(t) - x, 1e-5f, "the sway stays at " + t);
            }
        }

        [Test]
        public void Offset_IsZeroForAStillClipAndClampedOutsideTheClip()
        {
            float x, z;
            RootTravel.Offset(1f, 1f, 3f, 3f, 0.3f, 0f, out x, out z);
            Assert.AreEqual(0f, x);
            Assert.AreEqual(0f, z);
            RootTravel.Offset(0f, 0f, 2f, 2f, 5f, 1f, out x, out z);
            Assert.AreEqual(2f, x);
            Assert.AreEqual(2f, z);
        }
    }
}
