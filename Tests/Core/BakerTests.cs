using System;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class BakerTests
    {
        static ClipFrames Clip(string name, int frames, int vertices, float length = 1f)
        {
            var clip = new ClipFrames { Name = name, Length = length, Loop = true };
            for (var f = 0; f < frames; f++)
            {
                var xyz = new float[3 * vertices];
                for (var i = 0; i < xyz.Length; i++) xyz[i] = (float)Math.Sin(0.37 * i + f) * (1 + i % 3);
                clip.Frames.Add(xyz);
            }
            return clip;
        }

        static BakeInput Input(Precision precision, Layout layout, params ClipFrames[] clips)
        {
            var input = new BakeInput { Name = "Model" };
            input.Settings.Precision = precision;
            input.Settings.Layout = layout;
            input.Clips.AddRange(clips);
            return input;
        }

        [Test]
        public void Bake_AtlasRgb24_DecodesEveryFrameWithinHalfAStep()
        {
            var input = Input(Precision.Rgb24, Layout.Atlas, Clip("A", 4, 30), Clip("B", 3, 30));
            var result = Baker.Bake(input);
            var p = result.SamplerParams;
            var bound = 0.5 * p.ScaleX / 255;
            for (var c = 0; c < 2; c++)
                for (var f = 0; f < input.Clips[c].Frames.Count; f++)
                    for (var v = 0; v < 30; v++)
                    {
                        result.Plan.Clips[c].Texel(v, f, result.Plan.Width, out var x, out var y);
                        for (var axis = 0; axis < 3; axis++)
                        {
                            var stored = result.Maps[0][0][3 * (y * result.Plan.Width + x) + axis];
                            var decoded = stored / 255.0 * p.Scale(axis) + p.Offset(axis);
                            Assert.LessOrEqual(Math.Abs(decoded - input.Clips[c].Frames[f][3 * v + axis]), bound * (1 + 1e-6));
                        }
                    }
        }

        [Test]
        public void Bake_BoundsCoverEveryClip()
        {
            var a = Clip("A", 2, 4);
            var b = Clip("B", 2, 4);
            b.Frames[1][0] = 100f;
            var result = Baker.Bake(Input(Precision.Rgb24Axis, Layout.PerClip, a, b));
            Assert.AreEqual(100.0, result.Bounds.MaxX);
            Assert.AreEqual(2, result.Maps.Length);
        }

        [Test]
        public void Bake_DifferentVertexCounts_ThrowsNamingTheFrame()
        {
            var clip = Clip("Run", 3, 10);
            clip.Frames[2] = new float[27];
            for (var f = 0; f < 3; f++) clip.FrameSources.Add($"frames/{f:D4}.obj");
            var e = Assert.Throws<BakeException>(() => Baker.Bake(Input(Precision.Rgb24, Layout.Atlas, clip)));
            Assert.AreEqual("frames/0002.obj", e.Subject);
            StringAssert.Contains("9 vertices", e.Message);
            StringAssert.Contains("frames/0000.obj has 10", e.Message);
        }

        [TestCase(float.NaN)]
        [TestCase(float.PositiveInfinity)]
        public void Bake_NonFiniteCoordinate_ThrowsNamingTheVertex(float value)
        {
            var clip = Clip("Run", 2, 10);
            clip.Frames[1][13] = value;
            var e = Assert.Throws<BakeException>(() => Baker.Bake(Input(Precision.Rgb24, Layout.Atlas, clip)));
            Assert.AreEqual("clip 'Run' frame 1", e.Subject);
            StringAssert.Contains("vertex 4", e.Message);
        }

        [Test]
        public void Bake_ZeroLengthClip_Throws()
        {
            var e = Assert.Throws<BakeException>(() => Baker.Bake(Input(Precision.Rgb24, Layout.Atlas, Clip("Pose", 2, 4, 0f))));
            StringAssert.Contains("greater than 0", e.Message);
        }

        [Test]
        public void Bake_NoClips_Throws()
        {
            Assert.Throws<BakeException>(() => Baker.Bake(Input(Precision.Rgb24, Layout.Atlas)));
        }

        [Test]
        public void Bake_HalfBeyondRange_SuggestsAnotherMode()
        {
            var clip = Clip("Run", 1, 2);
            clip.Frames[0][0] = 70000f;
            var e = Assert.Throws<BakeException>(() => Baker.Bake(Input(Precision.Half, Layout.Atlas, clip)));
            StringAssert.Contains("rgb24", e.Message);
            Assert.DoesNotThrow(() => Baker.Bake(Input(Precision.Rgb24, Layout.Atlas, clip)));
        }

        [Test]
        public void Bake_StillModel_AllStoredZeroNoNaN()
        {
            var clip = new ClipFrames { Name = "Idle", Length = 1f };
            clip.Frames.Add(new[] { 1f, 2f, 3f });
            clip.Frames.Add(new[] { 1f, 2f, 3f });
            var result = Baker.Bake(Input(Precision.Rgb24x2, Layout.Atlas, clip));
            Assert.AreEqual(new byte[6], result.Maps[0][0]);
            Assert.AreEqual(2f, result.SamplerParams.OffsetY);
        }
    }
}
