using System.Collections.Generic;
using UnityEditor;
using UnityEditor.Build;
using UnityEditor.Build.Reporting;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace GPUAnimBaker.Editor
{
    /// <summary>Fails a player build of a scene whose GPU-animated renderers are Batching Static (see <see cref="BuildGuard.StaticBatchingProblem"/>).</summary>
    sealed class GPUAnimStaticBatchingGuard : IProcessSceneWithReport
    {
        public int callbackOrder => 0;

        public void OnProcessScene(Scene scene, BuildReport report)
        {
            // Entering play mode processes scenes too, with no report: static batching then is the Editor's own business.
            if (report == null) return;
            var found = new List<string>();
            foreach (var root in scene.GetRootGameObjects())
                foreach (var renderer in root.GetComponentsInChildren<MeshRenderer>(true))
                    if (IsAnimated(renderer) && GameObjectUtility.AreStaticEditorFlagsSet(renderer.gameObject, StaticEditorFlags.BatchingStatic))
                        found.Add(PathOf(renderer.transform));
            var problem = BuildGuard.StaticBatchingProblem(scene.path, found);
            if (problem != null) throw new BuildFailedException("GPU Anim Baker: " + problem);
        }

        /// <summary>Drawn with a material of the package's shaders (one that has the clip's time, as GPUAnimPlayer tells them).</summary>
        static bool IsAnimated(Renderer renderer)
        {
            foreach (var material in renderer.sharedMaterials)
                if (material != null && material.HasProperty(ShaderPropertyNames.AnimTime)) return true;
            return false;
        }

        static string PathOf(Transform transform)
        {
            var path = transform.name;
            for (var parent = transform.parent; parent != null; parent = parent.parent) path = parent.name + "/" + path;
            return path;
        }
    }
}
