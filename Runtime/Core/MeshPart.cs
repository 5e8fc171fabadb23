using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// The mesh data of one skinned renderer, engine-free: what the Unity baker reads from BakeMesh
    /// output, already in the model's root space. Channels the source lacks are null.
    /// </summary>
    internal sealed class MeshPart
    {
        /// <summary>What the part came from (the renderer's path), used in error messages.</summary>
        public string Name;

        public int VertexCount;

        /// <summary>3 floats a vertex, or null.</summary>
        public float[] Normals;

        /// <summary>4 floats a vertex, or null.</summary>
        public float[] Tangents;

        /// <summary>4 floats (rgba) a vertex, or null.</summary>
        public float[] Colors;

        /// <summary>Per Unity uv channel 0..7: <see cref="UvDimensions"/> floats a vertex, or null.</summary>
        public readonly float[][] Uvs = new float[8][];

        /// <summary>Components (2 to 4) of each uv channel that is present.</summary>
        public readonly int[] UvDimensions = new int[8];

        /// <summary>Triangle index lists, one per submesh, indexing this part's vertices.</summary>
        public readonly List<int[]> Submeshes = new List<int[]>();

        /// <summary>Per submesh: index of its material in the model's list of distinct materials.</summary>
        public readonly List<int> Materials = new List<int>();
    }
}
