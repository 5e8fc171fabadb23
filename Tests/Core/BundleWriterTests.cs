using System;
using System.IO;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class BundleWriterTests
    {
        string root;

        // The host's PNG library is not the writer's business: these tests only need bytes per map.
        static byte[] FakePng(int width, int height, byte[] texels) => new byte[] { (byte)width, (byte)height };

        [SetUp]
        public void SetUp()
        {
            root = Path.Combine(Path.GetTempPath(), "gpuanim-bundle-test-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(root);
        }

        [TearDown]
        public void TearDown()
        {
            if (Directory.Exists(root)) Directory.Delete(root, true);
        }

        static BakeInput Input(Precision precision)
        {
            var input = new BakeInput { Name = "Fox" };
            input.Settings.Precision = precision;
            input.Source.Tool = "gpu-anim-baker-unity";
            input.Source.Input = "Assets/Fox.fbx";
            var clip = new ClipFrames { Name = "Run", Length = 1f, Loop = true };
            clip.Frames.Add(new[] { 0f, 1f, 2f, 3.5f, -4f, 5f });
            clip.Frames.Add(new[] { 1f, 1f, 2f, 3.25f, -4f, 6f });
            input.Clips.Add(clip);
            return input;
        }

        [Test]
        public void Write_DefaultReferences_AreTheBakedPositionsAsObj()
        {
            var input = Input(Precision.Rgb24x2);
            var outDir = Path.Combine(root, "Fox");
            BundleWriter.Write(outDir, input, Baker.Bake(input), FakePng);
            Assert.AreEqual(new[] { "Fox_Run_AnimMap_RGB24x2_Hi.png", "Fox_Run_AnimMap_RGB24x2_Lo.png", "manifest.json", "reference" },
                Listing(outDir));
            Assert.AreEqual("v 1 1 2\nv 3.25 -4 6\n", File.ReadAllText(Path.Combine(outDir, "reference/Run/0001.obj")));
            StringAssert.Contains("\"tool\": \"gpu-anim-baker-unity\"", File.ReadAllText(Path.Combine(outDir, "manifest.json")));
            Assert.AreEqual(new[] { "Fox" }, Listing(root), "no staging folder is left");
        }

        [Test]
        public void Write_HalfMapsAsNpy()
        {
            var input = Input(Precision.Half);
            var outDir = Path.Combine(root, "Fox");
            BundleWriter.Write(outDir, input, Baker.Bake(input), FakePng);
            Assert.IsTrue(File.Exists(Path.Combine(outDir, "Fox_Run_AnimMap_RGBAHalf.npy")));
        }

        [Test]
        public void Write_CustomReferences_AreWrittenByTheCaller()
        {
            var input = Input(Precision.Rgb24);
            var outDir = Path.Combine(root, "Fox");
            BundleWriter.Write(outDir, input, Baker.Bake(input), FakePng, (c, f, path) => File.WriteAllText(path, $"# clip {c} frame {f}\n"));
            Assert.AreEqual("# clip 0 frame 1\n", File.ReadAllText(Path.Combine(outDir, "reference/Run/0001.obj")));
        }

        [Test]
        public void Write_ReplacesAnEarlierBundle()
        {
            var outDir = Path.Combine(root, "Fox");
            var input = Input(Precision.Rgb24);
            BundleWriter.Write(outDir, input, Baker.Bake(input), FakePng);
            input = Input(Precision.Half);
            BundleWriter.Write(outDir, input, Baker.Bake(input), FakePng);
            Assert.AreEqual(new[] { "Fox_Run_AnimMap_RGBAHalf.npy", "manifest.json", "reference" }, Listing(outDir));
        }

        [Test]
        public void Write_FolderThatIsNotABundle_LeftUntouched()
        {
            var outDir = Path.Combine(root, "Mine");
            Directory.CreateDirectory(outDir);
            File.WriteAllText(Path.Combine(outDir, "notes.txt"), "my work");
            var input = Input(Precision.Rgb24);
            var e = Assert.Throws<BakeException>(() => BundleWriter.Write(outDir, input, Baker.Bake(input), FakePng));
            StringAssert.Contains("not a bundle", e.Message);
            Assert.AreEqual(new[] { "notes.txt" }, Listing(outDir));
        }

        [Test]
        public void Write_ParentMissing_Throws()
        {
            var input = Input(Precision.Rgb24);
            var e = Assert.Throws<BakeException>(() => BundleWriter.Write(Path.Combine(root, "no/such/Fox"), input, Baker.Bake(input), FakePng));
            StringAssert.Contains("parent does not exist", e.Message);
        }

        static string[] Listing(string dir)
        {
            var names = Array.ConvertAll(Directory.GetFileSystemEntries(dir), Path.GetFileName);
            Array.Sort(names, StringComparer.Ordinal);
            return names;
        }
    }
}
