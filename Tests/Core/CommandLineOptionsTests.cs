using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class CommandLineOptionsTests
    {
        [Test]
        public void Parse_Normals_IsAChoiceResolvedByTheShader()
        {
            Assert.AreEqual(NormalsChoice.Auto, CommandLineOptions.Parse(new[] { "-gpuanim-model", "A.fbx" }).Normals);
            Assert.AreEqual(NormalsChoice.On, CommandLineOptions.Parse(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-normals", "on" }).Normals);
            Assert.AreEqual(NormalsChoice.Off, CommandLineOptions.Parse(new[] { "-gpuanim-normals", "on", "-gpuanim-normals", "off", "-gpuanim-model", "A.fbx" }).Normals);
            StringAssert.Contains("-gpuanim-normals auto|on|off", CommandLineOptions.Usage);
            Assert.AreEqual("oct24", NormalsRule.Resolve(NormalsChoice.Auto, true));
            Assert.IsNull(NormalsRule.Resolve(NormalsChoice.Auto, false));
            Assert.AreEqual("oct24", NormalsRule.Resolve(NormalsChoice.On, false));
            Assert.IsNull(NormalsRule.Resolve(NormalsChoice.Off, true));
            StringAssert.Contains("not stored", NormalsRule.Describe(null));
            StringAssert.Contains("stored as oct24, within 0.0586 degrees", NormalsRule.Describe("oct24"));
        }

        [Test]
        public void Parse_SkipsUnitysArgumentsAndReadsOurs()
        {
            var options = CommandLineOptions.Parse(new[]
            {
                "/opt/Unity/Editor/Unity", "-batchmode", "-projectPath", "/p", "-executeMethod", "GPUAnimBaker.Editor.GPUAnimCommandLine.Bake",
                "-gpuanim-model", "Assets/Fox.fbx", "-gpuanim-model", "Assets/Bat.prefab",
                "-gpuanim-precision", "rgb24x2", "-gpuanim-layout", "atlas", "-gpuanim-max-width", "1024",
                "-gpuanim-copies", "3", "-gpuanim-trail-offset", "-1,0,0.5", "-gpuanim-keep", "normals,uv",
                "-gpuanim-sample-rate", "30", "-gpuanim-16bit-only", "-gpuanim-shader", "GPUAnimBaker/URP/Unlit", "-gpuanim-normalize", "-gpuanim-export", "/tmp/bundles", "-quit"
            });
            Assert.AreEqual(new[] { "Assets/Fox.fbx", "Assets/Bat.prefab" }, options.Models.ToArray());
            Assert.AreEqual(Precision.Rgb24x2, options.Settings.Precision);
            Assert.AreEqual(Layout.Atlas, options.Settings.Layout);
            Assert.AreEqual(1024, options.Settings.MaxWidth);
            Assert.AreEqual(3, options.Mesh.Copies);
            Assert.AreEqual(-1f, options.Mesh.MaxOffsetStepX);
            Assert.AreEqual(0.5f, options.Mesh.MaxOffsetStepZ);
            Assert.AreEqual(MeshChannels.Normals | MeshChannels.Uv, options.Mesh.Keep);
            Assert.AreEqual(30f, options.SampleRate);
            Assert.IsFalse(options.Mesh.Allow32BitIndices);
            Assert.IsTrue(options.Normalize);
            Assert.AreEqual("/tmp/bundles", options.ExportFolder);
            Assert.AreEqual(ShaderNames.UrpUnlit, options.ShaderName);
            Assert.AreEqual(RootMotion.InPlace, options.Settings.RootMotion);
            Assert.IsFalse(options.Mesh.KeepReadable);
        }

        [Test]
        public void Parse_RootMotionAndKeepReadable()
        {
            var options = CommandLineOptions.Parse(new[]
            {
                "-gpuanim-model", "Assets/Fox.fbx", "-gpuanim-root-motion", "baked-in", "-gpuanim-keep-readable", "-gpuanim-copies", "2"
            });
            Assert.AreEqual(RootMotion.BakedIn, options.Settings.RootMotion);
            Assert.IsTrue(options.Mesh.KeepReadable);
            Assert.AreEqual(2, options.Mesh.Copies, "a flag takes no value: the next option is read");
            Assert.AreEqual(RootMotion.InPlace,
                CommandLineOptions.Parse(new[] { "-gpuanim-root-motion", "in-place", "-gpuanim-model", "A.fbx" }).Settings.RootMotion);
        }

        [Test]
        public void Usage_NamesEveryOption()
        {
            foreach (var option in new[] { "-gpuanim-root-motion in-place|baked-in", "-gpuanim-keep-readable" })
                StringAssert.Contains(option, CommandLineOptions.Usage);
        }

        [Test]
        public void Parse_Defaults()
        {
            var options = CommandLineOptions.Parse(new[] { "-gpuanim-model", "Assets/Fox.fbx" });
            Assert.AreEqual(Precision.Rgb24, options.Settings.Precision);
            Assert.AreEqual(Layout.PerClip, options.Settings.Layout);
            Assert.AreEqual(1, options.Mesh.Copies);
            Assert.AreEqual(MeshChannelNames.Default, options.Mesh.Keep);
            Assert.IsNull(options.ExportFolder);
            Assert.AreEqual("", options.ShaderName, "the pipeline decides");
            Assert.AreEqual(RootMotion.InPlace, options.Settings.RootMotion, "a crowd moves its instances itself");
            Assert.IsFalse(options.Mesh.KeepReadable, "no second copy in CPU memory");
        }

        [TestCase(new[] { "-batchmode" }, "no model to bake")]
        [TestCase(new[] { "-gpuanim-model" }, "-gpuanim-model needs a value")]
        [TestCase(new[] { "-gpuanim-model", "-gpuanim-normalize" }, "needs a value")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-precision", "rgb16" }, "rgb24 | rgb24-axis | rgb24x2 | half")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-copies", "three" }, "whole number")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-keep", "uv3" }, "vertex ids")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-trail-offset", "1,2" }, "X,Y,Z")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-sample-rate", "0" }, "greater than 0")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-colour", "red" }, "unknown option -gpuanim-colour")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-root-motion", "none" }, "unknown root motion 'none'; use one of in-place | baked-in")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-normals", "oct24" }, "unknown normals choice 'oct24'; use one of auto | on | off")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-normals" }, "-gpuanim-normals needs a value")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-root-motion" }, "-gpuanim-root-motion needs a value")]
        [TestCase(new[] { "-gpuanim-model", "A.fbx", "-gpuanim-root-motion", "InPlace" }, "unknown root motion")]
        public void Parse_BadArguments_SayWhatIsWrong(string[] args, string words)
        {
            var e = Assert.Throws<BakeException>(() => CommandLineOptions.Parse(args));
            Assert.AreEqual("command line", e.Subject);
            StringAssert.Contains(words, e.Message);
        }
    }
}
