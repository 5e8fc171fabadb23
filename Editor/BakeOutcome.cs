using System.Collections.Generic;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>What a bake made.</summary>
    sealed class BakeOutcome
    {
        public GameObject Prefab;
        public GPUAnimData Data;

        /// <summary>The plan as it was baked (see <see cref="BakePlanSummary"/>).</summary>
        public string Summary;

        /// <summary>Channels dropped or filled, stale assets deleted; one sentence each.</summary>
        public readonly List<string> Notes = new List<string>();
    }
}
