using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using NUnit.Framework;

namespace GPUAnimBaker.Offline.Tests
{
    /// <summary>
    /// The C# side of the OBJ frame contract: every case of Tools~/testcases/obj-frames.json, which
    /// gpuanim-check's reader is tested against too (Tools~/python/tests/test_obj_contract.py).
    /// </summary>
    public class ObjContractTests
    {
        static string TablePath => Path.Combine(Path.GetDirectoryName(typeof(ObjContractTests).Assembly.Location), "..", "Tools~", "testcases", "obj-frames.json");

        static List<JsonValue> Cases() => JsonReader.Parse(File.ReadAllBytes(TablePath))["cases"].Items;

        public static IEnumerable<string> CaseNames()
        {
            foreach (var c in Cases()) yield return c["name"].Text;
        }

        [Test]
        public void Table_HasCasesOfEveryKind()
        {
            var cases = Cases();
            Assert.Greater(cases.Count, 40);
            Assert.IsTrue(cases.Exists(c => c["vertices"] != null));
            Assert.IsTrue(cases.Exists(c => c["error"] != null && c["error"]["line"].Kind == JsonKind.Null));
            Assert.IsTrue(cases.Exists(c => c["base64"] != null));
        }

        [TestCaseSource("CaseNames")]
        public void Reader_FollowsTheContract(string name)
        {
            var c = Cases().Find(x => x["name"].Text == name);
            var bytes = c["base64"] != null ? Convert.FromBase64String(c["base64"].Text) : new UTF8Encoding(false).GetBytes(c["text"].Text);
            const string path = "frames/Run/0007.obj";
            if (c["vertices"] != null)
            {
                var positions = ObjReader.ReadPositions(bytes, path);
                var expected = c["vertices"].Items;
                Assert.AreEqual(expected.Count * 3, positions.Length, "vertex count");
                for (var v = 0; v < expected.Count; v++)
                for (var axis = 0; axis < 3; axis++)
                    Assert.AreEqual((float)expected[v].Items[axis].Number, positions[v * 3 + axis], $"vertex {v} axis {axis}");
                return;
            }
            var error = c["error"];
            var e = Assert.Throws<BakeException>(() => ObjReader.ReadPositions(bytes, path));
            var line = error["line"];
            Assert.AreEqual(line.Kind == JsonKind.Null ? path : path + ":" + line.Text, e.Subject);
            Assert.AreEqual(error["message"].Text, e.Message);
        }

        public static IEnumerable<string> NormalCaseNames()
        {
            foreach (var c in Cases())
                if (c["normals"] != null || c["normalsError"] != null) yield return c["name"].Text;
        }

        [Test]
        public void Table_HasNormalCasesOfBothKinds()
        {
            var cases = Cases();
            Assert.GreaterOrEqual(cases.FindAll(c => c["normals"] != null).Count, 5);
            Assert.GreaterOrEqual(cases.FindAll(c => c["normalsError"] != null).Count, 10);
        }

        [TestCaseSource("NormalCaseNames")]
        public void Reader_AskedForNormals_FollowsTheContract(string name)
        {
            var c = Cases().Find(x => x["name"].Text == name);
            var bytes = c["base64"] != null ? Convert.FromBase64String(c["base64"].Text) : new UTF8Encoding(false).GetBytes(c["text"].Text);
            const string path = "frames/Run/0007.obj";
            if (c["normals"] != null)
            {
                var positions = ObjReader.Read(bytes, path, true, out var normals);
                Assert.AreEqual(c["vertices"].Items.Count * 3, positions.Length, "vertex count");
                var expected = c["normals"].Items;
                Assert.AreEqual(expected.Count * 3, normals.Length, "normal count");
                for (var v = 0; v < expected.Count; v++)
                for (var axis = 0; axis < 3; axis++)
                    Assert.AreEqual((float)expected[v].Items[axis].Number, normals[v * 3 + axis], $"normal {v} axis {axis}");
                return;
            }
            var error = c["normalsError"];
            var e = Assert.Throws<BakeException>(() => ObjReader.Read(bytes, path, true, out _));
            var line = error["line"];
            Assert.AreEqual(line.Kind == JsonKind.Null ? path : path + ":" + line.Text, e.Subject);
            Assert.AreEqual(error["message"].Text, e.Message);
        }

        [Test]
        public void ReadPositions_FromAFile_NamesAnUnreadableOne()
        {
            var dir = Path.Combine(Path.GetTempPath(), "gpuanim-obj-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(dir);
            try
            {
                var e = Assert.Throws<BakeException>(() => ObjReader.ReadPositions(dir));
                Assert.AreEqual(dir, e.Subject);
                StringAssert.StartsWith("cannot read the frame", e.Message);
            }
            finally
            {
                Directory.Delete(dir);
            }
        }
    }

    public class NaturalOrderTests
    {
        [Test]
        public void Sort_NumbersByValue()
        {
            var names = new List<string> { "frame_10.obj", "frame_2.obj", "frame_1.obj", "frame_100.obj", "frame_02.obj", "a.obj", "frame_9b.obj" };
            names.Sort(NaturalOrder.Instance);
            Assert.AreEqual(new[] { "a.obj", "frame_1.obj", "frame_02.obj", "frame_2.obj", "frame_9b.obj", "frame_10.obj", "frame_100.obj" }, names.ToArray());
        }

        [Test]
        public void Sort_PaddedNamesKeepTheirOrder()
        {
            var names = new List<string>();
            for (var i = 120; i >= 0; i--) names.Add(i.ToString("D4") + ".obj");
            names.Sort(NaturalOrder.Instance);
            for (var i = 0; i <= 120; i++) Assert.AreEqual(i.ToString("D4") + ".obj", names[i]);
        }

        [Test]
        public void Sort_LongDigitRunsDoNotOverflow()
        {
            var names = new List<string> { "f99999999999999999999999.obj", "f100000000000000000000000.obj", "f3.obj" };
            names.Sort(NaturalOrder.Instance);
            Assert.AreEqual(new[] { "f3.obj", "f99999999999999999999999.obj", "f100000000000000000000000.obj" }, names.ToArray());
        }
    }
}
