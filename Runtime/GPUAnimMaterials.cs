using UnityEngine;

namespace GPUAnimBaker
{
    /// <summary>Writes bake results into materials, so artists never type sampler params.</summary>
    public static class GPUAnimMaterials
    {
        static readonly int SamplerParamsId = Shader.PropertyToID(ShaderPropertyNames.SamplerParams);
        static readonly int SamplerScaleId = Shader.PropertyToID(ShaderPropertyNames.SamplerScale);

        /// <summary>Sets <c>_SamplerParams</c> and <c>_SamplerScale</c> for the precision mode of a bake.</summary>
        public static void SetSamplerParams(Material material, Precision precision, SamplerParams samplerParams)
        {
            samplerParams.ToShaderParams(precision, out var x, out var y, out var z, out var w);
            material.SetVector(SamplerParamsId, new Vector4(x, y, z, w));
            material.SetVector(SamplerScaleId,
                new Vector4(samplerParams.ScaleX, samplerParams.ScaleY, samplerParams.ScaleZ, 0f));
        }
    }
}
