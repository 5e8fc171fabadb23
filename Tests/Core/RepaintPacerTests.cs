using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class RepaintPacerTests
    {
        [Test]
        public void Due_AtMostOncePerInterval()
        {
            var pacer = new RepaintPacer(30.0);
            Assert.IsTrue(pacer.Due(10.0));
            Assert.IsFalse(pacer.Due(10.0));
            Assert.IsFalse(pacer.Due(10.02));
            Assert.IsTrue(pacer.Due(10.034));
            Assert.IsFalse(pacer.Due(10.06));
            Assert.IsTrue(pacer.Due(11.0));
        }

        [Test]
        public void Due_OverOneSecondOfTicks_IsAboutTheRate()
        {
            var pacer = new RepaintPacer(30.0);
            var repaints = 0;
            for (var tick = 0; tick < 1000; tick++)
                if (pacer.Due(tick / 1000.0)) repaints++;
            Assert.That(repaints, Is.InRange(29, 31));
        }

        [Test]
        public void Due_AfterTheClockWentBack_IsDue()
        {
            var pacer = new RepaintPacer(30.0);
            Assert.IsTrue(pacer.Due(100.0));
            Assert.IsTrue(pacer.Due(1.0));
            Assert.IsFalse(pacer.Due(1.01));
        }

        [Test]
        public void Constructor_NoRate_FallsBackToOncePerSecond()
        {
            Assert.AreEqual(1.0, new RepaintPacer(0.0).Interval);
            Assert.AreEqual(1.0, new RepaintPacer(-5.0).Interval);
        }

        [Test]
        public void Policy_SearchesOnceAtStart_ThenOnlyAfterAHierarchyChange()
        {
            var policy = new SceneRepaintPolicy();
            Assert.IsTrue(policy.NeedsScan(5.0, false));
            policy.Scanned(5.0, true);
            Assert.IsFalse(policy.NeedsScan(6.0, false));
            Assert.IsFalse(policy.NeedsScan(600.0, false));
            policy.HierarchyChanged();
            Assert.IsTrue(policy.NeedsScan(601.0, false));
        }

        [Test]
        public void Policy_ABurstOfChanges_IsSearchedAtMostOncePerRescanInterval()
        {
            var policy = new SceneRepaintPolicy(30.0, 0.5);
            policy.Scanned(10.0, false);
            var scans = 0;
            // A change every millisecond for 0.999 s: one search at 10.5, then the rest wait.
            for (var tick = 1; tick <= 999; tick++)
            {
                var now = 10.0 + tick / 1000.0;
                policy.HierarchyChanged();
                if (!policy.NeedsScan(now, false)) continue;
                policy.Scanned(now, false);
                scans++;
            }
            Assert.AreEqual(1, scans);
            // The last changes of the burst are still searched, once the interval has passed.
            Assert.IsFalse(policy.NeedsScan(10.9995, false));
            Assert.IsTrue(policy.NeedsScan(11.0, false));
        }

        [Test]
        public void Policy_NeverSearchesInPlayMode_AndSearchesOnReturn()
        {
            var policy = new SceneRepaintPolicy();
            Assert.IsFalse(policy.NeedsScan(1.0, true));
            Assert.IsTrue(policy.NeedsScan(2.0, false));
        }

        [Test]
        public void Policy_NoAnimatedRenderer_NeverRepaints()
        {
            var policy = new SceneRepaintPolicy();
            policy.Scanned(0.0, false);
            for (var tick = 0; tick < 100; tick++) Assert.IsFalse(policy.ShouldRepaint(tick * 0.1, false));
        }

        [Test]
        public void Policy_AnimatedRenderer_RepaintsAtTheRate()
        {
            var policy = new SceneRepaintPolicy(30.0);
            policy.Scanned(0.0, true);
            Assert.IsTrue(policy.HasAnimated);
            var repaints = 0;
            for (var tick = 0; tick < 2000; tick++)
                if (policy.ShouldRepaint(tick / 1000.0, false)) repaints++;
            Assert.That(repaints, Is.InRange(59, 61));
        }

        [Test]
        public void Policy_PlayMode_NeverRepaints()
        {
            var policy = new SceneRepaintPolicy();
            policy.Scanned(0.0, true);
            Assert.IsFalse(policy.ShouldRepaint(1.0, true));
            Assert.IsTrue(policy.ShouldRepaint(2.0, false));
        }

        [Test]
        public void Policy_TheAnimatedRendererWentAway_StopsRepainting()
        {
            var policy = new SceneRepaintPolicy();
            policy.Scanned(0.0, true);
            Assert.IsTrue(policy.ShouldRepaint(1.0, false));
            policy.HierarchyChanged();
            Assert.IsTrue(policy.NeedsScan(2.0, false));
            policy.Scanned(2.0, false);
            Assert.IsFalse(policy.ShouldRepaint(3.0, false));
        }
    }
}
