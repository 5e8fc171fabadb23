using UnityEngine;

namespace GPUAnimBaker.Internal
{
    /// <summary>Property ids of the package's shader properties, and the per-instance writes into a block.</summary>
    internal static class GPUAnimPropertyIds
    {
        public static readonly int AnimMap = Shader.PropertyToID(ShaderPropertyNames.AnimMap);
        public static readonly int AnimMapLow = Shader.PropertyToID(ShaderPropertyNames.AnimMapLow);
        public static readonly int AnimNormalMap = Shader.PropertyToID(ShaderPropertyNames.AnimNormalMap);
        public static readonly int HasAnimNormals = Shader.PropertyToID(ShaderPropertyNames.HasAnimNormals);
        public static readonly int BumpMap = Shader.PropertyToID(ShaderPropertyNames.BumpMap);
        public static readonly int AnimMapTexelSize = Shader.PropertyToID(ShaderPropertyNames.AnimMap + "_TexelSize");
        public static readonly int SamplerParams = Shader.PropertyToID(ShaderPropertyNames.SamplerParams);
        public static readonly int SamplerScale = Shader.PropertyToID(ShaderPropertyNames.SamplerScale);
        public static readonly int CopyCount = Shader.PropertyToID(ShaderPropertyNames.CopyCount);
        public static readonly int FadeStep = Shader.PropertyToID(ShaderPropertyNames.FadeStep);
        public static readonly int AnimStep = Shader.PropertyToID(ShaderPropertyNames.AnimStep);
        public static readonly int OffsetStep = Shader.PropertyToID(ShaderPropertyNames.OffsetStep);
        public static readonly int AnimClip = Shader.PropertyToID(ShaderPropertyNames.AnimClip);
        public static readonly int AnimLength = Shader.PropertyToID(ShaderPropertyNames.AnimLength);
        public static readonly int AnimTime = Shader.PropertyToID(ShaderPropertyNames.AnimTime);
        public static readonly int AnimFade = Shader.PropertyToID(ShaderPropertyNames.AnimFade);
        public static readonly int AnimClipFrom = Shader.PropertyToID(ShaderPropertyNames.AnimClipFrom);
        public static readonly int AnimTimeFrom = Shader.PropertyToID(ShaderPropertyNames.AnimTimeFrom);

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
            if (maps.Map != null)
            {
                block.SetTexture(AnimMap, maps.Map);
                // Written too: the decode addresses texels with it.
                block.SetVector(AnimMapTexelSize, new Vector4(1f / maps.Map.width, 1f / maps.Map.height, maps.Map.width, maps.Map.height));
            }
            if (maps.Low != null) block.SetTexture(AnimMapLow, maps.Low);
            if (maps.Normals != null) block.SetTexture(AnimNormalMap, maps.Normals);
        }

        static Vector4 Vector(Float4 v) => new Vector4(v.X, v.Y, v.Z, v.W);
    }
}
