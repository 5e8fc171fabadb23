using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>What the bake needs to know of a model before sampling it, read from its Unity objects.</summary>
    internal sealed class ModelFacts
    {
        /// <summary>Project path of the model or prefab, for example <c>Assets/Models/Fox.fbx</c>.</summary>
        public string AssetPath = "";

        public string AssetGuid = "";

        /// <summary>SkinnedMeshRenderers with a mesh.</summary>
        public int SkinnedRenderers;

        /// <summary>Vertices of all skinned meshes together (one copy).</summary>
        public int VertexCount;

        /// <summary>Triangle indices of all skinned meshes together (one copy), for the memory estimate.</summary>
        public int IndexCount;

        /// <summary>Whether the model has an Animation component (Legacy) to sample with.</summary>
        public bool HasAnimation;

        public readonly List<ClipChoice> Clips = new List<ClipChoice>();

        /// <summary>Names of the distinct source materials, in the order the baked materials are made.</summary>
        public readonly List<string> Materials = new List<string>();

        /// <summary>Each skinned renderer's SkinQuality as Unity numbers it (0 Auto, 1, 2, 4 bones).</summary>
        public readonly List<int> SkinQualities = new List<int>();
    }
}
