namespace GPUAnimBaker
{
    /// <summary>Names of the package's shaders (Shaders/), for Shader.Find and the command line.</summary>
    public static class ShaderNames
    {
        /// <summary>Shaders/GPUAnimUnlit.shader, Built-in Render Pipeline: the default for baked materials.</summary>
        public const string Unlit = "GPUAnimBaker/Unlit";

        /// <summary>Shaders/GPUAnimUnlitURP.shader, Universal Render Pipeline.</summary>
        public const string UrpUnlit = "GPUAnimBaker/URP/Unlit";
    }
}
