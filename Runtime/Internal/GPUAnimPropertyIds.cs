using UnityEngine;

namespace GPUAnimBaker.Internal
{
    /// <summary>Property ids of the per-instance playback properties, and their writes into a block.</summary>
    internal static class GPUAnimPropertyIds
    {
        static readonly int AnimClip = Shader.PropertyToID(ShaderPropertyNames.AnimClip);
        static readonly int AnimLength = Shader.PropertyToID(ShaderPropertyNames.AnimLength);
        static readonly int AnimTime = Shader.PropertyToID(ShaderPropertyNames.AnimTime);
        static readonly int AnimFade = Shader.PropertyToID(ShaderPropertyNames.AnimFade);
        static readonly int AnimClipFrom = Shader.PropertyToID(ShaderPropertyNames.AnimClipFrom);
        static readonly int AnimTimeFrom = Shader.PropertyToID(ShaderPropertyNames.AnimTimeFrom);
        static readonly int AnimMap = Shader.PropertyToID(ShaderPropertyNames.AnimMap);
        static readonly int AnimMapLow = Shader.PropertyToID(ShaderPropertyNames.AnimMapLow);

        public static void Write(MaterialPropertyBlock block, PlaybackProperties p)
        {
            block.SetVector(AnimClip, Vector(p.Clip));
            block.SetFloat(AnimLength, p.Length);
            block.SetVector(AnimTime, Vector(p.Time));
            block.SetVector(AnimFade, Vector(p.Fade));
            block.SetVector(AnimClipFrom, Vector(p.ClipFrom));
            block.SetVector(AnimTimeFrom, Vector(p.TimeFrom));
        }

        public static void WriteMaps(MaterialPropertyBlock block, GPUAnimMapSet maps)
        {
            if (maps.Map != null) block.SetTexture(AnimMap, maps.Map);
            if (maps.Low != null) block.SetTexture(AnimMapLow, maps.Low);
        }

        static Vector4 Vector(Float4 v) => new Vector4(v.X, v.Y, v.Z, v.W);
    }
}
