using System.Linq;
using System.Text.RegularExpressions;
using GPUAnimBaker.Samples.Demo;
using NUnit.Framework;

// The demo's Shader Graph creature (Samples~/Demo/Editor/DemoLayout.cs, DemoShaderGraph): when the scene builder makes
// it, what its bake stores, where it stands and what it says when the sample graph is missing.
namespace GPUAnimBaker.Samples.Demo.Tests
{
    [TestFixture]
    public class DemoShaderGraphTests
    {
        [Test]
        public void OnlyUrpWithShaderGraphInstalledMakesTheCreature()
        {
            Assert.IsNull(DemoShaderGraph.Skipped(true, true));
            StringAssert.Contains("not installed", DemoShaderGraph.Skipped(false, false));
            StringAssert.Contains("not installed", DemoShaderGraph.Skipped(false, true));
            StringAssert.Contains("is not URP", DemoShaderGraph.Skipped(true, false));
        }

        [Test]
        public void UrpIsFoundByItsAssetTypeOrABaseType()
        {
            Assert.IsTrue(DemoShaderGraph.IsUrp(new[] { DemoShaderGraph.UrpAssetType, "UnityEngine.Rendering.RenderPipelineAsset" }));
            Assert.IsTrue(DemoShaderGraph.IsUrp(new[] { "Studio.CustomUrpAsset", DemoShaderGraph.UrpAssetType }), "a project's own subclass");
            Assert.IsFalse(DemoShaderGraph.IsUrp(new[] { "UnityEngine.Rendering.HighDefinition.HDRenderPipelineAsset", "UnityEngine.Rendering.RenderPipelineAsset" }));
            Assert.IsFalse(DemoShaderGraph.IsUrp(new string[0]), "no pipeline asset: the Built-in RP");
        }

        [Test]
        public void TheBakeStoresNormalsForAShaderThatReadsThem()
        {
            Assert.AreEqual("oct24", DemoShaderGraph.Normals(true));
            Assert.IsNull(DemoShaderGraph.Normals(false));
        }

        [Test]
        public void AMissingGraphIsNamedWithItsGuidAndTheFix()
        {
            Assert.IsTrue(Regex.IsMatch(DemoShaderGraph.GraphGuid, "^[0-9a-f]{32}$"), "a .meta GUID");
            Assert.IsNull(DemoShaderGraph.Missing("Assets/Samples/x/ShaderGraph/GPUAnimLitGraph.shadergraph", true));

            var absent = DemoShaderGraph.Missing("", false);
            StringAssert.Contains(DemoShaderGraph.GraphGuid, absent);
            StringAssert.Contains("import the demo sample again", absent);
            StringAssert.Contains("nothing was written", absent);
            Assert.AreEqual(DemoShaderGraph.GraphFile, DemoShaderGraph.Subject(null));

            var broken = DemoShaderGraph.Missing("Assets/G.shadergraph", false);
            StringAssert.Contains(DemoShaderGraph.ShaderName, broken);
            StringAssert.Contains("open it in Shader Graph", broken);
            Assert.AreEqual("Assets/G.shadergraph", DemoShaderGraph.Subject("Assets/G.shadergraph"));
        }

        [Test]
        public void TheCreatureStandsBesideLookOneAndClearOfTheRow()
        {
            var recipes = DemoLayout.Recipes();
            var x = DemoShaderGraph.X(recipes.Length, 1.6f);
            Assert.AreEqual(DemoLayout.RecipeX(0, recipes.Length, 1.6f) - 1.6f, x, 1e-5);
            var nearest = Enumerable.Range(0, recipes.Length).Min(i => System.Math.Abs(DemoLayout.RecipeX(i, recipes.Length, 1.6f) - x));
            Assert.AreEqual(1.6f, nearest, 1e-5, "one spacing from the nearest look");
        }
    }
}
