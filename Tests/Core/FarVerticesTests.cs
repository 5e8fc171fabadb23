using System.Collections.Generic;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class FarVerticesTests
    {
        /// <summary>A 7-unit model: 8 cube corners over two frames, the second one moved by 1.</summary>
        static List<float[]> Cube()
        {
            var frames = new List<float[]>();
            for (var f = 0; f < 2; f++)
            {
                var frame = new float[24];
                for (var v = 0; v < 8; v++)
                {
                    frame[v * 3] = (v & 1) * 7f + f;
                    frame[v * 3 + 1] = ((v >> 1) & 1) * 7f;
                    frame[v * 3 + 2] = ((v >> 2) & 1) * 7f;
                }
                frames.Add(frame);
            }
            return frames;
        }

        [Test]
        public void TryFind_OneVertexAt1e30_IsFoundWithItsPlace()
        {
            var frames = Cube();
            frames[1][3 * 3 + 1] = 1e30f;
            Assert.IsTrue(FarVertices.TryFind(frames, out var far));
            Assert.AreEqual(1, far.Frame);
            Assert.AreEqual(3, far.Vertex);
            Assert.AreEqual("y", far.AxisName);
            Assert.AreEqual(1e30f, far.Value);
            Assert.AreEqual(7.0, far.Size);
            Assert.AreEqual(3.5, far.Middle);
        }

        [Test]
        public void TryFind_RealisticModel_HasNoFarVertex()
        {
            Assert.IsFalse(FarVertices.TryFind(Cube(), out _));
        }

        [Test]
        public void TryFind_ExactlyAtTheLimitIsNotFar_JustAboveIs()
        {
            // Q1 = 0 and Q3 = 7 on every axis: middle 3.5, size 7, limit 700 from the middle.
            var frames = Cube();
            frames[0][1] = 703.5f;
            Assert.IsFalse(FarVertices.TryFind(frames, out _));
            frames[0][1] = 703.5625f;
            Assert.IsTrue(FarVertices.TryFind(frames, out var far));
            Assert.AreEqual(0, far.Vertex);
            Assert.AreEqual(1, far.Axis);
        }

        [Test]
        public void TryFind_ReportsTheFirstInFrameVertexAxisOrder()
        {
            var frames = Cube();
            frames[1][0] = -1e9f;
            frames[0][7 * 3 + 2] = 1e9f;
            Assert.IsTrue(FarVertices.TryFind(frames, out var far));
            Assert.AreEqual(0, far.Frame);
            Assert.AreEqual(7, far.Vertex);
            Assert.AreEqual(2, far.Axis);
        }

        [Test]
        public void TryFind_NoSpread_JudgesNothing()
        {
            var frames = new List<float[]> { new float[] { 1, 1, 1, 1, 1, 1, 1, 1, 1, 5e20f, 1, 1 } };
            Assert.IsFalse(FarVertices.TryFind(frames, out _), "more than half the coordinates are equal: size 0");
        }

        [Test]
        public void Bake_RefusesAFarVertexNamingItsFrame_UnlessAllowed()
        {
            var input = new BakeInput { Name = "M" };
            var clip = new ClipFrames { Name = "Run", Length = 1f, Loop = true };
            foreach (var frame in Cube()) clip.Positions.Add(frame);
            clip.Positions[1][3 * 3 + 1] = 1e30f;
            clip.FrameSources.Add("frames/Run/0000.obj");
            clip.FrameSources.Add("frames/Run/0001.obj");
            input.Clips.Add(clip);
            var e = Assert.Throws<BakeException>(() => MapEncoder.Encode(input));
            Assert.AreEqual("frames/Run/0001.obj", e.Subject);
            StringAssert.StartsWith("vertex 3 has y = 1E+30, ", e.Message);
            StringAssert.Contains("--allow-far-vertices", e.Message);
            input.Settings.AllowFarVertices = true;
            var result = MapEncoder.Encode(input);
            StringAssert.Contains("\"allowFarVertices\": true", BundleManifest.ToJson(input, result));
        }
    }
}
