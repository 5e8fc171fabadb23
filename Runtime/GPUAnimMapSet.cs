using System;
using UnityEngine;

namespace GPUAnimBaker
{
    /// <summary>
    /// The textures of a map set: <c>_AnimMap</c>, <c>_AnimMapLow</c> in rgb24x2, and the normals' texture when
    /// the bake stored normals. They share one texel address.
    /// </summary>
    [Serializable]
    public struct GPUAnimMapSet
    {
        [SerializeField] Texture2D map;
        [SerializeField] Texture2D low;
        [SerializeField] Texture2D normals;

        public GPUAnimMapSet(Texture2D map, Texture2D low, Texture2D normals = null)
        {
            this.map = map;
            this.low = low;
            this.normals = normals;
        }

        /// <summary>The positions (the high bytes in rgb24x2).</summary>
        public Texture2D Map => map;

        /// <summary>The low bytes of rgb24x2; null in the other precision modes.</summary>
        public Texture2D Low => low;

        /// <summary>The normals (oct24), or null when the bake stored none.</summary>
        public Texture2D Normals => normals;
    }
}
