using System;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class PreviewLayoutTests
    {
        static Bounds3 Box(double minX, double minY, double minZ, double maxX, double maxY, double maxZ) =>
            new Bounds3 { MinX = minX, MinY = minY, MinZ = minZ, MaxX = maxX, MaxY = maxY, MaxZ = maxZ };

        /// <summary>A 2-unit-tall character standing on its pivot.</summary>
        static readonly Bounds3 Character = Box(-0.5, 0.0, -0.3, 0.5, 2.0, 0.3);

        /// <summary>The centre of <paramref name="bounds"/> once its pivot is at (x, 0, z) and turned by <paramref name="turn"/>.</summary>
        static double[] TurnedCentre(Bounds3 bounds, double x, double z, double turn)
        {
            double cx = 0.5 * (bounds.MinX + bounds.MaxX), cy = 0.5 * (bounds.MinY + bounds.MaxY), cz = 0.5 * (bounds.MinZ + bounds.MaxZ);
            var t = turn * Math.PI / 180.0;
            return new[] { x + cx * Math.Cos(t) + cz * Math.Sin(t), cy, z - cx * Math.Sin(t) + cz * Math.Cos(t) };
        }

        /// <summary>
        /// How far a sphere is inside the four side planes of a camera at (cameraY, cameraZ) with the frame's
        /// pitch and field of view (negative: it crosses one), and whether it lies between the clip planes.
        /// </summary>
        static double SideClearance(PreviewFrame f, double aspect, double cameraY, double cameraZ, double[] centre, double radius,
            out bool betweenClipPlanes)
        {
            var p = f.Pitch * Math.PI / 180.0;
            double rx = centre[0] - f.CameraX, ry = centre[1] - cameraY, rz = centre[2] - cameraZ;
            // Camera axes for Euler (p, 0, 0): right (1,0,0), up (0, cos p, sin p), forward (0, -sin p, cos p).
            var x = rx;
            var y = ry * Math.Cos(p) + rz * Math.Sin(p);
            var z = -ry * Math.Sin(p) + rz * Math.Cos(p);
            var tanV = Math.Tan(0.5 * f.FieldOfView * Math.PI / 180.0);
            var v = Math.Atan(tanV);
            var h = Math.Atan(tanV * aspect);
            betweenClipPlanes = z - radius >= f.Near && z + radius <= f.Far;
            return Math.Min(z * Math.Sin(h) - Math.Abs(x) * Math.Cos(h), z * Math.Sin(v) - Math.Abs(y) * Math.Cos(v)) - radius;
        }

        /// <summary>Whether a sphere is wholly inside the frame's view frustum and between its clip planes.</summary>
        static bool InView(PreviewFrame f, double aspect, double[] centre, double radius)
        {
            var clearance = SideClearance(f, aspect, f.CameraY, f.CameraZ, centre, radius, out var between);
            return between && clearance >= 0.0;
        }

        [Test]
        public void Place_TwoEqualObjects_StandSymmetricLeftAndRight()
        {
            var f = PreviewLayout.Place(Character, Character, 0.0, 2.0);
            Assert.Less(f.LeftX, 0.0);
            Assert.That(f.RightX, Is.EqualTo(-f.LeftX).Within(1e-12));
            Assert.That(f.LeftZ, Is.EqualTo(0.0).Within(1e-12));
            Assert.That(f.CameraX, Is.EqualTo(0.0).Within(1e-12));
            Assert.Less(f.CameraZ, 0.0, "the camera looks along +z, so screen-right is +x and the left object has the smaller x");
            Assert.Greater(f.CameraY, 1.0, "tilted down onto the characters' middle");
        }

        [Test]
        public void Place_TheSpheresDoNotOverlap()
        {
            var r = PreviewLayout.Radius(Character);
            var f = PreviewLayout.Place(Character, Character, 0.0, 1.0);
            Assert.That(f.RightX - f.LeftX, Is.EqualTo(2.0 * r * (1.0 + 0.5 * PreviewLayout.Gap)).Within(1e-9));
            Assert.Greater(f.RightX - f.LeftX, 2.0 * r);
        }

        [TestCase(0.0)]
        [TestCase(90.0)]
        [TestCase(180.0)]
        [TestCase(-135.0)]
        public void Place_AnyTurn_KeepsEachCentreInItsSlot(double turn)
        {
            // Pivots off the centre: the source's at its heel, the baked one's far to one side.
            var source = Box(-0.5, 0.0, 0.0, 0.5, 2.0, 1.2);
            var baked = Box(1.0, 0.0, -0.5, 3.0, 1.5, 0.5);
            var still = PreviewLayout.Place(source, baked, 0.0, 1.5);
            var f = PreviewLayout.Place(source, baked, turn, 1.5);
            var left = TurnedCentre(source, f.LeftX, f.LeftZ, turn);
            var right = TurnedCentre(baked, f.RightX, f.RightZ, turn);
            var half = Math.Max(PreviewLayout.Radius(source), PreviewLayout.Radius(baked)) * (1.0 + 0.5 * PreviewLayout.Gap);
            Assert.That(left[0], Is.EqualTo(-half).Within(1e-9));
            Assert.That(left[2], Is.EqualTo(0.0).Within(1e-9));
            Assert.That(right[0], Is.EqualTo(half).Within(1e-9));
            Assert.That(right[2], Is.EqualTo(0.0).Within(1e-9));
            // The camera does not move when the objects turn.
            Assert.AreEqual(still.CameraY, f.CameraY);
            Assert.AreEqual(still.CameraZ, f.CameraZ);
        }

        [TestCase(0.25, 0.0, 0.0)]
        [TestCase(1.0, 30.0, 15.0)]
        [TestCase(3.0, 180.0, 15.0)]
        [TestCase(8.0, 45.0, 40.0)]
        [TestCase(1.6, 10.0, 0.0)]
        [TestCase(0.3, 0.0, 60.0)]
        [TestCase(5.0, 90.0, 75.0)]
        [TestCase(0.6, 0.0, 89.0)]
        public void Place_BothObjectsAreWhollyInView(double aspect, double turn, double pitch)
        {
            var source = Box(-0.4, 0.0, -0.2, 0.4, 1.8, 0.9);
            var baked = Box(-1.0, -0.1, -1.0, 1.0, 2.2, 1.0);
            var f = PreviewLayout.Place(source, baked, turn, aspect, 30.0, pitch);
            var r = Math.Max(PreviewLayout.Radius(source), PreviewLayout.Radius(baked));
            Assert.IsTrue(InView(f, aspect, TurnedCentre(source, f.LeftX, f.LeftZ, turn), r), "left");
            Assert.IsTrue(InView(f, aspect, TurnedCentre(baked, f.RightX, f.RightZ, turn), r), "right");
            Assert.Greater(f.Near, 0.0);
            Assert.Greater(f.Far, f.Near);
        }

        [TestCase(0.4, 0.0)]
        [TestCase(1.0, 15.0)]
        [TestCase(2.5, 15.0)]
        [TestCase(6.0, 60.0)]
        public void Place_WithoutTheMargin_OneObjectWouldJustTouchTheViewsEdge(double aspect, double pitch)
        {
            var source = Box(-0.4, 0.0, -0.2, 0.4, 1.8, 0.9);
            var baked = Box(-1.0, 0.5, -1.0, 1.0, 3.2, 1.0);
            var f = PreviewLayout.Place(source, baked, 0.0, aspect, 30.0, pitch);
            var r = Math.Max(PreviewLayout.Radius(source), PreviewLayout.Radius(baked));
            var left = TurnedCentre(source, f.LeftX, f.LeftZ, 0.0);
            var right = TurnedCentre(baked, f.RightX, f.RightZ, 0.0);
            // The camera pulled in along its view by the margin, towards the point it aims at.
            var p = pitch * Math.PI / 180.0;
            var distance = -f.CameraZ / Math.Cos(p);
            var aimY = f.CameraY - distance * Math.Sin(p);
            var closer = distance / PreviewLayout.Margin;
            double y = aimY + closer * Math.Sin(p), z = -closer * Math.Cos(p);
            var tightest = Math.Min(SideClearance(f, aspect, y, z, left, r, out _), SideClearance(f, aspect, y, z, right, r, out _));
            Assert.That(tightest, Is.EqualTo(0.0).Within(1e-9));
            Assert.That(0.5 * (left[1] + right[1]), Is.EqualTo(aimY).Within(1e-9), "aimed between the two centres' heights");
        }

        [Test]
        public void Place_ANarrowView_StandsFartherBack()
        {
            var wide = PreviewLayout.Place(Character, Character, 0.0, 3.0);
            var narrow = PreviewLayout.Place(Character, Character, 0.0, 0.5);
            Assert.Less(narrow.CameraZ, wide.CameraZ);
        }

        [Test]
        public void Place_ScalesWithTheModel()
        {
            var big = Box(-50.0, 0.0, -30.0, 50.0, 200.0, 30.0);
            var small = PreviewLayout.Place(Character, Character, 0.0, 2.0);
            var large = PreviewLayout.Place(big, big, 0.0, 2.0);
            Assert.That(large.CameraZ, Is.EqualTo(100.0 * small.CameraZ).Within(1e-6).Percent);
            Assert.That(large.Near, Is.EqualTo(100.0 * small.Near).Within(1e-6).Percent);
            Assert.That(large.Far, Is.EqualTo(100.0 * small.Far).Within(1e-6).Percent);
        }

        [Test]
        public void Place_NoRenderersOrNoAspect_StillGivesAFiniteFrame()
        {
            var f = PreviewLayout.Place(Bounds3.Empty, Box(0, 0, 0, 0, 0, 0), 0.0, 0.0);
            foreach (var value in new[] { f.LeftX, f.LeftZ, f.RightX, f.RightZ, f.CameraX, f.CameraY, f.CameraZ, f.Near, f.Far })
                Assert.IsFalse(double.IsNaN(value) || double.IsInfinity(value));
            Assert.Greater(f.Near, 0.0);
            Assert.Greater(f.Far, f.Near);
            Assert.Less(f.LeftX, f.RightX);
        }

        [Test]
        public void Radius_IsHalfTheDiagonal()
        {
            Assert.That(PreviewLayout.Radius(Box(0, 0, 0, 2, 3, 6)), Is.EqualTo(3.5).Within(1e-12));
            Assert.AreEqual(PreviewLayout.MinRadius, PreviewLayout.Radius(Bounds3.Empty));
        }
    }
}
