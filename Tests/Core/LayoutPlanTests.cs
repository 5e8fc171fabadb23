using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class LayoutPlanTests
    {
        static LayoutPlan Plan(Layout layout, int vertices, int maxWidth, Precision precision = Precision.Rgb24, params int[] frames)
        {
            var names = new string[frames.Length];
            for (var i = 0; i < names.Length; i++) names[i] = "Clip" + i;
            return LayoutPlan.Create("Fox", precision, layout, vertices, maxWidth, LayoutPlan.DefaultMaxHeight, names, frames);
        }

        [Test]
        public void PerClip_OneMapPerClip_SeedLayout()
        {
            var plan = Plan(Layout.PerClip, 1728, 2048, Precision.Rgb24, 64, 256);
            Assert.AreEqual(2, plan.Maps.Length);
            Assert.AreEqual(1, plan.RowsPerFrame);
            Assert.AreEqual(1728, plan.Maps[0].Width);
            Assert.AreEqual(64, plan.Maps[0].Height);
            Assert.AreEqual(256, plan.Maps[1].Height);
            Assert.AreEqual(0, plan.Clips[1].FirstRow);
            Assert.AreEqual(1, plan.Clips[1].Map);
            Assert.AreEqual("Fox_Clip1_AnimMap_RGB24", plan.Maps[1].Name);
            Assert.AreEqual(new[] { "Fox_Clip1_AnimMap_RGB24.png" }, plan.Maps[1].Files);
        }

        [Test]
        public void Atlas_StacksClipsInTableOrder()
        {
            var plan = Plan(Layout.Atlas, 100, 2048, Precision.Rgb24x2, 70, 206, 43);
            Assert.AreEqual(1, plan.Maps.Length);
            Assert.AreEqual(319, plan.Maps[0].Height);
            Assert.AreEqual(new[] { 0, 70, 276 }, new[] { plan.Clips[0].FirstRow, plan.Clips[1].FirstRow, plan.Clips[2].FirstRow });
            Assert.AreEqual(new[] { "Fox_Atlas_AnimMap_RGB24x2_Hi.png", "Fox_Atlas_AnimMap_RGB24x2_Lo.png" }, plan.Maps[0].Files);
            Assert.AreEqual(2L * 100 * 319 * 3, plan.TextureBytes);
            Assert.AreEqual(2L * 100 * 319 * 4, plan.GpuTextureBytes, "most GPUs store RGB24 as RGBA32");
        }

        [Test]
        public void Wrap_FoxAt512_FourRowsPerFrameOf432()
        {
            var plan = Plan(Layout.Atlas, 1728, 512, Precision.Rgb24, 70, 10);
            Assert.AreEqual(4, plan.RowsPerFrame);
            Assert.AreEqual(432, plan.Width);
            Assert.AreEqual(320, plan.Maps[0].Height);
            Assert.AreEqual(280, plan.Clips[1].FirstRow);
        }

        [Test]
        public void Wrap_EveryVertexOfEveryFrameHasItsOwnTexel()
        {
            var plan = Plan(Layout.Atlas, 1000, 300, Precision.Rgb24, 3, 2);
            Assert.AreEqual(4, plan.RowsPerFrame);
            Assert.AreEqual(250, plan.Width);
            var used = new bool[plan.Width * plan.Maps[0].Height];
            for (var c = 0; c < 2; c++)
                for (var f = 0; f < plan.Clips[c].FrameCount; f++)
                    for (var v = 0; v < 1000; v++)
                    {
                        plan.Clips[c].Texel(v, f, plan.Width, out var x, out var y);
                        Assert.Less(x, plan.Width);
                        Assert.IsFalse(used[y * plan.Width + x], $"clip {c} frame {f} vertex {v}");
                        used[y * plan.Width + x] = true;
                    }
        }

        [Test]
        public void Wrap_PaddingIsLessThanOneRow()
        {
            var plan = Plan(Layout.PerClip, 2049, 2048, Precision.Rgb24, 1);
            Assert.AreEqual(2, plan.RowsPerFrame);
            Assert.AreEqual(1025, plan.Width);
        }

        [Test]
        public void TooTall_ThrowsNamingTheClipAndTheFix()
        {
            var e = Assert.Throws<BakeException>(() => Plan(Layout.Atlas, 10, 2048, Precision.Rgb24, 4000, 5000));
            Assert.AreEqual("Clip1", e.Subject);
            StringAssert.Contains("5000 texels high", e.Message);
            StringAssert.Contains("max height 4096", e.Message);
            StringAssert.Contains("raise the max height (up to 16384", e.Message);
            e = Assert.Throws<BakeException>(() =>
                LayoutPlan.Create("Fox", Precision.Rgb24, Layout.Atlas, 10, 2048, LayoutPlan.MaxTextureSize, new[] { "Run" }, new[] { 16385 }));
            StringAssert.DoesNotContain("raise the max height", e.Message);
        }

        [Test]
        public void Atlas_ContinuesInAnotherMapSetPastTheMaxHeight()
        {
            var plan = Plan(Layout.Atlas, 100, 2048, Precision.Rgb24, 3000, 2000, 1500, 596);
            Assert.AreEqual(new[] { "Fox_Atlas_AnimMap_RGB24", "Fox_Atlas2_AnimMap_RGB24" }, System.Array.ConvertAll(plan.Maps, m => m.Name));
            Assert.AreEqual(new[] { 3000, 4096 }, System.Array.ConvertAll(plan.Maps, m => m.Height));
            Assert.AreEqual(new[] { 0, 1, 1, 1 }, System.Array.ConvertAll(plan.Clips, c => c.Map));
            Assert.AreEqual(new[] { 0, 0, 2000, 3500 }, System.Array.ConvertAll(plan.Clips, c => c.FirstRow));
            Assert.AreEqual(new[] { 1, 2, 3 }, plan.Maps[1].Clips.ToArray());
            Assert.AreEqual(LayoutPlan.DefaultMaxHeight, plan.MaxHeight);
        }

        [TestCase(0)]
        [TestCase(16385)]
        public void BadMaxHeight_Throws(int maxHeight)
        {
            var e = Assert.Throws<BakeException>(() =>
                LayoutPlan.Create("Fox", Precision.Rgb24, Layout.Atlas, 10, 2048, maxHeight, new[] { "Run" }, new[] { 4 }));
            StringAssert.Contains("max height", e.Message);
        }

        [TestCase(0)]
        [TestCase(16385)]
        public void BadMaxWidth_Throws(int maxWidth)
        {
            Assert.Throws<BakeException>(() => Plan(Layout.Atlas, 10, maxWidth, Precision.Rgb24, 4));
        }

        [Test]
        public void ClipNamesThatWriteTheSameFiles_Throw()
        {
            var e = Assert.Throws<BakeException>(() =>
                LayoutPlan.Create("Fox", Precision.Rgb24, Layout.PerClip, 10, 2048, LayoutPlan.DefaultMaxHeight, new[] { "Run!", "run?" }, new[] { 2, 2 }));
            StringAssert.Contains("rename", e.Message);
        }

        [Test]
        public void Filter_BilinearOnlyForAdjacentRowsOfOneByteMaps()
        {
            Assert.AreEqual(MapFilter.Bilinear, MapSampling.Filter(Precision.Rgb24, 1));
            Assert.AreEqual(MapFilter.Bilinear, MapSampling.Filter(Precision.Rgb24Axis, 1));
            Assert.AreEqual(MapFilter.Point, MapSampling.Filter(Precision.Half, 1));
            Assert.AreEqual(MapFilter.Point, MapSampling.Filter(Precision.Rgb24, 4));
            Assert.AreEqual(MapFilter.Point, MapSampling.Filter(Precision.Rgb24x2, 1));
        }

        [TestCase("Run", ExpectedResult = "Run")]
        [TestCase("Armature|Run 01", ExpectedResult = "Armature_Run_01")]
        [TestCase("..", ExpectedResult = "__")]
        [TestCase("", ExpectedResult = "_")]
        [TestCase("跑步", ExpectedResult = "跑步")]
        [TestCase("走路 02", ExpectedResult = "走路_02")]
        [TestCase("Ünïcødé-ok.v2", ExpectedResult = "Ünïcødé-ok.v2")]
        [TestCase("हिन्दी", ExpectedResult = "हिन्दी")]
        [TestCase("a\U0001F600b", ExpectedResult = "a_b")]
        [TestCase("\U00020000x", ExpectedResult = "\U00020000x")]
        [TestCase("tab\tnul\0", ExpectedResult = "tab_nul_")]
        public string Sanitize_KeepsLettersAndDigitsOfAnyScript(string name) => OutputNames.Sanitize(name);

        [Test]
        public void Create_TwoChineseClipNamesOfOneLength_DoNotCollide()
        {
            var plan = LayoutPlan.Create("狐狸", Precision.Rgb24, Layout.PerClip, 8, 2048, LayoutPlan.DefaultMaxHeight, new[] { "跑步", "走路" }, new[] { 4, 4 });
            Assert.AreEqual("狐狸_跑步_AnimMap_RGB24", plan.Maps[0].Name);
            Assert.AreEqual("狐狸_走路_AnimMap_RGB24", plan.Maps[1].Name);
        }

        [Test]
        public void Create_NameTooLongForAFileName_IsRefusedBeforeWriting()
        {
            var e = Assert.Throws<BakeException>(() =>
                LayoutPlan.Create("M", Precision.Rgb24, Layout.Atlas, 8, 2048, LayoutPlan.DefaultMaxHeight, new[] { new string('x', 300) }, new[] { 4 }));
            StringAssert.Contains("300 bytes long, more than the 255", e.Message);
            StringAssert.Contains("shorten the model or clip name", e.Message);
            e = Assert.Throws<BakeException>(() =>
                LayoutPlan.Create(new string('m', 240), Precision.Rgb24x2, Layout.PerClip, 8, 2048, LayoutPlan.DefaultMaxHeight, new[] { "Run" }, new[] { 4 }));
            StringAssert.Contains("more than the 255", e.Message);
        }

        [Test]
        public void Create_TooTallPerClipMap_DoesNotAdviseThePerClipLayout()
        {
            var e = Assert.Throws<BakeException>(() =>
                LayoutPlan.Create("M", Precision.Rgb24, Layout.PerClip, 70000, 2048, LayoutPlan.MaxTextureSize, new[] { "Run" }, new[] { 470 }));
            StringAssert.Contains("16450 texels high", e.Message);
            StringAssert.DoesNotContain("per-clip layout", e.Message);
            StringAssert.Contains("raise the max width", e.Message);
            e = Assert.Throws<BakeException>(() =>
                LayoutPlan.Create("M", Precision.Rgb24, Layout.Atlas, 70000, 2048, LayoutPlan.MaxTextureSize, new[] { "Run" }, new[] { 470 }));
            StringAssert.Contains("16450 texels high", e.Message);
        }
    }
}
