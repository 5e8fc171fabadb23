using UnityEngine;
using UnityEngine.Rendering;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// The shader baked materials get unless the artist picks another: the project's pipeline decides
    /// (URP's shader when a scriptable render pipeline is active, by the quality level's or the
    /// Graphics settings' pipeline asset: GraphicsSettings.currentRenderPipeline; renderPipelineAsset is
    /// obsolete in Unity 6). The bake window also holds the
    /// Built-in one as a default reference in BakeWindow.cs.meta; batch mode looks it up by name.
    /// </summary>
    static class ShaderDefaults
    {
        static bool Scriptable => GraphicsSettings.currentRenderPipeline != null;

        /// <summary>The shader named <paramref name="chosen"/>, or the project's default for an empty or other-pipeline default name.</summary>
        public static Shader Choose(string chosen) => Shader.Find(ShaderNames.Choose(chosen, Scriptable));

        /// <summary>Whether <paramref name="shader"/> lights with baked normals: it declares <see cref="ShaderPropertyNames.AnimNormalMap"/>.</summary>
        public static bool ReadsNormals(Shader shader) => shader != null && shader.FindPropertyIndex(ShaderPropertyNames.AnimNormalMap) >= 0;

        /// <summary><paramref name="chosen"/>, or the project's default shader when it is null or the other pipeline's default.</summary>
        public static Shader Choose(Shader chosen) => chosen != null && ShaderNames.Choose(chosen.name, Scriptable) == chosen.name ? chosen : Choose(chosen != null ? chosen.name : "");
    }
}
