using GPUAnimBaker.Internal;
using UnityEngine;

namespace GPUAnimBaker
{
    /// <summary>Writes bake results into materials, so artists never type sampler params.</summary>
    public static class GPUAnimMaterials
    {
        /// <summary>Sets <c>_SamplerParams</c> and <c>_SamplerScale</c> for the precision mode of a bake.</summary>
        public static void SetSamplerParams(Material material, Precision precision, SamplerParams samplerParams)
        {
            samplerParams.ToShaderParams(precision, out var x, out var y, out var z, out var w);
            material.SetVector(GPUAnimPropertyIds.SamplerParams, new Vector4(x, y, z, w));
            material.SetVector(GPUAnimPropertyIds.SamplerScale,
                new Vector4(samplerParams.ScaleX, samplerParams.ScaleY, samplerParams.ScaleZ, 0f));
        }

        /// <summary>Enables the keyword of <paramref name="precision"/> and disables the other precision keywords.</summary>
        public static void SetPrecision(Material material, Precision precision)
        {
            foreach (var keyword in ShaderKeywords.AllPrecisions) material.DisableKeyword(keyword);
            material.EnableKeyword(ShaderKeywords.Of(precision));
        }

        /// <summary>
        /// Sets the keywords and render state of <paramref name="settings"/> (one keyword per group,
        /// blend factors, ZWrite, channel mask, queue, RenderType), as the material panel does.
        /// </summary>
        public static void ApplySettings(Material material, MaterialSettings settings)
        {
            var state = MaterialSetup.Apply(settings);
            foreach (var keyword in state.DisabledKeywords) material.DisableKeyword(keyword);
            foreach (var keyword in state.EnabledKeywords) material.EnableKeyword(keyword);
            material.SetFloat("_SrcBlend", state.SrcBlend);
            material.SetFloat("_DstBlend", state.DstBlend);
            material.SetFloat("_ZWrite", state.ZWrite);
            material.SetFloat("_ColorMask", state.ColorMask);
            material.SetOverrideTag("RenderType", state.RenderType);
            material.renderQueue = state.RenderQueue;
        }

        /// <summary>
        /// Sets the afterimage steps of <paramref name="material"/>: the alpha each copy loses, the
        /// seconds of animation between copies, and each copy's object-space offset (the drifting
        /// looks). The copies themselves are in the baked mesh (the bake window's afterimage copies).
        /// </summary>
        public static void SetAfterimageSteps(Material material, float fadeStep, float animStep, Vector3 offsetStep)
        {
            material.SetFloat(GPUAnimPropertyIds.FadeStep, fadeStep);
            material.SetFloat(GPUAnimPropertyIds.AnimStep, animStep);
            material.SetVector(GPUAnimPropertyIds.OffsetStep, new Vector4(offsetStep.x, offsetStep.y, offsetStep.z, 0f));
        }

        /// <summary>The settings a material's keywords and render state express.</summary>
        public static MaterialSettings ReadSettings(Material material) =>
            MaterialSetup.Read(material.shaderKeywords, (int)material.GetFloat("_ColorMask"), material.renderQueue);

        /// <summary>
        /// Sets everything a bake decides (the "Material properties" of Documentation~/bundle-format.md)
        /// for playing clip <paramref name="clip"/> of <paramref name="data"/>.
        /// </summary>
        public static void Apply(Material material, GPUAnimData data, int clip)
        {
            var row = data.Clips[clip];
            var maps = data.Maps[row.Map];
            material.SetTexture(GPUAnimPropertyIds.AnimMap, maps.Map);
            material.SetTexture(GPUAnimPropertyIds.AnimMapLow, maps.Low);
            // Lit shaders: the baked normals, or flat shading where the bake stored none.
            if (material.HasProperty(GPUAnimPropertyIds.AnimNormalMap))
            {
                material.SetTexture(GPUAnimPropertyIds.AnimNormalMap, maps.Normals);
                material.SetFloat(GPUAnimPropertyIds.HasAnimNormals, maps.Normals != null ? 1f : 0f);
            }
            SetSamplerParams(material, data.Precision, data.SamplerParams);
            material.SetVector(GPUAnimPropertyIds.AnimClip, row.ShaderVector);
            material.SetFloat(GPUAnimPropertyIds.AnimLength, row.Length);
            material.SetFloat(GPUAnimPropertyIds.CopyCount, data.Copies);
            // Keep what an artist chose on a re-baked material; a new one gets a consistent set.
            var settings = MaterialSetup.IsConsistent(material.shaderKeywords) ? ReadSettings(material) : MaterialSetup.DefaultsFor(data.Copies, data.Precision);
            settings.Precision = data.Precision;
            settings.NormalMap = NormalMapRule.Applies(material.HasProperty(GPUAnimPropertyIds.BumpMap),
                material.HasProperty(GPUAnimPropertyIds.BumpMap) && material.GetTexture(GPUAnimPropertyIds.BumpMap) != null, maps.Normals != null);
            ApplySettings(material, settings);
        }
    }
}
