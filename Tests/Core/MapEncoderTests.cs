using System;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class MapEncoderTests
    {
        static ClipFrames Clip(string name, int frames, int vertices, float length = 1f)
        {
            var clip = new ClipFrames { Name = name, Length = length, Loop = true };
            for (var f = 0; f < frames; f++)
            {
                var xyz = new float[3 * vertices];
                for (var i = 0; i < xyz.Length; i++) xyz[i] = (float)Math.Sin(0.37 * i + f) * (1 + i % 3);
                clip.Positions.Add(xyz);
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

        /// <summary>A clip whose normals turn with the frame, not unit length (the bake normalizes them).</summary>
        static ClipFrames WithNormals(ClipFrames clip)
        {
            for (var f = 0; f < clip.Positions.Count; f++)
            {
                var n = new float[clip.Positions[f].Length];
                for (var v = 0; v < n.Length / 3; v++)
                {
                    var a = 0.7 * v + 0.3 * f;
                    n[3 * v] = (float)(2 * Math.Cos(a));
                    n[3 * v + 1] = (float)(2 * Math.Sin(a));
                    n[3 * v + 2] = (float)(2 * Math.Sin(1.3 * v - f));
                }
                clip.Normals.Add(n);
            }
            return clip;
        }

        [TestCase(Precision.Rgb24, Layout.Atlas, 30)]
        [TestCase(Precision.Rgb24x2, Layout.PerClip, 30)]
        [TestCase(Precision.Half, Layout.Atlas, 5000)]
        public void Encode_Normals_DecodeWithinTheBoundAtThePositionsTexel(Precision precision, Layout layout, int vertices)
        {
            var input = Input(precision, layout, WithNormals(Clip("A", 3, vertices)), WithNormals(Clip("B", 2, vertices)));
            input.Settings.Normals = "oct24";
            var result = MapEncoder.Encode(input);
            var worst = 0.0;
            for (var c = 0; c < 2; c++)
            {
                var placement = result.Plan.Clips[c];
                var map = result.Plan.Maps[placement.Map];
                var normals = map.Texture(StreamKind.Normal);
                Assert.AreEqual(MapEncoding.Of(precision).TexturesPerSet, normals.FirstFile, "the normals follow the position textures");
                var texture = result.Maps[placement.Map][normals.FirstFile];
                for (var f = 0; f < input.Clips[c].Normals.Count; f++)
                    for (var v = 0; v < vertices; v++)
                    {
                        placement.Texel(v, f, result.Plan.Width, out var x, out var y);
                        var t = 3 * (y * result.Plan.Width + x);
                        NormalOct24.Decode(texture[t], texture[t + 1], texture[t + 2], out var dx, out var dy, out var dz);
                        var n = input.Clips[c].Normals[f];
                        var length = Math.Sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2] * n[3 * v + 2]);
                        var dot = (dx * n[3 * v] + dy * n[3 * v + 1] + dz * n[3 * v + 2]) / length;
                        worst = Math.Max(worst, Math.Acos(Math.Min(1.0, dot)) * 180.0 / Math.PI);
                    }
            }
            Assert.LessOrEqual(worst, NormalOct24.BoundDegrees + 1e-4);
        }

        [Test]
        public void Encode_WithoutNormals_HasOnlyThePositionTextures()
        {
            var result = MapEncoder.Encode(Input(Precision.Rgb24x2, Layout.Atlas, Clip("A", 2, 4)));
            Assert.IsNull(result.Plan.Normals);
            Assert.AreEqual(1, result.Plan.Maps[0].Textures.Length);
            Assert.AreEqual(2, result.Maps[0].Length);
            Assert.IsNull(result.Plan.Maps[0].Texture(StreamKind.Normal));
        }

        static BakeException Refusal(Action<BakeInput> spoil)
        {
            var input = Input(Precision.Rgb24, Layout.Atlas, WithNormals(Clip("A", 2, 4)));
            input.Settings.Normals = "oct24";
            input.Clips[0].FrameSources.AddRange(new[] { "frames/A/0.obj", "frames/A/1.obj" });
            spoil(input);
            return Assert.Throws<BakeException>(() => MapEncoder.Encode(input));
        }

        [Test]
        public void Encode_BadNormals_AreRefusedNamingTheFrameAndTheFix()
        {
            StringAssert.Contains("has normals for 1 of its 2 frames", Refusal(i => i.Clips[0].Normals.RemoveAt(1)).Message);
            StringAssert.Contains("has 3 normals for 4 vertices", Refusal(i => i.Clips[0].Normals[1] = new float[9]).Message);
            var zero = Refusal(i => { i.Clips[0].Normals[1][6] = 0f; i.Clips[0].Normals[1][7] = 0f; i.Clips[0].Normals[1][8] = 0f; });
            StringAssert.Contains("normal 2 has zero length; fix the mesh's normals", zero.Message);
            StringAssert.Contains("frames/A/1.obj", zero.OneLine);
            StringAssert.Contains("normal 0 is not finite", Refusal(i => i.Clips[0].Normals[0][1] = float.NaN).Message);
            StringAssert.Contains("'quat32' is not a normal encoding", Refusal(i => i.Settings.Normals = "quat32").Message);
            StringAssert.Contains("'rgb24' is not a normal encoding", Refusal(i => i.Settings.Normals = "rgb24").Message);
            StringAssert.Contains("has normals but the bake stores none", Refusal(i => i.Settings.Normals = null).Message);
        }

        [Test]
        public void Encode_AtlasRgb24_DecodesEveryFrameWithinHalfAStep()
        {
            var input = Input(Precision.Rgb24, Layout.Atlas, Clip("A", 4, 30), Clip("B", 3, 30));
            var result = MapEncoder.Encode(input);
            var p = result.SamplerParams;
            var bound = 0.5 * p.ScaleX / 255;
            for (var c = 0; c < 2; c++)
                for (var f = 0; f < input.Clips[c].Positions.Count; f++)
                    for (var v = 0; v < 30; v++)
                    {
                        result.Plan.Clips[c].Texel(v, f, result.Plan.Width, out var x, out var y);
                        for (var axis = 0; axis < 3; axis++)
                        {
                            var stored = result.Maps[0][0][3 * (y * result.Plan.Width + x) + axis];
                            var decoded = stored / 255.0 * p.Scale(axis) + p.Offset(axis);
                            Assert.LessOrEqual(Math.Abs(decoded - input.Clips[c].Positions[f][3 * v + axis]), bound * (1 + 1e-6));
                        }
                    }
        }

        [Test]
        public void Encode_BoundsCoverEveryClip()
        {
            var a = Clip("A", 2, 4);
            var b = Clip("B", 2, 4);
            b.Positions[1][0] = 100f;
            var result = MapEncoder.Encode(Input(Precision.Rgb24Axis, Layout.PerClip, a, b));
            Assert.AreEqual(100.0, result.Bounds.MaxX);
            Assert.AreEqual(2, result.Maps.Length);
        }

        [Test]
        public void Encode_DifferentVertexCounts_ThrowsNamingTheFrame()
        {
            var clip = Clip("Run", 3, 10);
            clip.Positions[2] = new float[27];
            for (var f = 0; f < 3; f++) clip.FrameSources.Add($"frames/{f:D4}.obj");
            var e = Assert.Throws<BakeException>(() => MapEncoder.Encode(Input(Precision.Rgb24, Layout.Atlas, clip)));
            Assert.AreEqual("frames/0002.obj", e.Subject);
            StringAssert.Contains("9 vertices", e.Message);
            StringAssert.Contains("frames/0000.obj has 10", e.Message);
        }

        [TestCase(float.NaN)]
        [TestCase(float.PositiveInfinity)]
        public void Encode_NonFiniteCoordinate_ThrowsNamingTheVertex(float value)
        {
            var clip = Clip("Run", 2, 10);
            clip.Positions[1][13] = value;
            var e = Assert.Throws<BakeException>(() => MapEncoder.Encode(Input(Precision.Rgb24, Layout.Atlas, clip)));
            Assert.AreEqual("clip 'Run' frame 1", e.Subject);
            StringAssert.Contains("vertex 4", e.Message);
        }

        [Test]
        public void Encode_ZeroLengthClip_Throws()
        {
            var e = Assert.Throws<BakeException>(() => MapEncoder.Encode(Input(Precision.Rgb24, Layout.Atlas, Clip("Pose", 2, 4, 0f))));
            StringAssert.Contains("greater than 0", e.Message);
        }

        [Test]
        public void Encode_NoClips_Throws()
        {
            Assert.Throws<BakeException>(() => MapEncoder.Encode(Input(Precision.Rgb24, Layout.Atlas)));
        }

        [Test]
        public void Encode_HalfBeyondRange_SuggestsAnotherMode()
        {
            var clip = Clip("Run", 1, 2);
            clip.Positions[0][0] = 70000f;
            var e = Assert.Throws<BakeException>(() => MapEncoder.Encode(Input(Precision.Half, Layout.Atlas, clip)));
            StringAssert.Contains("rgb24", e.Message);
            Assert.DoesNotThrow(() => MapEncoder.Encode(Input(Precision.Rgb24, Layout.Atlas, clip)));
        }

        [Test]
        public void Encode_StillModel_AllStoredZeroNoNaN()
        {
            var clip = new ClipFrames { Name = "Idle", Length = 1f };
            clip.Positions.Add(new[] { 1f, 2f, 3f });
            clip.Positions.Add(new[] { 1f, 2f, 3f });
            var result = MapEncoder.Encode(Input(Precision.Rgb24x2, Layout.Atlas, clip));
            Assert.AreEqual(new byte[6], result.Maps[0][0]);
            Assert.AreEqual(2f, result.SamplerParams.OffsetY);
        }
    }
}
