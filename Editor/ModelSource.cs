using System.Collections.Generic;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>A model or prefab asset read for baking: its facts, and the Unity objects the facts came from.</summary>
    sealed class ModelSource
    {
        public GameObject Asset;
        public ModelFacts Facts;

        /// <summary>The distinct source materials (null for an empty slot), in the order of <see cref="ModelFacts.Materials"/>.</summary>
        public readonly List<Material> Materials = new List<Material>();
    }
}
