using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class MaterialSetupTests
    {
        [Test]
        public void DefaultsFor_ABakedTrailFadesAndAPlainMeshIsOpaque()
        {
            var plain = MaterialSetup.DefaultsFor(1, Precision.Rgb24Axis);
            Assert.AreEqual(AnimDisplayMode.Normal, plain.DisplayMode);
            Assert.AreEqual(AnimBlendMode.Opaque, plain.BlendMode);
            Assert.AreEqual(Precision.Rgb24Axis, plain.Precision);
            var trail = MaterialSetup.DefaultsFor(4, Precision.Rgb24);
            Assert.AreEqual(AnimDisplayMode.Trail, trail.DisplayMode);
            Assert.AreEqual(AnimBlendMode.AlphaBlend, trail.BlendMode, "in Opaque the copies would be solid or cut, never faded");
            Assert.AreEqual(3000, MaterialSetup.Apply(trail).RenderQueue);
        }

        [Test]
        public void Apply_EnablesExactlyOneKeywordPerGroup()
        {
            var state = MaterialSetup.Apply(new MaterialSettings
            {
                PlayMode = AnimPlayMode.PingPong,
                DisplayMode = AnimDisplayMode.TrailSkipDrift,
                BlendMode = AnimBlendMode.Additive,
                Precision = Precision.Rgb24x2
            });
            Assert.AreEqual(new[] { "_PLAY_PINGPONG", "_DISPLAY_TRAIL_SKIP_DRIFT", "_BLEND_ADDITIVE", "_PRECISION_RGB24X2" },
                state.EnabledKeywords.ToArray());
            // The groups' other keywords, and the optional normal-map keyword.
            Assert.AreEqual(3 + 6 + 4 + 4 - 4 + 1, state.DisabledKeywords.Count);
            CollectionAssert.Contains(state.DisabledKeywords, MaterialSetup.NormalMapKeyword);
            Assert.IsTrue(MaterialSetup.IsConsistent(state.EnabledKeywords));
        }

        [TestCase(AnimBlendMode.Opaque, 1, 0, 1, 2450, "GPUAnimBaker")]
        [TestCase(AnimBlendMode.Solid, 1, 0, 1, 2000, "GPUAnimBaker")]
        [TestCase(AnimBlendMode.AlphaBlend, 5, 10, 0, 3000, "Transparent")]
        [TestCase(AnimBlendMode.Additive, 1, 1, 0, 3000, "Transparent")]
        public void Apply_SetsRenderStateForTheBlendMode(AnimBlendMode blend, int src, int dst, int zWrite, int queue, string type)
        {
            var state = MaterialSetup.Apply(new MaterialSettings { BlendMode = blend });
            Assert.AreEqual(src, state.SrcBlend);
            Assert.AreEqual(dst, state.DstBlend);
            Assert.AreEqual(zWrite, state.ZWrite);
            Assert.AreEqual(queue, state.RenderQueue);
            Assert.AreEqual(type, state.RenderType);
        }

        [Test]
        public void Apply_KeepsARenderQueueChosenByHandAndTheChannelMask()
        {
            var state = MaterialSetup.Apply(new MaterialSettings { BlendMode = AnimBlendMode.AlphaBlend, RenderQueue = 3100, ChannelMask = ChannelMask.RGB });
            Assert.AreEqual(3100, state.RenderQueue);
            Assert.AreEqual(14, state.ColorMask);
        }

        [Test]
        public void Read_RoundTripsEverySetting()
        {
            foreach (AnimPlayMode play in System.Enum.GetValues(typeof(AnimPlayMode)))
            foreach (AnimDisplayMode display in System.Enum.GetValues(typeof(AnimDisplayMode)))
            foreach (AnimBlendMode blend in System.Enum.GetValues(typeof(AnimBlendMode)))
            foreach (Precision precision in System.Enum.GetValues(typeof(Precision)))
            {
                var settings = new MaterialSettings { PlayMode = play, DisplayMode = display, BlendMode = blend, Precision = precision, ChannelMask = ChannelMask.A };
                var state = MaterialSetup.Apply(settings);
                var back = MaterialSetup.Read(state.EnabledKeywords, state.ColorMask, state.RenderQueue);
                Assert.AreEqual(play, back.PlayMode);
                Assert.AreEqual(display, back.DisplayMode);
                Assert.AreEqual(blend, back.BlendMode);
                Assert.AreEqual(precision, back.Precision);
                Assert.AreEqual(ChannelMask.A, back.ChannelMask);
                Assert.AreEqual(-1, back.RenderQueue, "the blend mode's own queue reads as automatic");
            }
        }

        [Test]
        public void Read_NoKeywords_IsTheShadersDefault_AndInconsistent()
        {
            var settings = MaterialSetup.Read(new List<string>());
            Assert.AreEqual(AnimPlayMode.Loop, settings.PlayMode);
            Assert.AreEqual(AnimDisplayMode.Normal, settings.DisplayMode);
            Assert.AreEqual(Precision.Rgb24, settings.Precision);
            Assert.IsFalse(MaterialSetup.IsConsistent(new List<string>()));
            Assert.IsFalse(MaterialSetup.IsConsistent(new List<string> { "_PLAY_LOOP", "_PLAY_ONCE", "_DISPLAY_NORMAL", "_BLEND_OPAQUE", "_PRECISION_HALF" }));
        }

        [Test]
        public void Read_KeepsAQueueThatIsNotTheDefault()
        {
            Assert.AreEqual(2000, MaterialSetup.Read(new List<string> { "_BLEND_OPAQUE" }, 15, 2000).RenderQueue);
            Assert.AreEqual(-1, MaterialSetup.Read(new List<string> { "_BLEND_OPAQUE" }, 15, 2450).RenderQueue, "2450 is Opaque's own queue");
            Assert.AreEqual(-1, MaterialSetup.Read(new List<string> { "_BLEND_SOLID" }, 15, 2000).RenderQueue, "2000 is Solid's own queue");
        }

        [Test]
        public void Copies_AndDrift_FollowTheDisplayMode()
        {
            Assert.IsFalse(MaterialSetup.HasCopies(AnimDisplayMode.Normal));
            Assert.IsTrue(MaterialSetup.HasCopies(AnimDisplayMode.MotionBlur));
            Assert.IsTrue(MaterialSetup.Drifts(AnimDisplayMode.TrailDrift));
            Assert.IsFalse(MaterialSetup.Drifts(AnimDisplayMode.TrailSkip));
        }
    }

    public class GuiTextTests
    {
        [Test]
        public void EveryLabelHasEnglishAndChinese()
        {
            foreach (var key in GuiText.Keys)
            {
                Assert.IsNotEmpty(GuiText.Get(key, GuiLanguage.English), key);
                Assert.IsNotEmpty(GuiText.Get(key, GuiLanguage.ChineseSimplified), key);
            }
            Assert.AreEqual("播放模式", GuiText.Get("playMode", GuiLanguage.ChineseSimplified));
            Assert.AreEqual("Play Mode", GuiText.Get("playMode", GuiLanguage.English));
        }

        [Test]
        public void EveryModeHasALabelInBothLanguages()
        {
            foreach (var language in new[] { GuiLanguage.English, GuiLanguage.ChineseSimplified })
            {
                foreach (var label in GuiText.Options<AnimPlayMode>("playMode", language)
                             .Concat(GuiText.Options<AnimDisplayMode>("displayMode", language))
                             .Concat(GuiText.Options<AnimBlendMode>("blendMode", language))
                             .Concat(GuiText.Options<ChannelMask>("channelMask", language)))
                    StringAssert.DoesNotContain(".", label, "a label is missing: " + label);
            }
            Assert.AreEqual("抽帧动作残影漂移", GuiText.Options<AnimDisplayMode>("displayMode", GuiLanguage.ChineseSimplified)[5]);
        }

        [TestCase(null, "ChineseSimplified", ExpectedResult = GuiLanguage.ChineseSimplified)]
        [TestCase("Auto", "ChineseTraditional", ExpectedResult = GuiLanguage.ChineseSimplified)]
        [TestCase("Auto", "English", ExpectedResult = GuiLanguage.English)]
        [TestCase("Auto", null, ExpectedResult = GuiLanguage.English)]
        [TestCase("English", "ChineseSimplified", ExpectedResult = GuiLanguage.English)]
        [TestCase("ChineseSimplified", "Japanese", ExpectedResult = GuiLanguage.ChineseSimplified)]
        public GuiLanguage Resolve_FollowsTheChoiceThenTheEditor(string choice, string locale) => GuiText.Resolve(choice, locale);
    }
}
