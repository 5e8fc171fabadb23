using System;
using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// Batch-mode entry point for build pipelines:
    /// <c>Unity -batchmode -projectPath P -executeMethod GPUAnimBaker.Editor.GPUAnimCommandLine.Bake -gpuanim-model Assets/Fox.fbx</c>
    /// (see <see cref="CommandLineOptions.Usage"/>). Exits 0 when every model baked, 1 otherwise.
    /// </summary>
    public static class GPUAnimCommandLine
    {
        public static void Bake()
        {
            var code = 1;
            try
            {
                var options = CommandLineOptions.Parse(Environment.GetCommandLineArgs());
                var shader = ShaderDefaults.Choose(options.ShaderName);
                if (shader == null)
                    throw new BakeException(options.ShaderName, $"no shader of this name; pass -gpuanim-shader {ShaderNames.Unlit}, {ShaderNames.Lit}, {ShaderNames.UrpUnlit} or {ShaderNames.UrpLit}");
                options.Settings.Normals = NormalsRule.Resolve(options.Normals, ShaderDefaults.ReadsNormals(shader));
                var failures = BatchBaker.BakePaths(options.Models, options.Settings, options.Mesh, options.SampleRate, shader,
                    options.ExportFolder, options.Normalize);
                code = failures.Count == 0 ? 0 : 1;
                Debug.Log($"GPU Anim Baker: {options.Models.Count - failures.Count} of {options.Models.Count} model(s) baked");
            }
            catch (BakeException e)
            {
                Debug.LogError("GPU Anim Baker: " + e.OneLine);
            }
            if (Application.isBatchMode) EditorApplication.Exit(code);
        }
    }
}
