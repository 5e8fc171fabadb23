namespace GPUAnimBaker
{
    /// <summary>Names of the package's shaders (Shaders/), for Shader.Find and the command line.</summary>
    internal static class ShaderNames
    {
        /// <summary>Shaders/GPUAnimUnlit.shader, Built-in Render Pipeline: the default for baked materials.</summary>
        public const string Unlit = "GPUAnimBaker/Unlit";

        /// <summary>Shaders/GPUAnimUnlitURP.shader, Universal Render Pipeline.</summary>
        public const string UrpUnlit = "GPUAnimBaker/URP/Unlit";

        /// <summary>The shader for a project: URP's when a scriptable render pipeline is active, else Built-in's.</summary>
        public static string ForPipeline(bool scriptableRenderPipeline) => scriptableRenderPipeline ? UrpUnlit : Unlit;

        /// <summary>
        /// The shader to bake with: the one chosen, unless it is empty or the other pipeline's default
        /// (a default that would draw magenta), then the project's default.
        /// </summary>
        public static string Choose(string chosen, bool scriptableRenderPipeline)
        {
            if (string.IsNullOrEmpty(chosen) || chosen == ForPipeline(!scriptableRenderPipeline)) return ForPipeline(scriptableRenderPipeline);
            return chosen;
        }
    }
}
