using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class NormalMapRuleTests
    {
        [Test]
        public void ANormalMapNeedsTheMeshsNormalsAndTangents()
        {
            Assert.IsTrue(NormalMapRule.MeshCanUse(MeshChannels.Normals | MeshChannels.Tangents | MeshChannels.Uv));
            Assert.IsFalse(NormalMapRule.MeshCanUse(MeshChannels.Normals | MeshChannels.Uv));
            Assert.IsFalse(NormalMapRule.MeshCanUse(MeshChannelNames.Default));
            Assert.IsTrue(NormalMapRule.CopyFromSource("oct24", MeshChannels.Normals | MeshChannels.Tangents));
            Assert.IsFalse(NormalMapRule.CopyFromSource(null, MeshChannels.Normals | MeshChannels.Tangents));
            Assert.IsFalse(NormalMapRule.CopyFromSource("oct24", MeshChannels.Uv));
        }

        [TestCase(true, true, true, ExpectedResult = true)]
        [TestCase(false, true, true, ExpectedResult = false)]
        [TestCase(true, false, true, ExpectedResult = false)]
        [TestCase(true, true, false, ExpectedResult = false)]
        public bool TheKeywordIsOnForALitMaterialWithANormalMapAndBakedNormals(bool shaderHasNormalMap, bool assigned, bool bakedNormals) =>
            NormalMapRule.Applies(shaderHasNormalMap, assigned, bakedNormals);

        [Test]
        public void TheKeywordRoundTripsThroughTheMaterialsKeywords()
        {
            var settings = MaterialSetup.DefaultsFor(1, Precision.Rgb24);
            Assert.IsFalse(settings.NormalMap);
            var off = MaterialSetup.Apply(settings);
            CollectionAssert.Contains(off.DisabledKeywords, MaterialSetup.NormalMapKeyword);
            CollectionAssert.DoesNotContain(off.EnabledKeywords, MaterialSetup.NormalMapKeyword);
            settings.NormalMap = true;
            var on = MaterialSetup.Apply(settings);
            CollectionAssert.Contains(on.EnabledKeywords, MaterialSetup.NormalMapKeyword);
            var read = MaterialSetup.Read(on.EnabledKeywords);
            Assert.IsTrue(read.NormalMap);
            Assert.IsFalse(MaterialSetup.Read(off.EnabledKeywords).NormalMap);
            // An optional keyword: a material with it is as consistent as one without.
            Assert.IsTrue(MaterialSetup.IsConsistent(on.EnabledKeywords) && MaterialSetup.IsConsistent(off.EnabledKeywords));
        }

        [Test]
        public void ThePlanSaysWhatHappensToTheSourcesNormalMaps()
        {
            Assert.IsNull(NormalMapRule.Describe(null, MeshChannels.Normals | MeshChannels.Tangents));
            StringAssert.Contains("kept", NormalMapRule.Describe("oct24", MeshChannels.Normals | MeshChannels.Tangents));
            StringAssert.Contains("keep the mesh's normals and tangents", NormalMapRule.Describe("oct24", MeshChannels.Uv));
        }
    }
}
