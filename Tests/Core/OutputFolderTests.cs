using System;
using System.IO;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class OutputFolderTests
    {
        string root;

        [SetUp]
        public void SetUp()
        {
            root = Path.Combine(Path.GetTempPath(), "gpuanim-folder-test-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(root);
        }

        [TearDown]
        public void TearDown()
        {
            foreach (var file in Directory.GetFiles(root, "*", SearchOption.AllDirectories)) File.SetAttributes(file, FileAttributes.Normal);
            Directory.Delete(root, true);
        }

        [Test]
        public void RequireWritable_NewFolderUnderAWritableOne_PassesAndWritesNothing()
        {
            OutputFolder.RequireWritable(Path.Combine(root, "Assets/Models/Fox"), "Assets/Models/Fox");
            Assert.AreEqual(0, Directory.GetFileSystemEntries(root).Length);
        }

        [Test]
        public void RequireWritable_FileWhereTheFolderGoes_Throws()
        {
            File.WriteAllText(Path.Combine(root, "Fox"), "");
            var e = Assert.Throws<BakeException>(() => OutputFolder.RequireWritable(Path.Combine(root, "Fox"), "Assets/Fox"));
            Assert.AreEqual("Assets/Fox", e.Subject);
            StringAssert.Contains("is a file", e.Message);
        }

        [Test]
        public void RequireWritable_UnwritableFolder_ThrowsNamingIt()
        {
            // /proc refuses new files even to root.
            if (!Directory.Exists("/proc/self")) Assert.Ignore("needs /proc");
            var e = Assert.Throws<BakeException>(() => OutputFolder.RequireWritable("/proc/self/gpuanim-out", "Assets/Fox"));
            Assert.AreEqual("Assets/Fox", e.Subject);
            StringAssert.Contains("read-only", e.Message);
            StringAssert.Contains("make it writable", e.Message);
        }

        [Test]
        public void RequireWritable_ReadOnlyFileToUpdate_ThrowsNamingIt()
        {
            var mesh = Path.Combine(root, "Fox_AnimMesh.asset");
            File.WriteAllText(mesh, "");
            File.SetAttributes(mesh, FileAttributes.ReadOnly);
            var e = Assert.Throws<BakeException>(() => OutputFolder.RequireWritable(root, "Assets/Fox", new[] { mesh }));
            Assert.AreEqual(mesh, e.Subject);
            StringAssert.Contains("check it out in version control", e.Message);
        }
    }
}
