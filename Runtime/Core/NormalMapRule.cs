namespace GPUAnimBaker
{
    /// <summary>
    /// When a baked material uses a tangent-space normal map. The lit shaders turn the mesh's bind-pose tangent
    /// frame with the baked normal, so a normal map needs baked normals (a lit bake) and a mesh that keeps its
    /// normals and tangents (<see cref="MeshChannels"/>).
    /// </summary>
    internal static class NormalMapRule
    {
        /// <summary>The mesh channels a normal map reads.</summary>
        public const MeshChannels Needs = MeshChannels.Normals | MeshChannels.Tangents;

        /// <summary>Whether the mesh a bake keeps has what a normal map reads.</summary>
        public static bool MeshCanUse(MeshChannels keep) => (keep & Needs) == Needs;

        /// <summary>
        /// Whether a material gets the normal map keyword: a shader with the normal map property (a lit one),
        /// a normal map assigned, and the baked normals it turns the tangent frame with.
        /// </summary>
        public static bool Applies(bool shaderHasNormalMap, bool normalMapAssigned, bool bakedNormals) =>
            shaderHasNormalMap && normalMapAssigned && bakedNormals;

        /// <summary>
        /// Whether a new baked material takes its source material's normal map: the bake stores normals and its
        /// mesh keeps normals and tangents.
        /// </summary>
        public static bool CopyFromSource(string normalsEncoding, MeshChannels keep) =>
            !string.IsNullOrEmpty(normalsEncoding) && MeshCanUse(keep);

        /// <summary>The plan's line on the source materials' normal maps, for a bake that stores normals; null otherwise.</summary>
        public static string Describe(string normalsEncoding, MeshChannels keep)
        {
            if (string.IsNullOrEmpty(normalsEncoding)) return null;
            return MeshCanUse(keep)
                ? "Normal maps: the source materials' normal maps are kept (the mesh keeps normals and tangents)"
                : "Normal maps: left out; keep the mesh's normals and tangents to use the source materials' normal maps";
        }
    }
}
