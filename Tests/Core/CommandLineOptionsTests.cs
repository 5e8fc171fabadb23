using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class CommandLineOptionsTests
    {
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
            Assert.AreEqual(Precision.Rgb24x2, options.Maps.Precision);
            Assert.AreEqual(Layout.Atlas, options.Maps.Layout);
            Assert.AreEqual(1024, options.Maps.MaxWidth);
            Assert.AreEqual(3, options.Mesh.Copies);
            Assert.AreEqual(-1f, options.Mesh.TrailOffsetX);
            Assert.AreEqual(0.5f, options.Mesh.TrailOffsetZ);
            Assert.AreEqual(MeshChannels.Normals | MeshChannels.Uv, options.Mesh.Keep);
            Assert.AreEqual(30f, options.SampleRate);
            Assert.IsFalse(options.Mesh.Allow32BitIndices);
            Assert.IsTrue(options.Normalize);
            Assert.AreEqual("/tmp/bundles", options.ExportFolder);
            Assert.AreEqual(ShaderNames.UrpUnlit, options.ShaderName);
        }

        [Test]
        public void Parse_Defaults()
        {
            var options = CommandLineOptions.Parse(new[] { "-gpuanim-model", "Assets/Fox.fbx" });
            Assert.AreEqual(Precision.Rgb24, options.Maps.Precision);
            Assert.AreEqual(Layout.PerClip, options.Maps.Layout);
            Assert.AreEqual(1, options.Mesh.Copies);
            Assert.AreEqual(MeshChannelNames.Default, options.Mesh.Keep);
            Assert.IsNull(options.ExportFolder);
            Assert.AreEqual("", options.ShaderName, "the pipeline decides");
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
        public void Parse_BadArguments_SayWhatIsWrong(string[] args, string words)
        {
            var e = Assert.Throws<BakeException>(() => CommandLineOptions.Parse(args));
            Assert.AreEqual("command line", e.Subject);
            StringAssert.Contains(words, e.Message);
        }
    }
}
