using System;
using UnityEngine;

namespace GPUAnimBaker
{
    /// <summary>The one or two textures of a map set: <c>_AnimMap</c>, and <c>_AnimMapLow</c> in rgb24x2.</summary>
    [Serializable]
    public struct GPUAnimMapSet
    {
        [SerializeField] Texture2D map;
        [SerializeField] Texture2D low;

        public GPUAnimMapSet(Texture2D map, Texture2D low)
        {
            this.map = map;
            this.low = low;
        }

        /// <summary>The positions (the high bytes in rgb24x2).</summary>
        public Texture2D Map => map;

        /// <summary>The low bytes of rgb24x2; null in the other precision modes.</summary>
        public Texture2D Low => low;
    }
}
