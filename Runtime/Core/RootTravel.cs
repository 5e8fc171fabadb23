namespace GPUAnimBaker
{
    /// <summary>
    /// The travel of a clip's root bone, taken out of each frame when the bake keeps clips in place.
    /// Most rigs carry root motion on a bone (the hips), not on the model's root object, so removing the
    /// root object's motion alone would leave a walk walking away. The bake removes the bone's horizontal
    /// (x, z) travel from the clip's start to its end, spread evenly over the clip: the sway within a
    /// cycle and every height (a jump's, a walk's bob) stay, and a looping clip ends where it starts.
    /// </summary>
    internal static class RootTravel
    {
        /// <summary>
        /// The offset (x, z, in the root's space) to subtract from every vertex of the frame at
        /// <paramref name="time"/>, for a root bone at (<paramref name="startX"/>, <paramref name="startZ"/>)
        /// at time 0 and (<paramref name="endX"/>, <paramref name="endZ"/>) at <paramref name="length"/>.
        /// </summary>
        public static void Offset(float startX, float startZ, float endX, float endZ, float time, float length,
            out float x, out float z)
        {
            var share = length > 0f ? time / length : 0f;
            if (share < 0f) share = 0f;
            if (share > 1f) share = 1f;
            x = (endX - startX) * share;
            z = (endZ - startZ) * share;
        }
    }
}
