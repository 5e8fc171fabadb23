namespace GPUAnimBaker
{
    /// <summary>
    /// Whether a bake saves its assets readable from scripts (Read/Write). A readable texture or mesh
    /// keeps a second, CPU copy of its data in players, so both are saved not readable unless
    /// <see cref="MeshBuildSettings.KeepReadable"/> is on. One exception keeps default builds correct:
    /// Unity's Vertex Compression (whose default includes TexCoord2) stores a compressed uv channel as
    /// half floats, which hold whole numbers exactly only up to 2048, and it compresses only meshes
    /// with Read/Write disabled (Unity 6 manual, "Configure vertex compression"). So a mesh whose uv3
    /// values (vertex id 0 .. vertices - 1, copy index 0 .. copies - 1) go past 2048 is saved readable.
    /// </summary>
    internal static class Readability
    {
        /// <summary>Largest whole number from which every smaller one is exact in half floats: 0 .. 2048.</summary>
        public const int HalfExactIntegers = 2048;

        /// <summary>The largest value uv3 holds: the last vertex id or the last copy index.</summary>
        public static int LargestId(int vertexCount, int copies) => System.Math.Max(System.Math.Max(vertexCount, copies) - 1, 0);

        /// <summary>Whether every uv3 value survives a round trip through half floats.</summary>
        public static bool IdsFitHalfFloats(int vertexCount, int copies) => LargestId(vertexCount, copies) <= HalfExactIntegers;

        /// <summary>The baked mesh is saved readable when asked to, or when its ids do not fit half floats.</summary>
        public static bool MeshReadable(bool keepReadable, int vertexCount, int copies) =>
            keepReadable || !IdsFitHalfFloats(vertexCount, copies);

        /// <summary>Maps are never vertex-compressed: they follow the option alone.</summary>
        public static bool MapsReadable(bool keepReadable) => keepReadable;

        /// <summary>The bake plan's line: "Readable in players: no (ids fit half floats)".</summary>
        public static string Describe(bool keepReadable, int vertexCount, int copies)
        {
            if (keepReadable) return "Readable in players: yes, maps and mesh (Keep readable: each keeps a CPU copy)";
            if (IdsFitHalfFloats(vertexCount, copies)) return "Readable in players: no (ids fit half floats)";
            return $"Readable in players: maps no, mesh yes (ids up to {LargestId(vertexCount, copies)} exceed half floats; " +
                   "Vertex Compression leaves a Read/Write mesh whole)";
        }
    }
}
