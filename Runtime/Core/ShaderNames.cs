namespace GPUAnimBaker
{
    /// <summary>How a package shader lights the animation (the material panel's Lighting choice).</summary>
    internal enum ShaderLighting
    {
        /// <summary>GPUAnimBaker/Unlit, GPUAnimBaker/URP/Unlit: colour only; the bake needs no normals.</summary>
        Unlit,
        /// <summary>GPUAnimBaker/Lit, GPUAnimBaker/URP/Lit: lit with the baked normals.</summary>
        Lit
    }

    /// <summary>Names of the package's shaders (Shaders/), for Shader.Find and the command line.</summary>
    internal static class ShaderNames
    {
        /// <summary>Shaders/GPUAnimUnlit.shader, Built-in Render Pipeline: the default for baked materials.</summary>
        public const string Unlit = "GPUAnimBaker/Unlit";

        /// <summary>Shaders/GPUAnimUnlitURP.shader, Universal Render Pipeline.</summary>
        public const string UrpUnlit = "GPUAnimBaker/URP/Unlit";

        /// <summary>Shaders/GPUAnimLit.shader, Built-in Render Pipeline, lit with the baked normals.</summary>
        public const string Lit = "GPUAnimBaker/Lit";

        /// <summary>Shaders/GPUAnimLitURP.shader, Universal Render Pipeline, lit with the baked normals.</summary>
        public const string UrpLit = "GPUAnimBaker/URP/Lit";

        /// <summary>Every package shader.</summary>
        public static readonly string[] All = { Unlit, UrpUnlit, Lit, UrpLit };

        /// <summary>The shader for a project: URP's when a scriptable render pipeline is active, else Built-in's; lit or unlit.</summary>
        public static string ForPipeline(bool scriptableRenderPipeline, bool lit = false) =>
            scriptableRenderPipeline ? (lit ? UrpLit : UrpUnlit) : (lit ? Lit : Unlit);

        /// <summary>Whether <paramref name="name"/> is one of the package's shaders.</summary>
        public static bool IsPackageShader(string name) => System.Array.IndexOf(All, name) >= 0;

        /// <summary>Whether <paramref name="name"/> is a package shader for URP.</summary>
        public static bool IsUrp(string name) => name == UrpUnlit || name == UrpLit;

        /// <summary>Whether <paramref name="name"/> is a package lit shader.</summary>
        public static bool IsLit(string name) => name == Lit || name == UrpLit;

        /// <summary>
        /// The package shader of the same pipeline as <paramref name="name"/>, lit or unlit (the material panel's
        /// Lighting choice); <paramref name="name"/> itself when it is no package shader.
        /// </summary>
        public static string WithLighting(string name, bool lit) => IsPackageShader(name) ? ForPipeline(IsUrp(name), lit) : name;

        /// <summary>
        /// The shader to bake with: the one chosen, unless it is empty or a package shader of the other pipeline (which
        /// would draw magenta), then the project's pipeline's shader, lit when the chosen one was.
        /// </summary>
        public static string Choose(string chosen, bool scriptableRenderPipeline)
        {
            if (string.IsNullOrEmpty(chosen)) return ForPipeline(scriptableRenderPipeline);
            if (IsPackageShader(chosen) && IsUrp(chosen) != scriptableRenderPipeline) return ForPipeline(scriptableRenderPipeline, IsLit(chosen));
            return chosen;
        }
    }
}
