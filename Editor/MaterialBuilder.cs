using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>Makes the GPU-animation material of one source material; the bake's own properties are set by <see cref="GPUAnimMaterials"/>.</summary>
    static class MaterialBuilder
    {
        static readonly string[] ColorTextures = { "_MainTex", "_BaseMap" };
        static readonly string[] Colors = { "_Color", "_BaseColor" };
        const string TargetTexture = "_MainTex";
        const string TargetColor = "_Color";

        /// <summary>
        /// A new material with <paramref name="shader"/> that keeps the source's colour texture and colour, and with
        /// <paramref name="normalMap"/> (<see cref="NormalMapRule.CopyFromSource"/>) its normal map and strength
        /// (Standard's and URP Lit's <c>_BumpMap</c>, <c>_BumpScale</c>), where the shader has them.
        /// </summary>
        public static Material Create(Shader shader, Material source, string name, bool normalMap)
        {
            // Instancing on: every player has a property block, which keeps it out of the SRP Batcher.
            var material = new Material(shader) { name = name, enableInstancing = true };
            if (source == null) return material;
            foreach (var property in ColorTextures)
            {
                if (!source.HasProperty(property) || !material.HasProperty(TargetTexture)) continue;
                material.SetTexture(TargetTexture, source.GetTexture(property));
                material.SetTextureScale(TargetTexture, source.GetTextureScale(property));
                material.SetTextureOffset(TargetTexture, source.GetTextureOffset(property));
                break;
            }
            foreach (var property in Colors)
            {
                if (!source.HasProperty(property) || !material.HasProperty(TargetColor)) continue;
                material.SetColor(TargetColor, source.GetColor(property));
                break;
            }
            if (normalMap && source.HasProperty(ShaderPropertyNames.BumpMap) && material.HasProperty(ShaderPropertyNames.BumpMap))
            {
                var bump = source.GetTexture(ShaderPropertyNames.BumpMap);
                material.SetTexture(ShaderPropertyNames.BumpMap, bump);
                material.SetTextureScale(ShaderPropertyNames.BumpMap, source.GetTextureScale(ShaderPropertyNames.BumpMap));
                material.SetTextureOffset(ShaderPropertyNames.BumpMap, source.GetTextureOffset(ShaderPropertyNames.BumpMap));
                if (source.HasProperty(ShaderPropertyNames.BumpScale))
                    material.SetFloat(ShaderPropertyNames.BumpScale, source.GetFloat(ShaderPropertyNames.BumpScale));
            }
            return material;
        }

        /// <summary>
        /// Points an existing baked material at <paramref name="shader"/> when it has another; every
        /// property an artist set (colour, afterimage settings) is kept.
        /// </summary>
        public static void Update(Material material, Shader shader)
        {
            if (material.shader != shader) material.shader = shader;
        }
    }
}
