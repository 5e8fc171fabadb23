using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// The merged mesh of a bake, engine-free. Copy c holds vertices [c * BaseVertexCount,
    /// (c + 1) * BaseVertexCount); copy 0 is the live pose.
    /// </summary>
    internal sealed class BakedMesh
    {
        /// <summary>Vertices of one copy: the vertex ids 0 .. BaseVertexCount-1 address the map.</summary>
        public int BaseVertexCount;

        public int Copies;

        public int VertexCount => BaseVertexCount * Copies;

        /// <summary>True when the mesh needs 32-bit indices (more than 65535 vertices).</summary>
        public bool Uses32BitIndices;

        /// <summary>3 floats a vertex: the first frame of the first clip, in the model's root space.</summary>
        public float[] Positions;

        /// <summary>Kept channels, or null: 3, 4 and 4 floats a vertex.</summary>
        public float[] Normals, Tangents, Colors;

        /// <summary>Kept uv channels by Unity index (never 2, which holds the ids), or null.</summary>
        public readonly float[][] Uvs = new float[8][];

        public readonly int[] UvDimensions = new int[8];

        /// <summary>uv3 (Unity uv channel 2): 2 floats a vertex, x = vertex id, y = copy index.</summary>
        public float[] VertexIds;

        /// <summary>One triangle list per distinct material; each holds every copy, oldest first, the live pose last.</summary>
        public int[][] Submeshes;

        /// <summary>Index in the model's material list of each submesh.</summary>
        public int[] Materials;

        /// <summary>Bounds over every frame of every clip and every trail offset.</summary>
        public Bounds3 Bounds;

        /// <summary>Channels the mesh holds besides positions and uv3.</summary>
        public MeshChannels Kept;

        /// <summary>What the build dropped or filled, one sentence each, for the bake report.</summary>
        public readonly List<string> Notes = new List<string>();
    }
}
