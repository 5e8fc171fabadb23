namespace GPUAnimBaker
{
    /// <summary>Mesh options an artist chooses in the bake window.</summary>
    public sealed class MeshBuildSettings
    {
        /// <summary>Source channels to keep; see <see cref="MeshChannelNames.Default"/> for why the default is uv only.</summary>
        public MeshChannels Keep = MeshChannelNames.Default;

        /// <summary>Copies of the mesh: 1 is the live pose alone, more make an afterimage trail.</summary>
        public int Copies = 1;

        /// <summary>Whether the mesh may use 32-bit indices when 16-bit ones cannot address it (some old mobile GPUs lack them).</summary>
        public bool Allow32BitIndices = true;

        /// <summary>Largest offset one trail copy may be moved from the previous one (model units): the largest <c>_OffsetStep</c> the material will use, so bounds hold the trail.</summary>
        public float MaxOffsetStepX, MaxOffsetStepY, MaxOffsetStepZ;

        /// <summary>
        /// Keep the maps and the baked mesh readable from scripts (Read/Write) in players, for CPU access
        /// to their data. Off by default: a readable texture or mesh keeps a second copy in CPU memory.
        /// </summary>
        public bool KeepReadable;
    }
}
