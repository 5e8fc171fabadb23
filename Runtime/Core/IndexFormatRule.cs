namespace GPUAnimBaker
{
    /// <summary>The mesh index format a bake needs, and the limits of vertex ids and copies.</summary>
    internal static class IndexFormatRule
    {
        /// <summary>Most vertices 16-bit indices address, as Unity documents it.</summary>
        public const int MaxUInt16Vertices = 65535;

        /// <summary>Most vertices a baked mesh may have: vertex ids are floats, exact integers up to 2^24.</summary>
        public const int MaxVertices = 1 << 24;

        /// <summary>Most copies an afterimage trail may have.</summary>
        public const int MaxCopies = 32;

        /// <summary>
        /// Whether <paramref name="vertexCount"/> vertices times <paramref name="copies"/> need 32-bit
        /// indices. Throws when the copies are out of range, or the mesh needs 32-bit indices and
        /// <paramref name="allow32Bit"/> is false, or it is beyond what any index format holds.
        /// </summary>
        public static bool Needs32Bit(string subject, int vertexCount, int copies, bool allow32Bit)
        {
            if (copies < 1 || copies > MaxCopies)
                throw new BakeException(subject, $"the afterimage copy count is {copies}; use 1 (no trail) to {MaxCopies}");
            var total = (long)vertexCount * copies;
            if (total > MaxVertices)
                throw new BakeException(subject, TooMany(vertexCount, copies, total, MaxVertices, "a baked mesh may have",
                    "use a lighter mesh"));
            if (total <= MaxUInt16Vertices) return false;
            if (!allow32Bit)
                throw new BakeException(subject, TooMany(vertexCount, copies, total, MaxUInt16Vertices, "16-bit indices address",
                    "allow 32-bit indices (some old mobile GPUs do not support them)"));
            return true;
        }

        static string TooMany(int vertexCount, int copies, long total, int limit, string what, string otherFix)
        {
            var text = $"{vertexCount} vertices x {copies} copies = {total} vertices, more than {what} ({limit}); ";
            var fitting = limit / System.Math.Max(1, vertexCount);
            return fitting >= 1 ? text + $"lower the afterimage copy count to {fitting} or less, or {otherFix}" : text + otherFix;
        }
    }
}
