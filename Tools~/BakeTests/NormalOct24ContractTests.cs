using System;
using System.IO;
using NUnit.Framework;

namespace GPUAnimBaker.Offline.Tests
{
    /// <summary>
    /// The baker's side of the 24-bit octahedral normal contract: every case of
    /// Tools~/testcases/normal-oct24.json, which the checker's oracle is tested against too
    /// (Tools~/python/tests/test_normals.py). Same texel, bit for bit, from two implementations.
    /// </summary>
    public class NormalOct24ContractTests
    {
        static string TablePath => Path.Combine(Path.GetDirectoryName(typeof(NormalOct24ContractTests).Assembly.Location), "..", "Tools~", "testcases", "normal-oct24.json");

        [Test]
        public void Encoder_WritesTheTablesTexels()
        {
            var cases = JsonReader.Parse(File.ReadAllBytes(TablePath))["cases"].Items;
            Assert.GreaterOrEqual(cases.Count, 64);
            var texel = new byte[3];
            foreach (var c in cases)
            {
                var n = c["normal"].Items;
                var t = c["texel"].Items;
                NormalOct24.Encode(n[0].Number, n[1].Number, n[2].Number, texel, 0);
                var where = $"normal ({n[0].Number}, {n[1].Number}, {n[2].Number})";
                Assert.AreEqual(new[] { (byte)t[0].Number, (byte)t[1].Number, (byte)t[2].Number }, texel, where);
                double x, y, z;
                NormalOct24.Decode(texel[0], texel[1], texel[2], out x, out y, out z);
                var dot = Math.Min(1.0, x * n[0].Number + y * n[1].Number + z * n[2].Number);
                Assert.LessOrEqual(Math.Acos(dot) * 180.0 / Math.PI, NormalOct24.BoundDegrees + 1e-6, where);
            }
        }
    }
}
