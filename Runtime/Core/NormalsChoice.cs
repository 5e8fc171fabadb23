namespace GPUAnimBaker
{
    /// <summary>Whether a bake stores the animated normals (the bake window's and the command line's choice).</summary>
    internal enum NormalsChoice
    {
        /// <summary>Stored when the bake's shader reads them (a lit shader), left out for an unlit one.</summary>
        Auto,
        /// <summary>Always stored, in <see cref="NormalsRule.DefaultEncoding"/>.</summary>
        On,
        /// <summary>Never stored.</summary>
        Off
    }

    /// <summary>What a <see cref="NormalsChoice"/> means for one bake.</summary>
    internal static class NormalsRule
    {
        /// <summary>The normal encoding a bake uses unless told another: 24-bit octahedral, mobile-safe RGB24.</summary>
        public const string DefaultEncoding = "oct24";

        /// <summary>
        /// The normal encoding to store (<see cref="BakeSettings.Normals"/>), or null for none, for a bake whose shader
        /// reads baked normals or not (it declares the normal map property).
        /// </summary>
        public static string Resolve(NormalsChoice choice, bool shaderReadsNormals) =>
            choice == NormalsChoice.On || (choice == NormalsChoice.Auto && shaderReadsNormals) ? DefaultEncoding : null;

        /// <summary>The plan's line for the normals a bake stores.</summary>
        public static string Describe(string encoding) =>
            string.IsNullOrEmpty(encoding)
                ? "Normals: not stored (the shader lights nothing, or the bake was told to leave them out)"
                : $"Normals: stored as {encoding}, within {NormalOct24.BoundDegrees} degrees of the sampled ones, for lit shaders";
    }
}
