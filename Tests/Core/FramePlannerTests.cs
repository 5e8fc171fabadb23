using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class FramePlannerTests
    {
        [TestCase(0, ExpectedResult = 0)]
        [TestCase(1, ExpectedResult = 1)]
        [TestCase(2, ExpectedResult = 2)]
        [TestCase(3, ExpectedResult = 4)]
        [TestCase(5, ExpectedResult = 4)]
        [TestCase(6, ExpectedResult = 8)]
        [TestCase(23, ExpectedResult = 16)]
        [TestCase(24, ExpectedResult = 32)]
        [TestCase(35, ExpectedResult = 32)]
        [TestCase(1024, ExpectedResult = 1024)]
        public int ClosestPowerOfTwo_MatchesUnity(int value) => FramePlanner.ClosestPowerOfTwo(value);

        [Test]
        public void Plan_SeedRule_FramesArePowerOfTwoOfRateTimesLength()
        {
            // 30 fps x 1.158 s = 34.7 -> floor 34 -> 32.
            var plan = FramePlanner.Plan(1.158f, 30f, true);
            Assert.AreEqual(32, plan.FrameCount);
            Assert.That(plan.FrameDuration, Is.EqualTo(1.158f / 32).Within(1e-7));
        }

        [Test]
        public void Plan_Loop_SamplesHalfOpenRange()
        {
            var plan = FramePlanner.Plan(2f, 4f, true);
            Assert.AreEqual(8, plan.FrameCount);
            Assert.AreEqual(0f, plan.TimeOf(0));
            Assert.That(plan.TimeOf(7), Is.EqualTo(2f * 7 / 8).Within(1e-7));
            Assert.Less(plan.TimeOf(7), plan.Length);
        }

        [Test]
        public void Plan_NonLoop_LastFrameIsExactlyTheLength()
        {
            var plan = FramePlanner.Plan(0.7083333f, 60f, false);
            Assert.AreEqual(32, plan.FrameCount); // 42.5 -> 42 -> 32
            Assert.AreEqual(0f, plan.TimeOf(0));
            Assert.AreEqual(plan.Length, plan.TimeOf(plan.FrameCount - 1));
            Assert.That(plan.FrameDuration, Is.EqualTo(0.7083333f / 31).Within(1e-7));
        }

        [Test]
        public void Plan_SampleRateOverride_ReplacesFrameRate()
        {
            Assert.AreEqual(128, FramePlanner.Plan(2f, 30f, true, 64f).FrameCount);
            Assert.AreEqual(64, FramePlanner.Plan(2f, 30f, true, 0f).FrameCount);
        }

        [Test]
        public void Plan_VeryShortClip_KeepsAtLeastOneOrTwoFrames()
        {
            Assert.AreEqual(1, FramePlanner.Plan(0.01f, 30f, true).FrameCount);
            var still = FramePlanner.Plan(0.01f, 30f, false);
            Assert.AreEqual(2, still.FrameCount);
            Assert.AreEqual(0.01f, still.TimeOf(1));
        }

        [TestCase(0f)]
        [TestCase(-1f)]
        [TestCase(float.NaN)]
        [TestCase(float.PositiveInfinity)]
        public void Plan_BadLength_Throws(float length)
        {
            var e = Assert.Throws<BakeException>(() => FramePlanner.Plan(length, 30f, true));
            StringAssert.Contains("length", e.Message);
        }

        [Test]
        public void Plan_NoRate_Throws()
        {
            Assert.Throws<BakeException>(() => FramePlanner.Plan(1f, 0f, true));
        }

        [Test]
        public void TimeOf_OutOfRange_Throws()
        {
            var plan = FramePlanner.Plan(1f, 8f, true);
            Assert.Throws<System.ArgumentOutOfRangeException>(() => plan.TimeOf(plan.FrameCount));
        }
    }
}
