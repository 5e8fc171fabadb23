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
        public string Choose_KeepsAChoiceButNotTheOtherPipelinesDefault(string chosen, bool scriptable) =>
            ShaderNames.Choose(chosen, scriptable);
    }
}
