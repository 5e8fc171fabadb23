using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class ShaderNamesTests
    {
        [TestCase("", false, ExpectedResult = "GPUAnimBaker/Unlit")]
        [TestCase(null, true, ExpectedResult = "GPUAnimBaker/URP/Unlit")]
        [TestCase("GPUAnimBaker/Unlit", true, ExpectedResult = "GPUAnimBaker/URP/Unlit")]
        [TestCase("GPUAnimBaker/URP/Unlit", false, ExpectedResult = "GPUAnimBaker/Unlit")]
        [TestCase("GPUAnimBaker/URP/Unlit", true, ExpectedResult = "GPUAnimBaker/URP/Unlit")]
        [TestCase("Studio/MyVat", true, ExpectedResult = "Studio/MyVat")]
        [TestCase("GPUAnimBaker/Lit", true, ExpectedResult = "GPUAnimBaker/URP/Lit")]
        [TestCase("GPUAnimBaker/URP/Lit", false, ExpectedResult = "GPUAnimBaker/Lit")]
        [TestCase("GPUAnimBaker/URP/Lit", true, ExpectedResult = "GPUAnimBaker/URP/Lit")]
        [TestCase("GPUAnimBaker/Lit", false, ExpectedResult = "GPUAnimBaker/Lit")]
        public string Choose_KeepsAChoiceButNotTheOtherPipelinesDefault(string chosen, bool scriptable) =>
            ShaderNames.Choose(chosen, scriptable);

        [TestCase("GPUAnimBaker/Unlit", true, ExpectedResult = "GPUAnimBaker/Lit")]
        [TestCase("GPUAnimBaker/Lit", false, ExpectedResult = "GPUAnimBaker/Unlit")]
        [TestCase("GPUAnimBaker/URP/Unlit", true, ExpectedResult = "GPUAnimBaker/URP/Lit")]
        [TestCase("GPUAnimBaker/URP/Lit", false, ExpectedResult = "GPUAnimBaker/URP/Unlit")]
        [TestCase("GPUAnimBaker/URP/Lit", true, ExpectedResult = "GPUAnimBaker/URP/Lit")]
        [TestCase("Studio/MyVat", true, ExpectedResult = "Studio/MyVat")]
        public string WithLighting_KeepsThePipeline(string name, bool lit) => ShaderNames.WithLighting(name, lit);

        [Test]
        public void TheNamesAreTheShadersNames()
        {
            var shaders = System.IO.Path.Combine(PackageRoot(), "Shaders");
            var declared = new System.Collections.Generic.List<string>();
            foreach (var file in System.IO.Directory.GetFiles(shaders, "*.shader"))
            {
                var match = System.Text.RegularExpressions.Regex.Match(System.IO.File.ReadAllText(file), "^Shader \"([^\"]+)\"", System.Text.RegularExpressions.RegexOptions.Multiline);
                Assert.IsTrue(match.Success, file);
                declared.Add(match.Groups[1].Value);
            }
            CollectionAssert.AreEquivalent(declared, ShaderNames.All);
            Assert.IsTrue(ShaderNames.IsLit(ShaderNames.UrpLit) && !ShaderNames.IsLit(ShaderNames.Unlit));
        }

        /// <summary>The package folder: two above this file, where the compiler read it.</summary>
        static string PackageRoot([System.Runtime.CompilerServices.CallerFilePath] string thisFile = "") =>
            System.IO.Path.GetFullPath(System.IO.Path.Combine(System.IO.Path.GetDirectoryName(thisFile), "..", ".."));
    }
}
